#!/usr/bin/python3
"""Viscous (Stokes-limit) relaxation, VALIDATION.md S3 "Bench": time to solution of implicit
against explicit viscosity, and the relaxation-rate error against resolution and cost.

The case is tutorials/surfaceTension/viscousRelaxation (a slightly elongated 2D disc, R ~ 1,
rho = sigma = 1, pairwise surface tension; the n = 2 deformation decays as exp(-gamma t),
gamma = sigma/(mu R)), run for one decay time mu R/sigma as the tutorial does (endTime 10 at
mu 10): endTime and writeInterval scale with mu. gamma comes from the tutorial's plot.py
(decay(): fit of ln(a_1/a_2 - 1) over the last 90% of the run); the error is
|gamma/(sigma/(mu R)) - 1|, sigma the requested one.

  (1) Oh sweep (--ohs, R/dx --oh-resolution): mu = Oh sqrt(rho sigma R) with R = 1 m nominal
      (the tutorial's Oh = 10 is mu = 10; the csv gives Oh with the measured R), implicit and
      explicit viscosity (flow.viscosity), the adaptive time step of the tutorial.
  (2) Resolution sweep (--resolutions, R/dx = 1/spacing), Oh 10, implicit viscosity (default).

Timing: the solver runs serially (OMP_NUM_THREADS=1) with its timers on the process CPU clock
(SPHERULE_CLOCK=cpu), as bench/flow does, so that other jobs on the shared machine do not
inflate the numbers; time to solution is the log's "wall time" of the time loop (particle
generation excluded; on an idle core it is the serial wall time). The elapsed wall time of
the whole Allrun (time.perf_counter, particle generation included) is recorded as well.

Every configuration first runs --probe-steps steps (stopAt nextWrite) for its time step and
cost per step. If the full run is predicted to take more than --max-run-seconds, it is run for
about --window-seconds instead and its time to solution is EXTRAPOLATED as steps needed (end
time / dt) x measured seconds per step; its gamma is fitted over the window it covered (column
gamma_window_decay_times) and, since the decay is not a single exponential (the rate falls
over the run), it is set beside the full implicit run of the same Oh and R/dx refitted over the
same window (same_window_implicit_gamma_ratio) when there is one. Below --min-fit-decay-times
no gamma is fitted. A run the solver stops (non-zero exit, e.g. a collapsed time step) is
recorded with the solver's diagnosis, not raised.

    /usr/bin/python3 bench/surfaceTension/viscousRelaxationBench.py [--ohs 10,100,1000]
        [--oh-resolution 10] [--resolutions 10,20,30] [--max-run-seconds 300]
        [--window-seconds 60] [--end-scale 1] [--out DIR] [--keep-cases] [--replot]

Needs the build's bin directory (SPHERULE_BUILD, default build/). Writes DIR/viscousRelaxation.csv,
.png (error against time to solution; time to solution implicit vs explicit per Oh) and .txt
(DIR default /tmp/spherule-bench/surfaceTension). --end-scale < 1 shortens every run (for
development; the gammas are then not the S3 ones). Never fails on accuracy: it measures."""
import argparse
import csv
import math
import os
import re
import shutil
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "validation"))
import casekit  # noqa: E402

TUTORIAL = "surfaceTension/viscousRelaxation"
decay = casekit.plot_module(TUTORIAL).decay
FIELDS = ["sweep", "Oh", "Oh_measured", "mu", "scheme", "R_by_dx", "particles", "R", "dt", "binding_limit",
          "end_time", "status", "steps_run", "time_run", "steps_to_solution", "seconds_per_step",
          "time_to_solution_s", "elapsed_s", "gamma", "gamma_reference", "gamma_ratio", "gamma_error",
          "gamma_window_decay_times", "same_window_implicit_gamma_ratio", "final_u_max", "note"]
NUMBER = r"([0-9.eE+-]+)"


