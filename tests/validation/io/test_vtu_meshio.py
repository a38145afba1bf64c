"""Every particles.vtu the solver writes reads in plain meshio (Debian's 5.3, without
etc/python/spheruleVtu.py's conversion), each array whole and itself:

- every time of a short squareDroplet run written at every step;
- the particle state of tests/validation/data/offsetCollision.vtu written by the current
  writer (vtuRewrite): as raw appended data, its offsets make meshio look up the wrong array
  (`Points` decodes with 2828 values); it must now read and equal the original.

Each array is checked against what VTK wrote into the header: NumberOfPoints tuples of
NumberOfComponents, and RangeMin/RangeMax (VTK's own range of the values, of the norm for
vectors), so an array decoded as another one fails. Not against VTK's Python reader:
python3-vtk9 is not a dependency (Debian's python3-paraview conflicts with it)."""
import os
import sys
import xml.etree.ElementTree as ET

import meshio
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import casekit  # noqa: E402

STEPS = 40


def header(path):
    """The <VTKFile> element without its appended data (raw bytes are not XML)."""
    with open(path, "rb") as fh:
        raw = fh.read()
    cut = raw.find(b"<AppendedData")
    return ET.fromstring(raw if cut < 0 else raw[:cut] + b"</VTKFile>")


def range_of(values):
    values = np.asarray(values, dtype=float)
    magnitude = np.linalg.norm(values, axis=1) if values.ndim == 2 and values.shape[1] > 1 else values.ravel()
    return magnitude.min(), magnitude.max()


def problems(path):
    """What is wrong with meshio's reading of `path` (empty if nothing)."""
    try:
        mesh = meshio.read(path)
    except Exception as e:  # meshio raises ReadError, CorruptionError, ValueError ...
        return ["meshio cannot read it: %s: %s" % (type(e).__name__, e)]
    root = header(path)
    piece = root.find("UnstructuredGrid/Piece")
    n = int(piece.get("NumberOfPoints"))
    found = []

    def compare(name, values, element):
        components = int(element.get("NumberOfComponents", "1"))
        values = np.asarray(values)
        if values.size != n * components:
            found.append("%s: %d values, expected %d x %d" % (name, values.size, n, components))
            return
        low, high = range_of(values.reshape(n, components))
        want = float(element.get("RangeMin")), float(element.get("RangeMax"))
        if not np.allclose((low, high), want, rtol=1e-9, atol=1e-300):
            found.append("%s: range (%.12g, %.12g), the header says (%.12g, %.12g)" % ((name, low, high) + want))

    for element in piece.find("PointData"):
        name = element.get("Name")
        if name not in mesh.point_data:
            found.append("%s: missing" % name)
        else:
            compare(name, mesh.point_data[name], element)
    compare("Points", mesh.points, piece.find("Points/DataArray"))
    vertices = [block.data for block in mesh.cells if block.type == "vertex"]
    if len(vertices) != 1 or not np.array_equal(np.asarray(vertices[0]).ravel(), np.arange(n)):
        found.append("cells: not one vertex per point")
    if "id" in mesh.point_data and not np.array_equal(np.sort(np.asarray(mesh.point_data["id"]).ravel()), np.arange(n)):
        found.append("id: not a permutation of 0..%d" % (n - 1))
    for element in root.find("UnstructuredGrid/FieldData"):
        name = element.get("Name")
        if name not in mesh.field_data or not np.isclose(casekit.field_data(mesh, name), float(element.get("RangeMin")),
                                                         rtol=1e-9, atol=0):
            found.append("field data %s: %s, the header says %s" % (name, mesh.field_data.get(name), element.get("RangeMin")))
    return found


def main():
    checks = casekit.Checks()

    case = casekit.copy_case("surfaceTension/squareDroplet")
    for entry, value in (("writeControl", "timeStep"), ("writeInterval", 1), ("adjustTimeStep", "no"),
                         ("deltaT", 1e-3), ("endTime", STEPS * 1e-3)):
        casekit.set_entry(case, "system/controlDict", entry, value)
    casekit.run(["spheruleParticles"], cwd=case)
    casekit.run(["spherule"], cwd=case)
    times = casekit.time_dirs(case)
    unreadable = {}
    for name in times:
        found = problems(os.path.join(case, name, "particles.vtu"))
        if found:
            unreadable[name] = found
    for name, found in sorted(unreadable.items()):
        print("  %s: %s" % (name, "; ".join(found)))
    checks(len(times) == STEPS + 1 and not unreadable,
           "squareDroplet: %d of %d written times read whole in meshio" % (len(times) - len(unreadable), len(times)))

    original = os.path.join(casekit.PROJECT, "tests", "validation", "data", "offsetCollision.vtu")
    rewritten = os.path.join(os.path.dirname(case), "offsetCollision.vtu")
    casekit.run([os.path.join(casekit.build_dir(), "bin", "vtuRewrite"), original, rewritten], cwd=os.path.dirname(case))
    found = problems(rewritten)
    for problem in found:
        print("  offsetCollision: %s" % problem)
    same = False
    if not found:
        expected, actual = casekit.read_vtu(original), meshio.read(rewritten)
        same = np.array_equal(expected.points, actual.points) and all(
            np.array_equal(np.asarray(expected.point_data[k]), np.asarray(actual.point_data[k]))
            for k in expected.point_data)
    checks(not found and same, "offsetCollision rewritten: reads whole in meshio, every value as written before")
    checks.finish()


if __name__ == "__main__":
    main()
