"""Laplace calibration of the pairwise surface tension (VALIDATION.md S1 "Bench", SPEC.md 8).

Runs the S1 drops (tutorial surfaceTension/sphericalDroplet, as tests/validation/surfaceTension/
test_laplace.py: the pressure is the radial integral of the applied gradient gradP) for each
dimension, projection and requested sigma, fits dp = a + b/R, and reports the effective sigma
(b in 2D, b/2 in 3D), the offset a in sigma/H, the fit's R^2, the spurious-current capillary
number max|u| mu/sigma and the wall time of the drops. Drop sizes: the test's and larger ones.

    /usr/bin/python3 bench/surfaceTension/laplaceCalibration.py [--sigmas 0.5,1,2]
        [--ratios2d 10,15,20,30,45] [--ratios3d 6,8,10,12,16] [--projections2d exact,approximate]
        [--projections3d approximate,exact] [--exact3d-max 12] [--out DIR]

Needs the build's bin directory (SPHERULE_BUILD, default build/). Writes DIR/laplace.csv,
DIR/laplace.png and DIR/laplace.txt (DIR default bench/surfaceTension/results). Never fails on
accuracy. The exact projection's CHOLMOD factorisation is dense-ish in 3D (R/dx 12: ~3 min on
one core), so 3D exact drops stop at --exact3d-max."""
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