def prepare(root, name, oh, scheme, r_by_dx, end_scale):
    """A copy of the tutorial at this Ohnesorge number, viscosity scheme and resolution; the
    end time and write interval scaled with mu so that every run covers the same decay times."""
    case = casekit.copy_case(TUTORIAL, name=name, root=root)
    tutorial_mu = casekit.get_number(case, "constant/transportProperties", "liquid.mu")
    rho = casekit.get_number(case, "constant/transportProperties", "liquid.rho")
    sigma = casekit.get_number(case, "constant/surfaceProperties", "sigma")
    mu = oh * math.sqrt(rho * sigma * 1.0)  # R = 1 m nominal, as the tutorial's Oh = 10
    for phase in ("liquid", "solid"):
        casekit.set_entry(case, "constant/transportProperties", phase + ".mu", "[1 -1 -1 0 0 0 0] %.10g" % mu)
    casekit.set_entry(case, "constant/physicsProperties", "flow.viscosity", scheme)
    casekit.set_entry(case, "system/particleDict", "spacing", "%.10g" % (1.0 / r_by_dx))
    scale = end_scale * mu / tutorial_mu
    end_time = scale * casekit.get_number(case, "system/controlDict", "endTime")
    write_interval = scale * casekit.get_number(case, "system/controlDict", "writeInterval")
    casekit.set_entry(case, "system/controlDict", "endTime", "%.10g" % end_time)
    casekit.set_entry(case, "system/controlDict", "writeInterval", "%.10g" % write_interval)
    return case, dict(mu=mu, rho=rho, sigma=sigma, end_time=end_time)


def stop_after(case, steps):
    """Ends the run after `steps` steps (the next write of a timeStep write control)."""
    for entry, value in (("stopAt", "nextWrite"), ("writeControl", "timeStep"), ("writeInterval", str(steps))):
        casekit.set_entry(case, "system/controlDict", entry, value)


def run(case):
    """Runs the Allrun (no time limit: a bench run takes what it takes); what its log says:
    steps, time reached, solver seconds, dt and limit, |u|max, the failure diagnosis (None if it
    ended), the elapsed seconds."""
    start = time.perf_counter()
    failure = None
    try:
        casekit.run_allrun(case, timeout=None)
    except RuntimeError as error:  # a non-zero exit: keep the diagnosis, the bench goes on
        failure = ([line for line in str(error).splitlines() if line.strip()] or ["Allrun failed"])[-1]
    return read_log(case, time.perf_counter() - start, failure)


def read_log(case, elapsed, failure=None):
    """What a run's log.spherule says (see run); elapsed is recorded as given."""
    path = os.path.join(case, "log.spherule")
    log = open(path).read() if os.path.isfile(path) else ""
    progress = re.findall(r"\nTime = %s  step ([0-9]+)  dt %s \(([A-Za-z]+).*?\|u\|max %s  wall %s s"
                          % (NUMBER, NUMBER, NUMBER, NUMBER), log)
    out = dict(elapsed=elapsed, failure=failure, steps=0, time=0.0, seconds=None, dt=None, limit="", u_max=None)
    if progress:
        t, step, dt, limit, u_max, wall = progress[-1]
        out.update(time=float(t), steps=int(step), dt=float(dt), limit=limit, u_max=float(u_max), seconds=float(wall))
    summary = re.search(r"\n  steps\s+([0-9]+)\n  wall time\s+%s s" % NUMBER, log)
    if summary:
        out.update(steps=int(summary.group(1)), seconds=float(summary.group(2)))
    if failure:
        lines = [line for line in log.strip().splitlines() if line.strip()]
        out["failure"] = (lines[-1] if lines else failure)[:300]  # the solver's own last word first
    n = re.search(r"particles\s+=\s*([0-9]+)", log)
    out["particles"] = int(n.group(1)) if n else None
    return out


def fit_window(t, deformation, t_end):
    """gamma fitted as plot.py's decay() does, over [0.1 t_end, t_end] of a longer record."""
    window = (t >= 0.1 * t_end) & (t <= t_end)
    if window.sum() < 3:
        return None
    return -np.polyfit(t[window], np.log(deformation[window]), 1)[0]


