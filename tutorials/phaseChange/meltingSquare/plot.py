"""Melting square: the melt front along the two mid-lines, measured from each face inward,
against the 1D two-phase Stefan solution of a slab (VALIDATION.md H2). Along a mid-line the
square melts as the slab does until the heat entering near the corners reaches it; the plot
marks when the corner's conduction disturbance there reaches 1% (erfc(d/(2 sqrt(alpha t))),
d the distance from the effective corner to the mid-line). Writes front.png; prints the
front at each written time and the energy bookkeeping of volumeIntegrate.
Run from the case directory with /usr/bin/python3 (meshio, numpy, matplotlib)."""
import math
import os
import re
import sys
import xml.etree.ElementTree as ET

import numpy as np


def entry(case, file, key):
    """A scalar entry (last word before ';', dimension set ignored) of a case dictionary."""
    text = open(os.path.join(case, file)).read()
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    if "." in key:
        block, key = key.split(".")
        text = re.search(block + r"\s*\{(.*?)\}", text, flags=re.S).group(1)
    m = re.search(r"(?:^|[\s;{])" + key + r"\s+([^;]*);", text)
    return float(m.group(1).split()[-1])


def stefan_lambda(st_l, st_s, ratio=1.0):
    """Root of St_l/(e^l^2 erf l) - St_s sqrt(r)/(e^(l^2/r) erfc(l/sqrt(r))) = l sqrt(pi),
    r = alpha_s/alpha_l (VALIDATION.md H2), by bisection."""
    def f(l):
        a = st_l / (math.exp(l * l) * math.erf(l))
        b = st_s * math.sqrt(ratio) / (math.exp(l * l / ratio) * math.erfc(l / math.sqrt(ratio))) if st_s > 0 else 0
        return a - b - l * math.sqrt(math.pi)
    lo, hi = 1e-9, 5.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if f(mid) > 0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


class Slab:
    """The 1D two-phase Stefan solution for the case's properties."""

    def __init__(self, case):
        p = lambda f, k: entry(case, "constant/" + f, k)
        self.Tm, self.L, self.Tw = p("thermophysicalProperties", "Tm"), p("thermophysicalProperties", "L"), \
            p("thermophysicalProperties", "T0")
        k_l, c_l = p("thermophysicalProperties", "liquid.k"), p("thermophysicalProperties", "liquid.C")
        k_s, c_s = p("thermophysicalProperties", "solid.k"), p("thermophysicalProperties", "solid.C")
        rho = p("transportProperties", "liquid.rho")
        self.dx = entry(case, "system/particleDict", "spacing")
        self.Ts0 = entry(case, "system/particleDict", "square.T")
        self.alpha_l = k_l / (rho * c_l)
        self.alpha_s = k_s / (rho * c_s)
        self.st_l = c_l * (self.Tw - self.Tm) / self.L
        self.st_s = c_s * (self.Tm - self.Ts0) / self.L
        self.lam = stefan_lambda(self.st_l, self.st_s, self.alpha_s / self.alpha_l)

    def front(self, t):
        return 2 * self.lam * math.sqrt(self.alpha_l * t)


def series(case):
    pvd = os.path.join(case, os.path.basename(os.path.abspath(case)) + ".pvd")
    root = ET.parse(pvd).getroot()
    return sorted((float(d.get("timestep")), os.path.join(case, d.get("file"))) for d in root.iter("DataSet"))


def crossing(xs, Ts, Tm):
    """Distance from the face where T first falls below Tm, interpolated between layers."""
    i = int(np.nonzero(Ts < Tm)[0][0])
    if i == 0:
        return xs[0]
    return xs[i - 1] + (Ts[i - 1] - Tm) / (Ts[i - 1] - Ts[i]) * (xs[i] - xs[i - 1])


def midline_fronts(points, T, dx, Tm):
    """Front from each of the four faces along the mid-lines (left, right, bottom, top). The
    mid-line is the middle row (odd N) or the mean of the two middle rows (even N); the face
    is the effective Dirichlet boundary one spacing outside the outermost centres (SPEC.md 3)."""
    fronts = []
    for along, across in ((0, 1), (1, 0)):
        centre = 0.5 * (points[:, across].min() + points[:, across].max())
        row = np.abs(points[:, across] - centre) <= 0.5 * dx + 1e-9 * dx
        index = np.rint(points[row, along] / dx - 0.5).astype(int)
        keys = np.unique(index)
        x = np.array([points[row, along][index == k].mean() for k in keys])
        t = np.array([T[row][index == k].mean() for k in keys])
        low, high = x[0] - dx, x[-1] + dx
        fronts.append(crossing(x - low, t, Tm))
        fronts.append(crossing((high - x)[::-1], t[::-1], Tm))
    return np.array(fronts), high - low


