#!/usr/bin/python3
"""Figures of a Superblock run or sweep folder, written to DIR/report/ (run by `superblock report`).

    report.py DIR

A run folder (run.json + signals.csv): one PNG per log group (the "group" of the diagram's log
entries, "signals" for entries without one), one subplot per log entry, its elements against time.
A sweep folder (results.csv): one PNG per swept variable, one subplot per collected column
(metrics, final and max_abs values) against that variable; cases that did not complete are drawn
as red crosses. Uses matplotlib (Agg backend).
"""
import csv
import json
import math
import os
import re
import stat
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def output_folder(out):
    """DIR/report, made 0755, or refused when it is a link, another user's, or writable by others
    (docs/reliability.md, "Trust model")."""
    os.makedirs(out, mode=0o755, exist_ok=True)
    st = os.lstat(out)
    if stat.S_ISLNK(st.st_mode) or not stat.S_ISDIR(st.st_mode) or st.st_uid != os.geteuid() or st.st_mode & 0o022:
        sys.exit(f"report.py: the output folder {out} is not a folder of this user that no one else can write "
                 f"(owner uid {st.st_uid}, mode {stat.S_IMODE(st.st_mode):04o})")


def save(fig, path, dpi):
    """A new file (O_EXCL, O_NOFOLLOW) renamed over `path`: a planted link is replaced, never followed."""
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(path), prefix="." + os.path.basename(path) + ".", suffix=".tmp")
    try:
        os.fchmod(fd, 0o644)
        with os.fdopen(fd, "wb") as f:
            fig.savefig(f, dpi=dpi, format="png")
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def safe(name):
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name).strip("_") or "signals"


def entry_of(column):
    m = re.fullmatch(r"(.*)\[(\d+)\]", column)
    return m.group(1) if m else column


def number(text):
    try:
        return float(text)
    except ValueError:
        return math.nan


def grid(n):
    cols = min(n, 3)
    return (n + cols - 1) // cols, cols


def run_report(folder, out):
    with open(os.path.join(folder, "run.json")) as f:
        run = json.load(f)
    csv_file = os.path.join(folder, "signals.csv")
    if not os.path.exists(csv_file):
        sys.exit(f"report.py: {csv_file} not found (report reads the CSV signals; rerun with --format csv)")
    with open(csv_file, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    columns = list(zip(*[[number(v) for v in r] for r in data])) if data else [[] for _ in header]
    groups = run.get("groups") or [""] * len(header)
    # group -> entry -> column indices, in log order
    by_group = {}
    for c in range(1, len(header)):
        by_group.setdefault(groups[c] or "signals", {}).setdefault(entry_of(header[c]), []).append(c)
    written = []
    title = run.get("diagram", {}).get("name", "") or os.path.basename(os.path.normpath(folder))
    for group, entries in by_group.items():
        rows_, cols_ = grid(len(entries))
        fig, axes = plt.subplots(rows_, cols_, figsize=(5 * cols_, 2.8 * rows_), squeeze=False)
        for ax, (entry, idx) in zip(axes.flat, entries.items()):
            for c in idx:
                ax.plot(columns[0], columns[c], label=header[c], linewidth=0.9)
            ax.set_title(entry, fontsize=9)
            ax.set_xlabel("time (s)", fontsize=8)
            ax.grid(True, alpha=0.3)
            if len(idx) > 1:
                ax.legend(fontsize=6)
        for ax in list(axes.flat)[len(entries):]:
            ax.axis("off")
        fig.suptitle(f"{title}: {group}" + ("" if run.get("status") == "complete" else " (INCOMPLETE)"))
        fig.tight_layout()
        path = os.path.join(out, safe(group) + ".png")
        save(fig, path, 90)
        plt.close(fig)
        written.append(path)
    return written


def sweep_report(folder, out):
    with open(os.path.join(folder, "results.csv"), newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    seed_col, status_col = header.index("seed"), header.index("status")
    variables = header[1:seed_col]
    values = header[status_col + 2:]
    ok = [r[status_col] == "complete" for r in data]
    name = os.path.basename(os.path.normpath(folder))
    manifest = os.path.join(folder, "manifest.json")
    if os.path.exists(manifest):
        with open(manifest) as f:
            name = json.load(f).get("sweep", {}).get("name") or name
    if not variables:  # Monte Carlo only: against the case index
        variables = ["case"]
    written = []
    for var in variables:
        vi = header.index(var)
        raw = [r[vi] for r in data]
        xs = [number(v) for v in raw]
        labels = None
        if any(math.isnan(x) for x in xs):  # string values: categorical axis
            labels = sorted(set(raw), key=raw.index)
            xs = [labels.index(v) for v in raw]
        rows_, cols_ = grid(max(1, len(values)))
        fig, axes = plt.subplots(rows_, cols_, figsize=(4.5 * cols_, 2.8 * rows_), squeeze=False)
        for ax, col in zip(axes.flat, values):
            ci = header.index(col)
            ys = [number(r[ci]) if r[ci] != "" else math.nan for r in data]
            good = [(x, y) for x, y, k in zip(xs, ys, ok) if k]
            bad = [(x, y if not math.isnan(y) else 0.0) for x, y, k in zip(xs, ys, ok) if not k]
            if good:
                ax.plot(*zip(*good), "o", markersize=3, alpha=0.6)
            if bad:
                ax.plot(*zip(*bad), "rx", markersize=5, label="failed")
                ax.legend(fontsize=6)
            ax.set_title(col, fontsize=8)
            ax.set_xlabel(var, fontsize=8)
            if labels:
                ax.set_xticks(range(len(labels)), labels, fontsize=7)
            ax.grid(True, alpha=0.3)
        for ax in list(axes.flat)[len(values):]:
            ax.axis("off")
        fig.suptitle(f"{name}: {len(data)} cases, {ok.count(False)} failed; against {var}")
        fig.tight_layout()
        path = os.path.join(out, safe(var) + ".png")
        save(fig, path, 80)
        plt.close(fig)
        written.append(path)
    return written


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: report.py DIR")
    folder = sys.argv[1]
    out = os.path.join(folder, "report")
    output_folder(out)
    if os.path.exists(os.path.join(folder, "results.csv")):
        written = sweep_report(folder, out)
    elif os.path.exists(os.path.join(folder, "run.json")):
        written = run_report(folder, out)
    else:
        sys.exit(f"report.py: {folder} holds neither results.csv nor run.json")
    for p in written:
        print(p)


if __name__ == "__main__":
    main()
