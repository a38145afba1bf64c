#!/usr/bin/env python3
"""Restart and output (VALIDATION.md): run a tutorial to t2 in one go; run it to t1, then
restart with `startFrom latestTime` to t2. The fields at t2 must be bit-identical (one
thread). Every written .vtu must read with meshio and carry the fields CASES.md names, and
the .pvd must list every written time.

usage: test_restart.py TUTORIAL T1 T2 [FIELD ...]   (FIELDs: model fields expected besides the standard ones)"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
import casekit  # noqa: E402

STANDARD = ["id", "m", "rho", "h", "freeSurface", "deficiency"]


def check_output(case, fields):
    problems = []
    dirs = casekit.time_dirs(case)
    listed = [f for _, f in casekit.series(case)]
    expected = [d + "/particles.vtu" for d in dirs]
    if listed != expected:
        problems.append("%s: .pvd lists %s, time directories hold %s" % (case, listed, expected))
    for d in dirs:
        mesh = casekit.read(case, d)
        missing = [f for f in STANDARD + fields if f not in mesh.point_data]
        if missing:
            problems.append("%s/%s: fields missing: %s" % (case, d, missing))
        if mesh.points.shape[0] == 0:
            problems.append("%s/%s: no points" % (case, d))
        for key in ("time", "timeIndex", "deltaT", "deltaT0"):
            if key not in mesh.field_data:
                problems.append("%s/%s: field data %s missing" % (case, d, key))
        if abs(casekit.field_data(mesh, "time") - float(d)) > 1e-9 * max(1.0, abs(float(d))):
            problems.append("%s/%s: field data time %g" % (case, d, casekit.field_data(mesh, "time")))
    return problems


def main():
    tutorial, t1, t2 = sys.argv[1], sys.argv[2], sys.argv[3]
    fields = sys.argv[4:]
    whole = casekit.copy_case(tutorial, "whole")
    casekit.set_entry(whole, "system/controlDict", "endTime", t2)
    casekit.run_allrun(whole)

    parts = casekit.copy_case(tutorial, "parts")
    casekit.set_entry(parts, "system/controlDict", "endTime", t1)
    casekit.run_allrun(parts)
    casekit.set_entry(parts, "system/controlDict", "endTime", t2)
    casekit.set_entry(parts, "system/controlDict", "startFrom", "latestTime")
    casekit.run(["spherule"], cwd=parts)

    problems = check_output(whole, fields) + check_output(parts, fields)
    name = casekit.time_dirs(whole)[-1]
    if casekit.time_dirs(parts)[-1] != name:
        problems.append("last times differ: %s vs %s" % (name, casekit.time_dirs(parts)[-1]))
    a, b = casekit.read(whole, name), casekit.read(parts, name)
    compared = 0
    if not np.array_equal(a.points, b.points):
        problems.append("positions differ at %s" % name)
    for field in a.point_data:
        x, y = np.asarray(a.point_data[field]), np.asarray(b.point_data.get(field))
        if y is None or x.shape != y.shape or not np.array_equal(x, y):
            diff = np.max(np.abs(x - y)) if y is not None and x.shape == y.shape else float("nan")
            problems.append("field %s differs at %s (max |diff| %g)" % (field, name, diff))
        compared += 1
    for key in ("time", "timeIndex", "deltaT", "deltaT0"):
        if casekit.field_data(a, key) != casekit.field_data(b, key):
            problems.append("field data %s differs: %r vs %r" % (key, casekit.field_data(a, key), casekit.field_data(b, key)))
    for p in problems:
        print("FAIL", p)
    print("compared %d fields at t = %s, restart at %s" % (compared, name, t1))
    print("%d passed, %d failed" % (1 if not problems else 0, 1 if problems else 0))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
