"""3D step cost against the machine's CSR product rate (issue #18 "Must show": the 3D step
cost per particle-neighbour pair at most 100 times the CSR matrix-vector product cost per
nonzero, both measured in the same run).

The case is tutorials/rounding/meltingGrain made 3D: `dimension 3`, the box region a unit
cube min (-0.5 -0.5 -0.5) max (0.5 0.5 0.5), spacing 1/n (N = n^3: 1000 at 1/10, 4096 at
1/16), every model on (implicit heat, enthalpy phase change, exact projection with CHOLMOD,
implicit viscosity with CG + incomplete Cholesky reused 20 steps, rigid solid, pairwise
surface tension). Per run: hByDx (system/sphSchemes; 2 is the tutorial's) with cutoffByDx
(constant/surfaceProperties) 8 for h = 2 dx and 6 for h = dx, a fixed deltaT 1e-3 (below
every limit of these cases: the step count is exact), no function objects, one write at the
end. The solver runs with OMP_NUM_THREADS as asked, under /usr/bin/time -f %M (peak resident
memory); at 1 thread with SPHERULE_CLOCK=cpu (its timers count process CPU time), at more
threads on its wall clock (the time a user waits: CPU time would sum the threads), the run's
CPU time beside it from getrusage.

The solver's clock at the end of each step (the log's `wall` column, CPU time here) gives
three step costs of the 1 + STEPS-step run:
  run        its mean step (what the issue's figures are),
  later      the mean of the steps after the first (the first carries the one-time work: the
             incomplete-Cholesky factorizations of U and T, reused for the next 19 steps),
  amortised  later + (first - later) / 20, the mean over the 20-step reuse interval (an upper
             estimate: it counts all of the first step's excess as recurring).
The split of a later step into parts (neighbours, each module's assembly and solve, pair
force, output) needs a second run: each 1-thread case runs once more for 1 step, and
(summary of the long run - summary of the 1-step run) / STEPS is the later step's split;
`rest` is what the parts leave of the later step by the run's own clock (run-to-run noise:
the two runs' first steps differ by a few percent on a shared machine). Runs at 2 threads
run once, on the wall clock; their thread speed-up against the 1-thread run of the same case is cpu1 / wall2
(the 1-thread CPU time is its wall time on a free core; the 2-thread wall time counts the
other jobs' share: a lower bound when the machine is loaded), with the cores obtained
(cpu2 / wall2) and the load average, which goes with every run.

bench_csrProduct (bench/linearSolvers) runs before and after the solver runs, at the
nonzeros per row given (default 100 and 600, 1e5 rows: the matrix streams from memory);
each case's ratio uses the faster of the two rates (other jobs' memory traffic slows the
product even on the CPU clock; the faster rate is the conservative side of the bound) at the
nonzeros per row nearest its neighbours per particle (in log):
  ratio = (step CPU seconds / neighbour pairs) / (CSR CPU seconds / nonzero)
        = the step's cost in CSR products over its pair pattern.
Neighbour pairs are the solver's `neighbour pairs = N` (ordered pairs a != b within the
kernel support, at the start).

    /usr/bin/python3 bench/flow/stepCost3d.py [--runs N:hByDx:threads,...] [--steps 10]
        [--timeout 600] [--csr-rows 1e5] [--csr-nonzeros 100,600] [--out DIR] [--keep] [--plot-only]

Default runs 1000:2:1,1000:1:1,4096:1:1,4096:1:2,4096:2:1,4096:2:2. A run that takes longer than
--timeout wall seconds is stopped and reported as such. Writes DIR/stepCost3d.csv,
stepCost3d.txt (the table) and stepCost3d.png (DIR default bench/flow/results). Needs the
build's bin directory (SPHERULE_BUILD, default build/). Never fails on speed: it measures."""
import argparse
import csv
import math
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "validation"))
import casekit  # noqa: E402

DT = 1e-3
NUMBER = r"([0-9.eE+-]+)"
REUSE = 20  # sphSolution U/T reusePreconditioner of the tutorial


