"""Laplace calibration of the pairwise surface tension (VALIDATION.md S1 "Bench", SPEC.md 8).

Runs the S1 drops (tutorial surfaceTension/sphericalDroplet, as tests/validation/surfaceTension/
test_laplace.py) for each dimension and end time, fits dp = a + b/R, and reports the effective
sigma (b in 2D, b/2 in 3D) and the offset a in sigma/H. Several end times show whether the
drops have settled: the fitted slope of an unsettled drop drifts with time (SPEC.md 8).

    /usr/bin/python3 bench/surfaceTension/laplaceCalibration.py [--times2d 0.5,1,2] [--times3d 0.5]
                                                                [--out DIR]

Needs the build's bin directory (SPHERULE_BUILD, default build/). Writes DIR/laplace.csv and
DIR/laplace.png (DIR default /tmp/spherule-bench/surfaceTension). Never fails on accuracy."""
import argparse
import csv
import os
import shutil
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "validation", "surfaceTension"))
import test_laplace as tl  # noqa: E402


def fit(drops):
    inv = np.array([1.0 / d["R"] for d in drops])
    dp = np.array([d["dp"] for d in drops])
    A = np.vstack([np.ones_like(inv), inv]).T
    (a, b), *_ = np.linalg.lstsq(A, dp, rcond=None)
    r2 = 1 - ((dp - A @ [a, b]) ** 2).sum() / ((dp - dp.mean()) ** 2).sum()
    return a, b, r2


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--times2d", default="0.5,1,2")
    parser.add_argument("--times3d", default="0.5")
    parser.add_argument("--out", default="/tmp/spherule-bench/surfaceTension")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    root = tempfile.mkdtemp(prefix="spherule_laplace_bench_")
    rows, series = [], []
    for dim, times in ((2, args.times2d), (3, args.times3d)):
        for t in [x for x in times.split(",") if x]:
            where = os.path.join(root, "%dD_t%s" % (dim, t))  # one directory per end time
            os.makedirs(where)
            drops = [tl.run_drop(dim, ratio, t, where) for ratio in tl.RATIOS[dim]]
            a, b, r2 = fit(drops)
            sigma, H = drops[0]["sigma"], drops[0]["H"]
            for d in drops:
                rows.append(dict(dim=dim, t=t, R_by_dx=d["R"] / d["dx"], R=d["R"], dp=d["dp"], ca=d["ca"],
                                 a_sigma_per_H=a * H / sigma, sigma_eff=b / tl.LAPLACE[dim] / sigma, r2=r2))
            series.append((dim, t, drops, a, b))
            print("%dD t %s: a %.4f sigma/H (predicted %.2f)  sigma_eff %.4f sigma  R^2 %.5f"
                  % (dim, t, a * H / sigma, drops[0]["offset"], b / tl.LAPLACE[dim] / sigma, r2))
    with open(os.path.join(args.out, "laplace.csv"), "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for dim, ax in zip((2, 3), axes):
        for d_, t, drops, a, b in series:
            if d_ != dim:
                continue
            inv = np.array([1 / d["R"] for d in drops])
            line = ax.plot(inv, [d["dp"] for d in drops], "o", label="t = %s" % t)[0]
            xs = np.linspace(0, inv.max() * 1.05, 50)
            ax.plot(xs, a + b * xs, "-", color=line.get_color(),
                    label="fit: sigma_eff %.3f sigma" % (b / tl.LAPLACE[dim] / drops[0]["sigma"]))
            d0 = drops[0]
            ax.plot(xs, d0["offset"] * d0["sigma"] / d0["H"] + tl.LAPLACE[dim] * d0["sigma"] * xs, "k--",
                    label="requested: %.3g sigma/H + %d sigma/R" % (d0["offset"], tl.LAPLACE[dim]))
        ax.set_xlabel("1/R (1/m)")
        ax.set_ylabel("mean p, inner half (Pa)")
        ax.set_title("%dD Laplace pressure, dp = a + b/R" % dim)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "laplace.png"), dpi=90)
    shutil.rmtree(root, ignore_errors=True)
    print("wrote %s/laplace.csv and laplace.png" % args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
