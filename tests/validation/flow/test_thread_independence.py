#!/usr/bin/python3
"""Results do not depend on the thread count beyond round-off in reductions.

Two short flow runs with implicit viscosity and the PPE, both solved by CG with incomplete
Cholesky to a relative residual of 1e-8, each run once with OMP_NUM_THREADS=1 and once with
OMP_NUM_THREADS=2 at a fixed dt (adjustTimeStep no):
  taylorGreen   periodic unit square, 25^2 particles, approximate projection, shifting on
                (every OpenMP loop of the flow step, no free surface), 30 steps of 5e-3 s;
  rotatingDisc  a free disc, R/dx = 20, the free-surface gate and its reductions, 30 steps
                of 1e-2 s.
The last output's positions (minimum image on periodic axes), U and p must agree to
max |a - b| / max |a| <= 1e-9 for each (the field scale: the largest |x|, |u|, |p|).
Why 1e-9: every per-particle sum runs over the neighbour list in the order the list holds,
whichever thread computes it; what a different thread count may change is the order of the
global reductions (the free-surface sum, the maxima are exact in any order), which moves a
result by round-off (~1e-16 relative), carried through 30 steps and two CG solves per step.
Such a difference stays orders of magnitude below the solver tolerance 1e-8: if it changed
the iteration at which a CG stops, the iterates would differ by up to that tolerance, which
1e-9 catches, and so does anything that depends on the thread schedule itself (a race, a
neighbour order that follows the threads, an atomic sum), which shows at O(1e-8) or above.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import casekit  # noqa: E402

TOLERANCE = 1e-9
check = casekit.Checks()


def prepare(tutorial, spacing, dt, steps, settings):
    case = casekit.copy_case(tutorial)
    for file, entry, value in settings:
        casekit.set_entry(case, file, entry, value)
    casekit.set_entry(case, "system/particleDict", "spacing", repr(spacing))
    control = {"adjustTimeStep": "no", "deltaT": repr(dt), "endTime": repr(steps * dt),
               "writeControl": "timeStep", "writeInterval": str(steps)}
    for entry, value in control.items():
        casekit.set_entry(case, "system/controlDict", entry, value)
    casekit.run(["spheruleParticles"], cwd=case)
    return case


def run_with_threads(case, threads):
    casekit.clear_results(case)
    os.environ["OMP_NUM_THREADS"] = str(threads)
    result = casekit.run(["spherule"], cwd=case)
    last = casekit.time_dirs(case)[-1]
    mesh = casekit.read(case, last)
    order = np.argsort(np.asarray(mesh.point_data["id"]).ravel())  # compare particle by particle
    return last, {"x": mesh.points[order], "U": np.asarray(mesh.point_data["U"])[order],
                  "p": np.asarray(mesh.point_data["p"]).ravel()[order]}, result


def compare(name, tutorial, spacing, dt, steps, settings, period=None):
    case = prepare(tutorial, spacing, dt, steps, settings)
    last1, one, _ = run_with_threads(case, 1)
    last2, two, result = run_with_threads(case, 2)
    check(last1 == last2 and float(last1) > 0, "%s: both runs end at time %s (%d particles)"
          % (name, last1, len(one["p"])))
    for field in ("x", "U", "p"):
        difference = two[field] - one[field]
        if field == "x" and period:  # the same point, wrapped on the periodic x and y axes
            difference[:, :2] -= period * np.round(difference[:, :2] / period)
        scale = np.abs(one[field]).max()
        relative = np.abs(difference).max() / scale
        bitwise = np.array_equal(one[field], two[field])
        check(relative <= TOLERANCE, "%s: %s with 1 and 2 threads: max difference %.3g relative to max |%s| %.4g "
              "(<= %g)%s" % (name, field, relative, field, scale, TOLERANCE, ", bitwise equal" if bitwise else ""))


settings_tg = [("constant/physicsProperties", "flow.projection", "approximate"),
               ("constant/physicsProperties", "flow.gradientCorrection", "off"),
               ("constant/physicsProperties", "flow.shifting", "on"),
               ("system/sphSolution", "p.solver", "CG"),
               ("system/sphSolution", "p.preconditioner", "incompleteCholesky"),
               ("system/sphSolution", "p.tolerance", "1e-8"),
               ("system/sphSolution", "p.maxIter", "1000")]
compare("taylorGreen", "flow/taylorGreen", 0.04, 5e-3, 30, settings_tg, period=1.0)
compare("rotatingDisc", "flow/rotatingDisc", 0.05, 1e-2, 30, [])

check.finish()
