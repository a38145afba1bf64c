"""VALIDATION.md S3: viscous (Stokes-limit) relaxation in 2D, implicit viscosity and surface
tension together. Tutorial surfaceTension/viscousRelaxation: a disc stretched along x (the
union of two discs, R/dx = 20 volume-equivalent), Oh = mu/sqrt(rho sigma R) = 10, no gravity.
The n = 2 deformation, a_1/a_2 - 1 of the shape function object, decays as exp(-gamma t)
with gamma = sigma/(mu R) (derived), sigma the requested one. Two fixed-dt runs: the
default surface-tension limit (capillary or capillaryViscous, SPEC.md 8, whichever the log marks
as binding), and half of it. Thresholds: gamma within 10% of sigma/(mu R); halving dt changes gamma by <= 2%.

Usage: test_viscous_relaxation.py [GAMMA_TOL DT_TOL]"""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import casekit  # noqa: E402

decay = casekit.plot_module("surfaceTension/viscousRelaxation").decay

gamma_tol = float(sys.argv[1]) if len(sys.argv) > 1 else 0.10
dt_tol = float(sys.argv[2]) if len(sys.argv) > 2 else 0.02



def relaxation(name, dt=None, end_time=None):
    """Runs a copy of the tutorial (fixed dt if given); returns (case, gamma, reference)."""
    case = casekit.copy_case("surfaceTension/viscousRelaxation", name=name)
    casekit.set_entry(case, "system/particleDict", "spacing", "0.05")  # R/dx = 20 (VALIDATION.md S3)
    if dt is not None:
        for entry, value in (("adjustTimeStep", "no"), ("deltaT", repr(dt))):
            casekit.set_entry(case, "system/controlDict", entry, value)
    if end_time is not None:
        casekit.set_entry(case, "system/controlDict", "endTime", repr(end_time))
        casekit.set_entry(case, "system/controlDict", "writeInterval", repr(end_time))
    casekit.run_allrun(case)
    if end_time is not None:
        return case, None, None
    _, _, gamma, reference, _ = decay(case)
    return case, gamma, reference


# The default surface-tension limit (SPEC.md 8) from the resolved settings of one step.
probe, _, _ = relaxation("probe", end_time=1e-3)
with open(os.path.join(probe, "log.spherule")) as fh:
    m = re.search(r"\n    (capillary|capillaryViscous) dt\s*= ([0-9.eE+-]+) s .*the surface-tension limit", fh.read())
if not m:
    raise SystemExit("FAIL: the log marks no surface-tension limit")
limit_name, dt = m.group(1), float(m.group(2))
_, gamma, reference = relaxation("defaultDt", dt)
_, gamma_half, _ = relaxation("halfDt", 0.5 * dt)
steps = round(10 / dt)

ratio = gamma / reference
change = abs(gamma_half / gamma - 1)
print("S3 viscous relaxation, R/dx = 20, Oh = 10: gamma %.5g 1/s (fixed dt %.4g s, the default %s limit, %d steps), "
      "sigma_requested/(mu R) %.5g 1/s: ratio %.4f (tolerance %g)" % (gamma, dt, limit_name, steps, reference, ratio, gamma_tol))
print("half dt %.4g s: gamma %.5g 1/s, change %.2f%% (tolerance %g%%)" % (0.5 * dt, gamma_half, 100 * change, 100 * dt_tol))
failed = []
if abs(ratio - 1) > gamma_tol:
    failed.append("gamma/(sigma/(mu R)) = %.4f, off by %.1f%% (> %g%%)" % (ratio, 100 * abs(ratio - 1), 100 * gamma_tol))
if change > dt_tol:
    failed.append("halving dt changes gamma by %.2f%% (> %g%%)" % (100 * change, 100 * dt_tol))
if failed:
    raise SystemExit("FAIL: " + "; ".join(failed))
print("PASS")
