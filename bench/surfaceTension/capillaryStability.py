#!/usr/bin/python3
"""Capillary time-step limit (SPEC.md section 8): the largest stable fixed dt of a 2D drop
(tutorials/surfaceTension/squareDroplet: a square of liquid rounding under the pairwise force,
implicit viscosity, quintic h = 1.333 dx, dx = 0.05, sigma = rho = 1) against the grid
Ohnesorge number Oh = tau_mu / tau_rho (mu from 0.01 to 1000), by geometric bisection; then
the fit of Galusinski & Vigneaux's form
    dt_max = (c2 tau_mu + sqrt((c2 tau_mu)^2 + 4 c1 tau_rho^2)) / 2,
    tau_mu = mu h / sigma, tau_rho = sqrt(rho h^3 / sigma),
to the largest stable dt (least squares in log dt). Stable (capillarykit.Run.stable): the run
of `steps` steps ends, the kinetic energy stays below the releasable surface energy and does
not grow over the last third, and the drop stays compact.

    /usr/bin/python3 bench/surfaceTension/capillaryStability.py [--quick] [--out DIR]

Needs the build's bin directory (SPHERULE_BUILD, default build/). Writes DIR/capillary_stability.csv
and DIR/capillary_stability.png (DIR default /tmp/spherule-bench/surfaceTension); prints the
table and the fit. Never fails: it measures."""
import argparse
import csv
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import capillarykit as ck  # noqa: E402


def limit(c1, c2, oh):
    """dt_max / tau_rho of the fitted form, Oh = tau_mu / tau_rho."""
    return 0.5 * (c2 * oh + np.sqrt((c2 * oh) ** 2 + 4 * c1))


def fit(oh, dt_by_tau_rho):
    """(c1, c2) minimising the squared log error (a grid refined three times)."""
    oh, y = np.asarray(oh), np.log(np.asarray(dt_by_tau_rho))
    best = None
    c1s, c2s = np.logspace(-3, 1, 81), np.concatenate(([0.0], np.logspace(-4, 1, 101)))
    for _ in range(4):
        for c1 in c1s:
            for c2 in c2s:
                e = float(np.sum((np.log(limit(c1, c2, oh)) - y) ** 2))
                if best is None or e < best[0]:
                    best = (e, c1, c2)
        _, c1, c2 = best
        c1s = c1 * np.logspace(-0.2, 0.2, 41)
        c2s = np.concatenate(([0.0], c2 * np.logspace(-0.2, 0.2, 41))) if c2 > 0 else np.concatenate(
            ([0.0], np.logspace(-4, -2, 41)))
    return best[1], best[2], math.sqrt(best[0] / len(y))


def search(mu, steps, iterations):
    drop = ck.Drop(mu)
    lo = 0.25 * drop.tau_rho
    if not drop.run(lo, steps).stable():
        raise RuntimeError("mu %g: unstable at 0.25 tau_rho" % mu)
    hi = 2 * lo
    while drop.run(hi, steps).stable():
        lo, hi = hi, 2 * hi
    lo, hi = ck.largest_stable_dt(drop, lo, hi, steps, iterations)
    row = dict(mu=mu, Oh=drop.oh, h=drop.h, tau_rho=drop.tau_rho, tau_mu=drop.tau_mu, steps=steps,
               largest_stable=lo, first_unstable=hi, stable_by_tau_rho=lo / drop.tau_rho,
               unstable_by_tau_rho=hi / drop.tau_rho)
    print("  mu %-7g Oh %-9.4g largest stable dt %.4g (%.3f tau_rho, %.3g tau_mu), first unstable %.4g"
          % (mu, drop.oh, lo, lo / drop.tau_rho, lo / drop.tau_mu, hi), flush=True)
    return row


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="mu 0.01, 1, 100, 1000; 3 bisection steps")
    parser.add_argument("--out", default="/tmp/spherule-bench/surfaceTension")
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--safety", type=float, default=0.5,
                        help="the suggested defaults stay below this fraction of the measured limit at every Oh")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    mus = (0.01, 1, 100, 1000) if args.quick else (0.01, 0.1, 1, 3, 10, 30, 100, 1000)
    iterations = 3 if args.quick else 4
    print("capillary stability search, %d steps per run, %d bisection steps" % (args.steps, iterations))
    rows = [search(mu, args.steps, iterations) for mu in mus]
    with open(os.path.join(args.out, "capillary_stability.csv"), "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    oh = np.array([r["Oh"] for r in rows])
    y = np.array([r["stable_by_tau_rho"] for r in rows])
    c1, c2, rms = fit(oh, y)
    # Defaults: the fit scaled in dt by s, the largest factor that keeps it below
    # safety x the measured limit at every Oh (c1 scales as s^2, c2 as s).
    s = args.safety * min(1.0, float(np.min(y / limit(c1, c2, oh))))
    print("fit of the largest stable dt: c1 %.4g, c2 %.4g (rms log error %.3f)" % (c1, c2, rms))
    print("defaults at <= %g x the measured limit: dt factor %.3f on the fit: c1 %.3g, c2 %.3g"
          % (args.safety, s, s * s * c1, s * c2))
    for r in rows:
        print("  Oh %-9.4g measured %.3f tau_rho, fit %.3f, default %.3f"
              % (r["Oh"], r["stable_by_tau_rho"], limit(c1, c2, r["Oh"]), limit(s * s * c1, s * c2, r["Oh"])))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.loglog(oh, y, "o", label="largest stable")
    ax.loglog(oh, [r["unstable_by_tau_rho"] for r in rows], "x", label="first unstable")
    grid = np.logspace(math.log10(oh.min()) - 0.3, math.log10(oh.max()) + 0.3, 200)
    ax.loglog(grid, limit(c1, c2, grid), "-", label="fit c1 %.3g, c2 %.3g" % (c1, c2))
    ax.loglog(grid, limit(s * s * c1, s * c2, grid), "--", label="default (x%g): c1 %.3g, c2 %.3g" % (s, s * s * c1, s * c2))
    ax.loglog(grid, 0.25 / math.sqrt(2 * math.pi) * np.ones_like(grid), ":", color="grey", label="Morris 0.25 sqrt(1/2pi)")
    ax.set_xlabel("Oh = mu / sqrt(rho sigma h)")
    ax.set_ylabel("dt / sqrt(rho h^3 / sigma)")
    ax.set_title("2D drop, fixed dt, %d steps" % args.steps)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "capillary_stability.png"), dpi=100)
    print("wrote %s/capillary_stability.csv and .png" % args.out)


if __name__ == "__main__":
    main()
