#!/usr/bin/python3
"""Oscillating drop, mode n = 2, VALIDATION.md S2 "Bench": the oscillation-period error and the
damping-rate error against resolution and against time to solution.

The case is tutorials/surfaceTension/oscillatingDroplet (a round 2D disc, R ~ 1, rho = sigma = 1,
Oh = 0.05, pairwise surface tension, started with the linear-theory potential flow
u = 0.15 (x, -y)/R, no gravity), run over its two periods (endTime 5.2) at every resolution
R/dx = 1/spacing (--resolutions), the write interval kept at the tutorial's 0.08 s (the fit uses
the written particle positions). omega and gamma come from the tutorial's plot.py
(oscillation(): damped sine fitted by least squares to (Mxx - Myy)/(Mxx + Myy)); the references
are omega^2 = 6 sigma/(rho R^3) and gamma = 4 nu/R^2, requested sigma, R the volume-equivalent
radius of the particle count (R/dx measured = sqrt(particles/pi)). The period error is
omega_ref/omega - 1 and the damping error gamma/gamma_ref - 1, signed in the csv; the chart
shows their absolute values (hollow markers: negative errors) against VALIDATION.md's
thresholds: period within 5% at R/dx = 20 (test) and 3% at R/dx = 40 (bench), damping rate
within 15%.

Timing: the solver runs serially (OMP_NUM_THREADS=1) with its timers on the process CPU clock
(SPHERULE_CLOCK=cpu), as bench/surfaceTension/viscousRelaxationBench.py does (its log parsing is
imported from there); time to solution is the log's "wall time" of the time loop (particle
generation excluded). The elapsed wall time of the whole Allrun (time.perf_counter, particle
generation included) is recorded as well.

Every resolution first runs --probe-steps steps (stopAt nextWrite) for its time step and cost
per step. A run predicted to take more than --max-run-seconds is SKIPPED (recorded with its
prediction, no accuracy: a shortened run would not cover the two periods the fit needs). A run
the solver stops (non-zero exit) is recorded with the solver's diagnosis, not raised.

    /usr/bin/python3 bench/surfaceTension/oscillatingDropletBench.py [--resolutions 10,20,30]
        [--cutoffs 6,8,10] [--merge CSV:H] [--adopt CASE] [--max-run-seconds 600] [--probe-steps 100]
        [--out DIR] [--keep-cases] [--replot]

--cutoffs sets the pair-force cutoff H/dx (surfaceProperties cutoffByDx) of every run, one series
each (the solver choice the chart compares; default the tutorial's own). --merge adds the rows of
an earlier run of this bench whose csv has no cutoff column, at the given H/dx, to the table and
chart (their measurements unchanged; the txt says which rows came from where). --adopt measures a
case directory this bench ran before and kept (or whose run outlived its bench) instead of running
it again: R/dx and H/dx from its dictionaries, time to solution from its log, elapsed not known.

R/dx 40 is available (--resolutions 10,20,30,40) but expensive. Needs the build's bin directory
(SPHERULE_BUILD, default build/). Writes DIR/oscillatingDroplet.csv, .png (errors against R/dx;
errors against time to solution) and .txt (DIR default /tmp/spherule-bench/surfaceTension).
Never fails on accuracy: it measures."""
import argparse
import math
import os
import shutil
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.dont_write_bytecode = True  # no __pycache__ beside the benches
from viscousRelaxationBench import (add_note, casekit, fmt, parse_and_start, read_csv, read_log,  # noqa: E402
                                    run, stop_after, write_results)

TUTORIAL = "surfaceTension/oscillatingDroplet"
oscillation = casekit.plot_module(TUTORIAL).oscillation
FIELDS = ["cutoff_by_dx", "R_by_dx", "R_by_dx_measured", "particles", "R", "Oh", "dt", "binding_limit", "end_time", "status",
          "steps", "seconds_per_step", "predicted_s", "time_to_solution_s", "elapsed_s", "samples",
          "omega", "omega_ref", "period", "period_ref", "period_ratio", "period_error",
          "gamma", "gamma_ref", "gamma_ratio", "gamma_error", "final_u_max", "note"]
