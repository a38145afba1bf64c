#!/usr/bin/python3
"""Elliptical-drop error against CPU time (VALIDATION.md F1 "Bench"), side by side with PySPH.

Runs tutorials/flow/ellipticalDrop (Monaghan 1994: u = -100 x, v = 100 y, t = 0.0076) over
particle spacings and solver choices (the exact projection with CHOLMOD, the tutorial's;
the paper's approximate PPE, without gradient correction, with CG and three preconditioners;
CFL 0.1 and 0.25; every other entry as the tutorial), each with
OMP_NUM_THREADS=1 and without function objects, and measures every run twice over:
  - 1/a from second moments normalised by t = 0 (VALIDATION.md F1, the validation measure),
  - 1/a as max(y) over the particles normalised by t = 0 (PySPH's own measure of its example:
    its lattice has a particle at y = 1, so the normalisation leaves its figures unchanged,
    while Spherule's cell-centred lattice starts at y = 1 - dx/2; edge_error_raw is unnormalised),
plus the convex-hull area drift. The time is the CPU time (user + sys) of the solver process
(resource.getrusage(RUSAGE_CHILDREN) deltas): the machine is shared and wall time would count
the other jobs' share; the wall time is recorded beside it.

PySPH (Debian python3-pysph) is run by the peers' scripts, not here:
    THREADS=t1 NXS="20 40 60" SCHEMES="wcsph iisph sisph" OUT=/tmp/peers/pysph/ed \
        bash /work/shared/peers/pysph/run_ed.sh
This bench reads their ed_results.csv (the last row of each label; user_s is the process CPU
time) and computes both measures on their first and last particle files, so the two codes are
compared with the same metrics. Without PySPH's results it charts Spherule alone.

    /usr/bin/python3 bench/flow/benchEllipticalDrop.py [--spacings 0.1,0.0667,0.05,0.04,0.025]
        [--variants NAME,...] [--pysph DIR] [--out DIR] [--keep DIR] [--replot | --append]

Needs the build's bin directory (SPHERULE_BUILD, default build/). Writes DIR/ellipticalDrop.csv
and DIR/ellipticalDrop.png (DIR default bench/flow/results) and prints, for each PySPH point,
Spherule's cheapest run at equal or better error and the CPU-time ratio. Never fails on
speed or accuracy: it measures."""
import argparse
import csv
import os
import re
import shutil
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "validation"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "validation", "flow"))
import casekit  # noqa: E402
import flowkit  # noqa: E402

MAX_HULL_DRIFT = 0.005  # VALIDATION.md F1 threshold on the convex-hull area drift

# name: (projection, gradientCorrection, p solver, p preconditioner, cfl). The approximate PPE
# is the paper's scheme, without the gradient correction: with it (whose corrected gradient is
# not the adjoint of the Laplacian) the drop blows up at dx <= 0.0667.
VARIANTS = {
    "exact-CHOLMOD-cfl0.1": ("exact", "on", "CHOLMOD", None, 0.1),  # the tutorial
    "exact-CHOLMOD-cfl0.25": ("exact", "on", "CHOLMOD", None, 0.25),
    "approximate-CG+jacobi-cfl0.1": ("approximate", "off", "CG", "jacobi", 0.1),
    "approximate-CG+incompleteCholesky-cfl0.1": ("approximate", "off", "CG", "incompleteCholesky", 0.1),
    "approximate-CG+amg-cfl0.1": ("approximate", "off", "CG", "amg", 0.1),
    "approximate-CG+jacobi-cfl0.25": ("approximate", "off", "CG", "jacobi", 0.25),
}

PYSPH_LABEL = re.compile(r"ed_(\w+?)_nx(\d+)_(t1|t2|omp1)$")


