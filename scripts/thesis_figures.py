#!/usr/bin/python3
"""Thesis-style figures from a closed-loop run directory (signals.csv, run.json).

    scripts/thesis_figures.py RUN_DIR [--name NAME] [--out docs/figures]

writes, in the manner of Pineiro (1987) Figures 5-1..5-8 and 5-33..5-41:
  NAME_tracking.png    gamma and q: command (solid) vs host response (dashed), and the
                       model-following index of eq (4-10): average |error| (solid) vs the
                       average of 10 % of |command| (dashed)
  NAME_surfaces.png    elevator and flaperon deflection and rate with their (scheduled) limits
  NAME_command.png     (a model_aircraft.json run) the command maneuver, Figures 4-12/4-13
  NAME_adaptation.png  (adaptive runs) fault detector r(kT) with r0 = 0.5, the estimates of
                       h11, h12, h21, h22 with the true H(T) of the current flight condition,
                       and the diagonal of P
Uses the system python3 with matplotlib (Agg backend) and numpy.
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DATA_FILE = os.path.join(HERE, "..", "diagrams", "thesis", "data", "afti_f16.json")
R0 = 0.5  # fault detector threshold, Table 4-3


def read_signals(run_dir):
    with open(os.path.join(run_dir, "signals.csv"), newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], np.array([[float(v) for v in r] for r in rows[1:]])
    return {name: body[:, i] for i, name in enumerate(header)}


def read_run(run_dir):
    path = os.path.join(run_dir, "run.json")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        return json.load(f)


def expm(m):
    """Matrix exponential by scaling and squaring with a Taylor series (numpy only)."""
    norm = np.linalg.norm(m, 1)
    s = max(0, int(np.ceil(np.log2(norm))) + 1) if norm > 0 else 0
    a = m / (2.0 ** s)
    e, term = np.eye(len(m)), np.eye(len(m))
    for k in range(1, 20):
        term = term @ a / k
        e = e + term
    for _ in range(s):
        e = e @ e
    return e


def flight_data():
    with open(DATA_FILE) as f:
        d = json.load(f)
    conds = []
    for c in d["conditions"]:
        der = c["derivatives"]
        a = np.zeros((4, 4))
        b = np.zeros((4, 2))
        a[0, 3] = 1.0
        for i, row in enumerate("XZM"):
            for j, s in enumerate(["theta", "u", "alpha", "q"]):
                a[i + 1, j] = der[row + "'" + s]
            b[i + 1, 0] = der[row + "'de"]
            b[i + 1, 1] = der[row + "'df"]
        lim = c["limits"]
        conds.append({"A": a, "B": b, "limits": lim})
    return np.array(d["C"], dtype=float), conds


def step_response_matrix(a, b, c, T):
    n, m = b.shape
    big = np.zeros((n + m, n + m))
    big[:n, :n] = a * T
    big[:n, n:] = b * T
    return c @ expm(big)[:n, n:]


def performance_index(t, model, host):
    """Eq (4-10): (1/t) int_.01^t |ym - yh| dt and (1/t) int_.01^t |.1 ym| dt."""
    # Trapezoids on the logged grid, as tests/thesis/thesis_fixture.cpp.
    dt = np.diff(t, prepend=t[0])
    mask = t >= 0.01 - 1e-12
    e, l = np.abs(model - host), np.abs(0.1 * model)
    e_mid = 0.5 * (e + np.concatenate(([e[0]], e[:-1])))
    l_mid = 0.5 * (l + np.concatenate(([l[0]], l[:-1])))
    err = np.cumsum(np.where(mask, e_mid * dt, 0.0))
    lim = np.cumsum(np.where(mask, l_mid * dt, 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(t > 0, err / t, 0.0), np.where(t > 0, lim / t, 0.0)


def mark_change(ax, change_time, t_end):
    if change_time is not None and change_time < t_end:
        ax.axvline(change_time, color="0.6", lw=0.8, ls=":")


def style(ax, title, ylabel):
    ax.set_title(title, fontsize=9)
    ax.set_ylabel(ylabel, fontsize=8)
    ax.set_xlabel("time (sec)", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.grid(True, lw=0.3)


def command_figure(s, name, out):
    """Figures 4-12/4-13: the command maneuver (a model_aircraft.json run)."""
    if "gamma_cmd_deg" not in s:
        return None
    t = s["time"]
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.3))
    axes[0].plot(t, s["gamma_cmd_deg"], "k-", lw=1.0)
    style(axes[0], "Flight path command maneuver (deg)", "deg")
    axes[1].plot(t, s["q_cmd_deg_s"], "k-", lw=1.0)
    style(axes[1], "Pitch rate command maneuver (deg/sec)", "deg/sec")
    fig.tight_layout()
    path = os.path.join(out, name + "_command.png")
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def tracking_figure(s, name, out, change_time):
    t = s["time"]
    fig, axes = plt.subplots(2, 2, figsize=(10, 6.5))
    for row, (i, label, unit) in enumerate([(0, "Flight path angle", "deg"), (1, "Pitch rate", "deg/sec")]):
        cmd, resp = s["command[%d]" % i], s["response[%d]" % i]
        ax = axes[row, 0]
        ax.plot(t, cmd, "k-", lw=1.0, label="command")
        ax.plot(t, resp, "k--", lw=1.0, label="response")
        mark_change(ax, change_time, t[-1])
        ax.legend(fontsize=7)
        style(ax, "%s command and response (%s)" % (label, unit), unit)
        if "pindx_error[%d]" % i in s:
            err, lim = s["pindx_error[%d]" % i], s["pindx_limit[%d]" % i]
        else:
            err, lim = performance_index(t, cmd, resp)
        ax = axes[row, 1]
        ax.plot(t, err, "k-", lw=1.0, label="average |error|")
        ax.plot(t, lim, "k--", lw=1.0, label="average |0.1 command|")
        mark_change(ax, change_time, t[-1])
        ax.legend(fontsize=7)
        style(ax, "%s tracking performance index (%s)" % (label, unit), unit)
    fig.suptitle(name, fontsize=10)
    fig.tight_layout()
    path = os.path.join(out, name + "_tracking.png")
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def surfaces_figure(s, name, out, change_time):
    t = s["time"]
    _, conds = flight_data()
    cond = s.get("condition", np.zeros_like(t))
    fig, axes = plt.subplots(2, 2, figsize=(10, 6.5))
    for row, (i, surf) in enumerate([(0, "elevator"), (1, "flaperon")]):
        lo = np.array([conds[int(round(c))]["limits"][surf]["lower"] for c in cond])
        up = np.array([conds[int(round(c))]["limits"][surf]["upper"] for c in cond])
        rate_lim = conds[0]["limits"][surf]["rate"]
        ax = axes[row, 0]
        ax.plot(t, s["surfaces[%d]" % i], "k-", lw=1.0)
        ax.plot(t, up, color="0.5", ls="--", lw=0.8, label="position limits")
        ax.plot(t, lo, color="0.5", ls="--", lw=0.8)
        mark_change(ax, change_time, t[-1])
        ax.legend(fontsize=7)
        style(ax, "%s deflection (deg)" % surf.capitalize(), "deg")
        ax = axes[row, 1]
        ax.plot(t, s["surface_rates[%d]" % i], "k-", lw=0.8)
        ax.axhline(rate_lim, color="0.5", ls="--", lw=0.8, label="rate limit")
        ax.axhline(-rate_lim, color="0.5", ls="--", lw=0.8)
        mark_change(ax, change_time, t[-1])
        ax.legend(fontsize=7)
        style(ax, "%s deflection rate (deg/sec)" % surf.capitalize(), "deg/sec")
    fig.suptitle(name, fontsize=10)
    fig.tight_layout()
    path = os.path.join(out, name + "_surfaces.png")
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def adaptation_figure(s, name, out, change_time, T):
    if "H_estimate[0]" not in s:
        return None
    t = s["time"]
    C, conds = flight_data()
    h_true = [step_response_matrix(c["A"], c["B"], C, T).reshape(-1) for c in conds]
    cond = s.get("condition", np.zeros_like(t))
    truth = np.array([h_true[int(round(c))] for c in cond])
    fig, axes = plt.subplots(3, 3, figsize=(12, 9))
    ax = axes[0, 0]
    if "fault_r" in s:
        ax.plot(t, s["fault_r"], "k-", lw=0.8)
        ax.axhline(R0, color="0.5", ls="--", lw=0.8, label="r0 = 0.5")
        ax.legend(fontsize=7)
    mark_change(ax, change_time, t[-1])
    style(ax, "Fault detector test signal r(kT)", "")
    labels = ["h11", "h12", "h21", "h22"]
    for k in range(4):
        ax = axes[(k + 1) // 3, (k + 1) % 3]
        ax.plot(t, s["H_estimate[%d]" % k], "k-", lw=0.9, label="estimate (filtered)")
        if "H_used[%d]" % k in s and not np.allclose(s["H_used[%d]" % k], s["H_estimate[%d]" % k]):
            ax.plot(t, s["H_used[%d]" % k], color="0.4", ls="-.", lw=0.8, label="used by CTRL")
        ax.plot(t, truth[:, k], color="0.5", ls="--", lw=0.8, label="true H(T)")
        mark_change(ax, change_time, t[-1])
        ax.legend(fontsize=6)
        style(ax, "Estimate of step-response matrix element %s(kT)" % labels[k], "")
    p_cols = sorted([c for c in s if c.startswith("P_diag[")], key=lambda c: int(c[7:-1]))
    for k, col in enumerate(p_cols[:4]):
        ax = axes[(k + 5) // 3, (k + 5) % 3]
        ax.semilogy(t, np.maximum(s[col], 1e-30), "k-", lw=0.8)
        mark_change(ax, change_time, t[-1])
        style(ax, "Covariance matrix element p%d%d(kT)" % (k + 1, k + 1), "")
    fig.suptitle(name, fontsize=10)
    fig.tight_layout()
    path = os.path.join(out, name + "_adaptation.png")
    fig.savefig(path, dpi=80)
    plt.close(fig)
    return path


def summary(s, run, name):
    """Key numbers of a run, one markdown table row (for docs/reproduction.md)."""
    t = s["time"]
    cells = [name, run.get("status", "?")]
    for i in (0, 1):
        err, lim = performance_index(t, s["command[%d]" % i], s["response[%d]" % i])
        late = t >= 2.0
        worst = np.max(err[late] - lim[late])
        cells.append("%.3f / %.3f %s" % (err[-1], lim[-1], "met" if worst <= 0 else "VIOLATED"))
    m = run.get("metrics", {})
    for surf in ("elevator", "flaperon"):
        mm = m.get("ac/%s/monitor" % surf, {})
        cells.append("%.1f deg, %.0f deg/s, %.2f s / %.2f s" % (
            mm.get("max_abs_position", float("nan")), mm.get("max_abs_rate", float("nan")),
            mm.get("time_at_position_limit", float("nan")), mm.get("time_at_rate_limit", float("nan"))))
    if "fault_r" in s:
        r = s["fault_r"]
        after = np.nonzero((t >= 6.0) & (r > R0))[0]
        cells.append("max %.2f before 6 s; first > r0 after 6 s: %s" % (
            np.max(r[t < 6.0]), "%.2f s" % t[after[0]] if len(after) else "none"))
    return "| " + " | ".join(cells) + " |"


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--name", help="figure name prefix (default: the run directory's name)")
    ap.add_argument("--out", default=os.path.join(HERE, "..", "docs", "figures"))
    ap.add_argument("--summary", action="store_true",
                    help="print a markdown row of the run's key numbers instead of drawing")
    ap.add_argument("--figures", default="tracking,surfaces,adaptation",
                    help="comma-separated subset of tracking, surfaces, adaptation")
    args = ap.parse_args(argv)
    if not os.path.isfile(os.path.join(args.run_dir, "signals.csv")):
        ap.error("%s has no signals.csv (give the --out directory of a superblock run)" % args.run_dir)
    s = read_signals(args.run_dir)
    run = read_run(args.run_dir)
    variables = run.get("variables", {})
    change_time = variables.get("change_time")
    T = variables.get("T", 0.01)
    name = args.name or os.path.basename(os.path.normpath(args.run_dir))
    if args.summary:
        if "command[0]" not in s:
            ap.error("--summary needs a closed-loop run (columns command[i], response[i])")
        print(summary(s, run, name))
        return 0
    os.makedirs(args.out, exist_ok=True)
    if "command[0]" not in s:  # a model_aircraft.json run: the command maneuver only
        path = command_figure(s, name, args.out)
        if path:
            print(os.path.relpath(path))
        return 0
    wanted = set(args.figures.split(","))
    unknown = wanted - {"tracking", "surfaces", "adaptation"}
    if unknown:
        ap.error("unknown figure kind(s): " + ", ".join(sorted(unknown)))
    makers = {"tracking": lambda: tracking_figure(s, name, args.out, change_time),
              "surfaces": lambda: surfaces_figure(s, name, args.out, change_time),
              "adaptation": lambda: adaptation_figure(s, name, args.out, change_time, T)}
    for kind in ("tracking", "surfaces", "adaptation"):
        if kind in wanted:
            path = makers[kind]()
            if path:
                print(os.path.relpath(path))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
