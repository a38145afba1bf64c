"""Heat-conduction benchmark (VALIDATION.md H1 "Bench"): error against wall time for the
free-surface square (2D, N = 20..160) and cube (3D, N = 10..40), explicit against implicit,
quintic (h = dx) against Wendland C2 (h = 1.5 dx); and the heat-only throughput of the
explicit step in particle-steps/s with OMP_NUM_THREADS = 1 and 2.

    /usr/bin/python3 bench/heat/benchHeat.py [--quick] [--out DIR]

Needs the build's bin directory (SPHERULE_BUILD, default build/). Writes DIR/heat_sweep.csv,
DIR/heat_throughput.csv and DIR/heat_error_vs_time.png (DIR default /tmp/spherule-bench/heat);
prints the tables. Never fails on accuracy: it measures."""
import argparse
import csv
import os
import re
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "validation", "heat"))
import heatcases  # noqa: E402
from heatcases import casekit  # noqa: E402

KERNELS = {"quintic": ("quintic", "1.0"), "wendlandC2": ("wendlandC2", "1.5")}


def solver_wall(case):
    with open(os.path.join(case, "log.spherule")) as fh:
        text = fh.read()
    wall = float(re.search(r"wall time\s+([0-9.eE+-]+) s", text).group(1))
    steps = int(re.search(r"\n  steps\s+(\d+)", text).group(1))
    rate = re.search(r"\(([0-9.eE+-]+) particle-steps/s\)", text)
    physics = float(re.search(r"physics\s+([0-9.eE+-]+) s", text).group(1))
    return wall, steps, float(rate.group(1)) if rate else float("nan"), physics


def sweep_case(dim, n, scheme, kernel, threads):
    tutorial = "heatTransfer/freeSurfaceSquare" if dim == 2 else "heatTransfer/freeSurfaceCube"
    name, h = KERNELS[kernel]
    extra = [("system/sphSchemes", "kernel", name), ("system/sphSchemes", "hByDx", h),
             ("system/sphSchemes", "freeSurface.bandWidthByDx", "1.5")]
    if scheme == "implicit":
        # Backward Euler at 100 steps to Fo = 0.05 (first order in time).
        length = 1.0 + 1.0 / n
        extra.append(("system/controlDict", "maxDeltaT", repr(0.05 * length**2 / 100)))
    os.environ["OMP_NUM_THREADS"] = str(threads)
    start = time.time()
    err, case = heatcases.run_block(tutorial, n, heat_factor=1.0, scheme=scheme, extra=extra)
    total = time.time() - start
    wall, steps, rate, physics = solver_wall(case)
    heatcases.cleanup(case)
    return dict(dim=dim, N=n, scheme=scheme, kernel=kernel, hByDx=h, threads=threads, relL2=err, steps=steps,
                solver_wall_s=wall, physics_s=physics, run_wall_s=total, particle_steps_per_s=rate)


def throughput(dim, n, threads, steps=400):
    """Explicit heat-only step: particle-steps/s of the solver loop and of the physics alone."""
    tutorial = "heatTransfer/freeSurfaceSquare" if dim == 2 else "heatTransfer/freeSurfaceCube"
    case = casekit.copy_case(tutorial, name="throughput")
    dx = 1.0 / n
    casekit.set_entry(case, "system/particleDict", "spacing", repr(dx))
    # A fixed step count at the Gershgorin limit; one write at the end; no function objects.
    casekit.set_entry(case, "system/controlDict", "adjustTimeStep", "no")
    dt = (0.36 if dim == 2 else 0.3) * dx * dx
    casekit.set_entry(case, "system/controlDict", "deltaT", repr(dt))
    casekit.set_entry(case, "system/controlDict", "endTime", repr(steps * dt))
    casekit.set_entry(case, "system/controlDict", "writeInterval", repr(10 * steps * dt))
    with open(os.path.join(case, "system/controlDict")) as fh:
        text = fh.read()
    text = re.sub(r"functions\s*\{.*\}\s*$", "functions {}\n", text, flags=re.S)
    with open(os.path.join(case, "system/controlDict"), "w") as fh:
        fh.write(text)
    os.environ["OMP_NUM_THREADS"] = str(threads)
    casekit.run_allrun(case)
    wall, nsteps, rate, physics = solver_wall(case)
    with open(os.path.join(case, "log.spherule")) as fh:
        particles = int(re.search(r"particles\s+=\s+(\d+)", fh.read()).group(1))
    heatcases.cleanup(case)
    return dict(dim=dim, N=n, particles=particles, threads=threads, steps=nsteps, solver_wall_s=wall,
                particle_steps_per_s=rate, physics_particle_steps_per_s=particles * nsteps / physics)


def write_csv(path, rows):
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)


def plot(path, rows):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for ax, dim in zip(axes, (2, 3)):
        for scheme in ("explicit", "implicit"):
            for kernel in KERNELS:
                sel = [r for r in rows if r["dim"] == dim and r["scheme"] == scheme and r["kernel"] == kernel]
                if not sel:
                    continue
                ax.loglog([r["solver_wall_s"] for r in sel], [100 * r["relL2"] for r in sel],
                          "o-" if scheme == "explicit" else "s--", label="%s, %s" % (scheme, kernel))
                for r in sel:
                    ax.annotate("N%d" % r["N"], (r["solver_wall_s"], 100 * r["relL2"]), fontsize=7)
        ax.set_xlabel("solver wall time (s)")
        ax.set_ylabel("rel L2 error of theta at Fo = 0.05 (%)")
        ax.set_title("free-surface heat conduction, %dD" % dim)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true", help="the smaller part of the sweep")
    parser.add_argument("--out", default="/tmp/spherule-bench/heat")
    parser.add_argument("--threads", type=int, default=1, help="threads for the sweep")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    sizes = {2: [20, 40, 80] if args.quick else [20, 40, 80, 160], 3: [10, 20] if args.quick else [10, 20, 30, 40]}

    rows = []
    print("%3s %4s %9s %11s %10s %7s %10s %12s" % ("dim", "N", "scheme", "kernel", "relL2 %", "steps", "wall s", "p-steps/s"))
    for dim in (2, 3):
        for kernel in KERNELS:
            for scheme in ("explicit", "implicit"):
                for n in sizes[dim]:
                    r = sweep_case(dim, n, scheme, kernel, args.threads)
                    rows.append(r)
                    print("%3d %4d %9s %11s %10.4f %7d %10.3f %12.4g" % (dim, n, scheme, kernel, 100 * r["relL2"],
                          r["steps"], r["solver_wall_s"], r["particle_steps_per_s"]), flush=True)
                    write_csv(os.path.join(args.out, "heat_sweep.csv"), rows)
    plot(os.path.join(args.out, "heat_error_vs_time.png"), rows)

    tp = []
    print("\nexplicit heat-only throughput (particle-steps/s)")
    print("%3s %4s %9s %7s %14s %14s" % ("dim", "N", "particles", "threads", "solver loop", "physics only"))
    for dim, n in ((2, 200), (3, 40)):
        for threads in (1, 2):
            r = throughput(dim, n, threads)
            tp.append(r)
            print("%3d %4d %9d %7d %14.4g %14.4g" % (dim, n, r["particles"], threads, r["particle_steps_per_s"],
                  r["physics_particle_steps_per_s"]), flush=True)
    write_csv(os.path.join(args.out, "heat_throughput.csv"), tp)
    print("\nwrote %s/heat_sweep.csv, heat_throughput.csv, heat_error_vs_time.png" % args.out)


if __name__ == "__main__":
    main()
