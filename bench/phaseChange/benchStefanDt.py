"""Phase-change bench "where methods fail" (VALIDATION.md H2 Bench): the Stefan slab
(tutorials/phaseChange/stefanSlab, two-phase, St_l = St_s = 0.1, dT = 0.05 (Tw - Tm)) with
implicit heat at a fixed step dt = 1, 3, 10, 30, 100 x the explicit limit (the Gershgorin bound
of the assembled heat operator the solver prints, SPEC.md 4), for effectiveCapacity and
enthalpy (effectiveCapacity with its default latentSpreading none, effectiveCapacityKernel with
the paper's kernel spreading; --adaptive adds a reference run with the solver's own dt). Measures the front error against the analytical solution at the end (as the
validation test does) and the energy-balance error |change of sensible + latent energy -
surface heat| / surface heat from the volumeIntegrate columns, and the solver's wall time.

    /usr/bin/python3 bench/phaseChange/benchStefanDt.py [--spacing DX] [--multiples 1,3,10,30,100] [--adaptive] [--replot]
                                                       [--models effectiveCapacity,effectiveCapacityKernel,enthalpy] [--out DIR]

--spacing coarsens the slab for the sweep (the tutorial has 0.0075 m); the periodic width
stays 8 spacings. Needs the build's bin directory (SPHERULE_BUILD, default build/). Writes
DIR/stefan_dt.csv and DIR/stefan_dt.png (DIR default /tmp/spherule-bench/phaseChange); prints
the table. Never fails on accuracy: it measures."""
import argparse
import csv
import math
import os
import re
import shutil
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "validation"))
import casekit  # noqa: E402

import numpy as np  # noqa: E402


# Model names of the sweep: the phaseChange entries each sets.
MODELS = {
    "effectiveCapacity": [("phaseChange.model", "effectiveCapacity")],
    "effectiveCapacityKernel": [("phaseChange.model", "effectiveCapacity"), ("phaseChange.latentSpreading", "kernel")],
    "enthalpy": [("phaseChange.model", "enthalpy")],
}


def prepare(root, name, model, spacing):
    case = casekit.copy_case("phaseChange/stefanSlab", name=name, root=root)
    width = 8 * spacing
    for k, v in MODELS[model]:
        casekit.set_entry(case, "constant/physicsProperties", k, v)
    for f, k, v in [
                    ("constant/physicsProperties", "heatTransfer.scheme", "implicit"),
                    ("system/particleDict", "spacing", repr(spacing)),
                    ("system/particleDict", "regions.slab.max", "(3 %r 0)" % width),
                    ("constant/domain", "max", "(4 %r 0)" % width)]:
        casekit.set_entry(case, f, k, v)
    return case


def explicit_limit(root, model, spacing):
    """The Gershgorin bound printed by the solver for the initial (all solid) state."""
    case = prepare(root, "limit_" + model, model, spacing)
    casekit.set_entry(case, "system/controlDict", "endTime", "1e-9")
    casekit.set_entry(case, "system/controlDict", "writeInterval", "1e-9")
    casekit.run(["spheruleParticles"], cwd=case)
    out = casekit.run(["spherule"], cwd=case)
    limit = float(re.search(r"Gershgorin dt\s*=\s*([0-9.eE+-]+)", out.stdout + out.stderr).group(1))
    shutil.rmtree(case, ignore_errors=True)
    return limit


def energy_error(case):
    dat = casekit.read_dat(os.path.join(case, "postProcessing", "integrals", "0", "integrals.dat"))
    change = dat["thermalEnergy"][-1] - dat["thermalEnergy"][0] + dat["latentEnergy"][-1] - dat["latentEnergy"][0]
    heat = dat["surfaceHeat"][-1] - dat["surfaceHeat"][0]
    return abs(change - heat) / abs(heat)


def run_point(root, model, spacing, limit, multiple):
    """multiple 0: the reference, dt adjusted by the solver (latentBand limit, SPEC.md 9)."""
    case = prepare(root, "%s_x%g" % (model, multiple), model, spacing)
    stefan = casekit.plot_module(case)
    end_time = stefan.entry(case, "system/controlDict", "endTime")
    if multiple > 0:
        dt = multiple * limit
        steps = int(math.ceil(end_time / dt - 1e-9))
        settings = [("adjustTimeStep", "no"), ("deltaT", repr(dt)), ("endTime", repr(steps * dt)),
                    ("writeControl", "timeStep"), ("writeInterval", str(steps))]
    else:
        settings = []
    for k, v in settings + [("functions.integrals.writeInterval", "1")]:
        casekit.set_entry(case, "system/controlDict", k, v)
    casekit.run(["spheruleParticles"], cwd=case)
    start = time.perf_counter()
    result = casekit.run(["spherule"], cwd=case, check=False)
    wall = time.perf_counter() - start
    if multiple == 0:
        steps = int(re.search(r"\n  steps\s+(\d+)", result.stdout + result.stderr).group(1)) if result.returncode == 0 else 0
        dt = end_time / steps if steps else float("nan")
    row = {"model": model, "multiple": multiple, "dt": dt, "steps": steps, "wall_s": wall,
           "exit": result.returncode, "front": float("nan"), "front_exact": float("nan"),
           "front_error": float("nan"), "profile_error": float("nan"), "energy_error": float("nan"),
           "picard_unconverged": len(re.findall(r"enthalpy iteration not converged", result.stdout + result.stderr)),
           "picard_iterations": float("nan")}
    picard = re.search(r"([0-9.eE+-]+) Picard iterations each", result.stdout + result.stderr)
    if picard:
        row["picard_iterations"] = float(picard.group(1))
    if result.returncode == 0:
        model_ref = stefan.Stefan(case)
        t, f = stefan.series(case)[-1]
        s, front_err, profile_err = stefan.measure(case, casekit.read_vtu(f), t, model_ref)
        row.update(front=s, front_exact=model_ref.front(t), front_error=front_err, profile_error=profile_err,
                   energy_error=energy_error(case))
    shutil.rmtree(case, ignore_errors=True)
    return row


