"""Centre temperature of the disc (2D) / ball (3D) against the lumped solution of
VALIDATION.md H3: T - T0 = (T_i - T0) exp(-t/tau), tau = rho C R/(2 hConv) in 2D and
rho C R/(3 hConv) in 3D, R the volume-equivalent radius of the particles (CASES.md).
Prints tau fitted to the mean temperature; writes centreTemperature.png.
Run from the case directory with /usr/bin/python3 (meshio, numpy, matplotlib)."""
import math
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
    out = subprocess.run(["spheruleDict", file, "-entry", key], capture_output=True, text=True, check=True)
    return out.stdout.split()[-1]


def series(case):
    pvd = os.path.join(case, os.path.basename(os.path.abspath(case)) + ".pvd")
    root = ET.parse(pvd).getroot()
    return sorted((float(d.get("timestep")), d.get("file")) for d in root.iter("DataSet"))


def main():
    T0 = float(entry("constant/thermophysicalProperties", "T0"))
    h = float(entry("constant/thermophysicalProperties", "hConv"))
    C = float(entry("constant/thermophysicalProperties", "solid.C"))
    rho = float(entry("constant/transportProperties", "solid.rho"))
    steps = series(".")
    first = spheruleVtu.read(steps[0][1])
    dx = float(np.ravel(first.field_data["spacing"])[0])
    dim = int(round(float(np.ravel(first.field_data["dimension"])[0])))
    n = len(first.points)
    if dim == 2:
        R = math.sqrt(n * dx**2 / math.pi)
    else:
        R = (3 * n * dx**3 / (4 * math.pi)) ** (1 / 3)
    tau = rho * C * R / (dim * h)
    x = first.points[:, :dim]
    centre = np.argmin(np.linalg.norm(x - x.mean(axis=0), axis=1))
    Ti = float(first.point_data["T"][centre])

    t, centreTheta, meanTheta = [], [], []
    for time, file in steps:
        mesh = spheruleVtu.read(file)
        T = mesh.point_data["T"]
        t.append(time)
        centreTheta.append((T[centre] - T0) / (Ti - T0))
        meanTheta.append((T.mean() - T0) / (Ti - T0))
    t = np.array(t)
    meanTheta = np.array(meanTheta)
    fit = -1.0 / np.polyfit(t[1:], np.log(meanTheta[1:]), 1)[0]
    print("R/dx %.4g  R %.6g  tau exact %.6g  tau fitted %.6g  error %+.3f%%" % (R / dx, R, tau, fit, 100 * (fit / tau - 1)))

    tf = np.linspace(0, t[-1], 200)
    plt.figure(figsize=(6, 4))
    plt.plot(tf, np.exp(-tf / tau), "k-", label="lumped: exp(-t/tau), tau = %.4g s" % tau)
    plt.plot(t, centreTheta, "o", label="Spherule centre, R/dx = %.3g" % (R / dx))
    plt.xlabel("t (s)")
    plt.ylabel("(T - T0)/(T_i - T0)")
    plt.title("Robin cooling, %dD (fitted tau %.4g s, %+.2f%%)" % (dim, fit, 100 * (fit / tau - 1)))
    plt.legend()
    plt.grid(alpha=0.3)
    plt.tight_layout()
    plt.savefig("centreTemperature.png", dpi=120)
    print("Wrote centreTemperature.png")


if __name__ == "__main__":
    main()