def load():
    return "%.2f %.2f %.2f" % os.getloadavg()


def parse_summary(text):
    """The solver's end-of-run summary (SolverLoop::printSummary and each module's
    timingSummary) as {name: seconds}, plus steps, pairs and the solvers' iteration counts.
    Module items are `module.item`; parenthesised details are dropped."""
    out = {}
    m = re.search(r"neighbour pairs\s+=\s+(\d+)", text)
    out["pairs"] = int(m.group(1)) if m else float("nan")
    m = re.search(r"particles\s+=\s+(\d+)", text)
    out["N"] = int(m.group(1)) if m else 0
    end = text.find("\nEnd:")
    if end < 0:
        return out
    summary = text[end:]
    m = re.search(r"\n  steps\s+(\d+)", summary)
    out["steps"] = int(m.group(1)) if m else 0
    m = re.search(r"\n  wall time\s+" + NUMBER + " s", summary)
    out["total"] = float(m.group(1)) if m else float("nan")
    for name in ("neighbours", "physics", "function objects", "output"):
        m = re.search(r"\n  " + name + r"\s+" + NUMBER + " s", summary)
        out[name] = float(m.group(1)) if m else 0.0
    for line in summary.splitlines():
        m = re.match(r"^  (\w+): (.*)$", line)
        if not m:
            continue
        module, rest = m.group(1), m.group(2)
        for it in re.finditer(r"(\w+) solve [^(]*\(\d+ solves, " + NUMBER + r" iterations each", rest):
            out["iterations." + it.group(1)] = float(it.group(2))
        while "(" in rest:  # drop the details, nested or not
            rest2 = re.sub(r"\([^()]*\)", "", rest)
            if rest2 == rest:
                break
            rest = rest2
        for piece in rest.split(","):
            pm = re.match(r"^\s*(.*?)\s*" + NUMBER + r" s\s*$", piece)
            if pm:
                item = pm.group(1) or "total"
                out[module + "." + item] = float(pm.group(2))
    return out


def timing_keys(summary):
    """The parts of a step: neighbours, each module's items, output."""
    keys = ["neighbours"]
    keys += [k for k in summary if "." in k and not k.startswith("iterations.")]
    keys += ["function objects", "output"]
    return keys


def make_case(root, name, n, h_by_dx, steps):
    shutil.rmtree(os.path.join(root, name), ignore_errors=True)
    case = casekit.copy_case("rounding/meltingGrain", name=name, root=root)
    cutoff = {2.0: 8, 1.0: 6}.get(float(h_by_dx), int(round(4 * h_by_dx)))
    edits = [
        ("constant/physicsProperties", "dimension", "3"),
        ("system/particleDict", "spacing", repr(1.0 / n)),
        ("system/particleDict", "regions.grain.min", "(-0.5 -0.5 -0.5)"),
        ("system/particleDict", "regions.grain.max", "(0.5 0.5 0.5)"),
        ("system/sphSchemes", "hByDx", repr(float(h_by_dx))),
        ("constant/surfaceProperties", "cutoffByDx", str(cutoff)),
        ("system/controlDict", "adjustTimeStep", "no"),
        ("system/controlDict", "deltaT", repr(DT)),
        ("system/controlDict", "endTime", repr(DT * (steps - 0.5))),
        ("system/controlDict", "writeControl", "timeStep"),
        ("system/controlDict", "writeInterval", "100000"),  # written once, at the end
        ("system/controlDict", "functions", "{}"),
    ]
    for file, entry, value in edits:
        casekit.set_entry(case, file, entry, value)
    casekit.run(["spheruleParticles", "-case", case], cwd=case)
    return case, cutoff


