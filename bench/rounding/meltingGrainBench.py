#!/usr/bin/python3
"""Melting and rounding times of tutorials/rounding/meltingGrain against resolution and cost:
how far the number a user reads from plot.py can be trusted.

The grain (side 1 m) is run with N x N particles for each N of --sides (R/dx = N/sqrt(pi)),
everything else the tutorial's (kernel h = 2 dx, pair cutoff 8 dx: both scale with dx). For
each run: the melting time (liquid fraction 0.99) and the rounding time (roundness excess
below --threshold, plot.py's definitions), the solver's time on the process CPU clock (one
thread, SPHERULE_CLOCK=cpu) and the steps. With three or more resolutions the observed order
of convergence p of each time and its Richardson extrapolation t_inf are fitted from the
finest three (t(dx) = t_inf + c dx^p); the "error" plotted is |t - t_inf| / t_inf against the
solver time. No exact solution exists: the extrapolation is the reference, and the chart says
so. Never fails: it measures.

    /usr/bin/python3 bench/rounding/meltingGrainBench.py [--sides 14,20,28] [--end-time 8]
        [--threshold 0.002] [--out DIR] [--replot]

Needs the build's bin directory (SPHERULE_BUILD, default build/). Writes DIR/meltingGrain.csv,
.png and .txt (DIR default /tmp/spherule-bench/rounding)."""
import argparse
import csv
import math
import os
import re
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "validation"))
import casekit  # noqa: E402

TUTORIAL = "rounding/meltingGrain"
plot_module = casekit.plot_module(TUTORIAL)
FIELDS = ["side", "R_by_dx", "particles", "steps", "cpu_s", "melting_time", "rounding_time", "final_excess"]


def measure(root, side, end_time, threshold):
    case = casekit.copy_case(TUTORIAL, name="N%d" % side, root=root)
    casekit.set_entry(case, "system/particleDict", "spacing", "%.12g" % (1.0 / side))
    casekit.set_entry(case, "system/controlDict", "endTime", repr(end_time))
    casekit.set_entry(case, "system/controlDict", "writeInterval", repr(end_time))
    casekit.run(["spheruleParticles"], cwd=case)
    result, cpu, _ = casekit.timed_serial_run(case)
    with open(os.path.join(case, "log.spherule"), "w") as fh:
        fh.write(result.stdout)
    steps = int(re.search(r"\n  steps\s+(\d+)", result.stdout).group(1))
    loop = float(re.search(r"\n  wall time\s+([0-9.eE+-]+) s", result.stdout).group(1))
    melting, rounding, data = plot_module.times(case, threshold)
    row = {"side": side, "R_by_dx": side / math.sqrt(math.pi), "particles": side * side, "steps": steps,
           "cpu_s": loop, "melting_time": melting, "rounding_time": rounding, "final_excess": data["excess"][-1]}
    print("N %3d (R/dx %.1f): %6d steps %8.1f s  melting %s  rounding %s  final excess %.2e"
          % (side, row["R_by_dx"], steps, loop, melting, rounding, row["final_excess"]), flush=True)
    return row


def richardson(dxs, values):
    """(t_inf, p) of v = t_inf + c dx^p through the three finest points (any refinement
    ratios: p by bisection in [0.1, 6]), or (None, None)."""
    pairs = sorted((d, v) for d, v in zip(dxs, values) if v is not None)[:3]
    if len(pairs) < 3 or pairs[0][1] == pairs[1][1]:
        return None, None
    (d1, v1), (d2, v2), (d3, v3) = pairs  # d1 finest

    def misfit(p):
        c = (v2 - v1) / (d2 ** p - d1 ** p)
        return v3 - (v1 + c * (d3 ** p - d1 ** p))
    lo, hi = 0.1, 6.0
    if misfit(lo) * misfit(hi) > 0:
        return None, None
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if misfit(lo) * misfit(mid) > 0 else (lo, mid)
    p = 0.5 * (lo + hi)
    c = (v2 - v1) / (d2 ** p - d1 ** p)
    return v1 - c * d1 ** p, p


