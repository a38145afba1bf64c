#!/usr/bin/python3
"""Taylor-Green vortex: kinetic energy against exp(2bt), b = -8 pi^2 mu/(rho U L); writes taylorGreen.png."""
import os
import subprocess
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

case = os.path.dirname(os.path.abspath(__file__)) if len(sys.argv) < 2 else sys.argv[1]
mu = float(subprocess.run(["spheruleDict", "constant/transportProperties", "-entry", "liquid.mu"], cwd=case,
                          capture_output=True, text=True).stdout.split()[-1])
data = np.loadtxt(os.path.join(case, "postProcessing/energy/0/energy.dat"))
t, E = data[:, 0], data[:, 1]
b = -8 * np.pi ** 2 * mu  # rho = U = L = 1
rate = np.polyfit(t, np.log(E), 1)[0]
plt.semilogy(t, E, label="Spherule (rate %.4f)" % rate)
plt.semilogy(t, E[0] * np.exp(2 * b * t), "k--", label="exact exp(2bt) (rate %.4f)" % (2 * b))
plt.xlabel("t"); plt.ylabel("kinetic energy"); plt.legend(); plt.grid(alpha=0.3)
plt.savefig(os.path.join(case, "taylorGreen.png"), dpi=120)
print("decay rate", rate, "exact", 2 * b, "error %.2f%%" % (100 * (rate / (2 * b) - 1)))
