"""Viscous stability map (VALIDATION.md F4 "Bench"): Taylor-Green in the periodic unit square.

1. For each viscous operator (laplacian, momentumConserving) and kernel (quintic h = dx,
   Wendland C2 h = 1.5 dx), the largest stable fixed dt of `viscosity explicit` by bisection,
   against the viscosity (Re = 1/mu = 0.01 .. 1), as a multiple of 0.125 h^2 rho/mu, beside
   the Gershgorin limit the solver derives. Stable: the run ends and the kinetic energy never
   grows from one step to the next (the vortex only decays).
2. Time to solution at Re = 0.01 to t = 4e-4 (2|b| t = 6.3): kinetic-energy decay-rate error
   against solver wall time, explicit (fractions of its Gershgorin limit) against implicit
   backward Euler (1 .. 100 x 0.125 h^2 rho/mu).

    /usr/bin/python3 bench/flow/stabilityMap.py [--quick] [--out DIR]

Needs the build's bin directory (SPHERULE_BUILD, default build/). Writes DIR/stability_map.csv,
DIR/time_to_solution.csv and DIR/stability_map.png (DIR default /tmp/spherule-bench/flow);
prints the tables. Never fails on accuracy: it measures."""
import argparse
import csv
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "validation", "flow"))
import stabilitykit as sk  # noqa: E402

OPERATORS = ("laplacian", "momentumConserving")
KERNELS = ("quintic", "wendlandC2")


def stability_row(mu, operator, kernel, spacing, steps, iterations):
    case = sk.Case(mu, "explicit", operator, kernel, spacing)
    probe = case.run(steps, case.nominal * 0.5)
    gershgorin = sk.gershgorin_limit(probe)
    lo = gershgorin
    first = case.run(steps, lo)
    if not first.stable():
        print("  %s %s mu %g: unstable at the Gershgorin limit %.4g" % (operator, kernel, mu, lo))
        lo = 0.5 * lo
    hi = 2 * lo
    while case.run(steps, hi).stable():
        lo, hi = hi, 2 * hi
    print("  %s %s mu %g: Gershgorin %.4g s (%.3f x nominal); bisecting [%.4g, %.4g]"
          % (operator, kernel, mu, gershgorin, gershgorin / case.nominal, lo, hi))
    lo, hi = sk.largest_stable_dt(case, lo, hi, steps, iterations)
    return dict(mu=mu, Re=1 / mu, operator=operator, kernel=kernel, dx=spacing, h=case.h, steps=steps,
                nominal=case.nominal, gershgorin=gershgorin, gershgorin_x=gershgorin / case.nominal,
                largest_stable=lo, first_unstable=hi, largest_stable_x=lo / case.nominal,
                first_unstable_x=hi / case.nominal)


def fixed_time_run(case, dt, end_time):
    steps = max(1, math.ceil(end_time / dt - 1e-9))
    return case.run(steps, end_time / steps), steps


def time_to_solution(spacing, end_time, quick):
    rows = []
    explicit = sk.Case(100.0, "explicit", "laplacian", "quintic", spacing)
    gershgorin = sk.gershgorin_limit(explicit.run(2, explicit.nominal * 0.5))
    for fraction in ([1.0] if quick else [0.25, 0.5, 1.0]):
        r, steps = fixed_time_run(explicit, fraction * gershgorin, end_time)
        rows.append(dict(scheme="explicit", dt=end_time / steps, dt_x=end_time / steps / explicit.nominal, steps=steps,
                         stable=r.stable(), rate_error=r.rate_error() if r.finite() else float("nan"),
                         solver_wall_s=r.solver_wall))
    implicit = sk.Case(100.0, "implicit", "laplacian", "quintic", spacing)
    for multiple in ([1, 10, 100] if quick else [1, 2, 5, 10, 20, 50, 100]):
        r, steps = fixed_time_run(implicit, multiple * implicit.nominal, end_time)
        rows.append(dict(scheme="implicit", dt=end_time / steps, dt_x=end_time / steps / implicit.nominal, steps=steps,
                         stable=r.stable(), rate_error=r.rate_error() if r.finite() else float("nan"),
                         solver_wall_s=r.solver_wall))
    return rows


