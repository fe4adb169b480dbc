#!/usr/bin/env python3
"""The table of scripts/bench.sh: minimum over repetitions of every benchmark, against the targets
of issue 6. usage: report.py <results dir> <peer t_final>"""
import json
import sys
from pathlib import Path

out = Path(sys.argv[1])
peer_tf = float(sys.argv[2])
UNIT = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def gbench(name, wall=False):
    """{benchmark name: (min CPU time s, counters of that run)} over the repetitions. CPU time:
    the machine may be shared; for these single-threaded programs it equals wall time when idle.
    wall: real time instead (the sweeps, whose work is in child processes)."""
    f = out / f"{name}.json"
    try:
        runs = json.loads(f.read_text())["benchmarks"]
    except (OSError, ValueError, KeyError):
        return {}
    best = {}
    for b in runs:
        if b.get("run_type") != "iteration":
            continue
        t = b["real_time" if wall else "cpu_time"] * UNIT[b["time_unit"]]
        n = b["run_name"]
        if n not in best or t < best[n][0]:
            best[n] = (t, b)
    return best


def hyper(name):
    """Minimum wall time over the hyperfine runs, and the mean CPU time (user + system)."""
    f = out / f"{name}.json"
    if not f.exists():
        return None
    r = json.loads(f.read_text())["results"][0]
    return min(r["times"]), r["user"] + r["system"]


def fmt(t):
    for u, s in (("s", 1.0), ("ms", 1e-3), ("us", 1e-6), ("ns", 1e-9)):
        if t >= s:
            return f"{t / s:.3g} {u}"
    return f"{t:.3g} s"


rows = []
def row(what, value, target="", ok=None):
    mark = "" if ok is None else ("met" if ok else "MISSED")
    rows.append((what, value, target, mark))


eo = gbench("bench_engine_overhead")
if "BM_Flagship_Engine" in eo and "BM_Flagship_HandFused" in eo:
    te, tf = eo["BM_Flagship_Engine"][0], eo["BM_Flagship_HandFused"][0]
    row("flagship 10 s, engine simulate()", fmt(te))
    if "BM_Flagship_Engine_FullStages" in eo:
        row("flagship 10 s, engine without stage pruning", fmt(eo["BM_Flagship_Engine_FullStages"][0]))
    row("flagship 10 s, hand-fused loop", fmt(tf))
    row("engine / hand-fused, interpreted plan", f"{te / tf:.2f}")
    if "BM_Flagship_Engine_Accelerated" in eo:
        ta = eo["BM_Flagship_Engine_Accelerated"][0]
        row("flagship 10 s, engine simulate() in accelerator mode", fmt(ta))
        row("engine / hand-fused, accelerator mode", f"{ta / tf:.2f}", "<= 1.2", ta / tf <= 1.2)

rt = gbench("bench_realtime")
if "BM_Flagship_RealTimeFactor_Simulate" in rt:
    t = rt["BM_Flagship_RealTimeFactor_Simulate"][0]
    row("real-time factor, simulation alone", f"{10.0 / t:.0f}x", ">= 2000x", 10.0 / t >= 2000)
if "BM_Flagship_LoadCompile" in rt:
    row("flagship load + compile", fmt(rt["BM_Flagship_LoadCompile"][0]))
if "BM_Flagship_Engine_Accelerated" in eo:
    row("real-time factor, simulation alone, accelerator mode (bench_engine_overhead)",
        f"{10.0 / eo['BM_Flagship_Engine_Accelerated'][0]:.0f}x")
for name, what in (("cli_flagship", "real-time factor, CLI end to end (hyperfine, wall / CPU)"),
                   ("cli_flagship_accelerated", "the same with --accelerate (library cached)")):
    cli = hyper(name)
    if cli:
        row(what, f"{10.0 / cli[0]:.0f}x / {10.0 / cli[1]:.0f}x ({fmt(cli[0])} / {fmt(cli[1])})")

gr = gbench("bench_growth")
for n in (10, 100, 1000, 10000):
    k = f"BM_StepCost_vs_Blocks/{n}"
    if k in gr:
        t, b = gr[k]
        steps = b["steps"]
        row(f"chain of {n} blocks: per step / per block-step", f"{fmt(t / steps)} / {fmt(t / steps / n)}")
for n in (1, 10, 100):
    k = f"BM_StepCost_vs_SimulatedTime/{n}"
    if k in gr:
        t, b = gr[k]
        row(f"chain of 100 blocks, {n} s simulated: per step", fmt(t / b["steps"]))
