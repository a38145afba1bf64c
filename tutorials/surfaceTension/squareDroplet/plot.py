#!/usr/bin/python3
"""Square droplet: the largest distance of a particle from the centroid over the
volume-equivalent radius R against time, which falls from sqrt(pi/2) = 1.25 (square) to
1 + dx/(2R) (disc) as the square rounds, and the final mean pressure of the inner half of the drop
against the reference dp = c sigma/H + sigma/R (cohesion offset plus Laplace pressure,
SPEC.md section 8; c of the case's pair-force profile, from the log); writes squareDroplet.png."""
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
import numpy as np

case = os.path.dirname(os.path.abspath(__file__)) if len(sys.argv) < 2 else sys.argv[1]
log = open(os.path.join(case, "log.spherule")).read()
sigma = float(re.search(r"\n    sigma\s+=?\s*([0-9.eE+-]+) N/m", log).group(1))
H = float(re.search(r"cutoff \(H\)\s+=?\s*([0-9.eE+-]+) m", log).group(1))
dx = float(re.search(r"spacing \(dx\)\s+([0-9.eE+-]+)", log).group(1))

times = spheruleVtu.time_dirs(case)
t, aspect = [], []
for value, name in times:
    mesh = spheruleVtu.read(os.path.join(case, name, "particles.vtu"))
    x = mesh.points[:, :2] - mesh.points[:, :2].mean(axis=0)
    R = math.sqrt(len(x) * dx * dx / math.pi)
    t.append(value)
    aspect.append(np.linalg.norm(x, axis=1).max() / R)
last = spheruleVtu.read(os.path.join(case, times[-1][1], "particles.vtu"))
x = last.points[:, :2] - last.points[:, :2].mean(axis=0)
R = math.sqrt(len(x) * dx * dx / math.pi)
inner = np.linalg.norm(x, axis=1) < 0.5 * R
dp = float(np.asarray(last.point_data["p"]).ravel()[inner].mean())
c = float(re.search(r"cohesion offset\s+=\s*\S+ Pa \(predicted ([0-9.eE+-]+) sigma/H", log).group(1))
reference = c * sigma / H + sigma / R

fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
left.plot(t, aspect, "o-", label="Spherule")
left.axhline(1 + 0.5 * dx / R, color="k", ls="--", label="disc (1 + dx/2R)")
left.axhline(math.sqrt(math.pi / 2), color="grey", ls=":", label="square (sqrt(pi/2))")
left.set_xlabel("t (s)"); left.set_ylabel("max |r - centroid| / R"); left.legend(); left.set_title("rounding")
right.bar(["Spherule", "%.3g sigma/H + sigma/R" % c], [dp, reference], color=["C0", "k"])
right.set_ylabel("mean p, inner half (Pa)")
right.set_title("pressure jump: %.4g vs %.4g (%+.1f%%)" % (dp, reference, 100 * (dp / reference - 1)))
fig.tight_layout()
fig.savefig(os.path.join(case, "squareDroplet.png"), dpi=100)
print("max |r - centroid| / R: %.4f at t = 0 (square sqrt(pi/2) = 1.2533) -> %.4f (disc 1 + dx/2R = %.4f)"
      % (aspect[0], aspect[-1], 1 + 0.5 * dx / R))
print("mean p of the inner half %.6g Pa, reference %.4g sigma/H + sigma/R = %.6g Pa (%+.2f%%)"
      % (dp, c, reference, 100 * (dp / reference - 1)))