def measures(first, last, t_end):
    """Both 1/a measures (relative errors against the exact 1/a at t_end) and the hull drift."""
    _, a = flowkit.elliptical_drop_exact(t_end)
    exact = 1.0 / a[-1]
    _, ay0 = flowkit.second_moment_axes(first)
    _, ay = flowkit.second_moment_axes(last)
    return dict(t_end=t_end, inverse_a_exact=exact, inverse_a_moment=ay / ay0,
                moment_error=abs(ay / ay0 / exact - 1), inverse_a_edge=last[:, 1].max() / first[:, 1].max(),
                edge_error=abs(last[:, 1].max() / first[:, 1].max() / exact - 1),
                edge_error_raw=abs(last[:, 1].max() / exact - 1),
                hull_drift=abs(flowkit.hull_area(last) / flowkit.hull_area(first) - 1))


def run_spherule(name, spacing, root, keep):
    projection, correction, solver, preconditioner, cfl = VARIANTS[name]
    label = "%s_dx%s" % (name, spacing)
    shutil.rmtree(os.path.join(root, label), ignore_errors=True)
    case = casekit.copy_case("flow/ellipticalDrop", name=label, root=root)
    edits = [
        ("system/particleDict", "spacing", spacing),
        ("constant/physicsProperties", "flow.projection", projection),
        ("constant/physicsProperties", "flow.gradientCorrection", correction),
        ("system/sphSchemes", "timeStep.cfl", repr(cfl)),
        ("system/sphSolution", "p.solver", solver),
    ]
    if preconditioner:
        edits += [("system/sphSolution", "p.preconditioner", preconditioner),
                  ("system/sphSolution", "p.tolerance", "1e-8"),
                  ("system/sphSolution", "p.maxIter", "5000")]
    for file, entry, value in edits:
        casekit.set_entry(case, file, entry, value)
    # No per-step function objects: the bench times the solver, as PySPH's runs time theirs.
    casekit.set_entry(case, "system/controlDict", "functions", "{}")
    casekit.run(["spheruleParticles", "-case", case], cwd=case)
    result, cpu, wall = casekit.timed_serial_run(case)
    dirs = casekit.time_dirs(case)
    first, last = casekit.read(case, dirs[0]).points, casekit.read(case, dirs[-1]).points
    row = dict(code="spherule", scheme=name, resolution="dx %s" % spacing, dx=float(spacing), N=len(first),
               cpu_s=cpu, wall_s=wall)
    m = re.search(r"\n  steps\s+(\d+)", result.stdout)
    row["steps"] = int(m.group(1)) if m else ""
    for key, pattern in (("pAssembly_s", r"p assembly ([0-9.eE+-]+) s"),
                         ("pPreconditioner_s", r"p preconditioner ([0-9.eE+-]+) s"),
                         ("pSolve_s", r"p solve ([0-9.eE+-]+) s")):
        m = re.search(pattern, result.stdout)
        row[key] = float(m.group(1)) if m else ""
    row.update(measures(first, last, float(dirs[-1])))
    if keep:
        with open(os.path.join(keep, "log.%s" % label), "w") as fh:
            fh.write(result.stdout)
    shutil.rmtree(case, ignore_errors=True)
    return row


def pysph_rows(directory):
    """PySPH's runs: the last row of each label in ed_results.csv, both measures on its files."""
    path = os.path.join(directory, "ed_results.csv")
    if not os.path.isfile(path):
        return []
    try:
        from pysph.solver.utils import get_files, load
    except ImportError:
        print("PySPH not importable: its particle files cannot be read, no PySPH series")
        return []
    latest = {}
    with open(path) as fh:
        for r in csv.DictReader(fh):
            if r.get("rc") == "0" and PYSPH_LABEL.match(r["label"]):
                latest[r["label"]] = r
    rows = []
    for label, r in sorted(latest.items()):
        scheme, nx, threads = PYSPH_LABEL.match(label).groups()
        if threads != "t1":
            continue  # serial runs only, as Spherule's
        files = get_files(os.path.join(directory, label))
        if not files:
            continue
        first, last = load(files[0]), load(files[-1])
        points = [np.column_stack([d["arrays"]["fluid"].x, d["arrays"]["fluid"].y]) for d in (first, last)]
        row = dict(code="pysph", scheme="pysph-" + scheme, resolution="nx %s" % nx, dx=1.0 / int(nx),
                   N=len(points[0]), cpu_s=float(r["user_s"]), wall_s=float(r["wall_s"]), steps=int(r["steps"]),
                   pysph_run_s=float(r["run_s"]) if r["run_s"] else "", foreign_cpu_s=float(r["foreign_cpu_s"]))
        row.update(measures(points[0], points[1], float(last["solver_data"]["t"])))
        rows.append(row)
    return rows


