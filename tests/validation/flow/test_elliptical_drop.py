#!/usr/bin/python3
"""VALIDATION.md F1: Monaghan's elliptical drop. Runs tutorials/flow/ellipticalDrop at the
given spacing and checks 1/a at t = 0.0076 (second-moment semi-axes normalised by t = 0)
against the analytical solution, and the drift of the convex-hull area.
Usage: test_elliptical_drop.py SPACING MAX_AXIS_ERROR MAX_HULL_DRIFT"""
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import casekit  # noqa: E402
import flowkit  # noqa: E402

spacing, max_axis_error, max_hull_drift = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
case = casekit.copy_case("flow/ellipticalDrop")
casekit.set_entry(case, "system/particleDict", "spacing", spacing)
start = time.time()
casekit.run_allrun(case)
wall = time.time() - start

dirs = casekit.time_dirs(case)
first, last = casekit.read(case, dirs[0]).points, casekit.read(case, dirs[-1]).points
t_end = float(dirs[-1])
ax0, ay0 = flowkit.second_moment_axes(first)
ax, ay = flowkit.second_moment_axes(last)
t, a = flowkit.elliptical_drop_exact(t_end)
inverse_a = ay / ay0
exact_inverse_a = 1 / a[-1]
axis_error = abs(inverse_a / exact_inverse_a - 1)
hull_drift = abs(flowkit.hull_area(last) / flowkit.hull_area(first) - 1)
print("ellipticalDrop dx %s: t %g, 1/a %.6f (exact %.6f), error %.3f%%, a error %.3f%%, hull-area drift %.3f%%, "
      "wall %.1f s" % (spacing, t_end, inverse_a, exact_inverse_a, 100 * axis_error,
                       100 * abs(ax / ax0 / a[-1] - 1), 100 * hull_drift, wall))
failures = []
if abs(t_end - 0.0076) > 1e-9:
    failures.append("last time %g is not 0.0076" % t_end)
if axis_error > max_axis_error:
    failures.append("1/a error %.3f%% exceeds %.3f%%" % (100 * axis_error, 100 * max_axis_error))
if hull_drift > max_hull_drift:
    failures.append("hull-area drift %.3f%% exceeds %.3f%%" % (100 * hull_drift, 100 * max_hull_drift))
if failures:
    print("FAIL: " + "; ".join(failures))
    sys.exit(1)
print("PASS")
