#!/usr/bin/python3
"""VALIDATION.md F5a: a fully solid disc (2D) or ball (3D) with `solidMotion rigid` falls
freely under gravity with an initial spin. Exact: the centroid follows x0 + v0 t + g t^2/2,
the angular velocity stays constant (torque-free, isotropic inertia of a lattice disc/ball),
every pairwise distance is preserved. Runs tutorials/flow/spinningGrain made fully solid,
with `advection trapezoidal` (exact for constant acceleration; with `implicit` the centroid
lags by g t dt/2, first order) and, as a second run, `advection implicit` at a fixed dt,
checked against that first-order lag exactly.
Usage: test_rigid_free_fall.py DIM SPACING RADIUS END_TIME MAX_CENTROID_ERROR MAX_OMEGA_CHANGE MAX_DISTANCE_CHANGE"""
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import casekit  # noqa: E402
import rigidkit  # noqa: E402

import numpy as np  # noqa: E402

dim = int(sys.argv[1])
spacing, radius, end_time = sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
max_centroid_error, max_omega_change, max_distance_change = map(float, sys.argv[5:8])

g = np.array([0.5, -9.81, 0.0] if dim == 2 else [0.5, -1.0, -9.81])[:dim]
v0 = np.array([1.0, 2.0, 0.0] if dim == 2 else [1.0, 2.0, 0.5])[:dim]
omega0 = np.array([2.0]) if dim == 2 else np.array([0.3, -0.5, 2.0])
if dim == 2:
    # u = v0 + omega x r
    U = ('"%g - %g*y"' % (v0[0], omega0[0]), '"%g + %g*x"' % (v0[1], omega0[0]), '"0"')
else:
    wx, wy, wz = omega0
    U = ('"%g + %g*z - %g*y"' % (v0[0], wy, wz), '"%g + %g*x - %g*z"' % (v0[1], wz, wx),
         '"%g + %g*y - %g*x"' % (v0[2], wx, wy))


def make_case(name, advection, fixed_dt=None):
    case = casekit.copy_case("flow/spinningGrain", name=name)
    physics, particles, control = "constant/physicsProperties", "system/particleDict", "system/controlDict"
    casekit.set_entry(case, physics, "dimension", dim)
    casekit.set_entry(case, physics, "gravity", "on")
    casekit.set_entry(case, physics, "flow.advection", advection)
    with open(os.path.join(case, "constant/g"), "w") as fh:
        fh.write("FoamFile { version 2.0; format ascii; class dictionary; object g; }\n"
                 "value [0 1 -2 0 0 0 0] (%g %g %g);\n" % tuple(np.append(g, [0.0] * (3 - dim))))
    casekit.set_entry(case, particles, "spacing", spacing)
    for region, r in (("disc", radius), ("core", radius / 2)):  # both solid: one body
        casekit.set_entry(case, particles, "regions.%s.radius" % region, r)
        casekit.set_entry(case, particles, "regions.%s.phase" % region, "solid")
        casekit.set_entry(case, particles, "regions.%s.U" % region, "(%s %s %s)" % U)
    casekit.set_entry(case, control, "endTime", end_time)
    casekit.set_entry(case, control, "writeInterval", end_time / 4)
    if fixed_dt:
        casekit.set_entry(case, control, "adjustTimeStep", "no")
        casekit.set_entry(case, control, "deltaT", fixed_dt)
    return case


def measure(case):
    dirs = casekit.time_dirs(case)
    x0, u0, m, phase = rigidkit.state(case, dirs[0], dim)
    c0, _, _, _ = rigidkit.rigid_motion(x0, u0, m)
    out = []
    for d in dirs[1:]:
        x, u, m1, _ = rigidkit.state(case, d, dim)
        c, v, L, omega = rigidkit.rigid_motion(x, u, m1)
        out.append((float(d), c, v, omega, rigidkit.distance_change(x0, x)))
    return c0, phase, out


failures = []
start = time.time()
case = make_case("freeFall%dD" % dim, "trapezoidal")
casekit.run_allrun(case)
c0, phase, results = measure(case)
if not np.all(phase == 0):
    failures.append("not every particle is solid")
scale = np.linalg.norm(g) * end_time ** 2 / 2 + np.linalg.norm(v0) * end_time
for t, c, v, omega, dist in results:
    exact = c0 + v0 * t + g * t * t / 2
    centroid_error = np.linalg.norm(c - exact) / scale
    velocity_error = np.linalg.norm(v - (v0 + g * t)) / np.linalg.norm(v0 + g * t)
    omega_change = np.linalg.norm(omega - omega0) / np.linalg.norm(omega0)
    print("trapezoidal t %g: centroid error %.3e (of the displacement scale %.3g), velocity error %.3e, "
          "omega change %.3e, max pairwise distance change %.3e" % (t, centroid_error, scale, velocity_error,
                                                                     omega_change, dist))
    if centroid_error > max_centroid_error or velocity_error > max_centroid_error:
        failures.append("t %g: centroid/velocity error %.3e/%.3e exceeds %.1e" %
                        (t, centroid_error, velocity_error, max_centroid_error))
    if omega_change > max_omega_change:
        failures.append("t %g: omega change %.3e exceeds %.1e" % (t, omega_change, max_omega_change))
    if dist > max_distance_change:
        failures.append("t %g: pairwise distance change %.3e exceeds %.1e" % (t, dist, max_distance_change))
if abs(results[-1][0] - end_time) > 1e-9:
    failures.append("last time %g is not %g" % (results[-1][0], end_time))

# Implicit advection at a fixed dt: c_N = x0 + v0 t + g t (t + dt)/2 (backward Euler of g).
dt = end_time / 200
case = make_case("freeFallImplicit%dD" % dim, "implicit", dt)
casekit.run_allrun(case)
c0, _, results = measure(case)
for t, c, v, omega, dist in results:
    exact = c0 + v0 * t + g * t * (t + dt) / 2
    centroid_error = np.linalg.norm(c - exact) / scale
    omega_change = np.linalg.norm(omega - omega0) / np.linalg.norm(omega0)
    print("implicit dt %g t %g: centroid error against x0 + v0 t + g t (t + dt)/2 %.3e, omega change %.3e, "
          "max pairwise distance change %.3e" % (dt, t, centroid_error, omega_change, dist))
    if centroid_error > max_centroid_error or omega_change > max_omega_change or dist > max_distance_change:
        failures.append("implicit t %g: centroid %.3e, omega %.3e, distances %.3e beyond %.1e, %.1e, %.1e" %
                        (t, centroid_error, omega_change, dist, max_centroid_error, max_omega_change,
                         max_distance_change))
print("wall %.1f s" % (time.time() - start))
if failures:
    print("FAIL: " + "; ".join(failures))
    sys.exit(1)
print("PASS")
