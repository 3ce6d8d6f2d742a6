"""What a mesh file's header claims, checked against the file's size before any reader trusts it.

A reader sizes its arrays from the header: a 4 KB PLY that announces 10^12
faces makes one allocate terabytes (QGIS's MDAL grew to 24 GB) or hang. Each
record takes a known minimum of bytes (binary: its fixed fields; text: a
digit and a separator per value), so a header whose counts cannot fit the
file is a lie, refused with the counts it claims and the size it has. OBJ
has no header; ASCII STL neither.
"""

import os
import re
from dataclasses import dataclass
from typing import Optional

from .errors import MeshError
from .i18n import Message

HEADER_BYTES = 65536  # a PLY header longer than this is not one a reader here would take
PLY_SIZES = {
    "char": 1,
    "uchar": 1,
    "int8": 1,
    "uint8": 1,
    "short": 2,
    "ushort": 2,
    "int16": 2,
    "uint16": 2,
    "int": 4,
    "uint": 4,
    "int32": 4,
    "uint32": 4,
    "float": 4,
    "float32": 4,
    "double": 8,
    "float64": 8,
    "int64": 8,
    "uint64": 8,
}
TEXT_VALUE_BYTES = 2  # "0 ": the least a number takes in a text format
STL_HEADER, STL_TRIANGLE = 84, 50


@dataclass(frozen=True)
class MeshHeader:
    vertices: int
    faces: int
    data_bytes: int  # what the file holds after its header
    minimum_bytes: int  # what the announced records take at the least


def _size_text(count):
    return Message("{:,} bytes", count) if count < 2**20 else Message("{:,} bytes ({:,.1f} MiB)", count, count / 2**20)


def _count(text, what, name):
    if not re.fullmatch(rb"\d+", text):
        raise MeshError(
            Message(
                "{} is corrupt: its header gives {} as the number of {}, which is not a count",
                name,
                text.decode("ascii", "replace"),
                what,
            )
        )
    return int(text)


def _ply_header(head, size, name):
    if not head.startswith(b"ply"):
        return None  # not a PLY: the reader says so
    end = re.search(rb"end_header\r?\n", head)
    if end is None:
        raise MeshError(
            Message("{} is corrupt: its header has no end_header line in its first {:,} bytes", name, HEADER_BYTES)
        )
    lines = head[: end.start()].decode("ascii", "replace").splitlines()
    formats = [line.split()[1:2] for line in lines if line.startswith("format")]
    if not formats:
        raise MeshError(Message("{} is corrupt: its header has no format line (format ascii 1.0 or binary)", name))
    text = formats[0] == ["ascii"]
    counts, minimum, current, names = {}, 0, None, {}
    for line in lines:
        words = line.split()
        if words[:1] == ["element"]:
            if len(words) != 3:
                raise MeshError(
                    Message("{} is corrupt: its header line '{}' is not 'element <name> <count>'", name, line)
                )
            current = words[1]
            counts[current] = _count(words[2].encode(), f"{current} records", name)
        elif words[:1] == ["property"] and current is not None:
            kinds = words[2:4] if words[1:2] == ["list"] else words[1:2]
            if len(words) != len(kinds) + 2 + (words[1:2] == ["list"]) or not all(k in PLY_SIZES for k in kinds):
                raise MeshError(Message("{} is corrupt: its header line '{}' is not a property PLY knows", name, line))
            names.setdefault(current, []).append(words[-1])
            # a list may be empty: its count is all it must hold
            minimum += counts[current] * (TEXT_VALUE_BYTES if text else PLY_SIZES[kinds[0]])
    if counts.get("vertex") and not {"x", "y", "z"} <= set(names.get("vertex", [])):
        raise MeshError(
            Message(
                "{} is corrupt: its vertices have no x, y and z (their properties: {})",
                name,
                ", ".join(names.get("vertex", [])) or "none",
            )
        )
    return MeshHeader(counts.get("vertex", 0), counts.get("face", 0), size - end.end(), minimum)


def _off_header(head, size, name):
    match = re.match(rb"\A\s*[A-Z]*OFF\b(?:\s*#[^\n]*)*\s*(\S+)[ \t]+(\S+)[ \t]+\S+[^\n]*\n", head)
    if match is None:
        return None
    vertices, faces = (_count(match.group(k), what, name) for k, what in ((1, "vertices"), (2, "faces")))
    # a vertex is three numbers; a face at least its corner count
    return MeshHeader(vertices, faces, size - match.end(), vertices * 3 * TEXT_VALUE_BYTES + faces * TEXT_VALUE_BYTES)


def _stl_header(head, size, name):
    if len(head) < STL_HEADER:
        return None
    faces = int.from_bytes(head[80:84], "little")
    if head.lstrip().startswith(b"solid") and size != STL_HEADER + STL_TRIANGLE * faces:
        return None  # ASCII STL: no counts
    return MeshHeader(0, faces, size - STL_HEADER, STL_TRIANGLE * faces)


_READERS = {".ply": _ply_header, ".off": _off_header, ".stl": _stl_header}


def read_mesh_header(path: str) -> Optional[MeshHeader]:
    """The MeshHeader of a PLY, OFF or binary STL, or None (OBJ, ASCII STL, no header, unreadable file)."""
    reader = _READERS.get(os.path.splitext(path)[1].lower())
    if reader is None:
        return None
    try:
        size = os.path.getsize(path)
        with open(path, "rb") as handle:
            head = handle.read(HEADER_BYTES)
    except OSError:
        return None  # the readers say what is wrong with the path
    return reader(head, size, os.path.basename(path))


def check_mesh_header(path: str) -> Optional[MeshHeader]:
    """The file's MeshHeader, or None; MeshError when the header announces more than the file can hold."""
    header = read_mesh_header(path)
    if header is not None and header.minimum_bytes > header.data_bytes:
        raise MeshError(
            Message(
                "{} is corrupt: its header announces {:,} vertices and {:,} faces, which take at least {}, "
                "but the file holds {} after its header",
                os.path.basename(path),
                header.vertices,
                header.faces,
                _size_text(header.minimum_bytes),
                _size_text(max(header.data_bytes, 0)),
            )
        )
    return header
