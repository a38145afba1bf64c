#!/usr/bin/python3
"""Oscillating disc, mode n = 2 (VALIDATION.md S2): the signed second-moment difference
D = (Mxx - Myy)/(Mxx + Myy) of the written particle positions (about the centroid; D = 2 e/R
for r = R + e cos(2 theta), to first order) against t, the least-squares fit of a damped
sine D = exp(-gamma t) (a cos(omega t) + b sin(omega t)) + c, and the linear theory: omega^2
= n (n^2 - 1) sigma/(rho R^3) = 6 sigma/(rho R^3), gamma = 2 n (n - 1) nu/R^2 = 4 nu/R^2,
requested sigma, R the volume-equivalent radius. The signed difference comes from the
particles, not from the shape function object: its aspect ratio a_1/a_2 >= 1 folds the sign
away each half period. Writes oscillatingDroplet.png."""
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


def deformation(case):
    """(t, D) of the written times of a finished case."""
    t, D = [], []
    for value, name in spheruleVtu.time_dirs(case):
        mesh = spheruleVtu.read(os.path.join(case, name, "particles.vtu"))
        x = mesh.points[:, :2] - mesh.points[:, :2].mean(axis=0)  # equal volumes: plain means
        mxx, myy = np.mean(x[:, 0] ** 2), np.mean(x[:, 1] ** 2)
        t.append(value)
        D.append((mxx - myy) / (mxx + myy))
    return np.array(t), np.array(D)


def fit_damped_sine(t, D):
    """Least squares over (omega, gamma) of the residual with (a, b, c) solved linearly
    (variable projection); a grid search refined by zooming. Returns (omega, gamma, a, b, c)."""
    def solve(omega, gamma):
        e = np.exp(-gamma * t)
        A = np.column_stack([e * np.cos(omega * t), e * np.sin(omega * t), np.ones_like(t)])
        coef, *_ = np.linalg.lstsq(A, D, rcond=None)
        return float(np.sum((A @ coef - D) ** 2)), coef

    # Start: the spacing of the zero crossings gives omega, the search covers +-50% of it.
    crossings = t[:-1][np.sign(D[:-1]) != np.sign(D[1:])]
    omega0 = math.pi / np.mean(np.diff(crossings)) if len(crossings) > 1 else 2 * math.pi / (t[-1] - t[0])
    omegas, gammas = np.linspace(0.5 * omega0, 1.5 * omega0, 41), np.linspace(-0.5, 2.0, 41)
    for _ in range(8):
        cost = np.array([[solve(w, g)[0] for g in gammas] for w in omegas])
        i, j = np.unravel_index(np.argmin(cost), cost.shape)
        w, g = omegas[i], gammas[j]
        dw, dg = 2 * (omegas[1] - omegas[0]), 2 * (gammas[1] - gammas[0])
        omegas, gammas = np.linspace(w - dw, w + dw, 21), np.linspace(g - dg, g + dg, 21)
    coef = solve(w, g)[1]
    return w, g, coef[0], coef[1], coef[2]


def oscillation(case):
    """Measured and linear-theory oscillation of a finished case: a dict with t, D, the fit
    (omega, gamma, a, b, c), R, sigma, rho, nu and the references omega_ref, gamma_ref."""
    log = open(os.path.join(case, "log.spherule")).read()
    sigma = float(re.search(r"\n    sigma\s+=?\s*([0-9.eE+-]+) N/m", log).group(1))
    dx = float(re.search(r"spacing \(dx\)\s+([0-9.eE+-]+)", log).group(1))
    n = int(re.search(r"particles\s+=\s*([0-9]+)", log).group(1))
    mu = float(re.search(r"\n    liquid\s+mu\s+([0-9.eE+-]+) Pa s", log).group(1))
    # The log does not print rho: the liquid entry of the case's transportProperties.
    transport = open(os.path.join(case, "constant", "transportProperties")).read()
    rho = float(re.search(r"liquid\s*\{[^}]*?rho\s+(?:\[[^]]*\]\s*)?([0-9.eE+-]+)", transport).group(1))
    R = math.sqrt(n * dx * dx / math.pi)
    t, D = deformation(case)
    omega, gamma, a, b, c = fit_damped_sine(t, D)
    return dict(t=t, D=D, omega=omega, gamma=gamma, a=a, b=b, c=c, R=R, sigma=sigma, rho=rho, nu=mu / rho,
                omega_ref=math.sqrt(6 * sigma / (rho * R ** 3)), gamma_ref=4 * mu / (rho * R ** 2))


if __name__ == "__main__":
    r = oscillation(case)
    t, D = r["t"], r["D"]
    fine = np.linspace(t[0], t[-1], 400)
    fitted = np.exp(-r["gamma"] * fine) * (r["a"] * np.cos(r["omega"] * fine) + r["b"] * np.sin(r["omega"] * fine)) + r["c"]
    # Linear theory with the measured initial rate: D = 2 e/R, de/dt(0) = U0 (the start-up flow).
    slope0 = r["b"] * r["omega"] - r["a"] * r["gamma"]
    theory = slope0 / r["omega_ref"] * np.exp(-r["gamma_ref"] * fine) * np.sin(r["omega_ref"] * fine)
    period, period_ref = 2 * math.pi / r["omega"], 2 * math.pi / r["omega_ref"]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(t, D, "o", ms=3, label="Spherule: (Mxx - Myy)/(Mxx + Myy)")
    ax.plot(fine, fitted, "-", label="fit: T %.4g s, gamma %.4g 1/s" % (period, r["gamma"]))
    ax.plot(fine, theory, "k--", label="linear theory: T %.4g s, gamma %.4g 1/s" % (period_ref, r["gamma_ref"]))
    # The shape function object's aspect ratio: a_1/a_2 - 1 = |D| to first order.
    shape = os.path.join(case, "postProcessing", "shape", "0", "shape.dat")
    if os.path.isfile(shape):
        rows = np.loadtxt(shape, comments="#", ndmin=2)
        header = open(shape).readline()[1:].split()
        ax.plot(rows[:, [c.lower() for c in header].index("time")], rows[:, header.index("aspectRatio")] - 1,
                ":", color="grey", label="shape: a_1/a_2 - 1 (= |D|)")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("D")
    ax.set_title("n = 2 oscillation: period %+.1f%%, damping %+.1f%%"
                 % (100 * (period / period_ref - 1), 100 * (r["gamma"] / r["gamma_ref"] - 1)))
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(case, "oscillatingDroplet.png"), dpi=100)
    print("period %.5g s, 2 pi sqrt(rho R^3/(6 sigma)) %.5g s (requested sigma, R %.4f): ratio %.4f"
          % (period, period_ref, r["R"], period / period_ref))
    print("damping %.5g 1/s, 4 nu/R^2 %.5g 1/s: ratio %.4f" % (r["gamma"], r["gamma_ref"], r["gamma"] / r["gamma_ref"]))
