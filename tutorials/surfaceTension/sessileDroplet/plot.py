#!/usr/bin/python3
"""Sessile droplet: the contact angle of a 2D drop resting on a fixed wall against the
requested one, cos(theta) = 2 s_ls/s_ll - 1 (SPEC.md section 8). As VALIDATION.md S4 says, a
circle is fitted to the drop's free-surface particles more than H above the wall, and theta is
the angle between that circle and the wall line, measured through the liquid. Free-surface
particles are the liquid particles whose Shepard sum sum_b V_b W_ab (solid neighbours included)
is below 0.9, the gate of SPEC.md section 3. Both surfaces are taken 0.5 dx beyond the outermost
particle centres (CASES.md, particleDict): the wall line lies 0.5 dx above the top row of wall
particles, and the circle's radius is the fit through the surface particles' centres plus
0.5 dx. Writes sessileDroplet.png; prints the measured and the requested angle."""
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.environ.get("SPHERULE_ETC") or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "etc"), "python"))
import spheruleVtu  # noqa: E402  (meshio, without its raw-appended offset mix-up)
import numpy as np

SHEPARD_THRESHOLD = 0.9  # SPEC.md section 3


def quintic_2d(r, h):
    """The quintic spline in 2D, support 3 h (Morris 1997)."""
    q = r / h
    w = np.maximum(3 - q, 0) ** 5 - 6 * np.maximum(2 - q, 0) ** 5 + 15 * np.maximum(1 - q, 0) ** 5
    return 7 / (478 * math.pi * h * h) * w


def fit_circle(x, y):
    """Algebraic least-squares circle (Kasa 1976): x^2 + y^2 + D x + E y + F = 0."""
    A = np.column_stack([x, y, np.ones_like(x)])
    D, E, F = np.linalg.lstsq(A, -(x * x + y * y), rcond=None)[0]
    xc, yc = -D / 2, -E / 2
    return xc, yc, math.sqrt(xc * xc + yc * yc - F)


def contact_angle(case, name=None):
    """Returns a dict: requested and measured angle (degrees), the circle, the wall line and
    the particles, for the written time `name` (default the last)."""
    log = open(os.path.join(case, "log.spherule")).read()
    if not re.search(r"\n  kernel\s+=?\s*quintic", log):
        raise SystemExit("plot.py: the Shepard sum here is the quintic spline's; the case uses another kernel")
    requested = float(re.search(r"contactAngle\s+=?\s*([0-9.eE+-]+) degrees", log).group(1))
    H = float(re.search(r"cutoff \(H\)\s+=?\s*([0-9.eE+-]+) m", log).group(1))
    dx = float(re.search(r"spacing \(dx\)\s+([0-9.eE+-]+)", log).group(1))
    times = spheruleVtu.time_dirs(case)
    # The wall is what lies below y = 0 at t = 0 (particleDict); it is fixed, and the
    # particle order is kept, so the same indices are the wall at every time.
    first = spheruleVtu.read(os.path.join(case, times[0][1], "particles.vtu"))
    solid = first.points[:, 1] < 0
    time, name = times[-1] if name is None else next(t for t in times if t[1] == name)
    mesh = spheruleVtu.read(os.path.join(case, name, "particles.vtu"))
    pts = mesh.points[:, :2]
    volume = np.asarray(mesh.point_data["m"]).ravel() / np.asarray(mesh.point_data["rho"]).ravel()
    h = np.asarray(mesh.point_data["h"]).ravel()
    r = np.linalg.norm(pts[:, None, :] - pts[None, :, :], axis=2)
    shepard = (volume[None, :] * quintic_2d(r, h[:, None])).sum(axis=1)
    wall_y = pts[solid, 1].max() + 0.5 * dx
    liquid = ~solid
    surface = liquid & (shepard < SHEPARD_THRESHOLD) & (pts[:, 1] > wall_y + H)
    if surface.sum() < 5:
        raise SystemExit("plot.py: only %d free-surface particles more than H above the wall" % surface.sum())
    xc, yc, radius = fit_circle(pts[surface, 0], pts[surface, 1])
    radius += 0.5 * dx
    # Through the liquid, the circle meets the wall at theta with cos(theta) = (wall_y - yc)/R.
    measured = math.degrees(math.acos(max(-1.0, min(1.0, (wall_y - yc) / radius))))
    return dict(time=time, requested=requested, measured=measured, centre=(xc, yc), radius=radius,
                wall_y=wall_y, H=H, dx=dx, points=pts, solid=solid, surface=surface)


if __name__ == "__main__":
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    case = os.path.dirname(os.path.abspath(__file__)) if len(sys.argv) < 2 else sys.argv[1]
    c = contact_angle(case)
    pts, solid, surface = c["points"], c["solid"], c["surface"]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(pts[solid, 0], pts[solid, 1], "s", ms=3, color="grey", label="wall (fixed)")
    ax.plot(pts[~solid, 0], pts[~solid, 1], "o", ms=3, color="C0", label="liquid")
    ax.plot(pts[surface, 0], pts[surface, 1], "o", ms=4, color="C3", label="free surface, > H above the wall")
    phi = np.linspace(0, 2 * math.pi, 400)
    xc, yc = c["centre"]
    above = yc + c["radius"] * np.sin(phi) >= c["wall_y"]
    ax.plot((xc + c["radius"] * np.cos(phi))[above], (yc + c["radius"] * np.sin(phi))[above], "k-", label="fitted circle")
    ax.axhline(c["wall_y"], color="k", ls=":", lw=1, label="wall line")
    ax.axhline(c["wall_y"] + c["H"], color="grey", ls="--", lw=1, label="wall + H")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)"); ax.set_ylabel("y (m)")
    ax.set_title("t = %g s: contact angle %.1f deg, requested %.1f deg" % (c["time"], c["measured"], c["requested"]))
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(case, "sessileDroplet.png"), dpi=100)
    print("t = %g s: contact angle %.2f degrees, requested %.2f degrees (cos theta = 2 s_ls/s_ll - 1), "
          "circle centre (%.4f, %.4f) m, radius %.4f m, %d free-surface particles"
          % (c["time"], c["measured"], c["requested"], xc, yc, c["radius"], surface.sum()))
