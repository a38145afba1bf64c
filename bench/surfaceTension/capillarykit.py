"""Fixed-dt runs of a 2D drop for the capillary stability search (SPEC.md section 8):
a copy of tutorials/surfaceTension/squareDroplet (a square of liquid rounding to a disc under
the pairwise force, implicit viscosity) with mu, the spacing and the viscosity scheme set
through spheruleDict, run `adjustTimeStep no` so that dt is exactly the one asked for."""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "validation"))
import casekit  # noqa: E402
import numpy as np  # noqa: E402


class Drop:
    """The square droplet, rho = 1, sigma = 1 (requested), quintic h = hByDx dx."""

    def __init__(self, mu, spacing=0.05, scheme="implicit", tutorial="surfaceTension/squareDroplet"):
        self.mu, self.spacing, self.scheme = mu, spacing, scheme
        self.path = casekit.copy_case(tutorial)
        c = self.path
        for phase in ("liquid", "solid"):
            casekit.set_entry(c, "constant/transportProperties", phase + ".mu", repr(mu))
        casekit.set_entry(c, "constant/physicsProperties", "flow.viscosity", scheme)
        casekit.set_entry(c, "system/particleDict", "spacing", repr(spacing))
        self.sigma = casekit.get_number(c, "constant/surfaceProperties", "sigma")
        self.rho = casekit.get_number(c, "constant/transportProperties", "liquid.rho")
        self.h = float(casekit.get_entry(c, "system/sphSchemes", "hByDx")) * spacing
        casekit.run(["spheruleParticles"], cwd=c)

        mesh = casekit.read(c, "0")
        x = np.asarray(mesh.points)[:, :2]
        self.area = len(x) * spacing ** 2
        side = math.sqrt(self.area)
        self.released_perimeter = 4 * side - 2 * math.sqrt(math.pi * self.area)

    def spread(self, mesh):
        """max |r - centroid| over the volume-equivalent radius."""
        x = np.asarray(mesh.points)[:, :2]
        x = x - x.mean(axis=0)
        return float(np.linalg.norm(x, axis=1).max() / math.sqrt(self.area / math.pi))

    @property
    def tau_mu(self):
        return self.mu * self.h / self.sigma

    @property
    def tau_rho(self):
        return math.sqrt(self.rho * self.h ** 3 / self.sigma)

    @property
    def oh(self):
        return self.tau_mu / self.tau_rho

    def clean(self):
        casekit.clear_results(self.path)

    def run(self, dt, steps):
        """`steps` steps of the fixed dt, the kinetic energy every step, the end state written."""
        self.clean()
        c = self.path
        for entry, value in (("adjustTimeStep", "no"), ("deltaT", repr(dt)), ("maxDeltaT", repr(dt)),
                             ("endTime", repr(dt * steps)), ("writeControl", "timeStep"),
                             ("writeInterval", str(steps)), ("timePrecision", "12")):
            casekit.set_entry(c, "system/controlDict", entry, value)
        result = casekit.run(["spherule"], cwd=c, check=False)
        return Run(self, dt, steps, result.returncode)


class Run:
    def __init__(self, drop, dt, steps, returncode):
        self.dt, self.steps, self.returncode = dt, steps, returncode
        self.ke = np.array([])
        self.spread = math.inf
        self.energy_bound = 2 * drop.sigma * drop.released_perimeter
        path = os.path.join(drop.path, "postProcessing", "energy", "0", "energy.dat")
        if os.path.isfile(path):
            self.ke = casekit.read_dat(path)["kineticEnergy"]
        dirs = casekit.time_dirs(drop.path)
        if returncode == 0 and len(dirs) > 1:
            self.spread = drop.spread(casekit.read(drop.path, dirs[-1]))

    def stable(self):
        """The run ended; every kinetic energy is finite and below the surface energy the
        rounding can release (sigma (P_0 - 2 sqrt(pi A)), doubled for the calibration excess
        of SPEC.md 8: the pair force is conservative); the last third of the steps never
        exceeds the largest kinetic energy of the first two thirds (the rounding flow decays,
        an instability grows); and the drop stays compact (max |r - c| / R <= 1.3, the square
        is 1.25): an instability that saturates scatters particles."""
        if self.returncode != 0 or len(self.ke) < self.steps or not np.all(np.isfinite(self.ke)):
            return False
        split = (2 * len(self.ke)) // 3
        return (float(self.ke.max()) <= self.energy_bound and
                float(self.ke[split:].max()) <= float(self.ke[:split].max()) and self.spread <= 1.3)


def largest_stable_dt(drop, lo, hi, steps, iterations):
    """Bisection (geometric) between a stable lo and an unstable hi."""
    for _ in range(iterations):
        mid = math.sqrt(lo * hi)
        if drop.run(mid, steps).stable():
            lo = mid
        else:
            hi = mid
    return lo, hi
