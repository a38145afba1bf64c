#!/usr/bin/python3
"""VALIDATION.md F3: a free viscous disc in rigid rotation (tutorials/flow/rotatingDisc: R = 1,
rho = 1, nu = 1, Omega = 1, R/dx = 20, implicit viscosity, adaptive dt) run to t = 10 R^2/nu.
Exact: the rotation persists, p = rho Omega^2 (r^2 - R^2) / 2. Checks that the run reaches the
end time and that the angular momentum (volumeIntegrate, about the origin) changes by at most
MAX_MOMENTUM_CHANGE with viscousOperator momentumConserving, and, since angular momentum alone
would pass a disc that spreads into a slower, wider one (the failure of r += dt u before the
density-invariance source: kinetic energy 0.45 of its start by t = 10), that the kinetic energy
changes by at most MAX_ENERGY_CHANGE. The laplacian (Morris) operator
damps a rigid rotation (SPEC.md section 2): its loss is reported and must exceed the threshold,
which shows the test can tell the two apart. Also printed: the hull-area change and the centre
pressure against -rho Omega^2 R^2 / 2.
Usage: test_rotating_disc.py SPACING END_TIME MAX_MOMENTUM_CHANGE MAX_ENERGY_CHANGE"""
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import casekit  # noqa: E402
import flowkit  # noqa: E402

import numpy as np  # noqa: E402

spacing, end_time, max_change, max_energy_change = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
check = casekit.Checks()


def run(operator):
    case = casekit.copy_case("flow/rotatingDisc", name="rotatingDisc_" + operator)
    casekit.set_entry(case, "system/particleDict", "spacing", spacing)
    casekit.set_entry(case, "system/controlDict", "endTime", repr(end_time))
    casekit.set_entry(case, "constant/physicsProperties", "flow.viscousOperator", operator)
    start = time.time()
    casekit.run_allrun(case, check=False)
    wall = time.time() - start
    dirs = casekit.time_dirs(case)
    integrals = casekit.read_dat(os.path.join(case, "postProcessing/integrals/0/integrals.dat"))
    L = integrals["angularMomentum_z"]
    change = L[-1] / L[0] - 1
    energy = casekit.read_dat(os.path.join(case, "postProcessing/energy/0/energy.dat"))["kineticEnergy"]
    energy_change = energy[-1] / energy[0] - 1
    first, last = casekit.read(case, dirs[0]), casekit.read(case, dirs[-1])
    r = np.linalg.norm(last.points - last.points.mean(axis=0), axis=1)
    centre = float(np.mean(last.point_data["p"][r < 2.5 * float(spacing)]))
    hull = flowkit.hull_area(last.points) / flowkit.hull_area(first.points) - 1
    print("rotatingDisc %s dx %s: reached t %s, angular-momentum change %.3e, kinetic-energy change %+.3f%%, hull-area change %+.3f%%, "
          "centre p %.4f (exact -0.5), wall %.1f s" % (operator, spacing, dirs[-1], change, 100 * energy_change, 100 * hull, centre, wall))
    return float(dirs[-1]), change, energy_change


t_end, change, energy_change = run("momentumConserving")
check(abs(t_end - end_time) < 1e-9, "momentumConserving reaches t = %g (last time %g)" % (end_time, t_end))
check(abs(change) <= max_change, "momentumConserving angular-momentum change %.3e within %.1e" % (change, max_change))
check(abs(energy_change) <= max_energy_change, "momentumConserving kinetic-energy change %.3f%% within %.1f%%: "
      "the disc keeps turning as a disc" % (100 * energy_change, 100 * max_energy_change))
t_end, change, energy_change = run("laplacian")
check(abs(change) > max_change, "laplacian operator damps the rotation: angular-momentum change %.3e beyond %.1e"
      % (change, max_change))
check.finish()