for n in (10, 100, 1000, 10000):
    k = f"BM_LoadAndCompile_vs_Blocks/{n}"
    if k in gr:
        row(f"load + compile, {n} blocks", fmt(gr[k][0]))
k = "BM_Issue7_LoadCheckCompile_10000Blocks_Under1s"
if k in gr:
    row("issue 7: 10,000 blocks load, check, compile", fmt(gr[k][0]), "< 1 s", gr[k][0] < 1.0)

es = gbench("bench_estimator")
for p in (4, 20, 40):
    u, c = es.get(f"BM_Hagglund_UD/{p}"), es.get(f"BM_Covariance_RLS/{p}")
    if u and c:
        row(f"estimator update, p = {p}: U-D / covariance", f"{fmt(u[0])} / {fmt(c[0])}")

sw = gbench("bench_sweep", wall=True)
for kind, label in (("Threads", "threads"), ("MpiRanks", "MPI ranks")):
    one, two = sw.get(f"BM_Sweep_{kind}/1/iterations:2/real_time"), sw.get(f"BM_Sweep_{kind}/2/iterations:2/real_time")
    if not (one and two):
        continue
    for counter, clock in (("cases_per_s", "end to end"), ("sweep_cases_per_s", "on the sweep's own clock")):
        if counter not in one[1]:
            continue
        r1, r2 = one[1][counter], two[1][counter]
        row(f"sweep, 200-case Monte Carlo, 1 / 2 {label}, {clock}: cases/s", f"{r1:.1f} / {r2:.1f}")
        row(f"parallel efficiency, 2 {label}, {clock}", f"{100 * r2 / (2 * r1):.0f} %", ">= 90 %", r2 / (2 * r1) >= 0.9)
# The most any program with the 1-thread sweep's work W could reach end to end on 2 ranks, when
# its only MPI cost were the bare launch F (MPI_Init + MPI_Finalize under mpirun): W split
# perfectly, nothing of MPI overlapped with it.
bare = [sw.get(f"BM_MpiLaunch_Bare/{n}/iterations:5/real_time") for n in (1, 2)]
work = sw.get("BM_Sweep_Threads/1/iterations:2/real_time")
if all(bare) and work:
    f1, f2, w = bare[0][0], bare[1][0], work[0]
    row("bare MPI launch (MPI_Init + MPI_Finalize under mpirun), 1 / 2 ranks", f"{fmt(f1)} / {fmt(f2)}")
    row("end to end on 2 MPI ranks if the bare launch were MPI's only cost, none of it overlapped: (F1 + W) / (2 F2 + W)",
        f"{100 * (f1 + w) / (2 * f2 + w):.1f} %")

peer = {n: hyper(f"peer_{n}") for n in ("superblock", "octave", "xcos")}
if all(peer.values()):
    for n, (t, c) in peer.items():
        row(f"peer PI loop {peer_tf:.0f} s, {n} end to end: per simulated s, wall / CPU",
            f"{fmt(t / peer_tf)} / {fmt(c / peer_tf)}")
    for n in ("octave", "xcos"):
        r = peer[n][0] / peer["superblock"][0]
        rc = peer[n][1] / peer["superblock"][1]
        row(f"{n} / superblock (wall / CPU)", f"{r:.1f}x / {rc:.1f}x", ">= 10x", min(r, rc) >= 10)
    acc = hyper("peer_superblock_accelerated")  # the same signals.csv, byte for byte (bench.sh)
    if acc:
        row(f"peer PI loop {peer_tf:.0f} s, superblock --accelerate end to end: per simulated s, wall / CPU",
            f"{fmt(acc[0] / peer_tf)} / {fmt(acc[1] / peer_tf)}")
        for n in ("octave", "xcos"):
            row(f"{n} / superblock --accelerate (wall / CPU)", f"{peer[n][0] / acc[0]:.1f}x / {peer[n][1] / acc[1]:.1f}x")
chk = out / "peer_check.txt"
if chk.exists():
    for line in chk.read_text().splitlines()[1:]:
        path, result = line.split(": ", 1)
        who = Path(path).parent.name if Path(path).name == "signals.csv" else Path(path).stem
        row("accuracy vs exact ZOH: " + who, result.replace("|", ""), "<= 1e-8", result.endswith("ok"))

w = [max(len(str(r[i])) for r in rows + [("result", "value", "target", "")]) for i in range(4)]
print("| " + " | ".join(h.ljust(w[i]) for i, h in enumerate(("result", "value", "target", ""))) + " |")
print("|" + "|".join("-" * (x + 2) for x in w) + "|")
for r in rows:
    print("| " + " | ".join(str(c).ljust(w[i]) for i, c in enumerate(r)) + " |")
