"""VALIDATION.md S4: contact angle (wetting). Tutorial surfaceTension/sessileDroplet: a 2D square
block of liquid (14 x 14 particles; as a half disc R = 0.559 m, R/dx = 11; H = 4 dx) on a
fixed solid wall 6 rows (1.5 H) thick, no gravity, Oh = mu/sqrt(rho sigma R) = 1.3, run to
t = 12 = 22 mu R/sigma (settled). s_ls/s_ll = 0.25, 0.5, 0.75 request 120, 90, 60 degrees from
cos(theta) = 2 s_ls/s_ll - 1 (SPEC.md section 8). The
angle is measured as VALIDATION.md says (the tutorial's plot.py: a circle fitted to the
free-surface particles more than H above the wall, its angle with the wall line). Threshold:
within 10 degrees of the requested angle.

Usage: test_sessile_droplet.py [ANGLE_TOL_DEGREES]"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import casekit  # noqa: E402

contact_angle = casekit.plot_module("surfaceTension/sessileDroplet").contact_angle

tolerance = float(sys.argv[1]) if len(sys.argv) > 1 else 10.0

failed = []
for ratio, theta in ((0.25, 120.0), (0.5, 90.0), (0.75, 60.0)):
    case = casekit.copy_case("surfaceTension/sessileDroplet", name="sRatio%g" % ratio)
    casekit.set_entry(case, "constant/surfaceProperties", "sRatio", repr(ratio))
    casekit.run_allrun(case)
    c = contact_angle(case)
    if abs(c["requested"] - theta) > 1e-6:
        raise SystemExit("FAIL: the log requests %.4f degrees for sRatio %g, expected %g" % (c["requested"], ratio, theta))
    error = c["measured"] - theta
    # Diagnosis only: a fixed wall should hold the liquid above its surface.
    below = int((~c["solid"] & (c["points"][:, 1] < c["wall_y"])).sum())
    print("S4 sRatio %.2f: contact angle %.2f degrees at t = %g s, requested %.1f (%+.2f, tolerance %g), "
          "circle radius %.4f m; %d of %d liquid particles below the wall line"
          % (ratio, c["measured"], c["time"], theta, error, tolerance, c["radius"], below, int((~c["solid"]).sum())))
    if abs(error) > tolerance:
        failed.append("sRatio %g: %.2f degrees, requested %g (off by %.2f > %g)" % (ratio, c["measured"], theta, abs(error), tolerance))
if failed:
    raise SystemExit("FAIL: " + "; ".join(failed))
print("PASS")
