"""Energy bookkeeping of the explicit scheme: every step, thermalEnergy(t) - thermalEnergy(0)
equals the heat that entered through the free surface (the sum of field surfaceHeat) to 1e-6
relative, for the Dirichlet deficiency term (jittered square) and for the Robin flux with
radiation (disc). Reads every step's particles.vtu (Float64), not the rounded .dat columns,
and checks that the volumeIntegrate columns agree with the fields."""
import os
import sys

import numpy as np

from heatcases import cleanup, casekit, number

TOLERANCE = 1e-6


def check(case, label, steps):
    C = number(case, "constant/thermophysicalProperties", "solid.C")
    dirs = casekit.time_dirs(case)
    if len(dirs) < steps + 1:
        print("%s: expected %d written steps, found %d" % (label, steps, len(dirs) - 1))
        return False
    e0 = None
    worst = 0.0
    last = None
    for d in dirs:
        mesh = casekit.read(case, d)
        energy = float(np.sum(mesh.point_data["m"] * C * mesh.point_data["T"]))
        heat = float(np.sum(mesh.point_data["surfaceHeat"]))
        if e0 is None:
            e0 = energy
            if heat != 0:
                print("%s: surfaceHeat not zero at the start" % label)
                return False
            continue
        rel = abs((energy - e0) - heat) / abs(heat)
        worst = max(worst, rel)
        last = (energy - e0, heat)
    dat = casekit.read_dat(os.path.join(case, "postProcessing", "integrals", "0", "integrals.dat"))
    dat_ok = np.allclose(dat["thermalEnergy"][-1] - dat["thermalEnergy"][0], dat["surfaceHeat"][-1], rtol=1e-6,
                         atol=1e-9 * abs(dat["thermalEnergy"][0]))
    passed = worst <= TOLERANCE and dat_ok and last[1] != 0
    print("%s: %d steps, energy change %.6e J, surface heat %.6e J, worst relative mismatch %.2e "
          "(tolerance %.0e); volumeIntegrate columns agree: %s  %s"
          % (label, len(dirs) - 1, last[0], last[1], worst, TOLERANCE, dat_ok, "ok" if passed else "FAIL"))
    return passed


def main():
    ok = True
    every_step = [("system/controlDict", "writeControl", "timeStep"), ("system/controlDict", "writeInterval", "1"),
                  ("system/controlDict", "deltaT", "1"), ("system/sphSchemes", "timeStep.heat", "0.9")]

    case = casekit.copy_case("heatTransfer/freeSurfaceSquare", name="energy")
    casekit.set_entry(case, "system/particleDict", "spacing", "0.05")
    casekit.set_entry(case, "system/particleDict", "jitter", "0.05")
    casekit.set_entry(case, "system/controlDict", "endTime", "0.02")
    for f, k, v in every_step:
        casekit.set_entry(case, f, k, v)
    casekit.run_allrun(case)
    ok &= check(case, "dirichlet, explicit, jittered square", 20)
    cleanup(case)

    case = casekit.copy_case("heatTransfer/robinCooling", name="energyRobin")
    casekit.set_entry(case, "constant/physicsProperties", "heatTransfer.scheme", "explicit")
    casekit.set_entry(case, "constant/thermophysicalProperties", "emissivity", "0.8")
    casekit.set_entry(case, "constant/thermophysicalProperties", "hConv", "[1 0 -3 -1 0 0 0] 50")
    casekit.set_entry(case, "constant/thermophysicalProperties", "solid.k", "[1 1 -3 -1 0 0 0] 1")
    casekit.set_entry(case, "system/particleDict", "spacing", "0.05")
    casekit.set_entry(case, "system/controlDict", "endTime", "0.02")
    casekit.set_entry(case, "system/controlDict", "maxDeltaT", "1")
    for f, k, v in every_step:
        casekit.set_entry(case, f, k, v)
    casekit.run_allrun(case)
    ok &= check(case, "robin with radiation, explicit, disc", 20)
    cleanup(case)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