def summary(rows):
    """For each PySPH point and measure: Spherule's cheapest run at equal or better error (any
    run; then only runs that also keep F1's hull-area drift), and Spherule at the same spacing."""
    ours = [r for r in rows if r["code"] == "spherule"]
    theirs = [r for r in rows if r["code"] == "pysph"]
    lines = []

    def cheapest(candidates, metric, p):
        matches = [r for r in candidates if r[metric] <= p[metric]]
        if not matches:
            return "none at <= this error"
        best = min(matches, key=lambda r: r["cpu_s"])
        return "%s %s %.3f%% %.2f s: %.1fx" % (best["scheme"], best["resolution"], 100 * best[metric], best["cpu_s"],
                                               p["cpu_s"] / best["cpu_s"])

    for metric, title in (("edge_error", "max(y) measure, normalised by t = 0 (PySPH's)"),
                          ("moment_error", "second-moment measure (F1)")):
        lines.append("%s:" % title)
        for scheme in sorted({r["scheme"] for r in theirs}):
            points = sorted((r for r in theirs if r["scheme"] == scheme), key=lambda r: r[metric])
            for k, p in enumerate(points):
                lines.append("  %s %-12s %-6s error %.3f%% hull drift %.2f%% cpu %6.1f s" % (
                    "best" if k == 0 else "    ", scheme, p["resolution"], 100 * p[metric], 100 * p["hull_drift"],
                    p["cpu_s"]))
                lines.append("       spherule cheapest at <= error:             " + cheapest(ours, metric, p))
                lines.append("       ... and hull drift <= %.1f%% (F1):          " % (100 * MAX_HULL_DRIFT) + cheapest(
                    [r for r in ours if r["hull_drift"] <= MAX_HULL_DRIFT], metric, p))
                same = [r for r in ours if abs(r["dx"] - p["dx"]) < 1e-3 * p["dx"]]
                for r in sorted(same, key=lambda r: r["cpu_s"]):
                    lines.append("       spherule at the same dx: %-40s %.3f%% %.2f s: %.1fx" % (
                        r["scheme"], 100 * r[metric], r["cpu_s"], p["cpu_s"] / r["cpu_s"]))
    return "\n".join(lines)


