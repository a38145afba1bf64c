#!/usr/bin/python3
"""The capillary time step with implicit viscosity (SPEC.md 8, Galusinski & Vigneaux 2008): how
large a fixed dt keeps the S3 relaxation rate dt-independent, against the Ohnesorge number.

The case is tutorials/surfaceTension/viscousRelaxation (2D disc, R ~ 1, rho = sigma = 1,
pairwise surface tension, implicit viscosity; its n = 2 deformation decays as exp(-gamma t),
gamma = sigma/(mu R)) at mu = Oh (R = 1 nominal) with a fixed dt = k tau, for each k of --ks;
tau is tau_rho = sqrt(rho h^3/sigma) (--unit rho, default) or tau_mu = mu h/sigma (--unit mu),
h the kernel's. Each run covers min(1, --decay-time-budget/Oh) decay times mu R/sigma, so that
the high-Oh runs stay affordable (the fit window is the same fraction of every run of one Oh).
gamma comes from the tutorial's plot.py (decay()); the reference is the smallest k's gamma of
the same Oh and pressure correction (flow.pressureCorrection: the rotational update, the
default, against the standard incremental one, --corrections).
A k is dt-independent when its gamma is within --tolerance (VALIDATION.md S3: 2%) of that
reference and the run ends (the solver stops a run that goes unstable, with a diagnosis).

    /usr/bin/python3 bench/surfaceTension/capillaryTimeStep.py [--ohs 10,100,1000]
        [--ks 0.1,0.2,0.3,0.45,0.6,1.1] [--unit rho|mu] [--decay-time-budget 30] [--resolution 10]
        [--tolerance 0.02] [--corrections rotational,standard] [--out DIR]

Needs the build's bin directory (SPHERULE_BUILD, default build/). Writes DIR/capillaryTimeStep.csv,
.png (gamma against k per Oh) and .txt (DIR default bench/surfaceTension/results). Never fails on
accuracy: it measures."""
import argparse
import csv
import itertools
import math
import os
import re
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "validation"))
import casekit  # noqa: E402

TUTORIAL = "surfaceTension/viscousRelaxation"
decay = casekit.plot_module(TUTORIAL).decay