def run_solver(case, threads, timeout, log_path):
    """spherule under /usr/bin/time -f %M: (summary dict, cpu s, wall s, maxrss KB, status).
    The solver's timers count process CPU time at 1 thread, wall time at more."""
    env = casekit.environment()
    env["OMP_NUM_THREADS"] = str(threads)
    if threads == 1:
        env["SPHERULE_CLOCK"] = "cpu"
    else:
        env.pop("SPHERULE_CLOCK", None)
    rss_path = log_path + ".rss"
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.time()
    status = "ok"
    with open(log_path, "w") as log:
        proc = subprocess.Popen(["/usr/bin/time", "-o", rss_path, "-f", "%M", "spherule", "-case", case],
                                cwd=case, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        try:
            rc = proc.wait(timeout=timeout)
            if rc != 0:
                status = "exit %d" % rc
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGTERM)  # our own process group: time and spherule
            try:
                proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
            status = "stopped after %.0f s wall" % timeout
    wall = time.time() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime)
    with open(log_path) as fh:
        text = fh.read()
    rss = float("nan")
    try:
        with open(rss_path) as fh:
            lines = [l for l in fh.read().split() if l.isdigit()]
            rss = float(lines[-1]) if lines else float("nan")
    except OSError:
        pass
    summary = parse_summary(text)
    clock = [float(w) for w in re.findall(r"\nTime = \S+\s+step \d+ .* wall " + NUMBER + " s", text)]
    summary["step_clock"] = clock  # the solver's clock at the end of each step (CPU s here)
    if status != "ok":
        summary["steps_done"] = len(clock)
    return summary, cpu, wall, rss, status


