"""The tests' and tutorials' .vtu reader (etc/python/spheruleVtu.py) on a file whose raw
appended offsets make meshio 5.0's own conversion look up the wrong array: a 2D drop of
2828 particles (R/dx 30, dx 0.125, rho 1) written by spherule at t = 2. Checks that every
array comes back whole and as itself: ids a permutation of 0..N-1, all densities 1, the
drop inside its radius, z = 0, and the time field."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import casekit  # noqa: E402


def main():
    mesh = casekit.read_vtu(os.path.join(casekit.PROJECT, "tests", "validation", "data", "offsetCollision.vtu"))
    n = 2828
    checks = {
        "points": mesh.points.shape == (n, 3) and np.all(mesh.points[:, 2] == 0),
        "id": np.array_equal(np.sort(np.asarray(mesh.point_data["id"]).ravel()), np.arange(n)),
        "rho": np.all(np.asarray(mesh.point_data["rho"]).ravel() == 1.0),
        "U": np.asarray(mesh.point_data["U"]).shape == (n, 3),
        "radius": np.linalg.norm(mesh.points[:, :2] - mesh.points[:, :2].mean(axis=0), axis=1).max() < 30 * 0.125,
        "time": casekit.field_data(mesh, "time") == 2.0,
    }
    for name, ok in checks.items():
        print("%-7s %s" % (name, "ok" if ok else "WRONG"))
    return 0 if all(checks.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