class Bench:
    def __init__(self, args, root):
        self.args, self.root = args, root
        self.rows = []
        self.records = {}  # (Oh, R/dx) -> (t in decay times, deformation) of the full implicit runs

    def measure(self, sweep, oh, scheme, r_by_dx):
        a = self.args
        name = "Oh%g_%s_R%g" % (oh, scheme, r_by_dx)
        row = dict(sweep=sweep, Oh=oh, scheme=scheme, R_by_dx=r_by_dx, note="")

        # Probe: the time step and cost per step, to decide between the full run and a window.
        probe_case, properties = prepare(self.root, name + "_probe", oh, scheme, r_by_dx, a.end_scale)
        stop_after(probe_case, a.probe_steps)
        probe = run(probe_case)
        row.update(properties)
        end_time = row["end_time"]
        if probe["failure"] or not probe["steps"]:
            return self.failed(row, probe)
        seconds_per_step = probe["seconds"] / probe["steps"]
        predicted_steps = math.ceil(end_time * probe["steps"] / probe["time"])
        predicted = predicted_steps * seconds_per_step
        full = predicted <= a.max_run_seconds

        case, _ = prepare(self.root, name, oh, scheme, r_by_dx, a.end_scale)
        if not full:
            window_steps = max(a.probe_steps, int(a.window_seconds / seconds_per_step))
            if window_steps >= predicted_steps:
                full = True
            else:
                stop_after(case, window_steps)
        print("%-26s dt %.4g s (%s), %d steps to solution, predicted %.0f s: %s"
              % (name, probe["time"] / probe["steps"], probe["limit"], predicted_steps, predicted,
                 "full run" if full else "window of %d steps, extrapolated" % window_steps))
        sys.stdout.flush()
        result = run(case)
        if not a.keep_cases:
            shutil.rmtree(probe_case, ignore_errors=True)
        if result["failure"] or not result["steps"]:
            return self.failed(row, result)

        row.update(status="full" if full else "extrapolated", particles=result["particles"], dt=result["time"] / result["steps"],
                   binding_limit=result["limit"], steps_run=result["steps"], time_run=result["time"],
                   seconds_per_step=result["seconds"] / result["steps"], elapsed_s=result["elapsed"],
                   final_u_max=result["u_max"])
        if full:
            row.update(steps_to_solution=result["steps"], time_to_solution_s=result["seconds"])
        else:
            steps_needed = math.ceil(end_time * result["steps"] / result["time"])
            row.update(steps_to_solution=steps_needed, time_to_solution_s=steps_needed * row["seconds_per_step"],
                       note="extrapolated: %d of %d steps run" % (result["steps"], steps_needed))
        self.add_gamma(row, case, full)
        if not a.keep_cases:
            shutil.rmtree(case, ignore_errors=True)
        self.rows.append(row)
        self.report(row)
        return row

    def add_gamma(self, row, case, full):
        try:
            t, deformation, gamma, reference, _ = decay(case)
        except (OSError, ValueError, AttributeError, IndexError) as error:
            add_note(row, "no gamma: %s" % error)
            return
        decay_time = 1.0 / reference
        R = row["sigma"] / (row["mu"] * reference)  # decay()'s R, from the particle count
        row.update(R=R, Oh_measured=row["mu"] / math.sqrt(row["rho"] * row["sigma"] * R), gamma_reference=reference,
                   gamma_window_decay_times=t[-1] / decay_time)
        if not full and t[-1] / decay_time < self.args.min_fit_decay_times:
            add_note(row, "window too short to fit gamma")
            return
        if not np.all(deformation > 0) or not math.isfinite(gamma):
            add_note(row, "deformation not positive: no fit")
            return
        row.update(gamma=gamma, gamma_ratio=gamma / reference, gamma_error=abs(gamma / reference - 1))
        # The full implicit runs refitted over the window this run covered, in decay times
        # (a rate in units of 1/decay time is the ratio to sigma/(mu R)): the same (Oh, R/dx)
        # in its own column, the others of the same Oh or R/dx in the note of a window run.
        key, window = (row["Oh"], row["R_by_dx"]), t[-1] / decay_time
        same_window = {k: fit_window(t_full, deformation_full, window)
                       for k, (t_full, deformation_full) in self.records.items() if k[0] == key[0] or k[1] == key[1]}
        if key in same_window and row["scheme"] != "implicit":
            row["same_window_implicit_gamma_ratio"] = same_window[key]
        others = ["Oh %g R/dx %g %.4f" % (k + (g,)) for k, g in sorted(same_window.items()) if k != key and g is not None]
        if not full and others:
            add_note(row, "full implicit runs over the same window: " + ", ".join(others))
        if full and row["scheme"] == "implicit":
            self.records[key] = (t / decay_time, deformation)

    def failed(self, row, result):
        row.update(status="failed", particles=result.get("particles"), steps_run=result["steps"], time_run=result["time"],
                   binding_limit=result["limit"], elapsed_s=result["elapsed"], final_u_max=result["u_max"],
                   note="stopped: " + (result["failure"] or "no step"))
        self.rows.append(row)
        self.report(row)
        return row

    @staticmethod
    def report(row):
        print("  %-9s Oh %-5g %-8s R/dx %-3g %-12s steps %s/%s  time to solution %s s  gamma ratio %s  %s"
              % (row["sweep"], row["Oh"], row["scheme"], row["R_by_dx"], row["status"], row.get("steps_run"),
                 row.get("steps_to_solution", "-"), fmt(row.get("time_to_solution_s")), fmt(row.get("gamma_ratio"), 4),
                 row["note"]))
        sys.stdout.flush()


