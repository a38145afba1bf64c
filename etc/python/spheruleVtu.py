"""Reads a Spherule particles.vtu with meshio, safely.

Spherule 0.1 wrote VTK XML with raw appended, zlib-compressed data (later versions write
base64, which meshio reads as it is: ARCHITECTURE.md "Output encoding"). meshio 5.0 (Debian 12)
converts such a file to base64 before parsing it, renaming each DataArray's offset as it
goes; when a renamed offset equals the original offset of an array not yet converted, the
later lookup finds the wrong array and the file reads as corrupt (or, worse, with one field
swapped for another). This module does the conversion itself, every array looked up once,
and hands meshio an inline-binary file, which meshio reads without renaming anything.

Usage from a tutorial's plot.py:
    sys.path.insert(0, os.path.join(os.environ.get("SPHERULE_ETC", ...), "python"))
    import spheruleVtu; mesh = spheruleVtu.read(path); times = spheruleVtu.time_dirs(case)
"""
import base64
import os
import re
import struct
import tempfile
import xml.etree.ElementTree as ET
import zlib

import meshio

_HEADER = {"UInt32": ("<I", 4), "UInt64": ("<Q", 8)}


def _inline(raw):
    """The XML text of `raw` (bytes of an appended-raw .vtu) with every appended array inline
    base64; None if the file has no raw appended data."""
    start = re.search(rb"<AppendedData[^>]*>", raw)
    if start is None or b'encoding="raw"' not in start.group(0):
        return None
    stop = raw.rfind(b"</AppendedData>")
    blob = raw[start.end():stop]
    blob = blob[blob.index(b"_") + 1:]
    root = ET.fromstring(raw[:start.start()].decode() + raw[stop + len(b"</AppendedData>"):].decode())
    fmt, size = _HEADER[root.get("header_type", "UInt32")]
    compressed = root.get("compressor") is not None
    for array in list(root.iter("DataArray")):
        if array.get("format") != "appended":
            continue
        offset = int(array.get("offset").strip())
        if compressed:
            blocks = struct.unpack_from(fmt, blob, offset)[0]
            sizes = struct.unpack_from("<%d%s" % (blocks, fmt[1]), blob, offset + 3 * size)
            at = offset + (3 + blocks) * size
            data = bytearray()
            for block in sizes:
                data += zlib.decompress(blob[at:at + block])
                at += block
            data = bytes(data)
        else:
            length = struct.unpack_from(fmt, blob, offset)[0]
            data = blob[offset + size:offset + size + length]
        # Inline binary, uncompressed: one header word (the byte count), then the bytes.
        array.set("format", "binary")
        del array.attrib["offset"]
        array.text = base64.b64encode(struct.pack(fmt, len(data)) + data).decode()
    root.attrib.pop("compressor", None)
    return ET.tostring(root, encoding="unicode")


def time_dirs(case):
    """[(time, directory name)] of the case's written times (numeric directories holding
    particles.vtu), sorted by time."""
    times = []
    for d in os.listdir(case):
        if re.fullmatch(r"[-+]?[0-9.]+(e[-+]?[0-9]+)?", d) and os.path.isfile(os.path.join(case, d, "particles.vtu")):
            times.append((float(d), d))
    return sorted(times)


def read(path):
    """meshio.Mesh of a .vtu file (any encoding; raw appended ones through the conversion)."""
    with open(path, "rb") as fh:
        raw = fh.read()
    text = _inline(raw)
    if text is None:
        return meshio.read(path)
    with tempfile.TemporaryDirectory(prefix="spheruleVtu_") as tmp:
        converted = os.path.join(tmp, os.path.basename(path))
        with open(converted, "w") as fh:
            fh.write(text)
        return meshio.read(converted)
