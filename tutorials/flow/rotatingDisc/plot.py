#!/usr/bin/python3
"""Rotating disc: angular momentum and kinetic energy relative to t = 0 (exact: constant);
writes rotatingDisc.png."""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
sys.path.insert(0, os.path.join(os.environ.get("SPHERULE_ETC") or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "etc"), "python"))
from spheruleDat import read_dat as read  # noqa: E402


case = os.path.dirname(os.path.abspath(__file__)) if len(sys.argv) < 2 else sys.argv[1]
d = read(os.path.join(case, "postProcessing/integrals/0/integrals.dat"))
e = read(os.path.join(case, "postProcessing/energy/0/energy.dat"))
L = d["angularMomentum_z"]
plt.plot(d["Time"], L / L[0], label="angular momentum / initial")
plt.plot(e["Time"], e["kineticEnergy"] / e["kineticEnergy"][0], label="kinetic energy / initial")
plt.axhline(1, color="k", ls="--", label="exact")
plt.xlabel("t (R^2/nu)"); plt.legend(); plt.grid(alpha=0.3)
plt.savefig(os.path.join(case, "rotatingDisc.png"), dpi=120)
print("angular-momentum change %.3f%% at t = %g" % (100 * (L[-1] / L[0] - 1), d["Time"][-1]))