def numbers(text, kind=float):
    return [kind(v) for v in text.split(",") if v]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--sigmas", default="0.5,1,2")
    parser.add_argument("--ratios2d", default="10,15,20,30,45")
    parser.add_argument("--ratios3d", default="6,8,10,12,16")
    parser.add_argument("--projections2d", default="exact,approximate")
    parser.add_argument("--projections3d", default="approximate,exact")
    parser.add_argument("--exact3d-max", type=int, default=12)
    parser.add_argument("--out", default=os.path.join(HERE, "results"))
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    root = tempfile.mkdtemp(prefix="spherule_laplace_bench_")
    rows, fits = [], []
    for dim, ratios, projections in ((2, args.ratios2d, args.projections2d), (3, args.ratios3d, args.projections3d)):
        end = "2" if dim == 2 else "0.5"  # as the tests: t = 2 mu R/sigma (2D), 0.5 (3D) at sigma = 1
        for projection in [p for p in projections.split(",") if p]:
            for sigma in numbers(args.sigmas):
                chosen = [r for r in numbers(ratios, int) if not (dim == 3 and projection == "exact" and r > args.exact3d_max)]
                where = os.path.join(root, "%dD_%s_%g" % (dim, projection, sigma))
                os.makedirs(where)
                drops = [tl.run_drop(dim, r, end, projection, where, sigma=sigma) for r in chosen]
                shutil.rmtree(where, ignore_errors=True)
                H = drops[0]["H"]
                # The test's drop set and the whole set (with the larger drops).
                test_set = [d for d, r in zip(drops, chosen) if r in tl.RATIOS[dim]]
                for label, subset in (("test", test_set), ("all", drops)):
                    if len(subset) < 2 or (label == "all" and len(subset) == len(test_set)):
                        continue
                    a, b, r2 = tl.fit(subset)
                    entry = dict(dim=dim, projection=projection, sigma=sigma, drops=label,
                                 ratios="/".join("%.0f" % (d["R"] / d["dx"]) for d in subset),
                                 sigma_eff=b / tl.LAPLACE[dim], sigma_error=b / tl.LAPLACE[dim] / sigma - 1,
                                 a_sigma_per_H=a * H / sigma, offset_error=a / (drops[0]["offset"] * sigma / H) - 1,
                                 r2=r2, ca=max(d["ca"] for d in subset), wall=sum(d["wall"] for d in subset))
                    fits.append(dict(entry, a=a, b=b, subset=subset))
                    rows.append(entry)
                    print("%dD %-11s sigma %-4g %-4s R/dx %-16s sigma_eff %.4f (%+.1f%%)  a %.3f sigma/H (%+.1f%%)  "
                          "R^2 %.5f  Ca %.3g  wall %.1f s"
                          % (dim, projection, sigma, label, entry["ratios"], entry["sigma_eff"], 100 * entry["sigma_error"],
                             entry["a_sigma_per_H"], 100 * entry["offset_error"], r2, entry["ca"], entry["wall"]),
                          flush=True)
    shutil.rmtree(root, ignore_errors=True)
    with open(os.path.join(args.out, "laplace.csv"), "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(args.out, "laplace.txt"), "w") as fh:
        fh.write("S1 Laplace calibration (bench/surfaceTension/laplaceCalibration.py), tutorial sphericalDroplet:\n"
                 "quintic h = dx, H = 3 dx, tapered profile; pressure = radial integral of gradP; wall = sum over the\n"
                 "drops on this machine (OMP threads as the environment sets them).\n\n")
        for e in rows:
            fh.write("%dD %-11s sigma %-4g drops %-4s R/dx %-16s sigma_eff/sigma %.4f  a %.3f sigma/H (%+.1f%% of predicted)"
                     "  R^2 %.5f  Ca %.3g  wall %.0f s\n"
                     % (e["dim"], e["projection"], e["sigma"], e["drops"], e["ratios"], 1 + e["sigma_error"],
                        e["a_sigma_per_H"], 100 * e["offset_error"], e["r2"], e["ca"], e["wall"]))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 2, figsize=(11, 9))
    for dim, ax in zip((2, 3), axes[0]):
        if not any(f["dim"] == dim for f in fits):
            ax.set_visible(False)
            continue
        for f in fits:
            if f["dim"] != dim or f["sigma"] != 1 or f["drops"] != ("all" if any(
                    g["dim"] == dim and g["drops"] == "all" and g["projection"] == f["projection"] for g in fits) else "test"):
                continue
            inv = np.array([1 / d["R"] for d in f["subset"]])
            line = ax.plot(inv, [d["dp"] for d in f["subset"]], "o", label=f["projection"])[0]
            xs = np.linspace(0, inv.max() * 1.05, 50)
            ax.plot(xs, f["a"] + f["b"] * xs, "-", color=line.get_color(),
                    label="fit: sigma_eff %.3f sigma, R^2 %.4f" % (f["sigma_eff"], f["r2"]))
        d0 = next(f for f in fits if f["dim"] == dim)["subset"][0]
        xs = np.linspace(0, 1.05 / (min(numbers(args.ratios2d if dim == 2 else args.ratios3d)) * d0["dx"]), 50)
        ax.plot(xs, d0["offset"] / d0["H"] + tl.LAPLACE[dim] * xs, "k--",
                label="%.3g sigma/H + %d sigma/R" % (d0["offset"], tl.LAPLACE[dim]))
        ax.set_xlabel("1/R (1/m)")
        ax.set_ylabel("inner-half pressure (Pa)")
        ax.set_title("%dD, sigma = 1: dp = a + b/R" % dim)
        ax.legend(fontsize=7)
    ax = axes[1][0]
    for dim, marker in ((2, "o"), (3, "s")):
        for projection in ("exact", "approximate"):
            sel = [f for f in fits if f["dim"] == dim and f["projection"] == projection and f["drops"] == "test"]
            if sel:
                ax.plot([f["sigma"] for f in sel], [f["sigma_eff"] for f in sel], marker, ls="-",
                        label="%dD %s (test drops)" % (dim, projection))
    s = numbers(args.sigmas)
    ax.plot([0, max(s) * 1.1], [0, max(s) * 1.1], "k:", lw=0.8, label="measured = requested")
    ax.plot([0, max(s) * 1.1], [0, max(s) * 1.21], color="grey", lw=0.5, label="+-10%")
    ax.plot([0, max(s) * 1.1], [0, max(s) * 0.99], color="grey", lw=0.5)
    ax.set_xlabel("requested sigma (N/m)")
    ax.set_ylabel("measured sigma (N/m)")
    ax.set_title("calibration: measured against requested")
    ax.legend(fontsize=7)
    ax = axes[1][1]
    for f in fits:
        if f["sigma"] != 1:
            continue
        ax.loglog(f["wall"], max(abs(f["sigma_error"]), 1e-4), "o" if f["dim"] == 2 else "s")
        ax.annotate("%dD %s, R/dx %s" % (f["dim"], f["projection"][:5], f["ratios"]), (f["wall"], max(abs(f["sigma_error"]), 1e-4)),
                    fontsize=6)
    ax.axhline(0.10, color="grey", lw=0.5)
    ax.set_xlabel("wall time of the drops (s)")
    ax.set_ylabel("|sigma_eff / sigma - 1|")
    ax.set_title("sigma error against cost (sigma = 1)")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "laplace.png"), dpi=90)
    print("wrote %s/laplace.csv, laplace.txt and laplace.png" % args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
