#!/usr/bin/python3
"""Spinning grain: angular velocity (L / I about the centroid) of the rigid core and of the
liquid ring, and the total angular momentum relative to t = 0 (exact: all 1);
writes spinningGrain.png."""
import os
import sys
import xml.etree.ElementTree as ET

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
sys.path.insert(0, os.path.join(os.environ.get("SPHERULE_ETC") or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "etc"), "python"))
import spheruleVtu  # noqa: E402  (meshio, without its raw-appended offset mix-up)
import numpy as np


def omega(x, u, m):
    c = (m[:, None] * x).sum(axis=0) / m.sum()
    d = x - c
    return (m * (d[:, 0] * u[:, 1] - d[:, 1] * u[:, 0])).sum() / (m * (d ** 2).sum(axis=1)).sum()


case = os.path.dirname(os.path.abspath(__file__)) if len(sys.argv) < 2 else sys.argv[1]
pvd = os.path.join(case, os.path.basename(os.path.normpath(case)) + ".pvd")
t, core, ring, L = [], [], [], []
for d in sorted(ET.parse(pvd).getroot().iter("DataSet"), key=lambda e: float(e.get("timestep"))):
    mesh = spheruleVtu.read(os.path.join(case, d.get("file")))
    x, u = mesh.points[:, :2], mesh.point_data["U"][:, :2]
    m, phase = mesh.point_data["m"].ravel(), mesh.point_data["phase"].ravel()
    c = (m[:, None] * x).sum(axis=0) / m.sum()
    t.append(float(d.get("timestep")))
    core.append(omega(x[phase == 0], u[phase == 0], m[phase == 0]))
    ring.append(omega(x[phase == 1], u[phase == 1], m[phase == 1]))
    L.append((m * ((x[:, 0] - c[0]) * u[:, 1] - (x[:, 1] - c[1]) * u[:, 0])).sum())
L = np.array(L)
plt.plot(t, core, "o-", label="omega of the rigid core")
plt.plot(t, ring, "s--", label="omega of the liquid ring")
plt.plot(t, L / L[0], "k^:", label="angular momentum / initial")
plt.axhline(1, color="grey", lw=0.8)
plt.xlabel("t (R^2/nu)"); plt.ylabel("relative to initial"); plt.legend(); plt.grid(alpha=0.3)
plt.savefig(os.path.join(case, "spinningGrain.png"), dpi=120)
print("t = %g: omega core %.5f, ring %.5f, angular-momentum change %.2e" % (t[-1], core[-1], ring[-1], L[-1] / L[0] - 1))
