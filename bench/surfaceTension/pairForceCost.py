#!/usr/bin/python3
"""What the pairwise surface-tension force costs per flow step (issue: at most 20%): the
surface-tension tutorials run serially with the solver's timers on the process CPU clock; the
pair force's own timer against the rest of the step (wall-time summary of the log).

    /usr/bin/python3 bench/surfaceTension/pairForceCost.py [--out DIR]

Writes DIR/pair_force_cost.csv (DIR default bench/surfaceTension/results). Never fails: it
measures."""
import argparse
import csv
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "validation"))
import casekit  # noqa: E402

CASES = [
    # (tutorial, dimension or None for the tutorial's own, endTime)
    ("surfaceTension/oscillatingDroplet", None, "1"),
    ("surfaceTension/viscousRelaxation", None, "0.5"),
    ("surfaceTension/sphericalDroplet", 3, "0.1"),
]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--out", default=os.path.join(HERE, "results"))
    args = parser.parse_args()
    rows = []
    for tutorial, dim, end in CASES:
        case = casekit.copy_case(tutorial)
        if dim is not None:
            casekit.set_entry(case, "constant/physicsProperties", "dimension", dim)
        casekit.set_entry(case, "system/controlDict", "endTime", end)
        casekit.set_entry(case, "system/controlDict", "writeInterval", end)
        casekit.run(["spheruleParticles", "-case", case], cwd=case)
        result, cpu, _ = casekit.timed_serial_run(case)
        log = result.stdout
        total = float(re.search(r"\n  wall time\s+([0-9.eE+-]+) s", log).group(1))
        pair = float(re.search(r"pairwise force ([0-9.eE+-]+) s \(([0-9]+) steps", log).group(1))
        steps = int(re.search(r"pairwise force [0-9.eE+-]+ s \(([0-9]+) steps", log).group(1))
        n = int(re.search(r"particles\s+=\s*([0-9]+)", log).group(1))
        share = pair / (total - pair)
        rows.append(dict(case=tutorial.split("/")[-1], dimension=dim or 2, particles=n, steps=steps,
                         total_cpu_s=round(total, 3), pair_force_cpu_s=round(pair, 3),
                         added_to_step=round(share, 4)))
        print("%-20s %dD %6d particles %5d steps: step %.2f s CPU, pair force %.2f s: adds %.1f%% to the rest"
              % (rows[-1]["case"], rows[-1]["dimension"], n, steps, total, pair, 100 * share))
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "pair_force_cost.csv"), "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


if __name__ == "__main__":
    main()
