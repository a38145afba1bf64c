"""Shared pieces of the heat validation tests (VALIDATION.md H1, H3): the exact series
solution, running a tutorial at a resolution, and the measures the thresholds are stated in."""
import math
import os
import shutil
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import casekit  # noqa: E402


def theta1(x, length, fo, terms=400):
    """Slab of length `length`, unit initial value, zero at both ends (VALIDATION.md H1)."""
    m = 2 * np.arange(terms)[:, None] + 1
    return np.sum(4 / (m * np.pi) * np.sin(m * np.pi * x[None, :] / length) * np.exp(-(m**2) * np.pi**2 * fo), axis=0)


number = casekit.get_number


def run_block(tutorial, n, fo=0.05, heat_factor=0.1, jitter=0.0, seed=1, scheme=None, extra=()):
    """Runs tutorials/<tutorial> (a unit square/cube block) with N particles per side to
    Fo = fo (L = L_eff = N dx + dx) and returns (relative L2 error of theta, case dir, steps)."""
    case = casekit.copy_case(tutorial, name="block")
    dx = 1.0 / n
    alpha = number(case, "constant/thermophysicalProperties", "solid.k") / (
        number(case, "constant/thermophysicalProperties", "solid.C")
        * number(case, "constant/transportProperties", "solid.rho")
    )
    length = n * dx + dx
    end_time = fo * length**2 / alpha
    casekit.set_entry(case, "system/particleDict", "spacing", repr(dx))
    casekit.set_entry(case, "system/particleDict", "jitter", repr(jitter))
    casekit.set_entry(case, "system/particleDict", "jitterSeed", str(seed))
    casekit.set_entry(case, "system/controlDict", "endTime", repr(end_time))
    casekit.set_entry(case, "system/controlDict", "writeInterval", repr(end_time))
    casekit.set_entry(case, "system/sphSchemes", "timeStep.heat", repr(heat_factor))
    if scheme:
        casekit.set_entry(case, "constant/physicsProperties", "heatTransfer.scheme", scheme)
    for file, key, value in extra:
        casekit.set_entry(case, file, key, value)
    casekit.run_allrun(case)
    err = block_error(case, n, dx, alpha)
    return err, case


def block_error(case, n, dx, alpha):
    T0 = number(case, "constant/thermophysicalProperties", "T0")
    dirs = casekit.time_dirs(case)
    first = casekit.read(case, dirs[0])
    last = casekit.read(case, dirs[-1])
    t = casekit.field_data(last, "time")
    dim = int(round(casekit.field_data(first, "dimension")))
    Ti = float(np.max(first.point_data["T"]))
    # The block's faces lie on the box faces (origin 0); the Dirichlet boundary sits one
    # spacing outside the outermost centres, i.e. half a spacing beyond the faces (SPEC.md 3).
    xi = first.points[:, :dim] + 0.5 * dx
    length = n * dx + dx
    ref = np.ones(len(xi))
    for d in range(dim):
        ref *= theta1(xi[:, d], length, alpha * t / length**2)
    theta = (last.point_data["T"] - T0) / (Ti - T0)
    return float(np.linalg.norm(theta - ref) / np.linalg.norm(ref))


def observed_order(ns, errors):
    """Least-squares slope of log error against log dx (VALIDATION.md Conventions)."""
    return float(np.polyfit(np.log(1.0 / np.asarray(ns, float)), np.log(errors), 1)[0])


def run_robin(dim, r_by_dx):
    """tutorials/heatTransfer/robinCooling at R/dx (R = 0.5 the region's radius); returns
    (tau fitted to the mean temperature, tau exact with the volume-equivalent R)."""
    case = casekit.copy_case("heatTransfer/robinCooling", name="robin%dD" % dim)
    casekit.set_entry(case, "constant/physicsProperties", "dimension", str(dim))
    casekit.set_entry(case, "system/particleDict", "spacing", repr(0.5 / r_by_dx))
    if dim == 3:
        # 1.5 time constants of the ball (tau = 0.167 s) suffice for the fit; the tutorial's
        # dt (tau/134: backward Euler lengthens tau by 0.37%) is kept.
        casekit.set_entry(case, "system/controlDict", "endTime", "0.25")
    casekit.run_allrun(case)
    T0 = number(case, "constant/thermophysicalProperties", "T0")
    h = number(case, "constant/thermophysicalProperties", "hConv")
    rhoC = number(case, "constant/thermophysicalProperties", "solid.C") * number(
        case, "constant/transportProperties", "solid.rho"
    )
    dirs = casekit.time_dirs(case)
    first = casekit.read(case, dirs[0])
    dx = casekit.field_data(first, "spacing")
    n = len(first.points)
    R = math.sqrt(n * dx**2 / math.pi) if dim == 2 else (3 * n * dx**3 / (4 * math.pi)) ** (1 / 3)
    tau = rhoC * R / (dim * h)
    t, theta = [], []
    Ti = float(np.mean(first.point_data["T"]))
    for d in dirs[1:]:
        mesh = casekit.read(case, d)
        t.append(casekit.field_data(mesh, "time"))
        theta.append((np.mean(mesh.point_data["T"]) - T0) / (Ti - T0))
    fit = -1.0 / np.polyfit(np.array(t), np.log(np.array(theta)), 1)[0]
    return fit, tau, case


def cleanup(case):
    shutil.rmtree(os.path.dirname(case), ignore_errors=True)