PERIOD_THRESHOLDS = ((20, 0.05, "test"), (40, 0.03, "bench"))  # (R/dx, |period error|, where)
GAMMA_THRESHOLD = 0.15


def tutorial_cutoff():
    """The tutorial's cutoffByDx (H/dx)."""
    return casekit.get_number(os.path.join(casekit.PROJECT, "tutorials", TUTORIAL), "constant/surfaceProperties",
                              "cutoffByDx")


def prepare(root, name, r_by_dx, cutoff):
    """A copy of the tutorial at R/dx = 1/spacing and H = cutoff dx (end time and write interval
    the tutorial's)."""
    case = casekit.copy_case(TUTORIAL, name=name, root=root)
    casekit.set_entry(case, "system/particleDict", "spacing", "%.10g" % (1.0 / r_by_dx))
    casekit.set_entry(case, "constant/surfaceProperties", "cutoffByDx", "%.10g" % cutoff)
    return case


def measure(args, root, r_by_dx, cutoff):
    name = "R%g_H%g" % (r_by_dx, cutoff)
    row = dict(cutoff_by_dx=cutoff, R_by_dx=r_by_dx, note="")

    # Probe: the time step and cost per step, to decide whether the full run fits.
    probe_case = prepare(root, name + "_probe", r_by_dx, cutoff)
    row["end_time"] = float(casekit.get_entry(probe_case, "system/controlDict", "endTime"))
    stop_after(probe_case, args.probe_steps)
    probe = run(probe_case)
    if not args.keep_cases:
        shutil.rmtree(probe_case, ignore_errors=True)
    if probe["failure"] or not probe["steps"]:
        return failed(row, probe)
    row.update(particles=probe["particles"], R_by_dx_measured=math.sqrt(probe["particles"] / math.pi))
    seconds_per_step = probe["seconds"] / probe["steps"]
    predicted_steps = math.ceil(row["end_time"] * probe["steps"] / probe["time"])
    row["predicted_s"] = predicted_steps * seconds_per_step
    print("R/dx %-4g H/dx %-4g %d particles, dt %.4g s (%s), %d steps, predicted %.0f s: %s"
          % (r_by_dx, cutoff, probe["particles"], probe["time"] / probe["steps"], probe["limit"], predicted_steps,
             row["predicted_s"], "run" if row["predicted_s"] <= args.max_run_seconds else "skipped"))
    sys.stdout.flush()
    if row["predicted_s"] > args.max_run_seconds:
        row.update(status="skipped", dt=probe["time"] / probe["steps"], binding_limit=probe["limit"],
                   seconds_per_step=seconds_per_step,
                   note="skipped: predicted %.0f s (%d steps) > --max-run-seconds %g (probe of %d steps)"
                   % (row["predicted_s"], predicted_steps, args.max_run_seconds, probe["steps"]))
        return report(row)

    case = prepare(root, name, r_by_dx, cutoff)
    result = run(case)
    if result["failure"] or not result["steps"]:
        return failed(row, result)
    record_full_run(row, result, case)
    if not args.keep_cases:
        shutil.rmtree(case, ignore_errors=True)
    return report(row)


def adopt(case):
    """The row of a finished case of this bench, measured without running it."""
    r_by_dx = 1.0 / casekit.get_number(case, "system/particleDict", "spacing")
    cutoff = casekit.get_number(case, "constant/surfaceProperties", "cutoffByDx")
    row = dict(cutoff_by_dx=cutoff, R_by_dx=round(r_by_dx, 6), note="adopted: %s, run earlier" % case)
    result = read_log(case, None)
    end = casekit.get_number(case, "system/controlDict", "endTime")
    row["end_time"] = end
    if not result["steps"] or abs(result["time"] - end) > 1e-9 * end:
        return failed(row, dict(result, failure="did not reach endTime %g (time %g)" % (end, result["time"])))
    record_full_run(row, result, case)
    return report(row)


def record_full_run(row, result, case):
    """A run that reached its end time: what its log says (see run), and the fit."""
    row.update(status="full", particles=result["particles"], R_by_dx_measured=math.sqrt(result["particles"] / math.pi),
               dt=result["time"] / result["steps"], binding_limit=result["limit"], steps=result["steps"],
               seconds_per_step=result["seconds"] / result["steps"], time_to_solution_s=result["seconds"],
               elapsed_s=result["elapsed"], final_u_max=result["u_max"])
    add_fit(row, case)


