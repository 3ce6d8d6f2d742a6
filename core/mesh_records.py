"""The records of a mesh file, checked where trimesh lets a fault through or names it in its own terms.

trimesh reads OBJ index 0 as the last vertex (Python's -1), drops faces of
fewer than three corners without a word, stops a PLY at the faces it finds and
fails with numpy's text ("index 3 is out of bounds", "cannot reshape array").
These checks say what is wrong in the file's terms: which line, which record.
The first-fault search walks the text line by line, but only after a read has
failed.
"""

import os
import re
from typing import Optional

import numpy as np

from .errors import MeshError
from .i18n import Message

# an OBJ face corner (vertex, texture or normal number) that is 0: OBJ counts from 1
_OBJ_ZERO = re.compile(rb"^f(?=[ \t])[^\n]*?[ \t/]0(?=[/ \t\r\n#]|$)", re.MULTILINE)
# an OBJ face line with fewer than three corners
_OBJ_SHORT = re.compile(rb"^f(?:[ \t]+[^ \t\r\n#]+){0,2}[ \t]*(?:#[^\n]*)?\r?$", re.MULTILINE)


def _line_number(data, offset):
    return data.count(b"\n", 0, offset) + 1


def check_obj(path: str) -> int:
    """The number of OBJ faces with fewer than three corners; MeshError for a 0-based file."""
    with open(path, "rb") as handle:
        data = handle.read()
    zero = _OBJ_ZERO.search(data)
    if zero:
        raise MeshError(
            Message(
                "{} is corrupt: line {:,} has a face with vertex number 0, but OBJ numbers vertices from 1 "
                "(the file was probably written counting from 0)",
                os.path.basename(path),
                _line_number(data, zero.start()),
            )
        )
    return len(_OBJ_SHORT.findall(data))


def _corner_lists(data):
    """The vertex index lists among a PLY face element's properties (a dict, or a record array)."""
    names = list(data) if isinstance(data, dict) else list(data.dtype.names or [])
    if not names:
        return data
    return data[next((name for name in ("vertex_indices", "vertex_index") if name in names), names[0])]


def ply_short_faces(loaded, name: str) -> int:
    """The number of PLY faces with fewer than three corners in trimesh's `loaded`; MeshError when faces are
    missing."""
    raw = (getattr(loaded, "metadata", None) or {}).get("_ply_raw", {}).get("face")
    if raw is None or raw.get("data") is None:
        return 0
    lists = _corner_lists(raw["data"])
    if lists.dtype.names:  # binary: records of a corner count (f0) and the corners
        corners = lists["f0"]
    elif lists.dtype == object:  # faces of several sizes
        corners = np.fromiter(map(len, lists), dtype=np.int64, count=len(lists))
    else:
        corners = np.full(len(lists), lists.shape[1] if lists.ndim > 1 else 1)
    if len(corners) < raw["length"]:
        raise MeshError(
            Message(
                "{} is corrupt: it ends after {:,} of the {:,} faces its header announces",
                name,
                len(corners),
                raw["length"],
            )
        )
    return int((np.asarray(corners) < 3).sum())


def first_fault(path: str) -> Optional[str]:
    """What is wrong in a text mesh (OBJ, ASCII PLY, OFF) that failed to read: its first bad line, or None."""
    ext = os.path.splitext(path)[1].lower()
    try:
        with open(path, "rb") as handle:
            lines = handle.read().decode("utf-8", "replace").split("\n")
    except OSError:
        return None
    fault = _obj_fault(lines) if ext == ".obj" else _table_fault(lines, ext)
    return f"{os.path.basename(path)} is corrupt: {fault}" if fault else None


def unreadable(path: str, error: str) -> str:
    """The message for a mesh no reader could take and no line of which could be blamed."""
    name = os.path.basename(path)
    with open(path, "rb") as handle:
        head = handle.read(512)
    if head.startswith(b"ply") and b"format binary" in head:
        return f"{name} is corrupt: its binary data does not match the records its header announces"
    return f"Cannot read mesh {name}: it does not follow its format, or it is truncated ({error})"


