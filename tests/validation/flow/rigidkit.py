"""Measures of rigid solid bodies from the particle output (VALIDATION.md F5, SPEC.md 7)."""
import numpy as np

import casekit


def state(case, time_name, dim):
    """Particles of one written time sorted by id: positions, velocities, masses, phases."""
    mesh = casekit.read(case, time_name)
    order = np.argsort(np.asarray(mesh.point_data["id"]).ravel())
    x = np.asarray(mesh.points)[order, :dim]
    u = np.asarray(mesh.point_data["U"])[order, :dim]
    m = np.asarray(mesh.point_data["m"]).ravel()[order]
    phase = np.asarray(mesh.point_data["phase"]).ravel()[order]
    return x, u, m, phase


def cross(d, u):
    """d x u per row: the z component in 2D."""
    if d.shape[1] == 2:
        return d[:, 0] * u[:, 1] - d[:, 1] * u[:, 0]
    return np.cross(d, u)


def rigid_motion(x, u, m):
    """Centroid, mass-weighted velocity, angular momentum about the centroid and the angular
    velocity omega = I^-1 L of a set of particles."""
    M = m.sum()
    c = (m[:, None] * x).sum(axis=0) / M
    v = (m[:, None] * u).sum(axis=0) / M
    d = x - c
    L = (m[:, None] * np.atleast_2d(cross(d, u)).reshape(len(m), -1)).sum(axis=0)
    if x.shape[1] == 2:
        inertia = (m * (d ** 2).sum(axis=1)).sum()
        omega = L / inertia
    else:
        inertia = sum(mi * (di @ di * np.eye(3) - np.outer(di, di)) for mi, di in zip(m, d))
        omega = np.linalg.solve(inertia, L)
    return c, v, L, omega


def total_angular_momentum(x, u, m):
    """sum m (x - c) x u about the centroid of all particles (z component in 2D)."""
    c = (m[:, None] * x).sum(axis=0) / m.sum()
    return (m[:, None] * np.atleast_2d(cross(x - c, u)).reshape(len(m), -1)).sum(axis=0)


def pair_distances(x):
    """All pairwise distances (upper triangle)."""
    i, j = np.triu_indices(len(x), 1)
    return np.linalg.norm(x[i] - x[j], axis=1)


def distance_change(x0, x1):
    """max |d_ij(t) - d_ij(0)| / d_ij(0) over all pairs."""
    d0, d1 = pair_distances(x0), pair_distances(x1)
    return np.max(np.abs(d1 - d0) / d0)