def add_fit(row, case):
    """omega and gamma of the damped-sine fit, the references and the signed errors."""
    try:
        r = oscillation(case)
    except (OSError, ValueError, AttributeError, IndexError, ArithmeticError) as error:
        add_note(row, "no fit: %s" % error)
        return
    period, period_ref = 2 * math.pi / r["omega"], 2 * math.pi / r["omega_ref"]
    row.update(R=r["R"], Oh=r["nu"] * r["rho"] / math.sqrt(r["rho"] * r["sigma"] * r["R"]), samples=len(r["t"]),
               omega=r["omega"], omega_ref=r["omega_ref"], period=period, period_ref=period_ref,
               period_ratio=period / period_ref, period_error=r["omega_ref"] / r["omega"] - 1,
               gamma=r["gamma"], gamma_ref=r["gamma_ref"], gamma_ratio=r["gamma"] / r["gamma_ref"],
               gamma_error=r["gamma"] / r["gamma_ref"] - 1)


def failed(row, result):
    row.update(status="failed", particles=result.get("particles"), steps=result["steps"], binding_limit=result["limit"],
               elapsed_s=result["elapsed"], final_u_max=result["u_max"], note="stopped: " + (result["failure"] or "no step"))
    return report(row)


def report(row):
    print("  R/dx %-4g H/dx %-4g %-8s steps %s  time to solution %s s  period ratio %s  gamma ratio %s  %s"
          % (row["R_by_dx"], row["cutoff_by_dx"], row["status"], row.get("steps", "-"), fmt(row.get("time_to_solution_s")),
             fmt(row.get("period_ratio"), 4), fmt(row.get("gamma_ratio"), 4), row["note"]))
    sys.stdout.flush()
    return row


