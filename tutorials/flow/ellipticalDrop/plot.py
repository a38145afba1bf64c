#!/usr/bin/python3
"""Elliptical drop: semi-axes from second moments (normalised by t = 0) against the
analytical solution of Monaghan (1994); writes ellipticalDrop.png."""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
sys.path.insert(0, os.path.join(os.environ.get("SPHERULE_ETC") or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "etc"), "python"))
import spheruleVtu  # noqa: E402  (meshio, without its raw-appended offset mix-up)
import numpy as np

case = os.path.dirname(os.path.abspath(__file__)) if len(sys.argv) < 2 else sys.argv[1]


def exact(t_end, steps=20000):
    """dA/dt = A^2 (a^4 - 1)/(a^4 + 1), da/dt = -a A, A(0) = 100, a(0) = 1 (RK4)."""
    def f(y):
        A, a = y
        return np.array([A * A * (a ** 4 - 1) / (a ** 4 + 1), -a * A])
    y = np.array([100.0, 1.0])
    h = t_end / steps
    ts, as_ = [0.0], [1.0]
    for i in range(steps):
        k1 = f(y); k2 = f(y + h / 2 * k1); k3 = f(y + h / 2 * k2); k4 = f(y + h * k3)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        ts.append((i + 1) * h); as_.append(y[1])
    return np.array(ts), np.array(as_)


def semi_axes(points):
    c = points - points.mean(axis=0)
    return 2 * np.sqrt((c[:, 0] ** 2).mean()), 2 * np.sqrt((c[:, 1] ** 2).mean())


times = spheruleVtu.time_dirs(case)
t, ax, ay = [], [], []
for value, name in times:
    ex, ey = semi_axes(spheruleVtu.read(os.path.join(case, name, "particles.vtu")).points[:, :2])
    t.append(value); ax.append(ex); ay.append(ey)
t = np.array(t); ax = np.array(ax) / ax[0]; ay = np.array(ay) / ay[0]
te, ae = exact(max(t[-1], 0.0076))
plt.plot(te * 1e3, ae, "k-", label="exact a")
plt.plot(te * 1e3, 1 / ae, "k--", label="exact 1/a")
plt.plot(t * 1e3, ax, "o", label="Spherule a (x)")
plt.plot(t * 1e3, ay, "s", label="Spherule 1/a (y)")
plt.xlabel("t (ms)"); plt.ylabel("semi-axis / R"); plt.legend(); plt.grid(alpha=0.3)
plt.title("Elliptical drop: final 1/a error %.2f%%" % (100 * (ay[-1] / (1 / np.interp(t[-1], te, ae)) - 1)))
plt.savefig(os.path.join(case, "ellipticalDrop.png"), dpi=120)
print("t", t[-1], "a", ax[-1], "1/a", ay[-1], "exact 1/a", 1 / np.interp(t[-1], te, ae))