def add_note(row, text):
    row["note"] = row["note"] + "; " + text if row["note"] else text


def fmt(value, digits=3):
    return "-" if value in (None, "") else "%.*g" % (digits, float(value))


def read_csv(path):
    rows = []
    with open(path) as fh:
        for r in csv.DictReader(fh):
            rows.append({k: (v if k in ("sweep", "scheme", "status", "binding_limit", "note") or v == ""
                             else float(v)) for k, v in r.items()})
    return rows


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax_error, ax_time) = plt.subplots(1, 2, figsize=(13, 5.5))

    # Left: error against time to solution, one marker series per scheme / Oh / resolution.
    markers = {"implicit": "o", "explicit": "s"}
    colours = dict(zip(sorted({r["Oh"] for r in rows}), ["C0", "C1", "C2", "C3", "C4"]))
    sizes = {10: 6, 20: 9, 30: 12, 40: 15}
    for r in rows:
        if r["status"] == "failed" or r.get("gamma_error") in (None, ""):
            continue
        extrapolated = r["status"] == "extrapolated"
        label = "%s Oh %g R/dx %g" % (r["scheme"], r["Oh"], r["R_by_dx"])
        if extrapolated:
            label += " (time extrapolated; gamma over %.2g decay times)" % r["gamma_window_decay_times"]
        colour = colours[r["Oh"]]
        ax_error.loglog([r["time_to_solution_s"]], [r["gamma_error"]], markers[r["scheme"]], color=colour,
                        markersize=sizes.get(int(r["R_by_dx"]), 10), label=label,
                        markerfacecolor="none" if extrapolated else colour)
    resolution = sorted((r for r in rows if r["scheme"] == "implicit" and r["Oh"] == 10 and r["status"] == "full"
                         and r.get("gamma_error") not in (None, "")), key=lambda r: r["R_by_dx"])
    if len(resolution) > 1:
        ax_error.loglog([r["time_to_solution_s"] for r in resolution], [r["gamma_error"] for r in resolution],
                        "k:", linewidth=0.8)
        for r in resolution:
            ax_error.annotate("R/dx %g" % r["R_by_dx"], (r["time_to_solution_s"], r["gamma_error"]),
                              textcoords="offset points", xytext=(6, 4), fontsize=7)
    ax_error.set_xlabel("time to solution (s, solver timer, 1 thread, CPU clock)")
    ax_error.set_ylabel("|gamma / (sigma/(mu R)) - 1|")
    ax_error.set_title("S3 relaxation-rate error against cost\n(filled: full run; hollow: extrapolated)")
    errors = [r["gamma_error"] for r in rows if r.get("gamma_error") not in (None, "")]
    if errors:
        ax_error.set_ylim(min(errors) / 12, max(errors) * 4)  # room for the legend and the note
    ax_error.text(0.02, 0.98, "hollow: error of the early window the run covered; the rate falls\n"
                  "over the run, so it is not comparable with a full run's", transform=ax_error.transAxes,
                  va="top", fontsize=7)
    ax_error.legend(fontsize=6.5, loc="lower right")
    ax_error.grid(True, which="both", alpha=0.3)

    # Right: time to solution, implicit against explicit, per Oh (the Oh sweep's resolution).
    sweep = [r for r in rows if r["sweep"] in ("Oh", "Oh+resolution")]
    ohs = sorted({r["Oh"] for r in sweep})
    width = 0.38
    top = max([r["time_to_solution_s"] for r in sweep if r.get("time_to_solution_s") not in (None, "")] or [1.0])
    for k, scheme in enumerate(("implicit", "explicit")):
        for i, oh in enumerate(ohs):
            r = next((r for r in sweep if r["Oh"] == oh and r["scheme"] == scheme), None)
            if r is None:
                continue
            x = i + (k - 0.5) * width
            if r["status"] == "failed":
                ax_time.text(x, 1.0, "failed", ha="center", rotation=90, fontsize=8, color="red")
                continue
            extrapolated = r["status"] == "extrapolated"
            ax_time.bar(x, r["time_to_solution_s"], width, color="C0" if scheme == "implicit" else "C3",
                        hatch="//" if extrapolated else None, edgecolor="k", linewidth=0.5,
                        alpha=0.55 if extrapolated else 0.9,
                        label=(scheme + (" (extrapolated)" if extrapolated else "")))
            accuracy = "gamma %.3f" % r["gamma_ratio"] if r.get("gamma_ratio") not in (None, "") else "gamma: window\ntoo short"
            if extrapolated and r.get("gamma_ratio") not in (None, ""):
                accuracy += "\n(%.2g decay t)" % r["gamma_window_decay_times"]
            ax_time.text(x, r["time_to_solution_s"] * 1.15, "%s s\n%s%s" % (
                fmt(r["time_to_solution_s"]), accuracy, "\nextrapolated" if extrapolated else ""),
                ha="center", va="bottom", fontsize=6.5)
    handles, labels = ax_time.get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    ax_time.legend(unique.values(), unique.keys(), fontsize=8, loc="upper left")
    ax_time.set_yscale("log")
    ax_time.set_ylim(top=top * 30)
    ax_time.set_xticks(range(len(ohs)))
    ax_time.set_xticklabels(["Oh %g" % oh for oh in ohs])
    res = sorted({r["R_by_dx"] for r in sweep})
    ax_time.set_ylabel("time to solution, one decay time (s)")
    ax_time.set_title("implicit vs explicit viscosity, R/dx %s\n(hatched: extrapolated from a window)"
                      % "/".join("%g" % x for x in res))
    ax_time.grid(True, axis="y", which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def summary(rows, args, total_seconds):
    lines = ["S3 viscous relaxation bench (bench/surfaceTension/viscousRelaxationBench.py)",
             "command: /usr/bin/python3 bench/surfaceTension/viscousRelaxationBench.py " + " ".join(sys.argv[1:]),
             "case: tutorials/%s, one decay time mu R/sigma per run (end scale %g), rho = sigma = 1, "
             "mu = Oh (R = 1 m nominal)" % (TUTORIAL, args.end_scale),
             "time to solution: the solver's time-loop timer, 1 thread, SPHERULE_CLOCK=cpu (particle "
             "generation excluded); elapsed: perf_counter around Allrun",
             "runs predicted above %g s: %g s window, time extrapolated (steps to solution x seconds per step)"
             % (args.max_run_seconds, args.window_seconds), ""]
    header = "%-13s %-5s %-8s %-4s %-12s %-9s %-9s %9s %11s %10s %9s %8s %9s %8s %s" % (
        "sweep", "Oh", "scheme", "R/dx", "status", "limit", "dt (s)", "steps run", "steps total",
        "ms/step", "time (s)", "elapsed", "gamma/ref", "window", "same-window implicit")
    lines += [header, "-" * len(header)]
    for r in rows:
        lines.append("%-13s %-5g %-8s %-4g %-12s %-9s %-9s %9s %11s %10s %9s %8s %9s %8s %s" % (
            r["sweep"], r["Oh"], r["scheme"], r["R_by_dx"], r["status"], r.get("binding_limit") or "-",
            fmt(r.get("dt"), 4), fmt(r.get("steps_run"), 9), fmt(r.get("steps_to_solution"), 9),
            fmt(1e3 * r["seconds_per_step"] if r.get("seconds_per_step") not in (None, "") else None),
            fmt(r.get("time_to_solution_s"), 4), fmt(r.get("elapsed_s")), fmt(r.get("gamma_ratio"), 4),
            fmt(r.get("gamma_window_decay_times"), 2), fmt(r.get("same_window_implicit_gamma_ratio"), 4)))
        if r["note"]:
            lines.append("    note: " + r["note"])
    lines += ["", "ratio explicit / implicit time to solution, per Oh (R/dx %g):" % args.oh_resolution]
    for oh in sorted({r["Oh"] for r in rows}):
        pair = {r["scheme"]: r for r in rows if r["Oh"] == oh and r["R_by_dx"] == args.oh_resolution
                and r["sweep"] != "resolution" and r.get("time_to_solution_s") not in (None, "")}
        if len(pair) == 2:
            lines.append("  Oh %-5g %8.3g  (implicit %s, explicit %s)" % (
                oh, pair["explicit"]["time_to_solution_s"] / pair["implicit"]["time_to_solution_s"],
                pair["implicit"]["status"], pair["explicit"]["status"]))
    if total_seconds is not None:
        lines += ["", "total bench elapsed %.0f s" % total_seconds]
    return "\n".join(lines) + "\n"


def write_csv(rows, path, fields=None):
    fields = fields or FIELDS
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=fields)
        w.writeheader()
        for r in rows:
            w.writerow({k: ("%.6g" % r[k] if isinstance(r.get(k), float) else r.get(k, "")) for k in fields})