def has(row, key):
    return row.get(key) not in (None, "")


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax_res, ax_time) = plt.subplots(1, 2, figsize=(13, 5.5))
    done = sorted((r for r in rows if has(r, "period_error")), key=lambda r: (r["cutoff_by_dx"], r["R_by_dx"]))
    cutoffs = sorted({r["cutoff_by_dx"] for r in done})
    series = (("period_error", "period", "o", "-"), ("gamma_error", "damping", "s", "--"))
    for ax, x_key in ((ax_res, "R_by_dx"), (ax_time, "time_to_solution_s")):
        for k, cutoff in enumerate(cutoffs):
            colour = "C%d" % k
            group = [r for r in done if r["cutoff_by_dx"] == cutoff]
            for key, label, marker, line in series:
                ax.loglog([r[x_key] for r in group], [abs(r[key]) for r in group], line, color=colour)
                for r in group:  # filled: error > 0, hollow: error < 0
                    ax.loglog([r[x_key]], [abs(r[key])], marker, color=colour,
                              markerfacecolor=colour if r[key] > 0 else "none")
                ax.plot([], [], marker + line, color=colour, label="%s, H = %g dx" % (label, cutoff))
        for limit, error, where in PERIOD_THRESHOLDS:
            ax.axhline(error, color="k", linestyle="--" if where == "test" else ":", linewidth=1,
                       label="period threshold %g%% (R/dx %g, %s)" % (100 * error, limit, where))
        ax.axhline(GAMMA_THRESHOLD, color="k", linestyle="-.", linewidth=1,
                   label="damping threshold %g%%" % (100 * GAMMA_THRESHOLD))
        errors = [abs(r[key]) for r in done for key, _, _, _ in series if r[key] != 0]
        ax.set_ylim(min(errors + [0.03]) / 2.5, max(errors + [GAMMA_THRESHOLD]) * 2)
        ax.grid(True, which="both", alpha=0.3)
    for limit, error, where in PERIOD_THRESHOLDS:  # where each period threshold applies
        ax_res.plot([limit], [error], "v", color="k", markersize=8, markerfacecolor="none")
    for r in done:
        ax_time.annotate("R/dx %g" % r["R_by_dx"], (r["time_to_solution_s"], abs(r["period_error"])),
                         textcoords="offset points", xytext=(6, 4), fontsize=7)
    others = ["R/dx %g H %g %s%s" % (r["R_by_dx"], r["cutoff_by_dx"], r["status"], " (predicted %.0f s)" % r["predicted_s"]
                                     if has(r, "predicted_s") and r["status"] == "skipped" else "")
              for r in rows if not has(r, "period_error")]
    if others:
        ax_res.text(0.02, 0.02, "not measured: " + ", ".join(others), transform=ax_res.transAxes, fontsize=7)
    resolutions = sorted({r["R_by_dx"] for r in rows} | {limit for limit, _, _ in PERIOD_THRESHOLDS})
    ax_res.set_xticks(resolutions)
    ax_res.set_xticklabels(["%g" % x for x in resolutions])
    ax_res.minorticks_off()
    ax_res.set_xlim(min(resolutions) / 1.2, max(resolutions) * 1.2)
    ax_res.set_xlabel("R/dx (nominal, 1/spacing)")
    ax_res.set_ylabel("relative error")
    ax_res.set_title("S2 oscillating drop n = 2: errors against resolution, per pair cutoff H\n"
                     "(filled: error > 0, hollow: < 0; triangles: where the period thresholds apply)")
    ax_res.legend(fontsize=7, loc="lower left", bbox_to_anchor=(0, 0.06), ncol=2)
    ax_time.set_xlabel("time to solution (s, solver timer, 1 thread, CPU clock)")
    ax_time.set_ylabel("relative error")
    ax_time.set_title("S2 oscillating drop n = 2: errors against time to solution\n(two periods, t = 0..5.2 s)")
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def orders(rows, key):
    """Observed orders -d ln|error| / d ln(R/dx) between successive measured resolutions of one
    cutoff (none across a change of sign: the error passes through zero there)."""
    done = sorted((r for r in rows if has(r, key) and r[key] != 0), key=lambda r: (r["cutoff_by_dx"], r["R_by_dx"]))
    done = [(a, b) for a, b in zip(done, done[1:]) if a["cutoff_by_dx"] == b["cutoff_by_dx"]]
    return ["H %g R/dx %g->%g %s" % (a["cutoff_by_dx"], a["R_by_dx"], b["R_by_dx"], "sign change" if a[key] * b[key] < 0 else "%.2f" % (
        -math.log(abs(b[key] / a[key])) / math.log(b["R_by_dx"] / a["R_by_dx"]))) for a, b in done]


