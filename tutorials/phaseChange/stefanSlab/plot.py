"""Stefan slab (VALIDATION.md H2): front position and liquid profile against the analytical
two-phase similarity solution; writes front.png. Also imported by the validation tests."""
import math
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np


def entry(case, file, key):
    """A scalar entry (last word before ';', dimension set ignored) of a case dictionary."""
    import re
    text = open(os.path.join(case, file)).read()
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    if "." in key:
        block, key = key.split(".")
        text = re.search(block + r"\s*\{(.*?)\}", text, flags=re.S).group(1)
    m = re.search(r"(?:^|[\s;{])" + key + r"\s+([^;]*);", text)
    return float(m.group(1).split()[-1])


def erf(x):
    return np.vectorize(math.erf)(x)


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


class Stefan:
    def __init__(self, case):
        p = lambda f, k: entry(case, f, k)
        self.Tm = p("constant/thermophysicalProperties", "Tm")
        self.L = p("constant/thermophysicalProperties", "L")
        self.dT = p("constant/thermophysicalProperties", "dT")
        self.Tw = p("constant/thermophysicalProperties", "T0")
        k_l, c_l = p("constant/thermophysicalProperties", "liquid.k"), p("constant/thermophysicalProperties", "liquid.C")
        k_s, c_s = p("constant/thermophysicalProperties", "solid.k"), p("constant/thermophysicalProperties", "solid.C")
        rho = p("constant/transportProperties", "liquid.rho")
        self.dx = p("system/particleDict", "spacing")
        self.Ts0 = p("system/particleDict", "slab.T")
        self.alpha_l = k_l / (rho * c_l)
        alpha_s = k_s / (rho * c_s)
        self.st_l = c_l * (self.Tw - self.Tm) / self.L
        self.st_s = c_s * (self.Tm - self.Ts0) / self.L
        self.lam = stefan_lambda(self.st_l, self.st_s, alpha_s / self.alpha_l)

    def front(self, t):
        return 2 * self.lam * math.sqrt(self.alpha_l * t)

    def theta(self, x, t):
        return 1 - erf(x / (2 * math.sqrt(self.alpha_l * t))) / math.erf(self.lam)


def series(case):
    pvd = os.path.join(case, os.path.basename(os.path.abspath(case)) + ".pvd")
    root = ET.parse(pvd).getroot()
    return sorted((float(d.get("timestep")), os.path.join(case, d.get("file"))) for d in root.iter("DataSet"))


def layers(points, T, dx):
    """Layer-averaged T along x: (layer centre x, mean T), sorted."""
    index = np.rint(points[:, 0] / dx - 0.5).astype(int)
    keys = np.unique(index)
    x = np.array([points[index == k, 0].mean() for k in keys])
    t = np.array([T[index == k].mean() for k in keys])
    return x, t


def measure(case, mesh, t, model):
    """Front position from each face (mean of the two), its relative error, and the liquid
    profile's relative L2 error of theta, both against the analytical solution."""
    x, T = layers(mesh.points, mesh.point_data["T"], model.dx)
    # The Dirichlet boundary sits one spacing outside the outermost centres (SPEC.md 3).
    left_face, right_face = x[0] - model.dx, x[-1] + model.dx
    fronts, errs_num, errs_den = [], 0.0, 0.0
    for xs, Ts in ((x - left_face, T), ((right_face - x)[::-1], T[::-1])):
        below = np.nonzero(Ts < model.Tm)[0]
        i = below[0]
        # Linear interpolation between the last liquid layer and the first solid one.
        s = xs[i - 1] + (Ts[i - 1] - model.Tm) / (Ts[i - 1] - Ts[i]) * (xs[i] - xs[i - 1]) if i > 0 else xs[0]
        fronts.append(s)
        exact_s = model.front(t)
        liquid = xs < exact_s
        theta = (Ts[liquid] - model.Tm) / (model.Tw - model.Tm)
        ref = model.theta(xs[liquid], t)
        errs_num += float(np.sum((theta - ref) ** 2))
        errs_den += float(np.sum(ref**2))
    s = 0.5 * (fronts[0] + fronts[1])
    exact = model.front(t)
    return s, abs(s - exact) / exact, math.sqrt(errs_num / errs_den) if errs_den > 0 else float("nan")


def main(case="."):
    sys.path.insert(0, os.path.join(os.environ.get("SPHERULE_ETC") or os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "etc"), "python"))
    import spheruleVtu  # noqa: E402  (meshio, without its raw-appended offset mix-up)
    model = Stefan(case)
    rows = []
    for t, f in series(case):
        if t <= 0:
            continue
        mesh = spheruleVtu.read(f)
        s, err, prof = measure(case, mesh, t, model)
        rows.append((t, s, model.front(t), err, prof))
    rows = np.array(rows)
    print("lambda %.6f (St_l %.4g, St_s %.4g); final front %.5f m, exact %.5f m, error %.3f%%, "
          "profile L2 %.3f%%, %d particles across the layer"
          % (model.lam, model.st_l, model.st_s, rows[-1, 1], rows[-1, 2], 100 * rows[-1, 3], 100 * rows[-1, 4],
             rows[-1, 2] / model.dx))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 3.5))
    tt = np.linspace(0, rows[-1, 0], 200)
    ax.plot(tt, [model.front(v) for v in tt], "k-", label="analytical 2 lambda sqrt(alpha t)")
    ax.plot(rows[:, 0], rows[:, 1], "o", label="Spherule")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("front position s (m)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(case, "front.png"), dpi=120)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