def measure(case):
    """(t, mean front, spread of the four fronts, slab front) at each written time t > 0."""
    sys.path.insert(0, os.path.join(os.environ.get("SPHERULE_ETC") or os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "etc"), "python"))
    import spheruleVtu  # noqa: E402  (meshio, without its raw-appended offset mix-up)
    slab = Slab(case)
    rows, side = [], None
    for t, f in series(case):
        if t <= 0:
            continue
        mesh = spheruleVtu.read(f)
        fronts, side = midline_fronts(mesh.points, mesh.point_data["T"], slab.dx, slab.Tm)
        rows.append((t, fronts.mean(), fronts.max() - fronts.min(), slab.front(t)))
    return slab, np.array(rows), side


def integrals(case):
    """Columns of the volumeIntegrate output, or None when it is absent."""
    path = os.path.join(case, "postProcessing", "integrals", "0", "integrals.dat")
    if not os.path.exists(path):
        return None
    sys.path.insert(0, os.path.join(os.environ.get("SPHERULE_ETC") or os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "etc"), "python"))
    import spheruleDat  # noqa: E402
    return spheruleDat.read_dat(path)


def main(case="."):
    slab, rows, side = measure(case)
    # Corner disturbance at the mid-line: erfc(d / (2 sqrt(alpha t))) = 1%, d = half the
    # effective side (conduction estimate; the front lags the heat, so it is felt later).
    d = 0.5 * side
    t_corner = (d / (2 * 1.8213863677)) ** 2 / slab.alpha_l
    print("lambda %.6f (St_l %.4g, St_s %.4g); effective side %.4g m; corner disturbance 1%% at the mid-line "
          "from t = %.4g s" % (slab.lam, slab.st_l, slab.st_s, side, t_corner))
    print("%10s %10s %10s %10s %9s" % ("t", "front", "slab", "spread", "dev %"))
    for t, s, spread, exact in rows:
        print("%10.5g %10.5f %10.5f %10.2e %9.3f" % (t, s, exact, spread, 100 * (s - exact) / exact))
    dat = integrals(case)
    if dat is not None:
        # Energy bookkeeping: sensible + latent energy gained = heat in through the surface.
        gained = dat["thermalEnergy"] - dat["thermalEnergy"][0] + dat["latentEnergy"] - dat["latentEnergy"][0]
        heat = dat["surfaceHeat"] - dat["surfaceHeat"][0]
        print("volumeIntegrate at t = %.5g s: latent energy %.6g J, liquid fraction %.4f, surface heat %.6g J; "
              "energy gained - surface heat = %.2e of the surface heat"
              % (dat["Time"][-1], dat["latentEnergy"][-1], dat["liquidFraction"][-1], dat["surfaceHeat"][-1],
                 (gained[-1] - heat[-1]) / heat[-1]))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, dev) = plt.subplots(1, 2, figsize=(10, 3.8))
    tt = np.linspace(0, rows[-1, 0], 200)
    ax.plot(tt, [slab.front(v) for v in tt], "k-", label="1D slab, two-phase Stefan")
    ax.plot(rows[:, 0], rows[:, 1], "o", label="square, mid-line (mean of 4 faces)")
    dev.plot(rows[:, 0], 100 * (rows[:, 1] - rows[:, 3]) / rows[:, 3], "o-")
    dev.axhline(0, color="k", lw=0.8)
    for a in (ax, dev):
        a.axvline(t_corner, color="0.6", ls="--", label="corner heat reaches mid-line (1%)")
        a.set_xlabel("t (s)")
    ax.set_ylabel("front from the face (m)")
    dev.set_ylabel("square - slab (% of slab)")
    ax.set_title("meltingSquare: lambda %.4f, dx %.3g m" % (slab.lam, slab.dx), fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(case, "front.png"), dpi=120)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