def plot(rows, models, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for model, marker in zip(models, "os^"):
        r = [x for x in rows if x["model"] == model and x["exit"] == 0 and x["multiple"] > 0]
        m = np.array([x["multiple"] for x in r])
        w = np.array([x["wall_s"] for x in r])
        fe = np.array([max(x["front_error"], 1e-8) for x in r])
        ee = np.array([max(x["energy_error"], 1e-12) for x in r])
        pe = np.array([x["profile_error"] for x in r])
        for ax, xs in ((axes[0], m), (axes[1], w)):
            ax.loglog(xs, fe, marker + "-", label=model + " front error")
            ax.loglog(xs, pe, marker + ":", label=model + " liquid theta L2")
            ax.loglog(xs, ee, marker + "--", label=model + " energy-balance error")
    axes[0].set_xlabel("dt / explicit limit")
    axes[1].set_xlabel("solver wall time (s)")
    for ax in axes:
        ax.set_ylabel("relative error")
        ax.axhline(0.01, color="0.6", lw=0.8)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle("Stefan slab, implicit heat, fixed dt", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--spacing", type=float, default=0.015)
    parser.add_argument("--multiples", default="1,3,10,30,100")
    parser.add_argument("--models", default="effectiveCapacity,effectiveCapacityKernel,enthalpy",
                        help="of " + ", ".join(MODELS) + " (effectiveCapacityKernel: latentSpreading kernel, paper eq. 14)")
    parser.add_argument("--adaptive", action="store_true",
                        help="add a reference run per model with the solver's own dt (x = 0 in the table)")
    parser.add_argument("--replot", action="store_true", help="redraw DIR/stefan_dt.png from DIR/stefan_dt.csv")
    parser.add_argument("--out", default="/tmp/spherule-bench/phaseChange")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    models = args.models.split(",")
    if args.replot:
        with open(os.path.join(args.out, "stefan_dt.csv")) as fh:
            rows = [{k: (v if k == "model" else float(v)) for k, v in r.items()} for r in csv.DictReader(fh)]
        plot(rows, [m for m in models if any(r["model"] == m for r in rows)], os.path.join(args.out, "stefan_dt.png"))
        return 0
    multiples = ([0.0] if args.adaptive else []) + [float(m) for m in args.multiples.split(",") if m]
    root = os.path.join(args.out, "cases")
    os.makedirs(root, exist_ok=True)
    rows = []
    fields = ["model", "multiple", "dt", "steps", "wall_s", "exit", "front", "front_exact", "front_error",
              "profile_error", "energy_error", "picard_iterations", "picard_unconverged"]
    csv_path = os.path.join(args.out, "stefan_dt.csv")
    print("%-17s %6s %10s %6s %8s %10s %10s %10s %5s" % ("model", "x", "dt", "steps", "wall s", "front err",
                                                         "theta L2", "energy err", "exit"))
    for model in models:
        limit = explicit_limit(root, model, args.spacing)
        for multiple in multiples:
            row = run_point(root, model, args.spacing, limit, multiple)
            rows.append(row)
            print("%-17s %6g %10.4g %6d %8.2f %9.3f%% %9.3f%% %10.2e %5d%s"
                  % (model, multiple, row["dt"], row["steps"], row["wall_s"], 100 * row["front_error"],
                     100 * row["profile_error"], row["energy_error"], row["exit"],
                     "  (Picard %.3g iterations/step, %d steps not converged)" % (row["picard_iterations"], row["picard_unconverged"])
                  if row["picard_iterations"] == row["picard_iterations"] else ""),
                  flush=True)
            with open(csv_path, "w", newline="") as fh:
                writer = csv.DictWriter(fh, fieldnames=fields)
                writer.writeheader()
                writer.writerows(rows)
    plot(rows, models, os.path.join(args.out, "stefan_dt.png"))
    print("wrote %s and %s" % (csv_path, os.path.join(args.out, "stefan_dt.png")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