def parse_and_start(parser, name, plot_rows):
    """Adds the output options and parses; after --replot None, else (args, (csv, png, txt),
    start time, case root) with the runs set up by start_runs."""
    add_output_arguments(parser, name)
    args = parser.parse_args()
    paths = output_paths(args, name, plot_rows)
    if paths is None:
        return None
    return (args, paths) + start_runs(name)


def add_output_arguments(parser, name):
    parser.add_argument("--out", default="/tmp/spherule-bench/surfaceTension")
    parser.add_argument("--keep-cases", action="store_true", help="keep the case directories (printed)")
    parser.add_argument("--replot", action="store_true", help="no runs: the png from DIR/%s.csv" % name)


def output_paths(args, name, plot_rows):
    """(csv, png, txt) under --out; None once --replot has redrawn the png from the csv."""
    os.makedirs(args.out, exist_ok=True)
    paths = tuple(os.path.join(args.out, name + "." + e) for e in ("csv", "png", "txt"))
    if args.replot:
        plot_rows(read_csv(paths[0]), paths[1])
        print("wrote %s" % paths[1])
        return None
    return paths


def start_runs(name):
    """(start time, case root): serial runs on the CPU clock, steady timings on a machine shared
    with other jobs."""
    os.environ["OMP_NUM_THREADS"] = "1"
    os.environ["SPHERULE_CLOCK"] = "cpu"
    return time.perf_counter(), tempfile.mkdtemp(prefix="spherule_%s_bench_" % name)


