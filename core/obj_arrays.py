"""An OBJ of several materials read as it is written: one vertex per `v` line, one face per `f` line.

trimesh splits an OBJ at each change of material and gives each part its own
copies of the vertices: a TIN exported with a colour per face (as MeshLab
writes one) reads as 632 thousand vertices for 911, and its faces share no
edge until cleaning merges them again. read_obj keeps the file's own
numbering. An OBJ of one material, which trimesh reads whole and faster, and
any layout other than triangles of positive vertex numbers (polygons, relative
corners, line continuations, a word that is not a number) are left to trimesh
(None here), whose faults core/mesh_records.py names.
"""

import re
from typing import Optional, Tuple

import numpy as np

_VERTEX_LINE = re.compile(rb"^v[ \t]", re.MULTILINE)
_FACE_LINE = re.compile(rb"^f[ \t]", re.MULTILINE)
_VERTEX = re.compile(rb"^v[ \t]+(\S+)[ \t]+(\S+)[ \t]+(\S+)", re.MULTILINE)
_CORNER = rb"[ \t]+(\d+)(?:/\d*){0,2}"  # a vertex number, then its texture and normal numbers if any
_TRIANGLE = re.compile(rb"^f" + _CORNER * 3 + rb"[ \t]*(?:#[^\n]*)?\r?$", re.MULTILINE)


def read_obj(path: str) -> Optional[Tuple[np.ndarray, np.ndarray]]:
    """(vertices (n, 3) float64, faces (m, 3) int64 counted from 0) of an OBJ of several materials whose
    faces are all triangles of positive vertex numbers, or None."""
    with open(path, "rb") as handle:
        data = handle.read()
    if data.count(b"usemtl") < 2 or b"\\\n" in data or b"\\\r\n" in data:
        return None
    vertices = _VERTEX.findall(data)
    faces = _TRIANGLE.findall(data)
    if len(vertices) != len(_VERTEX_LINE.findall(data)) or len(faces) != len(_FACE_LINE.findall(data)):
        return None
    try:
        vertex_array = np.array(vertices, dtype=np.bytes_).astype(np.float64).reshape(-1, 3)
    except ValueError:  # a word that is not a number
        return None
    return vertex_array, np.array(faces, dtype=np.bytes_).astype(np.int64).reshape(-1, 3) - 1
