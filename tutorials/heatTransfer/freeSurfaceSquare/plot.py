"""Centre temperature of the block against the exact series solution (VALIDATION.md H1):
theta = (T - T0)/(T_i - T0), the product of theta_1(x) over the axes, with the Dirichlet
boundary one spacing outside the outermost particle centres (L_eff = N dx + dx, SPEC.md 3).
Writes centreTemperature.png and prints the relative L2 error of theta at each written time.
Run from the case directory with /usr/bin/python3 (meshio, numpy, matplotlib)."""
import os
import sys
import subprocess
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
sys.path.insert(0, os.path.join(os.environ.get("SPHERULE_ETC") or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "etc"), "python"))
import spheruleVtu  # noqa: E402  (meshio, without its raw-appended offset mix-up)
import numpy as np


def entry(file, key):
    """Last token of an entry, via spheruleDict (a dimensioned value keeps its set)."""
    out = subprocess.run(["spheruleDict", file, "-entry", key], capture_output=True, text=True, check=True)
    return out.stdout.split()[-1]


def theta1(x, length, fo, terms=400):
    """Exact 1D slab solution, unit initial value, zero at x = 0 and x = length."""
    m = 2 * np.arange(terms)[:, None] + 1
    return np.sum(4 / (m * np.pi) * np.sin(m * np.pi * x[None, :] / length) * np.exp(-(m**2) * np.pi**2 * fo), axis=0)


def series(case):
    pvd = os.path.join(case, os.path.basename(os.path.abspath(case)) + ".pvd")
    root = ET.parse(pvd).getroot()
    return sorted((float(d.get("timestep")), d.get("file")) for d in root.iter("DataSet"))


def main():
    case = "."
    T0 = float(entry("constant/thermophysicalProperties", "T0"))
    k = float(entry("constant/thermophysicalProperties", "solid.k"))
    C = float(entry("constant/thermophysicalProperties", "solid.C"))
    rho = float(entry("constant/transportProperties", "solid.rho"))
    alpha = k / (rho * C)
    steps = series(case)
    first = spheruleVtu.read(steps[0][1])
    dx = float(np.ravel(first.field_data["spacing"])[0])
    dim = int(round(float(np.ravel(first.field_data["dimension"])[0])))
    x0 = first.points[:, :dim]
    origin = dx * np.round(x0.min(axis=0) / dx - 0.5)  # the block's lower faces
    n = np.round((x0.max(axis=0) - x0.min(axis=0)) / dx).astype(int) + 1
    length = n * dx + dx  # L_eff per axis
    Ti = float(np.max(first.point_data["T"]))
    # Reference coordinates: the first particle centre sits one dx from the boundary.
    xi = x0 - origin + 0.5 * dx
    centre = 0.5 * length
    central = np.all(np.abs(xi - centre) < 0.75 * dx, axis=1)  # the 2^d particles around the centre

    times, fo, computed, exact = [], [], [], []
    print("%10s %8s %10s %10s %10s" % ("time", "Fo", "theta_c", "exact_c", "relL2"))
    for t, file in steps:
        mesh = spheruleVtu.read(file)
        theta = (mesh.point_data["T"] - T0) / (Ti - T0)
        f = alpha * t / length**2  # Fo per axis
        ref = np.ones(len(theta))
        if t > 0:
            for d in range(dim):
                ref *= theta1(xi[:, d], length[d], f[d])
        err = np.linalg.norm(theta - ref) / np.linalg.norm(ref)
        times.append(t)
        fo.append(f[0])
        computed.append(theta[central].mean())
        exact.append(ref[central].mean())
        print("%10.6g %8.4f %10.6f %10.6f %10.3e" % (t, f[0], computed[-1], exact[-1], err))

    # The exact curve on a fine time grid, at the central particles.
    tf = np.linspace(0, times[-1], 200)
    curve = []
    for t in tf:
        ref = np.ones(np.count_nonzero(central))
        if t > 0:
            for d in range(dim):
                ref *= theta1(xi[central, d], length[d], alpha * t / length[d] ** 2)
        curve.append(ref.mean())
    plt.figure(figsize=(6, 4))
    plt.plot(alpha * tf / length[0] ** 2, curve, "k-", label="exact series (L_eff = N dx + dx)")
    plt.plot(fo, computed, "o", label="Spherule, N = %d" % n[0])
    plt.xlabel("Fo = alpha t / L_eff^2")
    plt.ylabel("centre theta = (T - T0)/(T_i - T0)")
    plt.title("Free-surface heat conduction, %dD block" % dim)
    plt.legend()
    plt.grid(alpha=0.3)
    plt.tight_layout()
    plt.savefig("centreTemperature.png", dpi=120)
    print("Wrote centreTemperature.png")


if __name__ == "__main__":
    main()
