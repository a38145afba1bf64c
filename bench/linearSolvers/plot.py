"""Plots bench_linearSolvers' CSV: thread CPU time per solve (compute + solve) and Krylov
iterations against N, one row of panels per stencil. Capped solves are drawn at the cap
with an open marker.

    /usr/bin/python3 bench/linearSolvers/plot.py linearSolvers.csv [--out linearSolvers.png]"""
import argparse
import csv
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("csv")
    parser.add_argument("--out", default=None)
    args = parser.parse_args()
    rows = list(csv.DictReader(open(args.csv)))
    stencils = list(dict.fromkeys(r["stencil"] for r in rows))
    fig, axes = plt.subplots(len(stencils), 2, figsize=(11, 4 * len(stencils)), squeeze=False)
    markers = "osD^v<>px"
    for i, stencil in enumerate(stencils):
        series = defaultdict(list)
        for r in rows:
            if r["stencil"] == stencil:
                series[r["method"]].append(r)
        ax_t, ax_i = axes[i]
        cap = None
        for k, (method, data) in enumerate(series.items()):
            ok = [r for r in data if r["status"].startswith("ok")]
            capped = [r for r in data if not r["status"].startswith("ok")]
            m = markers[k % len(markers)]
            line, = ax_t.loglog([float(r["N"]) for r in ok], [float(r["threadCpuSeconds"]) for r in ok], m + "-",
                                label=method)
            if capped:
                cap = float(capped[0]["threadCpuSeconds"])
                ax_t.loglog([float(r["N"]) for r in capped], [cap] * len(capped), m, mfc="none",
                            color=line.get_color())
            if not method.startswith(("CHOLMOD", "UMFPACK")) and ok:
                ax_i.loglog([float(r["N"]) for r in ok], [float(r["iterations"]) for r in ok], m + "-",
                            color=line.get_color(), label=method)
        if cap:
            ax_t.axhline(cap, color="grey", ls=":", lw=1)
            ax_t.text(ax_t.get_xlim()[0], cap * 1.1, " cap %g s (open: capped)" % cap, fontsize=7, color="grey")
        nnz = float(next(r for r in rows if r["stencil"] == stencil)["nonZerosPerRow"])
        ax_t.set_title("%s (%.0f nonzeros/row): compute + solve" % (stencil, nnz))
        ax_t.set_xlabel("N (unknowns)")
        ax_t.set_ylabel("thread CPU seconds (OMP_NUM_THREADS=1)")
        ax_i.set_title("%s: iterations to |r|/|b| < 1e-8" % stencil)
        ax_i.set_xlabel("N (unknowns)")
        ax_i.set_ylabel("iterations")
        for ax in (ax_t, ax_i):
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=7)
    fig.tight_layout()
    out = args.out or args.csv.rsplit(".", 1)[0] + ".png"
    fig.savefig(out, dpi=100)
    print("wrote " + out)


if __name__ == "__main__":
    main()
