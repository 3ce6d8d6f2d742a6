"""The plugin's own binary PLY layout (core/mesh_io.write_ply), read without a parser.

A vertex is three little-endian doubles; a face is a uchar 3 and three int32.
read_ply reads those two blocks straight into their arrays (no second copy, no
mapped pages in the process's memory). Any other layout (other properties,
ASCII, big-endian) is left to trimesh (None here).
"""

import re
from typing import Optional, Tuple

import numpy as np

FACE_RECORD = np.dtype([("n", "u1"), ("v", "<i4", (3,))])
RECORDS_READ = 1 << 20  # face records read at a time: 13 MB
_LAYOUT = re.compile(
    rb"\Aply\r?\nformat binary_little_endian 1\.0\r?\n(?:(?:comment|obj_info)[^\n]*\n)*"
    rb"element vertex (\d+)\r?\nproperty double x\r?\nproperty double y\r?\nproperty double z\r?\n"
    rb"element face (\d+)\r?\nproperty list uchar int vertex_indices\r?\nend_header\r?\n"
)


def _layout(path: str) -> Optional[Tuple[int, int, int]]:
    """(vertex count, face count, offset of the vertices) of a PLY of the plugin's layout and of the
    right size for its header, else None."""
    with open(path, "rb") as handle:
        head = handle.read(65536)
        size = handle.seek(0, 2)
    match = _LAYOUT.match(head)
    if match is None:
        return None
    n_vertices, n_faces, start = int(match.group(1)), int(match.group(2)), match.end()
    if size != start + 24 * n_vertices + FACE_RECORD.itemsize * n_faces or n_vertices == 0 or n_faces == 0:
        return None
    return n_vertices, n_faces, start


def read_ply(path: str) -> Optional[Tuple[np.ndarray, np.ndarray]]:
    """(vertices (n, 3) float64, faces (m, 3) int32) read from a PLY of the plugin's layout, or None when the
    file has another layout or the wrong size for its header, or when a face is not a triangle. The faces are
    read a block of records at a time."""
    layout = _layout(path)
    if layout is None:
        return None
    n_vertices, n_faces, start = layout
    vertices = np.empty((n_vertices, 3), dtype="<f8")
    faces = np.empty((n_faces, 3), dtype="<i4")
    records = np.empty(min(n_faces, RECORDS_READ), dtype=FACE_RECORD)
    with open(path, "rb") as handle:
        handle.seek(start)
        if not _read_into(handle, vertices):
            return None
        for lo in range(0, n_faces, len(records)):
            block = records[: min(len(records), n_faces - lo)]
            if not _read_into(handle, block) or (block["n"] != 3).any():
                return None  # cut short since its size was checked, or not triangles after all
            faces[lo : lo + len(block)] = block["v"]
    return vertices, faces


def _read_into(handle, array) -> bool:
    """Fill the contiguous array from the file's next bytes; False where the file ends first."""
    view = memoryview(array.reshape(-1).view(np.uint8))
    done = 0
    while done < len(view):
        count = handle.readinto(view[done:])
        if not count:
            return False
        done += count
    return True
