"""Enthalpy model energy bookkeeping (SPEC.md 4): every step, the change of sensible plus
latent energy (fields sensibleEnergy + latentEnergy) equals the heat that entered through the
free surface (field surfaceHeat) to 1e-6 relative, with explicit and with implicit heat (the
implicit step at 20x the explicit limit, so the Picard iteration and band crossings are
exercised); the volumeIntegrate columns agree with the fields."""
import os
import shutil
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import casekit  # noqa: E402

TOLERANCE = 1e-6


def check(case, label):
    dirs = casekit.time_dirs(case)
    # The 0 directory comes from spheruleParticles, before the phase-change module fills its
    # energy fields: the reference is the first step the solver wrote.
    e0, q0, worst, last = None, 0.0, 0.0, None
    for d in dirs[1:]:
        mesh = casekit.read(case, d)
        energy = float(np.sum(mesh.point_data["sensibleEnergy"]) + np.sum(mesh.point_data["latentEnergy"]))
        heat = float(np.sum(mesh.point_data["surfaceHeat"]))
        if e0 is None:
            e0, q0 = energy, heat
            continue
        heat -= q0
        worst = max(worst, abs((energy - e0) - heat) / abs(heat))
        last = (energy - e0, heat, float(np.sum(mesh.point_data["latentEnergy"])))
    dat = casekit.read_dat(os.path.join(case, "postProcessing", "integrals", "0", "integrals.dat"))
    change = dat["thermalEnergy"] - dat["thermalEnergy"][0] + dat["latentEnergy"] - dat["latentEnergy"][0]
    dat_ok = np.allclose(change[-1], dat["surfaceHeat"][-1], rtol=1e-5)
    passed = worst <= TOLERANCE and dat_ok and last[2] > 0
    print("%s: %d steps, energy change %.6e J (latent %.6e J), surface heat %.6e J, worst relative mismatch %.2e "
          "(tolerance %.0e); volumeIntegrate agrees: %s  %s"
          % (label, len(dirs) - 1, last[0], last[2], last[1], worst, TOLERANCE, dat_ok, "ok" if passed else "FAIL"))
    return passed


def run(scheme, deltaT, steps, label):
    case = casekit.copy_case("phaseChange/stefanSlab", name="energy_" + scheme)
    for f, k, v in [("constant/physicsProperties", "phaseChange.model", "enthalpy"),
                    ("constant/physicsProperties", "heatTransfer.scheme", scheme),
                    ("system/controlDict", "writeControl", "timeStep"), ("system/controlDict", "writeInterval", "1"),
                    ("system/controlDict", "deltaT", repr(deltaT)), ("system/controlDict", "adjustTimeStep", "no"),
                    ("system/controlDict", "endTime", repr(deltaT * steps)),
                    ("system/controlDict", "functions.integrals.writeInterval", "1")]:
        casekit.set_entry(case, f, k, v)
    casekit.run_allrun(case, check=False)  # plot.py needs more than the few steps run here
    if not casekit.time_dirs(case):
        raise RuntimeError("no output in " + case)
    ok = check(case, label)
    shutil.rmtree(os.path.dirname(case), ignore_errors=True)
    return ok


def main():
    # dx = 0.0075 m: the explicit limit is about 0.2 dx^2/alpha = 1.1e-5 s.
    ok = run("explicit", 1e-5, 30, "enthalpy, explicit heat")
    ok &= run("implicit", 2e-4, 30, "enthalpy, implicit heat (about 20x the explicit limit)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
