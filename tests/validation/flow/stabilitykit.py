"""Taylor-Green runs at a fixed time step for the viscous stability checks (VALIDATION.md F4,
and F2's low-Re variant): a copy of tutorials/flow/taylorGreen with the viscosity, scheme,
operator, kernel and resolution set through spheruleDict, run with `adjustTimeStep no` so
that dt is exactly the one asked for (the stability limits then do not cap it; the log warns)."""
import math
import os
import re
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import casekit  # noqa: E402
import flowkit  # noqa: E402

KERNELS = {"quintic": 1.0, "wendlandC2": 1.5}  # hByDx: SPEC.md section 0 defaults


class Case:
    """One Taylor-Green case directory, rho = 1, U = 1, L = 1, so Re = 1/mu."""

    def __init__(self, mu, scheme="explicit", operator="laplacian", kernel="quintic", spacing=0.04,
                 projection="approximate"):
        self.mu, self.scheme, self.operator, self.kernel, self.spacing = mu, scheme, operator, kernel, spacing
        self.h = KERNELS[kernel] * spacing
        self.path = casekit.copy_case("flow/taylorGreen")
        c = self.path
        for phase in ("liquid", "solid"):
            casekit.set_entry(c, "constant/transportProperties", phase + ".mu", repr(mu))
        casekit.set_entry(c, "constant/physicsProperties", "flow.viscosity", scheme)
        casekit.set_entry(c, "constant/physicsProperties", "flow.viscousOperator", operator)
        casekit.set_entry(c, "system/sphSchemes", "kernel", kernel)
        casekit.set_entry(c, "system/sphSchemes", "hByDx", repr(KERNELS[kernel]))
        casekit.set_entry(c, "system/particleDict", "spacing", repr(spacing))
        if projection == "approximate":
            # The tutorial's exact projection, gradient correction and shifting keep the lattice
            # healthy at Re = 100; at Re <= 1 the particles barely move (the viscous step is what
            # is tested) and the paper's PPE with CG gives the same decay rate 3x faster.
            casekit.set_entry(c, "constant/physicsProperties", "flow.projection", "approximate")
            casekit.set_entry(c, "constant/physicsProperties", "flow.gradientCorrection", "off")
            casekit.set_entry(c, "constant/physicsProperties", "flow.shifting", "off")
            casekit.set_entry(c, "system/sphSolution", "p.solver", "CG")
        casekit.set_entry(c, "system/controlDict", "functions.integrals.writeControl", "timeStep")
        casekit.set_entry(c, "system/controlDict", "functions.integrals.writeInterval", "1000000")
        casekit.run(["spheruleParticles"], cwd=c)

    @property
    def nominal(self):
        """The rule-of-thumb explicit limit 0.125 h^2 rho/mu (SPEC.md section 6)."""
        return 0.125 * self.h ** 2 / self.mu

    @property
    def decay_rate(self):
        """Exact kinetic-energy decay rate 2b, b = -8 pi^2 nu (VALIDATION.md F2)."""
        return -16 * math.pi ** 2 * self.mu

    def clean(self):
        casekit.clear_results(self.path)

    def run(self, steps, dt=None, write_every=None, adaptive=False, end_time=None):
        """Runs `steps` steps of the fixed dt (or, adaptive, to end_time with the default
        limits binding). Returns a Result."""
        self.clean()
        c = self.path
        set_ = lambda e, v: casekit.set_entry(c, "system/controlDict", e, v)  # noqa: E731
        if adaptive:
            set_("adjustTimeStep", "yes")
            set_("deltaT", repr(end_time))  # caps only the first step
            set_("maxDeltaT", repr(end_time))
            set_("endTime", repr(end_time))
            set_("writeControl", "adjustableRunTime")
            set_("writeInterval", repr(end_time / 4))
        else:
            set_("adjustTimeStep", "no")
            set_("deltaT", repr(dt))
            set_("endTime", repr(steps * dt))
            set_("writeControl", "timeStep")
            set_("writeInterval", str(write_every or steps))
        start = time.time()
        proc = casekit.run(["spherule"], cwd=c, check=False)
        wall = time.time() - start
        with open(os.path.join(c, "log.spherule"), "w") as fh:
            fh.write(proc.stdout + proc.stderr)
        return Result(self, proc, wall)


class Result:
    def __init__(self, case, proc, wall):
        self.case, self.returncode, self.wall = case, proc.returncode, wall
        self.stderr = proc.stderr
        self.stdout = proc.stdout
        path = os.path.join(case.path, "postProcessing/energy/0/energy.dat")
        self.energy = casekit.read_dat(path) if os.path.exists(path) else None
        self.steps = len(self.energy["Time"]) - 1 if self.energy is not None else 0
        m = re.search(r"wall time\s+([0-9.eE+-]+) s", proc.stdout + proc.stderr)
        self.solver_wall = float(m.group(1)) if m else wall

    def finite(self):
        return self.energy is not None and all(math.isfinite(e) for e in self.energy["kineticEnergy"])

    def monotone(self):
        """The kinetic energy never grows from one step to the next (the vortex only decays).
        1e-6 relative allows for the printed digits once the energy has reached the floor of the
        mean velocity that the implicit solve's tolerance leaves (E ~ 1e-19 E0, conserved in a
        periodic box); an instability grows by orders of magnitude more per step."""
        e = self.energy["kineticEnergy"]
        return all(e[i + 1] <= e[i] * (1 + 1e-6) for i in range(len(e) - 1))

    def stable(self):
        return self.returncode == 0 and self.finite() and self.monotone()

    def rate(self):
        """Least-squares slope of log E over the steps with E >= 1e-12 E0 (above the floor)."""
        t, e = self.energy["Time"], self.energy["kineticEnergy"]
        keep = e >= 1e-12 * e[0]
        return flowkit.log_slope(t[keep], e[keep])

    def rate_error(self):
        return abs(self.rate() / self.case.decay_rate - 1)


def largest_stable_dt(case, lo, hi, steps, iterations, log=print):
    """Bisection on a fixed dt between a stable `lo` and an unstable `hi`; returns (lo, hi)."""
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        r = case.run(steps, mid)
        log("    dt %.6g (%.4f x nominal): %s" % (mid, mid / case.nominal, "stable" if r.stable() else "unstable"))
        if r.stable():
            lo = mid
        else:
            hi = mid
    return lo, hi


def gershgorin_limit(result):
    """The explicit viscous limit the solver derived (printed at the start of its log)."""
    m = re.search(r"explicit viscous dt=\s*([0-9.eE+-]+) s", result.stdout)
    return float(m.group(1))
