#!/usr/bin/python3
"""VALIDATION.md S5 (3D part): one surface mode of a viscous ball relaxing in the Stokes limit.
Tutorial surfaceTension/capillaryModes made 3D (Oh = 100, the boundary r = R (1 + 0.05 P_l(cos
theta))) at R/dx 12 with h = dx, the pair cutoff 6 dx and the viscous operator's isotropy
correction (`viscousIsotropy on`, SPEC.md 2: at h = dx the square lattice's anisotropy would
slow l = 2 to 0.86), two e-folds of the mode, epsilon_l of the shape function object fitted over
0.2-1 of the run, against the derived gamma_l = 20/19, 35/22 sigma/(mu R) for l = 2, 3
(bench/surfaceTension/stokesModeRates.py). Checks: l = 2 and 3 within 5% at R/dx 12. l = 4 is
outside 5% (0.933, VALIDATION.md S5) and not asserted. Two runs of 7268 particles, ~15 min on
one core: label long."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import casekit  # noqa: E402

TUTORIAL = "surfaceTension/capillaryModes"
plot = casekit.plot_module(TUTORIAL)
check = casekit.Checks()


def ratio(l, resolution=12):
    case = casekit.copy_case(TUTORIAL, name="ball_mode%d_r%d" % (l, resolution))
    casekit.set_entry(case, "constant/physicsProperties", "dimension", "3")
    casekit.set_entry(case, "constant/physicsProperties", "flow.viscousIsotropy", "on")
    casekit.set_entry(case, "system/particleDict", "regions.drop.mode", "(%d 0.05)" % l)
    casekit.set_entry(case, "system/particleDict", "spacing", "%.12g" % (1.0 / resolution))
    casekit.set_entry(case, "system/sphSchemes", "hByDx", "1")
    casekit.set_entry(case, "constant/surfaceProperties", "cutoffByDx", "6")
    casekit.set_entry(case, "system/sphSolution", "U.reusePreconditioner", "20")
    # Two e-folds of the mode (mu R/sigma = 100 s); the run starts at half the largest step.
    end_time = 2 / (plot.stokes_rate(l, 3) / 100.0)
    for entry, value in (("endTime", end_time), ("writeInterval", end_time), ("deltaT", 0.5)):
        casekit.set_entry(case, "system/controlDict", entry, "%.6g" % value)
    casekit.run_allrun(case)
    _, _, gamma, reference, _ = plot.relaxation(case, l)
    print("  l %d, R/dx %d: gamma %.5g 1/s, Stokes %.5g 1/s, ratio %.4f" % (l, resolution, gamma, reference,
                                                                          gamma / reference))
    return gamma / reference


r2, r3 = ratio(2), ratio(3)
check(abs(r2 - 1) <= 0.05, "l = 2 at R/dx 12: ratio %.4f within 5%%" % r2)
check(abs(r3 - 1) <= 0.05, "l = 3 at R/dx 12: ratio %.4f within 5%%" % r3)
check.finish()