def run_csr(args, label):
    exe = os.path.join(casekit.build_dir(), "bin", "bench_csrProduct")
    env = casekit.environment()
    env["OMP_NUM_THREADS"] = "1"
    fd, path = tempfile.mkstemp(suffix=".csv")
    os.close(fd)
    uptime = load()
    result = subprocess.run([exe, "--rows", str(args.csr_rows), "--nonzeros", args.csr_nonzeros, "--csv", path],
                            env=env, capture_output=True, text=True, check=True)
    print("CSR bench (%s, load %s):\n%s" % (label, uptime, result.stdout.rstrip()))
    rates = {}
    with open(path) as fh:
        for row in csv.DictReader(fh):
            rates[int(row["nonzeros_per_row"])] = (float(row["nonzeros_per_cpu_s"]), float(row["nonzeros_per_wall_s"]),
                                                   int(row["rows"]))
    os.remove(path)
    return rates, uptime, result.stdout


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", default="1000:2:1,1000:1:1,4096:1:1,4096:1:2,4096:2:1,4096:2:2",
                        help="N:hByDx:threads,... (N = n^3, spacing 1/n)")
    parser.add_argument("--steps", type=int, default=10, help="steps after the first")
    parser.add_argument("--timeout", type=float, default=600, help="wall seconds a solver run may take")
    parser.add_argument("--csr-rows", default="1e5")
    parser.add_argument("--csr-nonzeros", default="100,600")
    parser.add_argument("--out", default=os.path.join(HERE, "results"))
    parser.add_argument("--keep", action="store_true", help="keep the cases and logs (in a temporary dir)")
    parser.add_argument("--plot-only", action="store_true", help="redraw DIR/stepCost3d.png from DIR/stepCost3d.csv")
    args = parser.parse_args()
    if args.plot_only:
        replot(os.path.join(args.out, "stepCost3d"))
        return
    os.makedirs(args.out, exist_ok=True)
    root = tempfile.mkdtemp(prefix="stepCost3d_")
    print("cases in " + root)

    csr_before, load_csr_before, _ = run_csr(args, "before the solver runs")
    rows = []
    for spec in args.runs.split(","):
        n_target, h_by_dx, threads = spec.split(":")
        n = int(round(float(n_target) ** (1.0 / 3.0)))
        h_by_dx, threads = float(h_by_dx), int(threads)
        name = "cube%d_h%g_t%d" % (n ** 3, h_by_dx, threads)
        row = {"run": name, "n_side": n, "dx": 1.0 / n, "hByDx": h_by_dx, "threads": threads,
               "solver_clock": "cpu" if threads == 1 else "wall"}
        baseline = None
        if threads == 1:
            case, cutoff = make_case(root, name + "_first", n, h_by_dx, 1)
            load0 = load()
            baseline, cpu, wall, rss, status = run_solver(case, threads, args.timeout,
                                                          os.path.join(root, "log." + name + "_first"))
            print("%s first step: %s, cpu %.1f s, wall %.1f s, load %s" % (name, status, cpu, wall, load0))
            sys.stdout.flush()
            if status != "ok":
                baseline = None
            shutil.rmtree(case, ignore_errors=True)
        case, cutoff = make_case(root, name, n, h_by_dx, 1 + args.steps)
        load0 = load()
        s, cpu, wall, rss, status = run_solver(case, threads, args.timeout, os.path.join(root, "log." + name))
        load1 = load()
        shutil.rmtree(case, ignore_errors=True)
        row.update(N=s.get("N", n ** 3), cutoffByDx=cutoff, pairs=s.get("pairs"), status=status,
                   run_cpu_s=cpu, run_wall_s=wall, maxrss_MB=rss / 1024.0, load_before=load0, load_after=load1)
        row["pairs_per_particle"] = row["pairs"] / row["N"]
        row["bytes_per_particle"] = rss * 1024.0 / row["N"]
        row["bytes_per_pair"] = rss * 1024.0 / row["pairs"]
        print("%s: %s, %s steps, cpu %.1f s, wall %.1f s, maxrss %.0f MB, load %s -> %s"
              % (name, status, s.get("steps", s.get("steps_done")), cpu, wall, rss / 1024.0, load0, load1))
        sys.stdout.flush()
        if status != "ok":
            row["steps"] = s.get("steps_done", 0)
            rows.append(row)
            continue
        steps = s["steps"]
        row["steps"] = steps
        row["run_step_s"] = s["total"] / steps
        for k, v in s.items():
            if k.startswith("iterations."):
                row[k] = v
        keys = timing_keys(s)
        split = {}
        clock = s["step_clock"]
        if len(clock) == steps and steps > 1:  # first and later steps of this run, by its own clock
            row["first_step_s"] = clock[0]
            row["later_step_s"] = (clock[-1] - clock[0]) / (steps - 1)
            row["amortised_step_s"] = row["later_step_s"] + (row["first_step_s"] - row["later_step_s"]) / REUSE
        if baseline is not None and baseline.get("steps") == 1:
            row["first_run_step_s"] = baseline["total"]
            for k in keys:
                split[k] = (s.get(k, 0.0) - baseline.get(k, 0.0)) / (steps - 1)
                row["first." + k] = baseline.get(k, 0.0)
            # What the parts' difference leaves of the run's own later step: run-to-run noise.
            split["rest"] = row.get("later_step_s", 0.0) - sum(split.values())
            keys = keys + ["rest"]
        else:
            for k in keys:
                split[k] = s.get(k, 0.0) / steps
        for k in keys:
            row["run." + k] = s.get(k, 0.0) / steps
            row["step." + k] = split[k]
        row["split_keys"] = keys
        rows.append(row)

    csr_after, load_csr_after, _ = run_csr(args, "after the solver runs")
    ks = sorted(csr_before)
    # The faster of the two: other jobs' memory traffic slows the product even on the CPU clock,
    # and the faster rate makes the ratio the larger (the conservative side of the bound).
    csr_rate = {k: max(csr_before[k][0], csr_after[k][0]) for k in ks}
    for row in rows:
        if "run_step_s" not in row or row["threads"] != 1:  # the bound is per core: 1-thread CPU time
            continue
        k = min(ks, key=lambda k: abs(math.log(k / (row["pairs_per_particle"] + 1))))
        row["csr_nonzeros_per_row"] = k
        row["csr_nonzeros_per_cpu_s"] = csr_rate[k]
        per_nz = 1.0 / csr_rate[k]
        for which in ("run", "later", "amortised"):
            if which + "_step_s" in row:
                per_pair = row[which + "_step_s"] / row["pairs"]
                row[which + "_ns_per_pair"] = 1e9 * per_pair
                row[which + "_ratio"] = per_pair / per_nz
    by_case = {(r["N"], r["hByDx"], r["threads"]): r for r in rows}
    for r in rows:
        one = by_case.get((r["N"], r["hByDx"], 1))
        if r["threads"] > 1 and one and r["status"] == "ok" and one["status"] == "ok":
            r["speedup_cpu1_over_wall"] = one["run_cpu_s"] / r["run_wall_s"]
            r["work_ratio"] = r["run_cpu_s"] / one["run_cpu_s"]
            r["speedup_wall_ratio"] = one["run_wall_s"] / r["run_wall_s"]
            r["cores_obtained"] = r["run_cpu_s"] / r["run_wall_s"]
            if "later_step_s" in r and "later_step_s" in one:
                r["speedup_later_step"] = one["later_step_s"] / r["later_step_s"]

    write_outputs(rows, args, csr_before, csr_after, load_csr_before, load_csr_after)
    if args.keep:
        print("kept " + root)
    else:
        shutil.rmtree(root, ignore_errors=True)


