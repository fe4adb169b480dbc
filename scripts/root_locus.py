#!/usr/bin/python3
"""Root-locus tables and z-plane plots from `superblock linearize --sweep ... --json` output.

  root_locus.py SWEEP.json... -o roots.png     z-plane plot with the unit circle (matplotlib, Agg)
  root_locus.py --markdown SWEEP.json...       Appendix D tables (12 significant digits)

With --markdown the roots are labelled as in Appendix D when the point sets sigma1, sigma2 and
rho: R1, R2 nearest 1 - sigma_i (D-1), R6 nearest 1, R5 the largest remaining (the transmission
zero), R3, R4 the other two (1 - T rho, D-2). Otherwise they are listed by modulus.
"""
import argparse
import json
import sys


def load(path):
    with open(path) as f:
        doc = json.load(f)
    if "sweep" not in doc:
        sys.exit(f"{path}: not the JSON of `superblock linearize --sweep ... --json`")
    return doc


def roots_of(point):
    return [complex(r["re"], r["im"]) for r in point["eigenvalues"]]


def fmt(z):
    if z.imag == 0.0:
        return f"{z.real:.12g}"
    return f"{z.real:.12g} {'+' if z.imag > 0 else '-'} {abs(z.imag):.12g}j"


def appendix_d_labels(point, roots):
    s = point.get("set", {})
    try:
        sig = [float(s["sigma1"]), float(s["sigma2"])]
    except KeyError:
        return None
    if len(roots) != 6:
        return None
    rest = list(roots)

    def take(target):
        r = min(rest, key=lambda z: abs(z - target))
        rest.remove(r)
        return r

    r1, r2 = take(1 - sig[0]), take(1 - sig[1])
    r6 = take(1.0)
    rest.sort(key=abs)
    r3, r4, r5 = rest
    return [r1, r2, r3, r4, r5, r6]


def markdown(docs, titles):
    out = []
    for i, doc in enumerate(docs):
        var = ", ".join(doc["variables"])
        fixed = {k: v for k, v in doc["sweep"][0].get("set", {}).items() if k not in doc["variables"]}
        title = f"Sweep of {var}" + (" (" + ", ".join(f"{k} = {v}" for k, v in sorted(fixed.items())) + ")"
                                     if fixed else "")
        if i < len(titles):
            title = f"{titles[i]}: {title[0].lower()}{title[1:]}"
        out.append(f"#### {title}\n")
        labelled = all(appendix_d_labels(p, roots_of(p)) for p in doc["sweep"])
        n = max(len(p["eigenvalues"]) for p in doc["sweep"])
        names = [f"R{i + 1}" for i in range(n)] if labelled else [f"root {i + 1}" for i in range(n)]
        out.append("| " + " | ".join(doc["variables"] + names) + " |")
        out.append("|" + "---|" * (len(doc["variables"]) + n))
        for p in doc["sweep"]:
            roots = roots_of(p)
            if labelled:
                roots = appendix_d_labels(p, roots)
            vals = [str(p["point"][v]) for v in doc["variables"]]
            out.append("| " + " | ".join(vals + [fmt(z) for z in roots]) + " |")
        out.append("")
    return "\n".join(out)


def plot(docs, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import math

    fig, axes = plt.subplots(1, 2, figsize=(12, 6))
    for ax, zoom in zip(axes, (False, True)):
        th = [2 * math.pi * k / 720 for k in range(721)]
        ax.plot([math.cos(t) for t in th], [math.sin(t) for t in th], "k-", lw=0.8, label="unit circle")
        markers = "o^sDvx+*"
        for d, doc in enumerate(docs):
            var = ", ".join(doc["variables"])
            for i, p in enumerate(doc["sweep"]):
                roots = roots_of(p)
                label = f"{var} = " + ", ".join(str(p["point"][v]) for v in doc["variables"])
                ax.scatter([z.real for z in roots], [z.imag for z in roots], marker=markers[d % len(markers)],
                           s=28, alpha=0.8, label=label if not zoom else None)
        ax.axhline(0, color="0.7", lw=0.5)
        ax.axvline(0, color="0.7", lw=0.5)
        ax.set_xlabel("Re z")
        ax.set_ylabel("Im z")
        if zoom:
            ax.set_xlim(0.98, 1.002)
            ax.set_ylim(-0.011, 0.011)
            ax.set_title("slow roots near z = 1")
        else:
            ax.set_aspect("equal")
            ax.set_title("closed-loop discrete roots")
            ax.legend(fontsize=6, loc="lower left")
    fig.tight_layout()
    fig.savefig(path, dpi=130)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweeps", nargs="+", help="JSON from superblock linearize --sweep ... --json")
    ap.add_argument("-o", "--output", default="root_locus.png", help="plot file (PNG, SVG, PDF)")
    ap.add_argument("--markdown", action="store_true", help="print markdown tables instead of plotting")
    ap.add_argument("--titles", default="", help="comma-separated table titles, one per sweep file")
    a = ap.parse_args()
    docs = [load(p) for p in a.sweeps]
    if a.markdown:
        print(markdown(docs, [t for t in a.titles.split(",") if t]))
    else:
        plot(docs, a.output)
        print(a.output)


if __name__ == "__main__":
    main()