def chart(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(13, 5.2))
    schemes = sorted({r["scheme"] for r in rows}, key=lambda s: (s.startswith("pysph"), s))
    for ax, metric, title in ((axes[0], "moment_error", "1/a by second moments, normalised by t = 0 (F1)"),
                              (axes[1], "edge_error", "1/a as max(y) / max(y at t = 0) (PySPH's measure)")):
        for scheme in schemes:
            pts = sorted((r for r in rows if r["scheme"] == scheme), key=lambda r: r["dx"], reverse=True)
            cpu = [r["cpu_s"] for r in pts]
            err = [max(100 * r[metric], 1e-4) for r in pts]
            style = "s--" if scheme.startswith("pysph") else "o-"
            line = ax.loglog(cpu, err, style, label=scheme, ms=5)[0]
            ax.annotate(pts[-1]["resolution"], (cpu[-1], err[-1]), fontsize=6, color=line.get_color())
        ax.axhline(1.0, color="k", ls=":", lw=0.8)
        ax.set_xlabel("CPU s (user + sys; PySPH: user), one thread")
        ax.set_ylabel("|1/a - 1/a exact| / (1/a exact), % at t = 0.0076")
        ax.set_title(title, fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle("Elliptical drop (Monaghan 1994): error against CPU time, Spherule and PySPH 1.0b1")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--spacings", default="0.1,0.0667,0.05,0.04,0.025")
    parser.add_argument("--variants", default=",".join(VARIANTS), help="comma-separated, from: " + ", ".join(VARIANTS))
    parser.add_argument("--pysph", default="/tmp/peers/pysph/ed", help="run_ed.sh's OUT directory")
    parser.add_argument("--out", default=os.path.join(HERE, "results"))
    parser.add_argument("--keep", default="", help="directory for the solver logs")
    parser.add_argument("--replot", action="store_true",
                        help="no runs: Spherule's rows from DIR/ellipticalDrop.csv, PySPH's read afresh")
    parser.add_argument("--append", action="store_true",
                        help="keep DIR/ellipticalDrop.csv's Spherule rows of the variants not run")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    if args.keep:
        os.makedirs(args.keep, exist_ok=True)
    for name in args.variants.split(","):
        if name not in VARIANTS:
            parser.error("unknown variant %s (known: %s)" % (name, ", ".join(VARIANTS)))
    rows = []
    if args.replot or args.append:
        with open(os.path.join(args.out, "ellipticalDrop.csv")) as fh:
            for r in csv.DictReader(fh):
                if r["code"] == "spherule" and r["scheme"] in VARIANTS and \
                        (args.replot or r["scheme"] not in args.variants.split(",")):
                    rows.append({k: (v if k in ("code", "scheme", "resolution") or v == "" else float(v))
                                 for k, v in r.items()})
    root = tempfile.mkdtemp(prefix="spherule_ellipticalDrop_bench_")
    for name in ([] if args.replot else args.variants.split(",")):
        for spacing in [s for s in args.spacings.split(",") if s]:
            try:
                row = run_spherule(name, spacing, root, args.keep)
            except RuntimeError as error:  # a solver that gives up is a result too
                print("%-42s dx %-6s failed: %s" % (name, spacing, str(error).splitlines()[0]))
                continue
            rows.append(row)
            print("%-42s dx %-6s N %5d steps %4s  cpu %7.2f s (wall %6.1f)  1/a error: moment %.3f%%, edge %.3f%%  "
                  "hull drift %.3f%%" % (name, spacing, row["N"], row["steps"], row["cpu_s"], row["wall_s"],
                                          100 * row["moment_error"], 100 * row["edge_error"], 100 * row["hull_drift"]))
            sys.stdout.flush()
    shutil.rmtree(root, ignore_errors=True)
    peers = pysph_rows(args.pysph)
    for row in peers:
        print("%-42s %-9s N %5d steps %4s  cpu %7.2f s (wall %6.1f)  1/a error: moment %.3f%%, edge %.3f%%  "
              "hull drift %.3f%%" % (row["scheme"], row["resolution"], row["N"], row["steps"], row["cpu_s"],
                                      row["wall_s"], 100 * row["moment_error"], 100 * row["edge_error"],
                                      100 * row["hull_drift"]))
    rows += peers
    keys = ["code", "scheme", "resolution", "dx", "N", "steps", "cpu_s", "wall_s", "t_end", "inverse_a_exact",
            "inverse_a_moment", "moment_error", "inverse_a_edge", "edge_error", "edge_error_raw", "hull_drift", "pAssembly_s",
            "pPreconditioner_s", "pSolve_s", "pysph_run_s", "foreign_cpu_s"]
    path = os.path.join(args.out, "ellipticalDrop.csv")
    with open(path, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=keys, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    print("wrote " + path)
    if peers:
        print(summary(rows))
    try:
        chart(rows, os.path.join(args.out, "ellipticalDrop.png"))
        print("wrote " + os.path.join(args.out, "ellipticalDrop.png"))
    except ImportError:
        print("matplotlib missing: no PNG")
    return 0


if __name__ == "__main__":
    sys.exit(main())
