"""VALIDATION.md S2: oscillating disc, mode n = 2, 2D. Tutorial surfaceTension/oscillatingDroplet:
a round disc R/dx = 20 (volume-equivalent R ~ 1), rho = sigma = 1, Oh = 0.05, started with the
linear-theory potential flow u = U0 (x, -y)/R, no gravity. A damped sine is fitted by least
squares to the signed second-moment difference (Mxx - Myy)/(Mxx + Myy) over the two periods of
the run; references omega^2 = 6 sigma/(rho R^3) (requested sigma), gamma = 4 nu/R^2.
Thresholds: period within 5%, damping rate within 15%.

Usage: test_oscillating_droplet.py [PERIOD_TOL GAMMA_TOL]"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import casekit  # noqa: E402

oscillation = casekit.plot_module("surfaceTension/oscillatingDroplet").oscillation

period_tol = float(sys.argv[1]) if len(sys.argv) > 1 else 0.05
gamma_tol = float(sys.argv[2]) if len(sys.argv) > 2 else 0.15

case = casekit.copy_case("surfaceTension/oscillatingDroplet")
casekit.set_entry(case, "system/particleDict", "spacing", "0.05")  # R/dx = 20 (VALIDATION.md S2)
casekit.run_allrun(case)
r = oscillation(case)

period, period_ref = 2 * math.pi / r["omega"], 2 * math.pi / r["omega_ref"]
period_error = period / period_ref - 1
gamma_error = r["gamma"] / r["gamma_ref"] - 1
print("S2 oscillating drop, R/dx = 20, R = %.4f, Oh = %.3g: %d samples over t = %.3g s"
      % (r["R"], r["nu"] * r["rho"] / math.sqrt(r["rho"] * r["sigma"] * r["R"]), len(r["t"]), r["t"][-1]))
print("period %.5g s, 2 pi sqrt(rho R^3/(6 sigma)) %.5g s: error %+.2f%% (tolerance %g%%)"
      % (period, period_ref, 100 * period_error, 100 * period_tol))
print("damping rate %.5g 1/s, 4 nu/R^2 %.5g 1/s: error %+.2f%% (tolerance %g%%)"
      % (r["gamma"], r["gamma_ref"], 100 * gamma_error, 100 * gamma_tol))
failed = []
if abs(period_error) > period_tol:
    failed.append("period off by %+.1f%% (> %g%%)" % (100 * period_error, 100 * period_tol))
if abs(gamma_error) > gamma_tol:
    failed.append("damping rate off by %+.1f%% (> %g%%)" % (100 * gamma_error, 100 * gamma_tol))
if failed:
    raise SystemExit("FAIL: " + "; ".join(failed))
print("PASS")
