"""Flow-step throughput (ISSUE: 2D PPE + implicit viscosity at N = 1e5 on one core): a
free-surface liquid disc (tutorials/flow/ellipticalDrop with viscosity, laplacian viscous
operator, approximate projection, quintic kernel with h = dx) at N = 1e4, 3e4, 1e5 (and 3e5 with --large), a few steps
at a fixed CFL-scaled deltaT with OMP_NUM_THREADS=1 and SPHERULE_CLOCK=cpu (the solver's
timers count process CPU time: this machine is shared, and wall time would count the
other jobs' share). Parses the solver's timing summary
(SolverLoop::printSummary, FlowModule::timingSummary), writes CSV + PNG and prints the
time split and the log-log slope of step time against N.

    /usr/bin/python3 bench/flow/benchThroughput.py [--steps 10] [--large] [--out DIR]
        [--p-solver CG] [--p-preconditioner incompleteCholesky]
        [--u-solver CG] [--u-preconditioner incompleteCholesky] [--projection approximate]
        [--p-reuse STEPS] [--sizes N,N,...] [--tag NAME]

Needs the build's bin directory (SPHERULE_BUILD, default build/). Writes DIR/throughput.csv
and DIR/throughput.png (DIR default /tmp/spherule-bench/flow); run_wall_s is the wall time
of the whole run beside its CPU time cpu_s. Never fails on speed: it measures."""
import argparse
import csv
import math
import os
import re
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "validation"))
import casekit  # noqa: E402

RADIUS = 1.0   # tutorials/flow/ellipticalDrop: unit disc, u = (-100 x, 100 y)
SPEED = 100.0 * RADIUS
MU = 10.0      # Pa s with rho = 1: Re = 10, mu dt / (rho h^2) ~ 1 (the implicit step matters)

NUMBER = r"([0-9.eE+-]+)"


def parse_summary(text):
    def grab(pattern, default=float("nan")):
        m = re.search(pattern, text)
        return float(m.group(1)) if m else default

    row = {
        "steps": grab(r"\n  steps\s+(\d+)"),
        "wall_s": grab(r"wall time\s+" + NUMBER + " s"),
        "particle_steps_per_s": grab(r"\(" + NUMBER + r" particle-steps/s\)"),
        "neighbours_s": grab(r"\n  neighbours\s+" + NUMBER + " s"),
        "physics_s": grab(r"\n  physics\s+" + NUMBER + " s"),
        "output_s": grab(r"\n  output\s+" + NUMBER + " s"),
        "functionObjects_s": grab(r"function objects\s+" + NUMBER + " s"),
        "viscousTerms_s": grab(r"viscous terms " + NUMBER + " s"),
        "viscousAssembly_s": grab(r"viscous assembly " + NUMBER + " s"),
        "uSolve_s": grab(r"U solve " + NUMBER + " s"),
        "uIterations": grab(r"U solve [^(]*\(\d+ solves, " + NUMBER + " iterations each"),
        "pAssembly_s": grab(r"p assembly " + NUMBER + " s"),
        "pPreconditioner_s": grab(r"p preconditioner " + NUMBER + " s"),
        "pSolve_s": grab(r"p solve " + NUMBER + " s"),
        "pIterations": grab(r"p solve [^(]*\(\d+ solves, " + NUMBER + " iterations each"),
        "gradient_s": grab(r"gradient " + NUMBER + " s"),
        "forces_s": grab(r"forces " + NUMBER + " s"),
        "advection_s": grab(r"advection " + NUMBER + " s"),
    }
    m = re.search(r"U solve [^(]*\(\d+ solves, [0-9.eE+-]+ iterations each, ([^)]+)\)", text)
    row["uMethod"] = m.group(1) if m else ""
    m = re.search(r"p solve [^(]*\(\d+ solves, [0-9.eE+-]+ iterations each, ([^)]+)\)", text)
    row["pMethod"] = m.group(1) if m else ""
    return row


