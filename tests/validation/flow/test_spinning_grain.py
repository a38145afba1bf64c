#!/usr/bin/python3
"""VALIDATION.md F5b/F5c: a partly molten disc spinning freely (tutorials/flow/spinningGrain):
a solid core (phase 0, r < 0.5) inside a liquid ring (r < 1), u = Omega x r, Omega = 1,
nu = 1, no gravity. Exact: rigid rotation persists. Checks at every written time: the core's
largest relative change of a pairwise distance, the change of the total angular momentum
(about the centroid), and that the core turns with the liquid: the angular velocities
(L / I) of the core and of the ring agree. Both slow down from Omega as the liquid ring spreads
(the F3 behaviour of the liquid disc, SPEC.md 5): omega against Omega is printed, not checked.
`rigid`: solidMotion rigid (solid.mu as the tutorial has it); `viscous`: solidMotion viscous
with solid.mu = MU_RATIO liquid.mu.
Usage: test_spinning_grain.py rigid|viscous MU_RATIO SPACING END_TIME MAX_CORE_DISTANCE_CHANGE
       MAX_ANGULAR_MOMENTUM_CHANGE MAX_CORE_RING_OMEGA_DIFFERENCE"""
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import casekit  # noqa: E402
import rigidkit  # noqa: E402

import numpy as np  # noqa: E402

mode, mu_ratio, spacing, end_time = sys.argv[1], float(sys.argv[2]), sys.argv[3], float(sys.argv[4])
max_distance_change, max_momentum_change, max_omega_error = map(float, sys.argv[5:8])

case = casekit.copy_case("flow/spinningGrain", name="spinningGrain_" + mode)
casekit.set_entry(case, "constant/physicsProperties", "flow.solidMotion", mode)
mu_liquid = casekit.get_number(case, "constant/transportProperties", "liquid.mu")
if mode == "viscous":
    casekit.set_entry(case, "constant/transportProperties", "solid.mu", "%g" % (mu_ratio * mu_liquid))
casekit.set_entry(case, "system/particleDict", "spacing", spacing)
casekit.set_entry(case, "system/controlDict", "endTime", end_time)
casekit.set_entry(case, "system/controlDict", "writeInterval", end_time / 5)
start = time.time()
casekit.run_allrun(case)
wall = time.time() - start

dirs = casekit.time_dirs(case)
x0, u0, m, phase = rigidkit.state(case, dirs[0], 2)
core, ring = phase == 0, phase == 1
L0 = rigidkit.total_angular_momentum(x0, u0, m)[0]
failures = []
if core.sum() == 0 or ring.sum() == 0:
    failures.append("the case has no core (%d) or no ring (%d)" % (core.sum(), ring.sum()))
worst = dict(distance=0.0, momentum=0.0, omega=0.0)
for d in dirs[1:]:
    x, u, m1, phase1 = rigidkit.state(case, d, 2)
    if not np.array_equal(phase1, phase):
        failures.append("t %s: the phases changed without phase change" % d)
    distance = rigidkit.distance_change(x0[core], x[core])
    momentum = abs(rigidkit.total_angular_momentum(x, u, m1)[0] / L0 - 1)
    omega_core = rigidkit.rigid_motion(x[core], u[core], m1[core])[3][0]
    omega_ring = rigidkit.rigid_motion(x[ring], u[ring], m1[ring])[3][0]
    omega_error = abs(omega_core / omega_ring - 1)
    print("%s t %s: core pairwise distance change %.3e, angular momentum change %.3e, omega core %.6f, "
          "ring %.6f" % (mode, d, distance, momentum, omega_core, omega_ring))
    worst["distance"] = max(worst["distance"], distance)
    worst["momentum"] = max(worst["momentum"], momentum)
    worst["omega"] = max(worst["omega"], omega_error)
print("%s (solid.mu/liquid.mu %g) dx %s to t %s: worst core distance change %.3e, angular momentum change "
      "%.3e, |omega_core/omega_ring - 1| %.3e; %d core, %d ring particles; wall %.1f s"
      % (mode, mu_ratio if mode == "viscous" else float("nan"), spacing, dirs[-1], worst["distance"],
         worst["momentum"], worst["omega"], core.sum(), ring.sum(), wall))
if abs(float(dirs[-1]) - end_time) > 1e-9:
    failures.append("last time %s is not %g" % (dirs[-1], end_time))
if worst["distance"] > max_distance_change:
    failures.append("core distance change %.3e exceeds %.1e" % (worst["distance"], max_distance_change))
if worst["momentum"] > max_momentum_change:
    failures.append("angular momentum change %.3e exceeds %.1e" % (worst["momentum"], max_momentum_change))
if worst["omega"] > max_omega_error:
    failures.append("|omega_core/omega_ring - 1| %.3e exceeds %.1e" % (worst["omega"], max_omega_error))
if failures:
    print("FAIL: " + "; ".join(failures))
    sys.exit(1)
print("PASS")
