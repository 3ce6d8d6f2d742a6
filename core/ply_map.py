"""The plugin's own binary PLY layout (core/mesh_io.write_ply) as memory maps, without reading it.

A vertex is three little-endian doubles; a face is a uchar 3 and three int32.
np.memmap over those two blocks gives the arrays the tiles are cut from a block
at a time, so a mesh larger than the memory can still be tiled; any other
layout (other properties, ASCII, big-endian) is left to trimesh (None here).
"""

import re
from typing import Optional, Tuple

import numpy as np

FACE_RECORD = np.dtype([("n", "u1"), ("v", "<i4", (3,))])
_LAYOUT = re.compile(
    rb"\Aply\r?\nformat binary_little_endian 1\.0\r?\n(?:(?:comment|obj_info)[^\n]*\n)*"
    rb"element vertex (\d+)\r?\nproperty double x\r?\nproperty double y\r?\nproperty double z\r?\n"
    rb"element face (\d+)\r?\nproperty list uchar int vertex_indices\r?\nend_header\r?\n"
)


def map_ply(path: str) -> Optional[Tuple[np.ndarray, np.ndarray]]:
    """(vertices (n, 3) float64, faces (m, 3) int32) mapped read-only from a PLY of the plugin's layout,
    or None when the file has another layout or the wrong size for its header."""
    with open(path, "rb") as handle:
        head = handle.read(65536)
        size = handle.seek(0, 2)
    match = _LAYOUT.match(head)
    if match is None:
        return None
    n_vertices, n_faces, start = int(match.group(1)), int(match.group(2)), match.end()
    faces_at = start + 24 * n_vertices
    if size != faces_at + FACE_RECORD.itemsize * n_faces or n_vertices == 0 or n_faces == 0:
        return None
    vertices = np.memmap(path, dtype="<f8", mode="r", offset=start, shape=(n_vertices, 3))
    records = np.memmap(path, dtype=FACE_RECORD, mode="r", offset=faces_at, shape=(n_faces,))
    if (records["n"][:: max(1, n_faces // 4096)] != 3).any():
        return None  # not triangles after all
    return vertices, records["v"]