def fmt(v, f="%.3g"):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    return f % v


def short(k):
    return (k.replace("pressureProjection.", "p:").replace("viscosity.", "U:").replace("heat.", "T:")
            .replace("surfaceTension.", "st:").replace("phaseChange.", "H:").replace("solidMotion.", "solid:")
            .replace("advection.", "adv:"))


def write_outputs(rows, args, csr_before, csr_after, load_before, load_after):
    base = os.path.join(args.out, "stepCost3d")
    keys = []
    for r in rows:
        for k in r:
            if k != "split_keys" and k not in keys:
                keys.append(k)
    with open(base + ".csv", "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=keys, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)

    lines = []
    lines.append("3D melting cube (tutorials/rounding/meltingGrain in 3D), all models on, deltaT %g, %d steps after the first"
                 % (DT, args.steps))
    lines.append("CSR y = A x, 1 thread, CPU clock (the faster of the two is the ratio's): " + "; ".join(
        "%d nz/row (%d rows): %.3g nz/s before (load %s), %.3g after (load %s)"
        % (k, csr_before[k][2], csr_before[k][0], load_before, csr_after[k][0], load_after) for k in sorted(csr_before)))
    lines.append("")
    head = "%-18s %6s %9s %7s %7s %9s %9s %9s %8s %8s %8s %7s %7s %8s %7s  %s" % (
        "run", "N", "pairs", "pairs/N", "steps", "run s/st", "later s", "first s", "amort s", "ns/pair", "CSR nz/s",
        "ratio", "ratioL", "MB rss", "KB/part", "load (before -> after)")
    lines.append(head)
    for r in rows:
        if r["status"] != "ok":
            lines.append("%-18s %6d %9s %7s  %s (%s steps done), wall %.0f s, cpu %.0f s, load %s -> %s"
                         % (r["run"], r["N"], fmt(r.get("pairs"), "%d"), fmt(r.get("pairs_per_particle"), "%.0f"),
                            r["status"], r.get("steps"), r["run_wall_s"], r["run_cpu_s"], r["load_before"],
                            r["load_after"]))
            continue
        lines.append("%-18s %6d %9d %7.0f %7d %9s %9s %9s %8s %8s %8s %7s %7s %8.0f %7.1f  %s -> %s" % (
            r["run"], r["N"], r["pairs"], r["pairs_per_particle"], r["steps"], fmt(r["run_step_s"]),
            fmt(r.get("later_step_s")), fmt(r.get("first_step_s")), fmt(r.get("amortised_step_s")),
            fmt(r.get("amortised_ns_per_pair", r.get("run_ns_per_pair"))), fmt(r.get("csr_nonzeros_per_cpu_s")),
            fmt(r.get("amortised_ratio", r.get("run_ratio")), "%.0f"), fmt(r.get("later_ratio"), "%.0f"),
            r["maxrss_MB"], r["bytes_per_particle"] / 1024.0, r["load_before"], r["load_after"]))
    lines.append("  s/st: CPU s per step at 1 thread, wall s at 2 threads, by the run's own clock at each "
                 "step: run = mean of the run, first = its first step, later = mean of the steps after the first, "
                 "amort = later + (first - later)/%d" % REUSE)
    lines.append("  ns/pair and ratio: the amortised step per pair; ratio = step cost per "
                 "pair / CSR cost per nonzero; ratioL: the same for a later step. Issue #18 bound: ratio <= 100")
    lines.append("")
    for r in rows:
        if "speedup_cpu1_over_wall" in r:
            one = by_run(rows, r)
            lines.append("thread speed-up %s (%d threads): run wall %.1f s, CPU %.1f s (%.2f cores obtained = CPU/wall); "
                         "1 thread: wall %.1f s, CPU %.1f s. Speed-up cpu1/wall2 %.2f (the 1-thread CPU time is its "
                         "wall time on a free core; a lower bound when the machine is loaded), plain wall ratio %.2f, "
                         "work ratio cpu2/cpu1 %.2f; load %s -> %s (1-thread run %s -> %s) on %d cores"
                         % (r["run"], r["threads"], r["run_wall_s"], r["run_cpu_s"], r["cores_obtained"],
                            one["run_wall_s"], one["run_cpu_s"], r["speedup_cpu1_over_wall"], r["speedup_wall_ratio"],
                            r["work_ratio"], r["load_before"], r["load_after"], one["load_before"], one["load_after"],
                            os.cpu_count()))
            if "speedup_later_step" in r:
                lines.append("  later step: 1 thread %.3g CPU s, %d threads %.3g wall s: speed-up %.2f. By part (run means, "
                             "1-thread CPU s / %d-thread wall s):" % (one["later_step_s"], r["threads"], r["later_step_s"],
                                                                      r["speedup_later_step"], r["threads"]))
                for k in r.get("split_keys", []):
                    a, b = one.get("run." + k, 0.0), r.get("run." + k, 0.0)
                    if a > 1e-3 * one["run_step_s"]:
                        lines.append("    %-36s %9.4g %9.4g  %5.2f" % (k, a, b, a / b if b > 0 else float("nan")))
    lines.append("")
    lines.append("Split of a step (CPU s per step): a later step = (run - 1-step run) / %d where there is a 1-step run, "
                 "in brackets the 1-step run's own figure; else the run's mean. rest = the later step by the run's clock "
                 "minus the parts: run-to-run noise (a part below 0 is noise too)" % args.steps)
    all_keys = []
    for r in rows:
        for k in r.get("split_keys", []):
            if k not in all_keys:
                all_keys.append(k)
    shown = shown_parts(rows, all_keys)
    lines.append("%-30s" % "part" + "".join("%20s" % r["run"] for r in rows if "run_step_s" in r))
    for k in shown:
        cells = ""
        for r in rows:
            if "run_step_s" not in r:
                continue
            v = r.get("step." + k, 0.0)
            first = r.get("first." + k)
            cells += "%20s" % ("%.3g (%s)" % (v, fmt(first)) if first is not None else "%.3g" % v)
        lines.append("%-30s%s" % (k, cells))
    iters = sorted({k for r in rows for k in r if k.startswith("iterations.")})
    for k in iters:
        lines.append("%-30s" % (k + " (mean)") + "".join("%20s" % fmt(r.get(k), "%.3g") for r in rows if "run_step_s" in r))
    text = "\n".join(lines) + "\n"
    print("\n" + text)
    with open(base + ".txt", "w") as fh:
        fh.write(text)
    print("wrote %s.csv, %s.txt" % (base, base))
    plot(rows, shown, base + ".png")


def shown_parts(rows, keys):
    """The parts worth a bar: at least 0.1% of some run's step (rest always)."""
    return [k for k in keys if k == "rest" or any(r.get("step." + k, 0) > 1e-3 * r.get("run_step_s", 1) for r in rows)]


def replot(base):
    rows, keys = [], []
    with open(base + ".csv") as fh:
        for raw in csv.DictReader(fh):
            row = {}
            for k, v in raw.items():
                if v == "":
                    continue
                try:
                    row[k] = float(v)
                except ValueError:
                    row[k] = v
                if k.startswith("step.") and k[5:] not in keys:
                    keys.append(k[5:])
            for k in ("N", "threads"):
                row[k] = int(row[k])
            rows.append(row)
    plot(rows, shown_parts(rows, keys), base + ".png")


def by_run(rows, r):
    for o in rows:
        if o["N"] == r["N"] and o["hByDx"] == r["hByDx"] and o["threads"] == 1:
            return o
    return {}


def plot(rows, shown, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing: no PNG")
        return
    done = [r for r in rows if "run_step_s" in r]
    if not done:
        return
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(13, 5.2), gridspec_kw={"width_ratios": [1.6, 1]})
    labels = ["N %d\nh = %g dx\n%d thread%s" % (r["N"], r["hByDx"], r["threads"], "s" if r["threads"] > 1 else "")
              for r in done]
    x = list(range(len(done)))
    totals = [sum(max(0.0, r.get("step." + k, 0.0)) for k in shown) for r in done]
    bottom = [0.0] * len(done)
    cmap = plt.get_cmap("tab20")
    for i, k in enumerate(shown):
        v = [100.0 * max(0.0, r.get("step." + k, 0.0)) / t for r, t in zip(done, totals)]
        ax1.bar(x, v, bottom=bottom, color=cmap(i % 20), label=short(k))
        bottom = [b + vi for b, vi in zip(bottom, v)]
    for i, r in enumerate(done):
        later = "first_run_step_s" in r  # the split is a later step's (else the run's mean)
        seconds = r["later_step_s"] if later else r["run_step_s"]
        what = ("later step" if later else "run mean") + (", CPU" if r["threads"] == 1 else ", wall")
        ax1.text(i, 101, "%.3g s\n%s" % (seconds, what), ha="center", va="bottom", fontsize=7)
    ax1.set_ylim(0, 118)
    ax1.set_xlim(-0.6, len(done) - 0.4 + 1.6)  # room for the legend on the right
    ax1.set_xticks(x)
    ax1.set_xticklabels(labels, fontsize=7.5)
    ax1.set_ylabel("% of the step (CPU time at 1 thread, wall at 2)")
    ax1.legend(fontsize=6.5, loc="center right")
    ax1.grid(True, axis="y", alpha=0.3)
    ax1.set_title("time split of a 3D step (s per step on top)")
    done = [r for r in done if "run_ratio" in r]  # 1 thread: the bound is per core
    labels = ["N %d\nh = %g dx" % (r["N"], r["hByDx"]) for r in done]
    x = list(range(len(done)))
    ratio = [r.get("amortised_ratio", r.get("run_ratio", float("nan"))) for r in done]
    later = [r.get("later_ratio", float("nan")) for r in done]
    ax2.bar([i - 0.2 for i in x], ratio, width=0.4, label="amortised step")
    ax2.bar([i + 0.2 for i in x], later, width=0.4, label="later step")
    for i, (a, b) in enumerate(zip(ratio, later)):
        for dx_, v in ((-0.2, a), (0.2, b)):
            if v == v:  # not NaN
                ax2.text(i + dx_, v * 1.05, "%.0f" % v, ha="center", va="bottom", fontsize=7)
    ax2.axhline(100, color="r", ls=":", label="issue #18 bound 100")
    ax2.set_yscale("log")
    ax2.set_xticks(x)
    ax2.set_xticklabels(labels, fontsize=7.5)
    ax2.set_ylabel("(step CPU s / pair) / (CSR CPU s / nonzero)")
    ax2.legend(fontsize=7)
    ax2.grid(True, axis="y", which="both", alpha=0.3)
    ax2.set_title("step cost in CSR products over its pairs (1 thread)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print("wrote " + path)


if __name__ == "__main__":
    main()