def write_csv(path, rows):
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)


def plot(path, stability, timing):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5))
    for operator, marker in zip(OPERATORS, "os"):
        for kernel, colour in zip(KERNELS, ("C0", "C1")):
            rows = [r for r in stability if r["operator"] == operator and r["kernel"] == kernel]
            if not rows:
                continue
            mu = [r["mu"] for r in rows]
            left.loglog(mu, [r["largest_stable"] for r in rows], marker + "-", color=colour,
                        label="%s, %s: largest stable" % (operator, kernel))
            left.loglog(mu, [r["gershgorin"] for r in rows], marker + ":", color=colour, mfc="none",
                        label="%s, %s: Gershgorin" % (operator, kernel))
    left.set_xlabel("viscosity mu (rho = 1; Re = 1/mu)")
    left.set_ylabel("explicit viscous dt (s)")
    left.set_title("Taylor-Green: explicit viscosity stability")
    left.legend(fontsize=7)
    for scheme, marker in (("explicit", "o-"), ("implicit", "s-")):
        rows = [r for r in timing if r["scheme"] == scheme and r["stable"]]
        right.loglog([r["solver_wall_s"] for r in rows], [max(r["rate_error"], 1e-6) for r in rows], marker,
                     label=scheme)
        for r in rows:
            right.annotate("%.3gx" % r["dt_x"], (r["solver_wall_s"], max(r["rate_error"], 1e-6)), fontsize=7)
    right.set_xlabel("solver wall time (s)")
    right.set_ylabel("kinetic-energy decay-rate error")
    right.set_title("Re = 0.01 to 2|b|t = 6.3 (dt in units of 0.125 h^2 rho/mu)")
    right.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true", help="Re = 0.01 only, fewer bisection steps")
    parser.add_argument("--out", default="/tmp/spherule-bench/flow")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    spacing, steps = 0.04, 800
    iterations = 4 if args.quick else 6
    mus = [100.0] if args.quick else [100.0, 10.0, 1.0]
    stability = []
    for kernel in KERNELS:
        for operator in OPERATORS:
            for mu in (mus if kernel == "quintic" else [100.0]):
                stability.append(stability_row(mu, operator, kernel, spacing, steps, iterations))
                write_csv(os.path.join(args.out, "stability_map.csv"), stability)
    print("\n%-19s %-10s %8s %12s %12s %14s %14s" % ("operator", "kernel", "mu", "Gershgorin x", "stable x",
                                                    "unstable x", "largest dt s"))
    for r in stability:
        print("%-19s %-10s %8g %12.3f %12.3f %14.3f %14.4g" % (r["operator"], r["kernel"], r["mu"], r["gershgorin_x"],
                                                           r["largest_stable_x"], r["first_unstable_x"],
                                                           r["largest_stable"]))
    timing = time_to_solution(spacing, 4e-4, args.quick)
    write_csv(os.path.join(args.out, "time_to_solution.csv"), timing)
    print("\n%-9s %10s %8s %7s %7s %12s %10s" % ("scheme", "dt", "dt x", "steps", "stable", "rate error", "wall s"))
    for r in timing:
        print("%-9s %10.4g %8.3f %7d %7s %11.3f%% %10.3f" % (r["scheme"], r["dt"], r["dt_x"], r["steps"], r["stable"],
                                                          100 * r["rate_error"], r["solver_wall_s"]))
    plot(os.path.join(args.out, "stability_map.png"), stability, timing)
    print("\nwrote %s/{stability_map.csv,time_to_solution.csv,stability_map.png}" % args.out)


if __name__ == "__main__":
    main()
