#!/usr/bin/python3
"""VALIDATION.md F2: Taylor-Green vortex at Re = 100 in the periodic unit square. Runs
tutorials/flow/taylorGreen at the given spacing to t = 2 and checks the kinetic-energy decay
rate (least-squares slope of log E over the run) against 2b = -16 pi^2/Re and the L_inf
velocity error at t = 2 against the exact field, as a fraction of U = 1.
Usage: test_taylor_green.py SPACING MAX_RATE_ERROR MAX_VELOCITY_ERROR"""
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import casekit  # noqa: E402
import flowkit  # noqa: E402

spacing, max_rate_error, max_velocity_error = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
case = casekit.copy_case("flow/taylorGreen")
casekit.set_entry(case, "system/particleDict", "spacing", spacing)
start = time.time()
casekit.run_allrun(case)
wall = time.time() - start

nu = casekit.get_number(case, "constant/transportProperties", "liquid.mu")  # rho = 1
b = -8 * np.pi ** 2 * nu
energy = casekit.read_dat(os.path.join(case, "postProcessing/energy/0/energy.dat"))
rate = flowkit.log_slope(energy["Time"], energy["kineticEnergy"])
rate_error = abs(rate / (2 * b) - 1)

dirs = casekit.time_dirs(case)
t_end = float(dirs[-1])
mesh = casekit.read(case, dirs[-1])
x, y = mesh.points[:, 0], mesh.points[:, 1]
U = mesh.point_data["U"]
decay = np.exp(b * t_end)
exact = np.c_[-np.cos(2 * np.pi * x) * np.sin(2 * np.pi * y), np.sin(2 * np.pi * x) * np.cos(2 * np.pi * y)] * decay
velocity_error = np.abs(U[:, :2] - exact).max()
print("taylorGreen dx %s: t %g, decay rate %.5f (exact %.5f), error %.3f%%, L_inf velocity error %.4f U, wall %.1f s"
      % (spacing, t_end, rate, 2 * b, 100 * rate_error, velocity_error, wall))
failures = []
if abs(t_end - 2) > 1e-9:
    failures.append("last time %g is not 2" % t_end)
if rate_error > max_rate_error:
    failures.append("decay-rate error %.3f%% exceeds %.3f%%" % (100 * rate_error, 100 * max_rate_error))
if velocity_error > max_velocity_error:
    failures.append("L_inf velocity error %.4f exceeds %.4f" % (velocity_error, max_velocity_error))
if failures:
    print("FAIL: " + "; ".join(failures))
    sys.exit(1)
print("PASS")
