#!/usr/bin/python3
"""Viscous relaxation (VALIDATION.md S3): ln(a_1/a_2 - 1) of the shape function object
(second-moment aspect ratio; its departure from 1 is linear in the n = 2 amplitude) against
t, the fitted decay rate gamma against sigma/(mu R) (Stokes limit, n = 2, derived), R the
volume-equivalent radius; writes viscousRelaxation.png."""
import math
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
sys.path.insert(0, os.path.join(os.environ.get("SPHERULE_ETC") or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "etc"), "python"))
from spheruleDat import read_dat  # noqa: E402

case = os.path.dirname(os.path.abspath(__file__)) if len(sys.argv) < 2 else sys.argv[1]


def decay(case):
    """(t, deformation, gamma_fit, gamma_reference, window) of a finished case."""
    log = open(os.path.join(case, "log.spherule")).read()
    sigma = float(re.search(r"\n    sigma\s+=?\s*([0-9.eE+-]+) N/m", log).group(1))
    mu = float(re.search(r"liquid\.mu\s+=?\s*([0-9.eE+-]+)", log).group(1)) if re.search(
        r"liquid\.mu\s+=?\s*([0-9.eE+-]+)", log) else None
    if mu is None:
        Oh = float(re.search(r"Oh at h\s+=\s*([0-9.eE+-]+)", log).group(1))
        rho = 1.0
        h = float(re.search(r"\n  h\s+=\s*([0-9.eE+-]+) m", log).group(1))
        mu = Oh * math.sqrt(rho * sigma * h)
    dx = float(re.search(r"spacing \(dx\)\s+([0-9.eE+-]+)", log).group(1))
    n = int(re.search(r"particles\s+=\s*([0-9]+)", log).group(1))
    R = math.sqrt(n * dx * dx / math.pi)
    shape = read_dat(os.path.join(case, "postProcessing", "shape", "0", "shape.dat"))
    t = shape["Time"]
    deformation = shape["aspectRatio"] - 1
    # Fit over the part after the start-up (the first tenth of the run: the stadium's higher
    # modes decay 2x and more faster than n = 2).
    window = t >= 0.1 * t[-1]
    slope = np.polyfit(t[window], np.log(deformation[window]), 1)[0]
    return t, deformation, -slope, sigma / (mu * R), window


if __name__ == "__main__":
    t, deformation, gamma, reference, window = decay(case)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.semilogy(t, deformation, "-", label="Spherule: a_1/a_2 - 1")
    ax.semilogy(t, deformation[window][0] * np.exp(-reference * (t - t[window][0])), "k--",
                label="exp(-sigma t/(mu R)) (Stokes, n = 2)")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("a_1/a_2 - 1")
    ax.set_title("gamma %.4g vs sigma/(mu R) %.4g (ratio %.3f)" % (gamma, reference, gamma / reference))
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(case, "viscousRelaxation.png"), dpi=100)
    print("decay rate gamma %.5g 1/s, sigma/(mu R) %.5g 1/s (requested sigma): ratio %.4f"
          % (gamma, reference, gamma / reference))
