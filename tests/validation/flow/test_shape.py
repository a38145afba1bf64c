#!/usr/bin/python3
"""The shape function object (CASES.md "Function objects") in the solver.

2D: tutorials/flow/ellipticalDrop at the given spacing with `shape` every step. Its aspect
ratio, normalised by t = 0, must follow a(t)^2 of VALIDATION.md F1 (the semi-axes a and 1/a
each within F1's 1%, so a^2 within 2%); its semi-axes must equal the second-moment measure of
the written particle files (F1's own measure, plus each cell's own moment dx^2/12); the
volume must stay constant and the initial disc's circularity be within 4% of 1 (the unit
test's tolerance for R/dx = 10..80).
3D: tutorials/basic/blockAndDisc made 3D, the block moved away from the ball (R = 0.2,
R/dx = 10): two bodies, ball first; the ball's radius of gyration within 0.25% of R/sqrt(5)
(R volume-equivalent), its surface area within 5% of 4 pi R^2 and sphericity within 5% of 1
(unit-test tolerances at R/dx = 10); the cube's radius of gyration exact (side/sqrt(12)).
Usage: test_shape.py SPACING"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import casekit  # noqa: E402
import flowkit  # noqa: E402

check = casekit.Checks()


def add_shape(case, select=None, control="timeStep"):
    casekit.set_entry(case, "system/controlDict", "functions.shape.type", "shape")
    casekit.set_entry(case, "system/controlDict", "functions.shape.writeControl", control)
    if select:
        casekit.set_entry(case, "system/controlDict", "functions.shape.select", select)


def rows_by_time(table):
    out = {}
    for i, t in enumerate(table["Time"]):
        out.setdefault(t, []).append({k: v[i] for k, v in table.items()})
    return out


# --- 2D: the elliptical drop -------------------------------------------------------------
spacing = float(sys.argv[1])
case = casekit.copy_case("flow/ellipticalDrop")
casekit.set_entry(case, "system/particleDict", "spacing", repr(spacing))
add_shape(case)
casekit.run_allrun(case)
table = casekit.read_dat(os.path.join(case, "postProcessing/shape/0/shape.dat"))
rows = rows_by_time(table)
times = sorted(rows)
check(all(len(rows[t]) == 1 for t in times), "one body at every step (%d steps)" % len(times))
first, last = rows[times[0]][0], rows[times[-1]][0]
t_ref, a_ref = flowkit.elliptical_drop_exact(times[-1])
# The drop is squeezed along x (a < 1) and stretched along y (1/a): largest/smallest = 1/a^2.
aspect = last["aspectRatio"] / first["aspectRatio"]
aspect_error = abs(aspect * a_ref[-1] ** 2 - 1)
check(aspect_error <= 0.02, "aspect ratio at t %g: %.5f, 1/a^2 %.5f, error %.3f%% (<= 2%%)"
      % (times[-1], aspect, a_ref[-1] ** -2, 100 * aspect_error))
# At every written time: the function object's semi-axes against the particle file.
for name in casekit.time_dirs(case):
    t = float(name)
    points = casekit.read(case, name).points[:, :2]
    c = points - points.mean(axis=0)
    moment = c.T @ c / len(c) + np.eye(2) * spacing ** 2 / 12
    expected = np.sqrt(4 * np.sort(np.linalg.eigvalsh(moment))[::-1])
    match = [r for tt, rs in rows.items() if abs(tt - t) <= 1e-12 * max(1, t) for r in rs]
    got = np.array([match[0]["semiAxis_1"], match[0]["semiAxis_2"]]) if match else np.array([np.nan] * 2)
    dev = np.abs(got / expected - 1).max()
    check(dev < 1e-6, "t %s: semi-axes %s equal the particle file's %s (deviation %.1e)" % (name, got, expected, dev))
volumes = np.array([rows[t][0]["volume"] for t in times])
check(np.ptp(volumes) <= 1e-12 * volumes[0], "volume constant: %.12g .. %.12g" % (volumes.min(), volumes.max()))
check(abs(first["sphericity"] - 1) <= 0.04, "initial circularity %.4f within 4%% of 1" % first["sphericity"])
print("  circularity at t %g: %.4f; aspect-ratio error at intermediate times: %s" % (
    times[-1], last["sphericity"],
    ", ".join("t %g %.2f%%" % (t, 100 * abs(rows[t][0]["aspectRatio"] / first["aspectRatio"]
                                            * np.interp(t, t_ref, a_ref) ** 2 - 1))
              for t in times[:: max(1, len(times) // 4)])))

# --- 3D: a ball and a cube at rest -------------------------------------------------------
case = casekit.copy_case("basic/blockAndDisc")
casekit.set_entry(case, "constant/physicsProperties", "dimension", "3")
casekit.set_entry(case, "system/particleDict", "spacing", "0.02")
casekit.set_entry(case, "system/particleDict", "regions.block.min", "(1 1 1)")
casekit.set_entry(case, "system/particleDict", "regions.block.max", "(1.2 1.2 1.2)")
casekit.set_entry(case, "system/particleDict", "regions.drop.centre", "(0.5 0.6 0.5)")
add_shape(case, control="writeTime")
casekit.run_allrun(case)
table = casekit.read_dat(os.path.join(case, "postProcessing/shape/0/shape.dat"))
rows = rows_by_time(table)
check(all(len(r) == 2 for r in rows.values()), "two bodies at each of %d times" % len(rows))
ball, cube = rows[min(rows)]
R = (3 * ball["volume"] / (4 * math.pi)) ** (1 / 3)
rg_error = abs(ball["gyrationRadius_1"] / (R / math.sqrt(5)) - 1)
area_error = abs(ball["surfaceArea"] / (4 * math.pi * R ** 2) - 1)
check(int(cube["particles"]) == 1000 and abs(cube["volume"] - 0.008) < 1e-12, "cube of 1000 particles, volume 0.008")
check(abs(ball["centroid_x"] - 0.5) < 1e-9 and abs(ball["centroid_y"] - 0.6) < 1e-9 and abs(ball["centroid_z"] - 0.5)
      < 1e-9, "ball centroid (%.6f %.6f %.6f)" % (ball["centroid_x"], ball["centroid_y"], ball["centroid_z"]))
check(rg_error <= 0.0025, "ball R/dx %.2f: radius of gyration error %.3f%% (<= 0.25%%)" % (R / 0.02, 100 * rg_error))
check(area_error <= 0.05, "ball surface area error %.2f%% (<= 5%%)" % (100 * area_error))
check(abs(ball["sphericity"] - 1) <= 0.05, "ball sphericity %.4f within 5%% of 1" % ball["sphericity"])
check(abs(cube["gyrationRadius_3"] / (0.2 / math.sqrt(12)) - 1) < 1e-9 and abs(cube["aspectRatio"] - 1) < 1e-9,
      "cube radius of gyration 0.2/sqrt(12), aspect ratio 1")
static = all(abs(r[0]["surfaceArea"] - ball["surfaceArea"]) < 1e-12 * ball["surfaceArea"] for r in rows.values())
check(static, "a particle set at rest gives the same row at every time")

# Bad input: select liquid without a phase (flow and phase change off).
casekit.set_entry(case, "system/controlDict", "functions.shape.select", "liquid")
result = casekit.run(["spherule"], cwd=case, check=False)
check(result.returncode == 1 and "select" in result.stderr and "controlDict" in result.stderr,
      "select liquid without a phase is an error naming the entry: %s" % result.stderr.strip()[:200])

check.finish()
