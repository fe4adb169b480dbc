#!/usr/bin/python3
"""Summary of the design sweep (diagrams/thesis/studies/design_sweep.json): per design point the
two P-INDX ratios err/lim at t_final and the surfaces' peak rate and time at their limits; which
points meet both criteria with no time at a position or rate limit.

    design_study.py RESULTS_DIR
"""
import csv
import os
import sys


def main():
    with open(os.path.join(sys.argv[1], "results.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    ok = []
    print("| sigma1 | sigma2 | rho | gamma err/lim | q err/lim | both met | elev. peak rate | flap. peak rate | time at limits (s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        if r["status"] != "complete":
            print(f"| {r['sigma1']} | {r['sigma2']} | {r['rho']} | {r['status']}: {r['error']} |||||")
            continue
        g = float(r["pindx/pindx/error[0]"]) / float(r["pindx/pindx/limit[0]"])
        q = float(r["pindx/pindx/error[1]"]) / float(r["pindx/pindx/limit[1]"])
        met = r["pindx/pindx/met[0]"] == "1" and r["pindx/pindx/met[1]"] == "1"
        limits = sum(float(r[f"ac/{s}/monitor/time_at_{k}_limit"]) for s in ("elevator", "flaperon")
                     for k in ("position", "rate"))
        if met and limits == 0.0:
            ok.append((r["sigma1"], r["sigma2"], r["rho"]))
        print(f"| {r['sigma1']} | {r['sigma2']} | {r['rho']} | {g:.3f} | {q:.3f} | {'yes' if met else 'no'} | "
              f"{float(r['ac/elevator/monitor/max_abs_rate']):.1f} | {float(r['ac/flaperon/monitor/max_abs_rate']):.1f} | {limits:.2f} |")
    print(f"\n{len(ok)} of {len(rows)} design points meet both criteria with no time at a surface limit.")


if __name__ == "__main__":
    main()
