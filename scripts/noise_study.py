#!/usr/bin/python3
"""Summary and figure of the noise Monte Carlo (diagrams/thesis/studies/noise_monte_carlo.json).

    noise_study.py RESULTS_DIR [-o docs/figures/noise_monte_carlo.png] [--markdown]

For each estimator scaling and noise level: the fraction of runs that stay stable (the run
completes and the true response stays bounded: |gamma| and |q| below BOUND over the whole run,
five times the command's peak) and the fraction that are stable and meet both model-following
criteria of eq (4-10) at t_final (pindx met[0] and met[1]), with 95 % Wilson intervals.
"""
import argparse
import csv
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

BOUND = 25.0  # deg, deg/s: the command peaks at 3.9 deg and 4.9 deg/s


def wilson(k, n, z=1.96):
    if n == 0:
        return (math.nan, math.nan)
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


def summarize(path):
    with open(os.path.join(path, "results.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    groups = {}
    for r in rows:
        key = (float(r["scale_factor"]), float(r["noise_stddev"]))
        g = groups.setdefault(key, {"n": 0, "stable": 0, "met": 0, "gamma": 0, "q": 0, "qerr": []})
        g["n"] += 1
        if r["status"] != "complete":
            continue
        peak = max(float(r["max_abs:response[0]"]), float(r["max_abs:response[1]"]))
        if peak >= BOUND:
            continue
        g["stable"] += 1
        m0, m1 = r["pindx/pindx/met[0]"] == "1", r["pindx/pindx/met[1]"] == "1"
        g["gamma"] += m0
        g["q"] += m1
        g["met"] += m0 and m1
        g["qerr"].append(float(r["pindx/pindx/error[1]"]) / float(r["pindx/pindx/limit[1]"]))
    return groups


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("results")
    ap.add_argument("-o", "--output", default=None)
    ap.add_argument("--markdown", action="store_true")
    a = ap.parse_args()
    groups = summarize(a.results)
    scales = sorted({k[0] for k in groups})
    if a.markdown:
        print("| estimator | noise stddev | runs | stable | meet both criteria | gamma met | q met | median q err/lim |")
        print("|---|---|---|---|---|---|---|---|")
        for (sf, sd), g in sorted(groups.items()):
            med = sorted(g["qerr"])[len(g["qerr"]) // 2] if g["qerr"] else math.nan
            name = "unscaled (SF 1)" if sf == 1 else f"scaled (SF {sf:g})"
            print(f"| {name} | {sd:g} | {g['n']} | {g['stable']}/{g['n']} | {g['met']}/{g['n']} | "
                  f"{g['gamma']}/{g['n']} | {g['q']}/{g['n']} | {med:.2f} |")
    if a.output:
        fig, ax = plt.subplots(figsize=(7, 4.2))
        colors = {1.0: "tab:blue", 100.0: "tab:red"}
        for sf in scales:
            keys = sorted(k for k in groups if k[0] == sf)
            xs = [k[1] for k in keys]
            label = "unscaled (SF = 1)" if sf == 1 else f"scaled (SF = {sf:g})"
            for what, style, text in (("stable", "--", "stable"), ("met", "-", "stable and both criteria met")):
                ys = [groups[k][what] / groups[k]["n"] for k in keys]
                lo = [y - wilson(groups[k][what], groups[k]["n"])[0] for y, k in zip(ys, keys)]
                hi = [wilson(groups[k][what], groups[k]["n"])[1] - y for y, k in zip(ys, keys)]
                ax.errorbar(xs, ys, yerr=[lo, hi], fmt="o" + style, color=colors.get(sf), capsize=3,
                            label=f"{label}: {text}", alpha=0.9 if what == "met" else 0.6)
        for x, t in ((0.00181, "5.3.4: 0.00181"), (0.00573, "0.00573")):
            ax.axvline(x, color="gray", linewidth=0.6, linestyle=":")
            ax.text(x, 1.04, t, fontsize=7, ha="center", color="gray")
        ax.set_xscale("log")
        ax.set_ylim(-0.03, 1.1)
        ax.set_xlabel("sensor noise standard deviation (deg, deg/s)")
        ax.set_ylabel(f"fraction of {groups[next(iter(groups))]['n']} runs")
        ax.set_title("Adaptive law, Mach 0.9 -> 0.3 at 6 s: noise Monte Carlo", fontsize=10)
        ax.grid(True, alpha=0.3, which="both")
        ax.legend(fontsize=7, loc="lower left")
        fig.tight_layout()
        os.makedirs(os.path.dirname(os.path.abspath(a.output)), exist_ok=True)
        fig.savefig(a.output, dpi=110)
        print(a.output)


if __name__ == "__main__":
    main()
