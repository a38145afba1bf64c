"""Reads a particles.vtu into plain arrays and writes it back as VTK XML with inline binary
(base64, uncompressed) arrays, which VTK reads and which keep every value exactly, NaN
included: the tests edit particle files this way (ASCII cannot hold a NaN)."""
import base64
import os
import struct
import sys
import xml.etree.ElementTree as ET

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import casekit  # noqa: E402

_VTK_TYPE = {np.dtype("float64"): "Float64", np.dtype("int64"): "Int64", np.dtype("uint8"): "UInt8"}


class ParticleFile:
    """points (n x 3), point_data {name: array}, field_data {name: float}; the order kept."""

    def __init__(self, path):
        mesh = casekit.read_vtu(path)
        self.points = np.array(mesh.points, dtype=np.float64)
        # meshio gives (n, 1) for an array with NumberOfComponents="1": kept as (n,)
        self.point_data = {k: np.array(v).reshape(len(self.points), -1).squeeze(axis=1)
                           if np.asarray(v).ndim == 2 and np.asarray(v).shape[1] == 1 else np.array(v)
                           for k, v in mesh.point_data.items()}
        self.field_data = {k: float(np.asarray(v).ravel()[0]) for k, v in mesh.field_data.items()}

    def keep(self, count):
        """The first `count` particles only (0: an empty file with every array kept)."""
        self.points = self.points[:count]
        self.point_data = {k: v[:count] for k, v in self.point_data.items()}

    def write(self, path):
        n = len(self.points)
        root = ET.Element("VTKFile", type="UnstructuredGrid", version="1.0", byte_order="LittleEndian",
                          header_type="UInt64")
        grid = ET.SubElement(root, "UnstructuredGrid")
        fields = ET.SubElement(grid, "FieldData")
        for name, value in self.field_data.items():
            _array(fields, name, np.array([value], dtype=np.float64), NumberOfTuples="1")
        piece = ET.SubElement(grid, "Piece", NumberOfPoints=str(n), NumberOfCells=str(n))
        point_data = ET.SubElement(piece, "PointData")
        for name, values in self.point_data.items():
            _array(point_data, name, values)
        _array(ET.SubElement(piece, "Points"), "Points", self.points)
        cells = ET.SubElement(piece, "Cells")
        _array(cells, "connectivity", np.arange(n, dtype=np.int64))
        _array(cells, "offsets", np.arange(1, n + 1, dtype=np.int64))
        _array(cells, "types", np.ones(n, dtype=np.uint8))  # VTK_VERTEX
        os.makedirs(os.path.dirname(path), exist_ok=True)
        ET.ElementTree(root).write(path, xml_declaration=True)


def _array(parent, name, values, **attributes):
    values = np.ascontiguousarray(values)
    components = 1 if values.ndim == 1 else values.shape[1]
    raw = values.astype(values.dtype.newbyteorder("<")).tobytes()
    element = ET.SubElement(parent, "DataArray", type=_VTK_TYPE[values.dtype], Name=name,
                            NumberOfComponents=str(components), format="binary", **attributes)
    element.text = base64.b64encode(struct.pack("<Q", len(raw)) + raw).decode()
