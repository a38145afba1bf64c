#!/usr/bin/python3
"""Spherical droplet at rest: pressure against distance from the centroid at the last written
time (integrated from the applied gradient gradP), with the reference dp = c sigma/H + 2 sigma/R in 3D (c sigma/H + sigma/R in 2D), the
cohesion offset of the pairwise force (c from the log: 8.04 in 3D and 7.06 in 2D for the
tapered profile, 7.06 and 6.38 for the cosine) plus the Laplace pressure (SPEC.md section 8);
writes sphericalDroplet.png. R is the volume-equivalent radius of the particles."""
import math
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
sys.path.insert(0, os.path.join(os.environ.get("SPHERULE_ETC") or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "etc"), "python"))
import spheruleVtu  # noqa: E402  (meshio, without its raw-appended offset mix-up)
import spherulePressure  # noqa: E402  (the pressure integrated from gradP)
import numpy as np

case = os.path.dirname(os.path.abspath(__file__)) if len(sys.argv) < 2 else sys.argv[1]
log = open(os.path.join(case, "log.spherule")).read()
sigma = float(re.search(r"\n    sigma\s+=?\s*([0-9.eE+-]+) N/m", log).group(1))
H = float(re.search(r"cutoff \(H\)\s+=?\s*([0-9.eE+-]+) m", log).group(1))
dx = float(re.search(r"spacing \(dx\)\s+([0-9.eE+-]+)", log).group(1))
dim = int(re.search(r"\n  dimension\s+([23])", log).group(1))

times = spheruleVtu.time_dirs(case)
mesh = spheruleVtu.read(os.path.join(case, times[-1][1], "particles.vtu"))
n = len(mesh.points)
R = math.sqrt(n * dx ** 2 / math.pi) if dim == 2 else (3 * n * dx ** 3 / (4 * math.pi)) ** (1.0 / 3)
# The pressure the applied gradient builds inwards from p = 0 outside (the field p of the exact
# projection carries null modes of the gradient that move nothing: SPEC.md 5, 8).
r, p = spherulePressure.radial_pressure(mesh, dim)
# The offset per sigma/H of the case's pair-force profile, as the solver logs it.
offset = float(re.search(r"cohesion offset\s+=\s*\S+ Pa \(predicted ([0-9.eE+-]+) sigma/H", log).group(1)) * sigma / H
reference = offset + (1 if dim == 2 else 2) * sigma / R
inner = r < 0.5 * R
dp = float(p[inner].mean())

plt.plot(r / R, p, ".", ms=3, label="Spherule (from gradP), t = %s" % times[-1][1])
plt.axhline(reference, color="k", ls="--", label="offset + Laplace = %.4g Pa" % reference)
plt.axhline(offset, color="grey", ls=":", label="cohesion offset %.3g sigma/H" % (offset * H / sigma))
plt.axvline(0.5, color="grey", lw=0.5)
plt.xlabel("r / R"); plt.ylabel("p (Pa)"); plt.legend()
plt.title("%dD drop, R/dx = %.1f: inner-half mean %.4g Pa (%+.1f%%)" % (dim, R / dx, dp, 100 * (dp / reference - 1)))
plt.savefig(os.path.join(case, "sphericalDroplet.png"), dpi=100)
print("R = %.5g (R/dx %.2f); mean p of the inner half %.6g Pa, reference %.6g Pa (%+.2f%%)"
      % (R, R / dx, dp, reference, 100 * (dp / reference - 1)))