def report(rows, args):
    dxs = [1.0 / r["side"] for r in rows]
    lines = ["Melting grain bench (bench/rounding/meltingGrainBench.py): tutorials/rounding/meltingGrain",
             "command: /usr/bin/python3 bench/rounding/meltingGrainBench.py --sides %s --end-time %g --threshold %g"
             % (args.sides, args.end_time, args.threshold),
             "solver time: the time loop on the process CPU clock, one thread", "",
             "%5s %6s %9s %7s %9s %13s %14s %12s" % ("N", "R/dx", "particles", "steps", "cpu (s)", "melting (s)",
                                                    "rounding (s)", "final excess")]
    for r in rows:
        fmt = lambda v: "-" if v is None else "%.4f" % v  # noqa: E731
        lines.append("%5d %6.1f %9d %7d %9.1f %13s %14s %12.2e" % (r["side"], r["R_by_dx"], r["particles"], r["steps"],
                                                                  r["cpu_s"], fmt(r["melting_time"]),
                                                                  fmt(r["rounding_time"]), r["final_excess"]))
    extrapolated = {}
    for key in ("melting_time", "rounding_time"):
        t_inf, p = richardson(dxs, [r[key] for r in rows])
        extrapolated[key] = t_inf
        if t_inf is None:
            lines.append("%s: no Richardson extrapolation (fewer than three values, or not monotone)" % key)
        else:
            finest = min(rows, key=lambda r: 1.0 / r["side"])
            lines.append("%s: observed order %.2f, extrapolated %.4f s; the finest run is %.2f%% off it"
                         % (key, p, t_inf, 100 * (finest[key] / t_inf - 1)))
    return "\n".join(lines) + "\n", extrapolated


def plot(rows, extrapolated, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5))
    for key, colour in (("melting_time", "tab:red"), ("rounding_time", "tab:blue")):
        pts = [(r["R_by_dx"], r[key]) for r in rows if r[key] is not None]
        left.plot([p[0] for p in pts], [p[1] for p in pts], "o-", color=colour, label=key.replace("_", " "))
        if extrapolated.get(key) is not None:
            left.axhline(extrapolated[key], color=colour, ls=":", label="%s, Richardson" % key.replace("_", " "))
            err = [(r["cpu_s"], abs(r[key] / extrapolated[key] - 1)) for r in rows if r[key] is not None]
            right.loglog([e[0] for e in err], [max(e[1], 1e-6) for e in err], "o-", color=colour,
                         label=key.replace("_", " "))
            for r in rows:
                if r[key] is not None:
                    right.annotate("R/dx %.0f" % r["R_by_dx"], (r["cpu_s"], max(abs(r[key] / extrapolated[key] - 1), 1e-6)),
                                   fontsize=7, xytext=(3, 3), textcoords="offset points")
    left.set_xlabel("R/dx")
    left.set_ylabel("time (s)")
    left.set_title("melting and rounding times against resolution")
    left.legend(fontsize=8)
    right.set_xlabel("solver time (s, one thread, CPU clock)")
    right.set_ylabel("|t / t_Richardson - 1|")
    right.set_title("against cost (reference: the extrapolation, no exact solution)")
    right.legend(fontsize=8)
    right.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sides", default="14,20,28", help="particles along the grain's side")
    parser.add_argument("--end-time", type=float, default=8.0)
    parser.add_argument("--threshold", type=float, default=0.002)
    parser.add_argument("--out", default="/tmp/spherule-bench/rounding")
    parser.add_argument("--replot", action="store_true", help="no runs: the png and txt from DIR/meltingGrain.csv")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    csv_path = os.path.join(args.out, "meltingGrain.csv")
    if args.replot:
        with open(csv_path) as fh:
            rows = []
            for r in csv.DictReader(fh):
                rows.append({k: (None if r[k] in ("", "None") else (int(r[k]) if k in ("side", "particles", "steps")
                                                                    else float(r[k]))) for k in FIELDS})
    else:
        root = tempfile.mkdtemp(prefix="spherule_rounding_")
        rows = [measure(root, int(s), args.end_time, args.threshold) for s in args.sides.split(",")]
        with open(csv_path, "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=FIELDS)
            w.writeheader()
            for r in rows:
                w.writerow(r)
    text, extrapolated = report(rows, args)
    with open(os.path.join(args.out, "meltingGrain.txt"), "w") as fh:
        fh.write(text)
    plot(rows, extrapolated, os.path.join(args.out, "meltingGrain.png"))
    print(text)
    print("wrote %s/meltingGrain.{csv,png,txt}" % args.out)


if __name__ == "__main__":
    main()
