"""VALIDATION.md S1: Laplace pressure and sigma calibration of the pairwise surface tension
(SPEC.md section 8). A circular (2D) / spherical (3D) drop at rest, no gravity, viscous
(implicit viscosity) so that it settles; the mean pressure over the inner half of the drop
(r < R/2 about the centroid) at the end time is fitted as dp = a + b/R over the drops
R/dx = 10, 15, 20, 30 (2D) or 6, 8, 10, 12 (3D) at one spacing, so that the cutoff H and the
pair strength s are the same for every drop. R is the volume-equivalent radius of the
particles (CASES.md). Thresholds: fit R^2 >= 0.99; measured sigma (b in 2D, b/2 in 3D) within
10% of the requested sigma; offset a within 15% of the predicted cohesion offset c sigma/H, c
of the case's pair-force profile as the solver logs it (tapered: 7.06 in 2D, 8.04 in 3D;
cosine: 6.38, 7.06). Reports the spurious-current capillary number max|u| mu/sigma.

The pressure at a particle inside is the radial integral of the pressure gradient the solver
applied (output field gradP) from outside the drop, where p = 0, inwards
(etc/python/spherulePressure.py). With the exact projection the field p itself carries the
null modes of the gradient operator (SPEC.md 5 and 8: they move nothing, and their inner-half
mean scatters by more than sigma/R); gradP is free of them. The inner-half mean of p is
printed beside it.

Usage: test_laplace.py DIM [END_TIME [PROJECTION]]   (tutorial surfaceTension/sphericalDroplet;
PROJECTION approximate replaces the tutorial's exact projection, gradient correction off, CG)."""
import math
import os
import re
import shutil
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import casekit  # noqa: E402
import spherulePressure  # noqa: E402  (etc/python, on the path through casekit)

RATIOS = {2: (10, 15, 20, 30), 3: (6, 8, 10, 12)}
LAPLACE = {2: 1.0, 3: 2.0}    # dp = a + LAPLACE sigma / R


def logged(case, pattern):
    """A number the solver printed in its resolved-settings block."""
    with open(os.path.join(case, "log.spherule")) as fh:
        m = re.search(pattern, fh.read())
    if not m:
        raise RuntimeError("%s not found in %s/log.spherule" % (pattern, case))
    return float(m.group(1))


def run_drop(dim, ratio, end_time, projection, root, sigma=None):
    """One drop R/dx = ratio; sigma (N/m) replaces the tutorial's. Returns its measures and the
    run's wall time (for the bench)."""
    case = casekit.copy_case("surfaceTension/sphericalDroplet", name="laplace%dD_%d" % (dim, ratio), root=root)
    if sigma is not None:
        casekit.set_entry(case, "constant/surfaceProperties", "sigma", "[1 0 -2 0 0 0 0] %.12g" % sigma)
    casekit.set_entry(case, "constant/physicsProperties", "dimension", dim)
    dx = casekit.get_number(case, "system/particleDict", "spacing")
    casekit.set_entry(case, "system/particleDict", "regions.drop.radius", "%.12g" % (ratio * dx))
    if end_time is not None:
        casekit.set_entry(case, "system/controlDict", "endTime", end_time)
    if projection is not None:
        casekit.set_entry(case, "constant/physicsProperties", "flow.projection", projection)
        if projection == "approximate":  # well-posed: an iterative solver will do
            casekit.set_entry(case, "constant/physicsProperties", "flow.gradientCorrection", "off")
            casekit.set_entry(case, "system/sphSolution", "p.solver", "CG")
    end = float(casekit.get_entry(case, "system/controlDict", "endTime"))
    casekit.set_entry(case, "system/controlDict", "writeInterval", end)
    started = time.time()
    casekit.run_allrun(case)
    wall = time.time() - started

    sigma = casekit.get_number(case, "constant/surfaceProperties", "sigma")
    mu = casekit.get_number(case, "constant/transportProperties", "liquid.mu")
    H = logged(case, r"cutoff \(H\)\s+=?\s*([0-9.eE+-]+) m")
    offset = logged(case, r"cohesion offset\s+=\s*\S+ Pa \(predicted ([0-9.eE+-]+) sigma/H")
    times = casekit.time_dirs(case)
    first, last = casekit.read(case, times[0]), casekit.read(case, times[-1])
    if abs(casekit.field_data(last, "time") - end) > 1e-9 * end:
        raise RuntimeError("%s: the last written time %s is not the end time %g" % (case, times[-1], end))
    n = len(first.points)
    R = math.sqrt(n * dx ** 2 / math.pi) if dim == 2 else (3 * n * dx ** 3 / (4 * math.pi)) ** (1.0 / 3)
    r, integrated = spherulePressure.radial_pressure(last, dim)
    p = np.asarray(last.point_data["p"]).ravel()
    U = np.asarray(last.point_data["U"])[:, :dim]
    inner = r < 0.5 * R
    return dict(R=R, dp=float(integrated[inner].mean()), p=float(p[inner].mean()),
                inner=int(inner.sum()), n=n,
                ca=float(np.linalg.norm(U, axis=1).max() * mu / sigma), sigma=sigma, H=H, dx=dx, offset=offset, wall=wall)


def fit(drops):
    """(a, b, R^2) of the least-squares fit dp = a + b/R over the drops."""
    inv = np.array([1.0 / d["R"] for d in drops])
    dp = np.array([d["dp"] for d in drops])
    A = np.vstack([np.ones_like(inv), inv]).T
    (a, b), *_ = np.linalg.lstsq(A, dp, rcond=None)
    r2 = 1 - ((dp - A @ [a, b]) ** 2).sum() / ((dp - dp.mean()) ** 2).sum()
    return a, b, r2


def main():
    dim = int(sys.argv[1])
    end_time = sys.argv[2] if len(sys.argv) > 2 else None
    projection = sys.argv[3] if len(sys.argv) > 3 else None
    root = tempfile.mkdtemp(prefix="spherule_laplace_")
    drops = []
    for ratio in RATIOS[dim]:
        d = run_drop(dim, ratio, end_time, projection, root)
        drops.append(d)
        print("R/dx %2d: N %6d  R %.5g  inner %5d  dp %.6g (field p there: %.6g)  Ca (max|u| mu/sigma) %.3g"
              % (ratio, d["n"], d["R"], d["inner"], d["dp"], d["p"], d["ca"]))
    sigma, H = drops[0]["sigma"], drops[0]["H"]
    a, b, r2 = fit(drops)
    measured = b / LAPLACE[dim]
    predicted = drops[0]["offset"] * sigma / H
    ca = max(d["ca"] for d in drops)
    sigma_error = measured / sigma - 1
    offset_error = a / predicted - 1
    print("fit dp = a + b/R: a %.6g  b %.6g  R^2 %.6f" % (a, b, r2))
    print("sigma measured %.6g requested %.6g: error %+.2f%% (threshold 10%%)" % (measured, sigma, 100 * sigma_error))
    print("offset a %.6g predicted %.4g sigma/H = %.6g: error %+.2f%% (threshold 15%%)"
          % (a, drops[0]["offset"], predicted, 100 * offset_error))
    print("spurious currents: max|u| mu/sigma = %.3g" % ca)
    if os.environ.get("SPHERULE_KEEP_CASES") is None:
        shutil.rmtree(root, ignore_errors=True)
    ok = r2 >= 0.99 and abs(sigma_error) <= 0.10 and abs(offset_error) <= 0.15
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
