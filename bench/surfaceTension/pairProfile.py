#!/usr/bin/python3
"""What the pair-force profile does to a particle lattice and to the continuum it stands for
(SPEC.md section 8). No solver run; numbers only.

1. Lattice shear modulus (Cauchy-Born): the virial shear stress tau_xy = (n/2) sum_b F(r_b)
   x_b y_b / r_b of a square or hexagonal lattice (n = 1) under an affine shear x -> x + g y,
   G = d tau_xy / d g at g = 0, in units of sigma/H with sigma the calibration of the
   profile. A continuum (uniform density) has G = 0: every G here is discreteness.
2. Continuum check: a uniform-density drop with a sharp edge, 2D. The pressure balancing the
   body force n^2 int F, integrated from the edge in, fitted as a + b/R (Laplace: b = sigma),
   and the second variation of the pair energy 1/2 n^2 int int phi under an area-preserving
   n = 2 deformation (by the double boundary integral of G with lap G = phi) against the
   sharp-interface value sigma pi R (n^2 - 1).

Writes bench/surfaceTension/results/pairProfile.txt."""
import math
import os

import numpy as np

X = np.linspace(0.0, 1.0, 200001)  # quadrature grid on [0, 1] (numpy only: no scipy in the dependencies)


def cumulative_trapezoid(y, x):
    """int_x[0]^x y, trapezoidal, starting at 0."""
    return np.concatenate([[0.0], np.cumsum(0.5 * (y[1:] + y[:-1]) * np.diff(x))])

PROFILES = {
    "cosine": lambda x: np.cos(1.5 * np.pi * x),
    "taperedCosine": lambda x: np.cos(1.5 * np.pi * x) * (1 - x * x) ** 2,
}


def sigma_2d(f):
    """sigma / (s n^2 H^4) = -(1/3) int_0^1 f x^3 dx (Kirkwood-Buff)."""
    return -np.trapz(f(X) * X ** 3, X) / 3


def lattice(kind, N, shear):
    i, j = np.meshgrid(np.arange(-N, N + 1), np.arange(-N, N + 1))
    if kind == "hexagonal":
        c = 1 / math.sqrt(math.sqrt(3) / 2)  # n = 1
        x, y = (i + 0.5 * (j % 2)) * c, j * math.sqrt(3) / 2 * c
    else:
        x, y = i.astype(float), j.astype(float)
    x = (x + shear * y).ravel()
    y = np.asarray(y, dtype=float).ravel()
    r = np.hypot(x, y)
    keep = r > 0
    return x[keep], y[keep], r[keep]


def shear_modulus(f, H, kind):
    def stress(g):
        x, y, r = lattice(kind, int(H) + 6, g)
        F = np.where(r <= H, f(np.minimum(r / H, 1.0)), 0.0)
        return 0.5 * np.sum(F * x * y / r)
    g = 1e-5
    return (stress(g) - stress(-g)) / (2 * g) / (sigma_2d(f) * H ** 4 / H)


def laplace_fit(f, radii=(2.0, 3.0, 4.0, 6.0, 8.0, 12.0)):
    """(a per sigma/H, b per sigma) of the continuum inner pressure, H = 1."""
    rho = (np.arange(200) + 0.5) / 200
    th = (np.arange(720) + 0.5) / 720 * 2 * math.pi
    F = f(rho)
    p = []
    for R in radii:
        rs = np.linspace(max(0.0, R - 1), R, 401)
        rs = 0.5 * (rs[1:] + rs[:-1])
        total = 0.0
        for r in rs:
            inside = (r + rho[:, None] * np.cos(th)) ** 2 + (rho[:, None] * np.sin(th)) ** 2 < R * R
            fr = -np.sum(F[:, None] * rho[:, None] * np.cos(th) * inside) / 200 * (2 * math.pi / 720)
            total += fr * (min(R, 1.0) / 400)
        p.append(-total)
    R = np.array(radii)
    A = np.vstack([np.ones_like(R), 1 / R, 1 / R ** 2]).T
    a, b, _ = np.linalg.lstsq(A, np.array(p), rcond=None)[0]
    s = sigma_2d(f)
    return a / s, b / s


def mode_stiffness(f, R, n=2, M=3000, eps=0.02):
    """K / K_sharp of the n-mode, H = 1."""
    r = np.linspace(0, 1, 20001)
    F = f(r)
    phi = -cumulative_trapezoid(F[::-1], r[::-1])[::-1]  # phi(r) = int_r^1 F
    I = cumulative_trapezoid(phi * r, r)
    Gp = np.where(r > 0, I / np.maximum(r, 1e-300), 0)
    G = cumulative_trapezoid(Gp, r)

    def Gfun(d):
        return np.where(d <= 1, np.interp(d, r, G), G[-1] + I[-1] * np.log(np.maximum(d, 1e-300)))

    def energy(e):
        th = (np.arange(M) + 0.5) / M * 2 * math.pi
        rr = R * (1 + e * np.cos(n * th)) / math.sqrt(1 + e * e / 2)
        k = np.fft.fftfreq(M, d=1.0 / M)
        rp = np.real(np.fft.ifft(1j * k * np.fft.fft(rr)))
        x, y = rr * np.cos(th), rr * np.sin(th)
        tx, ty = rp * np.cos(th) - rr * np.sin(th), rp * np.sin(th) + rr * np.cos(th)
        d = np.hypot(x[:, None] - x[None, :], y[:, None] - y[None, :])
        nn = ty[:, None] * ty[None, :] + tx[:, None] * tx[None, :]
        return -0.5 * np.sum(Gfun(d) * nn) * (2 * math.pi / M) ** 2  # = 1/2 int int phi (lap G = phi)

    K = (energy(eps) + energy(-eps) - 2 * energy(0)) / eps ** 2
    return K / (sigma_2d(f) * math.pi * R * (n * n - 1))


def main():
    lines = []
    for name, f in PROFILES.items():
        lines.append("%s: sigma = %.6f s n^2 H^4 (2D)" % (name, sigma_2d(f)))
        for kind in ("square", "hexagonal"):
            values = " ".join("%g:%+.3f" % (H, shear_modulus(f, float(H), kind)) for H in (3, 4, 5, 6, 8, 10, 12))
            lines.append("  lattice shear modulus G/(sigma/H), %s, at H/dx: %s" % (kind, values))
        a, b = laplace_fit(f)
        lines.append("  continuum drop: p_in = %.3f sigma/H + %.4f sigma/R" % (a, b))
        lines.append("  continuum n = 2 stiffness / sharp: " +
                     " ".join("R/H %g: %.4f" % (R, mode_stiffness(f, R)) for R in (2.5, 10 / 3, 5, 10)))
        print("\n".join(lines[-5:]))
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results", "pairProfile.txt")
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with open(out, "w") as fh:
        fh.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