def write_results(rows, paths, text, plot_rows, root, keep_cases, fields=None):
    """csv, txt and png of a finished bench; removes the case root unless kept."""
    csv_path, png_path, txt_path = paths
    write_csv(rows, csv_path, fields)
    with open(txt_path, "w") as fh:
        fh.write(text)
    plot_rows(rows, png_path)
    print(text)
    if keep_cases:
        print("cases kept under %s" % root)
    else:
        shutil.rmtree(root, ignore_errors=True)
    print("wrote %s, %s and %s" % (csv_path, png_path, txt_path))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--ohs", default="10,100,1000", help="Ohnesorge numbers of the implicit/explicit sweep")
    parser.add_argument("--oh-resolution", type=float, default=10, help="R/dx of the Oh sweep")
    parser.add_argument("--resolutions", default="10,20,30", help="R/dx of the resolution sweep (Oh 10, implicit)")
    parser.add_argument("--max-run-seconds", type=float, default=300,
                        help="a run predicted longer is measured over a window and extrapolated")
    parser.add_argument("--window-seconds", type=float, default=60, help="cost of such a window (about)")
    parser.add_argument("--probe-steps", type=int, default=200)
    parser.add_argument("--min-fit-decay-times", type=float, default=0.005,
                        help="no gamma is fitted to a shorter window")
    parser.add_argument("--end-scale", type=float, default=1.0, help="fraction of one decay time to run (development)")
    started = parse_and_start(parser, "viscousRelaxation", plot)
    if started is None:
        return 0
    args, paths, start, root = started
    bench = Bench(args, root)
    ohs = [float(x) for x in args.ohs.split(",") if x]
    resolutions = [float(x) for x in args.resolutions.split(",") if x]
    # Implicit Oh 10 at the Oh sweep's resolution belongs to both sweeps: run once.
    shared = (10.0, args.oh_resolution)
    for oh in ohs:
        for scheme in ("implicit", "explicit"):
            both = scheme == "implicit" and (oh, args.oh_resolution) == shared and args.oh_resolution in resolutions
            bench.measure("Oh+resolution" if both else "Oh", oh, scheme, args.oh_resolution)
    for r_by_dx in resolutions:
        if not (10.0 in ohs and r_by_dx == args.oh_resolution):
            bench.measure("resolution", 10.0, "implicit", r_by_dx)
    total = time.perf_counter() - start
    write_results(bench.rows, paths, summary(bench.rows, args, total), plot, root,
                  args.keep_cases)
    return 0


if __name__ == "__main__":
    sys.exit(main())