def run(oh, k, unit, budget, resolution, correction, root):
    case = casekit.copy_case(TUTORIAL, name="oh%g_k%g_r%d_%s" % (oh, k, resolution, correction), root=root)
    casekit.set_entry(case, "constant/physicsProperties", "flow.pressureCorrection", correction)
    mu = oh  # Oh = mu / sqrt(rho sigma R), rho = sigma = R = 1
    for phase in ("liquid", "solid"):
        casekit.set_entry(case, "constant/transportProperties", phase + ".mu", "[1 -1 -1 0 0 0 0] %.10g" % mu)
    casekit.set_entry(case, "system/particleDict", "spacing", "%.10g" % (1.0 / resolution))
    h = casekit.get_number(case, "system/sphSchemes", "hByDx") / resolution
    dt = k * (mu * h if unit == "mu" else math.sqrt(h ** 3))  # k tau_mu or k tau_rho (rho = sigma = 1)
    end = mu * min(1.0, budget / oh)  # decay times mu R/sigma
    steps = max(1, round(end / dt))
    dt = end / steps
    for entry, value in (("endTime", end), ("writeInterval", end), ("deltaT", dt), ("maxDeltaT", dt)):
        casekit.set_entry(case, "system/controlDict", entry, "%.12g" % value)
    casekit.set_entry(case, "system/controlDict", "adjustTimeStep", "no")
    started = time.perf_counter()
    result = subprocess.run(["./Allrun"], cwd=case, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            env=casekit.environment())
    elapsed = time.perf_counter() - started
    row = dict(Oh=oh, correction=correction, k=k, unit="tau_" + unit, decay_times=end / mu, R_by_dx=resolution, mu=mu, dt=dt, steps=steps, elapsed_s=elapsed, status="ok",
               gamma_ratio="", note="")
    log = open(os.path.join(case, "log.spherule")).read() if os.path.exists(os.path.join(case, "log.spherule")) else ""
    m = re.search(r"capillary dt\s+=\s*([0-9.eE+-]+) s", log)
    row["morris_dt"] = float(m.group(1)) if m else ""
    if result.returncode != 0:
        row["status"] = "stopped"
        error = [line for line in log.splitlines() if "rror" in line or "failed" in line or "blow" in line]
        row["note"] = (error[-1] if error else "exit %d" % result.returncode)[:200]
        return row
    t, deformation, gamma, reference, _ = decay(case)
    row["gamma_ratio"] = gamma / reference
    row["final_deformation"] = float(deformation[-1])
    return row


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--ohs", default="10,100,1000")
    parser.add_argument("--ks", default="0.1,0.2,0.3,0.45,0.6,1.1")
    parser.add_argument("--unit", choices=("rho", "mu"), default="rho")
    parser.add_argument("--decay-time-budget", type=float, default=30)
    parser.add_argument("--resolution", type=int, default=10)
    parser.add_argument("--tolerance", type=float, default=0.02)
    parser.add_argument("--corrections", default="rotational,standard")
    parser.add_argument("--from-csv", help="rebuild .txt and .png from this csv instead of running")
    parser.add_argument("--out", default=os.path.join(HERE, "results"))
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    root = os.path.dirname(casekit.copy_case(TUTORIAL, name="probe"))
    rows = []
    corrections = [c for c in args.corrections.split(",") if c]
    if args.from_csv:  # rebuild the table and chart from measured rows
        with open(args.from_csv) as fh:
            for r in csv.DictReader(fh):
                for key in ("Oh", "k", "dt", "gamma_ratio", "elapsed_s"):
                    r[key] = float(r[key]) if r[key] != "" else ""
                r["steps"] = int(r["steps"])
                rows.append(r)
    for correction, oh, k in [] if args.from_csv else itertools.product(corrections, [float(v) for v in args.ohs.split(",")],
                                               sorted(float(v) for v in args.ks.split(","))):
        row = run(oh, k, args.unit, args.decay_time_budget, args.resolution, correction, root)
        rows.append(row)
        print("%-10s Oh %-6g k %-6g dt %.4g (%d steps, Morris dt %s): %s gamma/ref %s  %.1f s %s"
              % (correction, oh, k, row["dt"], row["steps"], row["morris_dt"], row["status"],
                 "%.4f" % row["gamma_ratio"] if row["gamma_ratio"] != "" else "-", row["elapsed_s"], row["note"]),
              flush=True)
    largest = {}
    for correction, oh in sorted({(r["correction"], r["Oh"]) for r in rows}):
        mine = [r for r in rows if r["Oh"] == oh and r["correction"] == correction]
        reference = mine[0]["gamma_ratio"]
        largest[(correction, oh)] = None
        unbroken = True  # the largest k is the last one of the unbroken run of good ones
        for r in mine:
            ok = r["status"] == "ok" and reference != "" and abs(r["gamma_ratio"] / reference - 1) <= args.tolerance
            r["change_from_smallest_k"] = (r["gamma_ratio"] / reference - 1) if (r["status"] == "ok" and reference != "") else ""
            r["dt_independent"] = "yes" if ok else "no"
            unbroken = unbroken and ok
            if unbroken:
                largest[(correction, oh)] = r["k"]
    fields = ["correction", "Oh", "k", "unit", "decay_times", "R_by_dx", "mu", "dt", "morris_dt", "steps", "status", "gamma_ratio", "change_from_smallest_k",
              "dt_independent", "final_deformation", "elapsed_s", "note"]
    with open(os.path.join(args.out, "capillaryTimeStep.csv"), "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=fields, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(args.out, "capillaryTimeStep.txt"), "w") as fh:
        fh.write("Viscous-regime capillary dt (bench/surfaceTension/capillaryTimeStep.py): tutorial viscousRelaxation,\n"
                 "R/dx %d, fixed dt = k tau_%s, min(1, %g/Oh) decay times; dt-independent: gamma within %g%% of the\n"
                 "smallest k's.\n\n" % (args.resolution, args.unit, args.decay_time_budget, 100 * args.tolerance))
        for r in rows:
            fh.write("%-10s Oh %-6g k %-6g dt %-10.4g steps %-6d %-8s gamma/ref %-8s change %-9s %s\n"
                     % (r["correction"], r["Oh"], r["k"], r["dt"], r["steps"], r["status"],
                        "%.4f" % r["gamma_ratio"] if r["gamma_ratio"] != "" else "-",
                        "%+.2f%%" % (100 * r["change_from_smallest_k"]) if r.get("change_from_smallest_k", "") != "" else "-",
                        r["note"]))
        fh.write("\nlargest dt-independent k (unbroken from the smallest): %s\n"
                 % ", ".join("%s Oh %g: %s" % (c, oh, k) for (c, oh), k in largest.items()))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for correction, oh in sorted({(r["correction"], r["Oh"]) for r in rows}):
        mine = [r for r in rows if r["Oh"] == oh and r["correction"] == correction and r["status"] == "ok"]
        ax.semilogx([r["k"] for r in mine], [r["gamma_ratio"] for r in mine], "o-" if correction == "rotational" else "s--",
                    label="Oh %g, %s" % (oh, correction))
        for r in rows:
            if r["Oh"] == oh and r["correction"] == correction and r["status"] != "ok":
                ax.axvline(r["k"], color="r", lw=0.5, ls=":")
    ax.set_xlabel("k = dt / " + ("(mu h / sigma)" if args.unit == "mu" else "sqrt(rho h^3 / sigma)"))
    ax.set_ylabel("gamma / (sigma / (mu R))")
    ax.set_ylim(0.5, 2.0)
    ax.set_title("S3 relaxation rate against the fixed time step (R/dx %d)" % args.resolution)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "capillaryTimeStep.png"), dpi=90)
    print("largest dt-independent k:", largest)
    return 0


if __name__ == "__main__":
    sys.exit(main())