def summary(rows, args, total_seconds):
    lines = ["S2 oscillating drop bench (bench/surfaceTension/oscillatingDropletBench.py)",
             "command: /usr/bin/python3 bench/surfaceTension/oscillatingDropletBench.py " + " ".join(sys.argv[1:]),
             "case: tutorials/%s (rho = sigma = 1, mu = 0.05, u0 = 0.15 (x, -y)), t = 0..5.2 s (two periods), "
             "writeInterval 0.08 s" % TUTORIAL,
             "references: omega^2 = 6 sigma/(rho R^3), gamma = 4 nu/R^2 (requested sigma, R = sqrt(particles/pi) dx); "
             "period ratio = omega_ref/omega",
             "thresholds (VALIDATION.md S2): period within 5% at R/dx 20 (test), 3% at R/dx 40 (bench); "
             "damping within 15%",
             "time to solution: the solver's time-loop timer, 1 thread, SPHERULE_CLOCK=cpu (particle "
             "generation excluded); elapsed: perf_counter around Allrun",
             "runs predicted above %g s are skipped (probe of %d steps)" % (args.max_run_seconds, args.probe_steps), ""]
    header = "%-5s %-4s %-6s %9s %-8s %-9s %-9s %6s %8s %9s %8s %7s %8s %8s %8s %8s %8s %8s %8s" % (
        "H/dx", "R/dx", "meas.", "particles", "status", "limit", "dt (s)", "steps", "ms/step", "time (s)", "elapsed",
        "Oh", "T (s)", "T_ref", "T/T_ref", "gamma", "gamma_r", "g/g_ref", "|u|max")
    lines += [header, "-" * len(header)]
    for r in sorted(rows, key=lambda r: (r["cutoff_by_dx"], r["R_by_dx"])):
        lines.append("%-5g %-4g %-6s %9s %-8s %-9s %-9s %6s %8s %9s %8s %7s %8s %8s %8s %8s %8s %8s %8s" % (
            r["cutoff_by_dx"], r["R_by_dx"], fmt(r.get("R_by_dx_measured"), 4), fmt(r.get("particles"), 9), r["status"],
            r.get("binding_limit") or "-", fmt(r.get("dt"), 4), fmt(r.get("steps"), 9),
            fmt(1e3 * r["seconds_per_step"] if has(r, "seconds_per_step") else None),
            fmt(r.get("time_to_solution_s"), 4), fmt(r.get("elapsed_s")), fmt(r.get("Oh")),
            fmt(r.get("period"), 4), fmt(r.get("period_ref"), 4), fmt(r.get("period_ratio"), 4),
            fmt(r.get("gamma"), 4), fmt(r.get("gamma_ref"), 4), fmt(r.get("gamma_ratio"), 4),
            fmt(r.get("final_u_max"))))
        if r["note"]:
            lines.append("    note: " + r["note"])
    lines += ["", "against the thresholds:"]
    for r in sorted(rows, key=lambda r: (r["cutoff_by_dx"], r["R_by_dx"])):
        if not has(r, "period_error"):
            continue
        limit = next((e for res, e, _ in PERIOD_THRESHOLDS if res == r["R_by_dx"]), None)
        lines.append("  H/dx %-4g R/dx %-4g period %+7.2f%%%s   damping %+7.2f%% (%s 15%%)" % (
            r["cutoff_by_dx"], r["R_by_dx"], 100 * r["period_error"],
            " (%s %g%%)" % ("within" if abs(r["period_error"]) <= limit else "outside", 100 * limit) if limit else "",
            100 * r["gamma_error"], "within" if abs(r["gamma_error"]) <= GAMMA_THRESHOLD else "outside"))
    lines += ["observed order of |period error|: " + (", ".join(orders(rows, "period_error")) or "-"),
              "observed order of |gamma error|:  " + (", ".join(orders(rows, "gamma_error")) or "-")]
    if total_seconds is not None:
        lines += ["", "total bench elapsed %.0f s" % total_seconds]
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--resolutions", default="10,20,30", help="R/dx = 1/spacing (40 available, expensive)")
    parser.add_argument("--max-run-seconds", type=float, default=600,
                        help="a run predicted longer (from its probe) is skipped")
    parser.add_argument("--probe-steps", type=int, default=100)
    parser.add_argument("--cutoffs", default="", help="pair cutoffs H/dx, one series each (default the tutorial's)")
    parser.add_argument("--merge", action="append", default=[], metavar="CSV:H",
                        help="rows of an earlier run of this bench without a cutoff column, at H/dx = H")
    parser.add_argument("--adopt", action="append", default=[], metavar="CASE",
                        help="measure this finished case of the bench instead of running it")
    started = parse_and_start(parser, "oscillatingDroplet", plot)
    if started is None:
        return 0
    args, paths, start, root = started
    cutoffs = [float(x) for x in args.cutoffs.split(",") if x] or [tutorial_cutoff()]
    rows = [measure(args, root, float(x), cutoff) for cutoff in cutoffs for x in args.resolutions.split(",") if x]
    rows += [adopt(case) for case in args.adopt]
    merged = []
    for spec in args.merge:
        path, cutoff = spec.rsplit(":", 1)
        for row in read_csv(path):
            row["cutoff_by_dx"] = float(cutoff)
            add_note(row, "merged from %s (a run of this bench without the cutoff column)" % os.path.basename(path))
            rows.append(row)
        merged.append("%s at H/dx %s" % (path, cutoff))
    total = time.perf_counter() - start
    text = summary(rows, args, total) + "".join("merged: %s\n" % m for m in merged)
    write_results(rows, paths, text, plot, root, args.keep_cases, FIELDS)
    return 0


if __name__ == "__main__":
    sys.exit(main())