def _number(word, kind, number):
    try:
        return kind(word)
    except ValueError:
        raise _Fault(f"line {number:,}: '{word}' is not a {'vertex number' if kind is int else 'number'}") from None


class _Fault(Exception):
    pass


def _corner(value, vertex_count, number, first=0):
    """A face corner's vertex number, counted from `first` (and back from -1 when negative), must exist."""
    if not -vertex_count <= (value - first if value > 0 else value) < vertex_count:
        raise _Fault(
            f"line {number:,}: a face refers to vertex {value:,}, but the file holds {vertex_count:,} "
            f"vertices (numbered from {first})"
        )


def _obj_fault(lines):
    vertex_count = sum(1 for line in lines if line.startswith("v "))
    try:
        for number, line in enumerate(lines, 1):
            words = line.split("#")[0].split()
            if words[:1] == ["v"]:
                if len(words) < 4:
                    raise _Fault(
                        f"line {number:,}: a vertex needs three coordinates (x y z), this one has {len(words) - 1}"
                    )
                for word in words[1:4]:
                    _number(word, float, number)
            elif words[:1] == ["f"]:
                for word in words[1:]:
                    _corner(_number(word.split("/")[0], int, number), vertex_count, number, first=1)
    except _Fault as fault:
        return str(fault)
    return None


def _table_layout(lines, ext):
    """(first body line, [(element, count, [is a list, ...])]) of an ASCII PLY or an OFF, or None."""
    if ext == ".off":
        return _off_layout(lines)
    if not lines or lines[0].strip() != "ply" or "format ascii 1.0" not in (line.strip() for line in lines[:3]):
        return None
    layout = []
    for k, line in enumerate(lines):
        words = line.split()
        if words[:1] == ["element"] and len(words) == 3 and words[2].isdigit():
            layout.append((words[1], int(words[2]), []))
        elif words[:1] == ["property"] and layout:
            layout[-1][2].append(words[1] == "list")
        elif words[:1] == ["end_header"]:
            return k + 1, layout
    return None


def _off_layout(lines):
    words = []
    for k, line in enumerate(lines):
        words += line.split("#")[0].split()
        if len(words) >= 4:  # OFF and the vertex, face and edge counts
            if not (words[0].endswith("OFF") and words[1].isdigit() and words[2].isdigit()):
                return None
            return k + 1, [("vertex", int(words[1]), [False] * 3), ("face", int(words[2]), [True])]
    return None


def _table_fault(lines, ext):
    layout = _table_layout(lines, ext)
    if layout is None:
        return None
    number, elements = layout
    vertex_count = next((count for name, count, _ in elements if name == "vertex"), 0)
    try:
        for name, count, properties in elements:
            for record in range(count):
                while number < len(lines) and not lines[number].split("#")[0].strip():
                    number += 1
                if number >= len(lines):
                    return f"it ends after {record:,} of the {count:,} {name} records its header announces"
                number += 1
                _check_record(lines[number - 1].split(), properties, name == "face", vertex_count, number)
    except _Fault as fault:
        return str(fault)
    return None


def _check_record(words, properties, is_face, vertex_count, number):
    """One record: a value per scalar property, a count and that many values per list."""
    at = 0
    for is_list in properties:
        if at >= len(words):
            raise _Fault(f"line {number:,}: the record ends after {len(words)} values")
        if not is_list:
            _number(words[at], float, number)
            at += 1
            continue
        corners = _number(words[at], int, number)
        values = words[at + 1 : at + 1 + corners]
        if len(values) < corners:
            raise _Fault(f"line {number:,}: a list of {corners} values holds {len(values)}")
        for word in values:
            value = _number(word, int, number)
            if is_face and value < 0:
                raise _Fault(f"line {number:,}: a face refers to vertex {value:,}; vertex numbers cannot be negative")
            if is_face:
                _corner(value, vertex_count, number)
        at += 1 + corners
