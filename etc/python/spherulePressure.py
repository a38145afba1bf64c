"""The pressure of a drop at rest from the pressure gradient the solver applied (point field
gradP, CASES.md Output), integrated radially inwards from p = 0 outside the drop:
p(r_i) = -sum_{r_j > r_i} (gradP_j . e_r) V_j / S(r_j), S = 2 pi r (2D) or 4 pi r^2 (3D).
With `projection exact` the field p itself carries the null modes of the gradient operator
(SPEC.md 5 and 8), which move nothing; gradP is free of them."""
import math

import numpy as np


def radial_pressure(mesh, dim):
    """(r, p): distance from the centroid and the integrated pressure, per particle."""
    x = mesh.points[:, :dim] - mesh.points[:, :dim].mean(axis=0)
    r = np.linalg.norm(x, axis=1)
    gradient = np.asarray(mesh.point_data["gradP"])[:, :dim]
    volume = np.asarray(mesh.point_data["m"]).ravel() / np.asarray(mesh.point_data["rho"]).ravel()
    radial = (gradient * x).sum(axis=1) / np.maximum(r, 1e-300)
    shell = 2 * math.pi * r if dim == 2 else 4 * math.pi * r ** 2
    term = -radial * volume / np.maximum(shell, 1e-300)
    order = np.argsort(-r)                          # outermost first
    further_out = np.cumsum(term[order]) - term[order]
    pressure = np.empty_like(r)
    pressure[order] = further_out
    return r, pressure
