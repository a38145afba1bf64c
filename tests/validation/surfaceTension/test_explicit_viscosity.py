#!/usr/bin/python3
"""VALIDATION.md F4 on the S3 relaxation: explicit viscosity with surface tension. Tutorial
surfaceTension/viscousRelaxation (Oh = 10, exact projection, momentumConserving viscosity,
pair force to 8 dx) at R/dx = 10 with `viscosity explicit`, t = 0-0.3 (3% of a decay time;
the fitted rate is that of the run, gamma = sigma/(mu R) the theory), the adaptive time step
with the viscous factor timeStep.viscous of system/sphSchemes as the variable:

  - factor 1 (the default, the Gershgorin step): runs to the end with `viscous` binding, gamma
    within S3's 10%, and the log's largest dt S/2D (the energy check, a lower bound of dt over
    the true limit) at most 1;
  - the largest stable factor by bisection in [1, 4] (4 halvings): 4 must be unstable; every
    run must end either with gamma within 10% or stopped by a blow-up diagnosis: a run that
    ends with a wrong rate is a silent failure (before the fix of SPEC.md 6 factor 1 ended
    with 100x the rate);
  - the largest stable factor gives gamma within 1% of factor 1: forward Euler's viscous term
    of u^n leaves no dt in the answer (of u*: 1.135 / 1.053 at factors 1 / 0.5);
  - 1.5x the first unstable factor, writing every 0.005 s: non-zero exit, the diagnosis names
    the blow-up and the timeStep.viscous entry, and the outputs written before it (at least
    one) are finite and in the .pvd.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import casekit  # noqa: E402

TUTORIAL = "surfaceTension/viscousRelaxation"
decay = casekit.plot_module(TUTORIAL).decay
check = casekit.Checks()
GAMMA_TOL = 0.10  # VALIDATION.md S3 (R/dx 20; here R/dx 10)

case = casekit.copy_case(TUTORIAL, name="explicitViscosity")
casekit.set_entry(case, "system/particleDict", "spacing", "0.1")
casekit.set_entry(case, "constant/physicsProperties", "flow.viscosity", "explicit")
casekit.set_entry(case, "system/controlDict", "endTime", "0.3")
casekit.set_entry(case, "system/controlDict", "writeInterval", "0.1")
casekit.run(["spheruleParticles"], cwd=case)


class Run:
    def __init__(self, factor):
        casekit.clear_results(case)
        casekit.set_entry(case, "system/sphSchemes", "timeStep.viscous", repr(factor))
        result = casekit.run(["spherule"], cwd=case, check=False)
        self.factor, self.returncode, self.stdout = factor, result.returncode, result.stdout
        with open(os.path.join(case, "log.spherule"), "w") as fh:  # as Allrun keeps it: plot.py reads it
            fh.write(result.stdout + result.stderr)
        lines = result.stderr.strip().splitlines()
        self.message = lines[-1] if lines else ""
        self.gamma_ratio = None
        if self.returncode == 0:
            _, _, gamma, reference, _ = decay(case)
            self.gamma_ratio = gamma / reference
        ratios = [float(line.split("largest dt S/2D")[1].split()[0]) for line in self.stdout.splitlines()
                  if "largest dt S/2D" in line]
        self.energy_ratio = ratios[-1] if ratios else None

    def detected(self):
        return self.returncode != 0 and "blow-up" in self.message

    def correct(self):
        return self.returncode == 0 and abs(self.gamma_ratio - 1) <= GAMMA_TOL

    def describe(self):
        if self.returncode == 0:
            return "factor %g: ended, gamma %.4f of sigma/(mu R), largest dt S/2D %s" % (
                self.factor, self.gamma_ratio, self.energy_ratio)
        return "factor %g: exit %d: %s" % (self.factor, self.returncode, self.message[:160])


def classify(run):
    """True stable, False detected; a run that is neither fails the test."""
    print("  " + run.describe())
    check(run.correct() or run.detected(), "factor %g: ends with gamma within %g%% or stops with a blow-up "
          "diagnosis (no silent failure)" % (run.factor, 100 * GAMMA_TOL))
    return run.correct()


default = Run(1.0)
check(default.correct(), "default factor 1: " + default.describe())
check("(viscous" in default.stdout, "the log names the viscous limit as binding")
check(default.energy_ratio is not None and default.energy_ratio <= 1,
      "the energy check's largest dt S/2D %s <= 1 within the Gershgorin step" % default.energy_ratio)

lo, hi = 1.0, 4.0
check(not classify(Run(hi)), "factor %g: unstable" % hi)
best = default
for _ in range(4):
    mid = 0.5 * (lo + hi)
    run = Run(mid)
    if classify(run):
        lo, best = mid, run
    else:
        hi = mid
print("largest stable timeStep.viscous in [%g, %g)" % (lo, hi))
if best.gamma_ratio is not None and default.gamma_ratio is not None:
    change = abs(best.gamma_ratio / default.gamma_ratio - 1)
    check(change <= 0.01, "factor %g against 1: gamma changes by %.3f%% (<= 1%%)" % (lo, 100 * change))

casekit.set_entry(case, "system/controlDict", "writeInterval", "0.005")  # outputs before the blow-up
beyond = Run(1.5 * hi)
print("  " + beyond.describe())
check(beyond.detected() and "timeStep.viscous" in beyond.message,
      "factor %g (1.5x the first unstable): stopped with a blow-up diagnosis naming timeStep.viscous" % beyond.factor)
written = [d for d in casekit.time_dirs(case) if d != "0"]
listed = [f.split("/")[0] for _, f in casekit.series(case)] if os.path.exists(
    os.path.join(case, os.path.basename(case) + ".pvd")) else []
intact = all(d in listed and np.isfinite(casekit.read(case, d).point_data["U"]).all() for d in written)
check(written and intact, "the %d time directories written before it are finite and listed in the .pvd (%s)"
      % (len(written), " ".join(written) or "none"))
check.finish()
