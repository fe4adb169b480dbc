#!/usr/bin/env python3
"""Validates with Draft202012Validator (Debian's python3-jsonschema): every shipped diagram
(diagrams/**/*.json with "format": "superblock/1") against diagrams/superblock.schema.json, and
every case of tests/data/invalid/ whose .expect lacks "schema": false must fail it.
Usage: validate_schema.py SOURCE_DIR"""
import json
import pathlib
import sys

try:
    from jsonschema import Draft202012Validator
except ImportError:
    sys.exit("needs python3-jsonschema (apt-get install python3-jsonschema)")

root = pathlib.Path(sys.argv[1])
schema = json.loads((root / "diagrams/superblock.schema.json").read_text())
Draft202012Validator.check_schema(schema)
validator = Draft202012Validator(schema)

# Needs plugins/example, built out of tree: only its block type is unknown to the shipped schema.
OUT_OF_TREE = {"diagrams/examples/example_plugin_lag.json": [["blocks", 1, "type"]]}

failures = []
shipped = 0
for f in sorted(root.glob("diagrams/**/*.json")):
    doc = json.loads(f.read_text())
    if not (isinstance(doc, dict) and doc.get("format") == "superblock/1"):
        continue
    shipped += 1
    rel = f.relative_to(root).as_posix()
    errors = list(validator.iter_errors(doc))
    paths = sorted(list(e.absolute_path) for e in errors)
    if paths != OUT_OF_TREE.get(rel, []):
        failures.append(f"{rel}: " + "; ".join(f"/{'/'.join(map(str, e.absolute_path))}: {e.message[:200]}"
                                               for e in errors) if errors else f"{rel}: expected errors at {OUT_OF_TREE[rel]}")

def reject_constant(name):
    raise ValueError(f"{name} is not JSON")  # Python accepts NaN/Infinity; JSON does not


invalid = 0
corpus = root / "tests/data/invalid"
for expect_file in sorted(corpus.glob("*.expect")):
    expect = json.loads(expect_file.read_text())
    if expect.get("schema", True) is False:
        continue
    cases = [p for p in corpus.glob(expect_file.stem + ".*") if p.suffix != ".expect"]
    if len(cases) != 1:
        failures.append(f"{expect_file.name}: expected one case file, found {[p.name for p in cases]}")
        continue
    invalid += 1
    try:
        doc = json.loads(cases[0].read_bytes(), parse_constant=reject_constant)
    except (ValueError, UnicodeDecodeError):
        continue  # not JSON at all: no schema accepts it
    if validator.is_valid(doc):
        failures.append(f"{cases[0].name}: passes the schema, but its .expect does not say \"schema\": false")

print(f"{shipped} shipped diagrams validated, {invalid} invalid cases rejected")
if shipped < 25:
    failures.append(f"only {shipped} shipped diagrams found")
if invalid < 8:
    failures.append(f"only {invalid} schema-catchable invalid cases found")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