def run_case(n_target, args, root):
    shutil.rmtree(os.path.join(root, "drop%d" % n_target), ignore_errors=True)  # a run that failed
    case = casekit.copy_case("flow/ellipticalDrop", name="drop%d" % n_target, root=root)
    dx = math.sqrt(math.pi * RADIUS ** 2 / n_target)
    dt = 0.05 * dx / SPEED  # CFL 0.05 on the initial speed
    edits = [
        ("system/particleDict", "spacing", repr(dx)),
        ("constant/physicsProperties", "flow.viscosity", "implicit"),
        ("constant/physicsProperties", "flow.viscousOperator", "laplacian"),
        ("constant/physicsProperties", "flow.projection", args.projection),
        ("constant/physicsProperties", "flow.gradientCorrection", "off"),
        ("constant/transportProperties", "liquid.mu", "[1 -1 -1 0 0 0 0] %g" % MU),
        ("constant/transportProperties", "solid.mu", "[1 -1 -1 0 0 0 0] %g" % MU),
        ("system/controlDict", "adjustTimeStep", "no"),
        ("system/controlDict", "deltaT", repr(dt)),
        ("system/controlDict", "endTime", repr(dt * (args.steps - 0.5))),
        ("system/controlDict", "writeControl", "timeStep"),
        ("system/controlDict", "writeInterval", str(args.steps)),  # one write, at the end
        ("system/controlDict", "timePrecision", "10"),
        ("system/sphSchemes", "timeStep.cfl", "1"),
        ("system/sphSchemes", "hByDx", "1.0"),  # quintic, h = dx (as tutorials/flow/taylorGreen)
        ("system/sphSolution", "p.solver", args.p_solver),
        ("system/sphSolution", "U.solver", args.u_solver),
    ]
    if args.p_solver in ("CG", "BiCGSTAB"):
        edits.append(("system/sphSolution", "p.preconditioner", args.p_preconditioner))
        edits.append(("system/sphSolution", "p.tolerance", "1e-8"))
        edits.append(("system/sphSolution", "p.maxIter", "5000"))
        if args.p_reuse > 0:
            edits.append(("system/sphSolution", "p.reusePreconditioner", str(args.p_reuse)))
    if args.u_solver in ("CG", "BiCGSTAB"):
        edits.append(("system/sphSolution", "U.preconditioner", args.u_preconditioner))
    for file, entry, value in edits:
        casekit.set_entry(case, file, entry, value)
    # No per-step function objects: the bench times the step.
    casekit.run(["spheruleDict", "system/controlDict", "-case", case, "-entry", "functions", "-set", "{}"],
                cwd=case)
    casekit.run(["spheruleParticles", "-case", case], cwd=case)
    result, cpu, total = casekit.timed_serial_run(case)
    row = parse_summary(result.stdout)
    m = re.search(r"particles\s+=\s+(\d+)", result.stdout)
    particles = int(m.group(1)) if m else 0
    if particles == 0:
        # ParticleSet size from the particle-steps: particle-steps / steps.
        particles = int(round(row["particle_steps_per_s"] * row["wall_s"] / max(row["steps"], 1)))
    row.update(N=particles, dx=dx, dt=dt, cpu_s=cpu,
               run_wall_s=total)
    row["step_s"] = row["physics_s"] / row["steps"] + row["neighbours_s"] / row["steps"]
    with open(os.path.join(root, "log.drop%d" % n_target), "w") as fh:
        fh.write(result.stdout)
    shutil.rmtree(case, ignore_errors=True)
    return row


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=10)
    parser.add_argument("--large", action="store_true", help="add N = 3e5")
    parser.add_argument("--sizes", default="", help="comma-separated N (overrides the default list)")
    parser.add_argument("--out", default="/tmp/spherule-bench/flow")
    parser.add_argument("--tag", default="", help="suffix of the output files")
    parser.add_argument("--p-solver", default="CG")
    parser.add_argument("--p-preconditioner", default="incompleteCholesky")
    parser.add_argument("--u-solver", default="CG")
    parser.add_argument("--u-preconditioner", default="incompleteCholesky")
    parser.add_argument("--projection", default="approximate")
    parser.add_argument("--p-reuse", type=int, default=0, help="sphSolution p.reusePreconditioner")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    sizes = [int(float(s)) for s in args.sizes.split(",") if s] or [10000, 30000, 100000] + ([300000] if args.large else [])
    rows = []
    split = ["neighbours_s", "viscousTerms_s", "viscousAssembly_s", "uSolve_s", "pAssembly_s", "pPreconditioner_s",
             "pSolve_s", "gradient_s", "forces_s", "advection_s", "output_s"]
    for n in sizes:
        row = run_case(n, args, args.out)
        rows.append(row)
        steps = row["steps"]
        print("N %7d  %d steps  %.4f s/step  %.3g particle-steps/s (solver cpu %.2f s, run cpu %.2f s)  p %s %.1f it, U %s %.1f it"
              % (row["N"], steps, row["step_s"], row["particle_steps_per_s"], row["wall_s"], row["cpu_s"],
                 row["pMethod"], row["pIterations"], row["uMethod"], row["uIterations"]))
        print("    per step: " + ", ".join("%s %.4f" % (k[:-2], row[k] / steps) for k in split) + " s")
        sys.stdout.flush()
    tag = ("_" + args.tag) if args.tag else ""
    path = os.path.join(args.out, "throughput%s.csv" % tag)
    keys = ["N", "dx", "dt", "steps", "step_s", "particle_steps_per_s", "wall_s", "cpu_s", "run_wall_s"] + split + \
        ["physics_s", "functionObjects_s", "pIterations", "uIterations", "pMethod", "uMethod"]
    with open(path, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=keys, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    import numpy as np
    N = np.array([r["N"] for r in rows], float)
    T = np.array([r["step_s"] for r in rows], float)
    slope = np.polyfit(np.log(N), np.log(T), 1)[0] if len(rows) > 1 else float("nan")
    print("log-log slope of step time against N: %.3f" % slope)
    print("wrote " + path)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
        ax1.loglog(N, T, "o-", label="step (slope %.2f)" % slope)
        for k in ["neighbours_s", "pSolve_s", "pPreconditioner_s", "pAssembly_s", "uSolve_s", "viscousAssembly_s"]:
            ax1.loglog(N, [r[k] / r["steps"] for r in rows], ".--", label=k[:-2])
        ax1.set_xlabel("N (particles)")
        ax1.set_ylabel("CPU seconds per step (1 thread)")
        ax1.legend(fontsize=7)
        ax1.grid(True, which="both", alpha=0.3)
        ax2.semilogx(N, [r["particle_steps_per_s"] for r in rows], "o-")
        ax2.axhline(2e5, color="r", ls=":", label="target 2e5 at N = 1e5")
        ax2.set_xlabel("N (particles)")
        ax2.set_ylabel("particle-steps / s")
        ax2.legend(fontsize=8)
        ax2.grid(True, which="both", alpha=0.3)
        fig.suptitle("2D free-surface disc, PPE (%s) + implicit viscosity (%s)" % (rows[0]["pMethod"], rows[0]["uMethod"]))
        fig.tight_layout()
        png = os.path.join(args.out, "throughput%s.png" % tag)
        fig.savefig(png, dpi=110)
        print("wrote " + png)
    except ImportError:
        print("matplotlib missing: no PNG")


if __name__ == "__main__":
    main()
