"""Cleaning a triangle mesh before it is measured: duplicate vertices and faces, degenerate and unused parts.

Every change is counted in a CleanReport, which the algorithms log.
"""

import os
from dataclasses import dataclass, replace
from typing import List, Optional, Tuple, Union

import numpy as np

from .errors import CancelCheck, MeshError, Progress, check_canceled
from .geometry import face_cross, index_dtype, local_frame
from .i18n import Message
from .mesh_io import declared_faces, read_mesh_records
from .resources import BYTES_PER_FACE_DETECT, check_memory


@dataclass(frozen=True)
class CleanReport:
    vertices_in: int
    faces_in: int
    merged_vertices: int
    degenerate_faces: int
    duplicate_faces: int
    unreferenced_vertices: int
    vertices_out: int
    faces_out: int
    short_faces: int = 0  # faces of the file with fewer than three corners, dropped when it was read

    def lines(self) -> List[Message]:
        """The report as log lines."""
        short = Message("The file's {:,} faces with fewer than three corners were dropped", self.short_faces)
        return [
            Message("Mesh before cleaning: {:,} vertices, {:,} faces", self.vertices_in, self.faces_in),
            *([short] if self.short_faces else []),
            Message(
                "Merged {:,} duplicate vertices, dropped {:,} degenerate (zero-area) faces, {:,} duplicate faces "
                "and {:,} unreferenced vertices",
                self.merged_vertices,
                self.degenerate_faces,
                self.duplicate_faces,
                self.unreferenced_vertices,
            ),
            Message("Mesh after cleaning: {:,} vertices, {:,} faces", self.vertices_out, self.faces_out),
        ]


def _row_hash(rows):
    """A 64-bit hash of each row of a 2-D float or int array (equal rows, equal hash)."""
    if rows.dtype.kind == "f":
        rows = rows.astype(np.float64) + 0.0  # -0.0 becomes 0.0, which it equals
    bits = np.ascontiguousarray(rows).view(np.uint64) if rows.dtype.itemsize == 8 else rows.astype(np.uint64)
    h = np.full(len(rows), 0x9E3779B97F4A7C15, dtype=np.uint64)
    for column in bits.T:
        h ^= column
        h *= np.uint64(0xBF58476D1CE4E5B9)
        h ^= h >> np.uint64(31)
    return h


def _sorted_corners(faces):
    """Each face's vertex ids in ascending order, by column min/max (faster than np.sort per row)."""
    low = np.minimum(np.minimum(faces[:, 0], faces[:, 1]), faces[:, 2])
    high = np.maximum(np.maximum(faces[:, 0], faces[:, 1]), faces[:, 2])
    middle = faces.sum(axis=1, dtype=np.int64) - low - high
    return np.column_stack([low, middle.astype(faces.dtype), high])


def _packed_key(corners, n_vertices):
    """An exact key of sorted corners (k, 3): one int64 while n_vertices**3 fits, else the keys
    (high, low * n + mid) for np.lexsort. Both stay nearly sorted for a mesh in grid or Morton order, which a
    stable sort runs through 8-16x faster than through a random row hash."""
    key = corners[:, 0].astype(np.int64)
    key *= n_vertices
    key += corners[:, 1]
    if n_vertices >= 2**21:
        return corners[:, 2], key
    key *= n_vertices
    key += corners[:, 2]
    return key


def first_occurrence(
    rows: np.ndarray,
    exact_key: Optional[Union[np.ndarray, Tuple[np.ndarray, ...]]] = None,
) -> np.ndarray:
    """For each row, the index (k,) int64 of the first row equal to it (rows (k, c), any dtype).

    One stable sort: of an exact key when given (or of exact keys, last one primary, as np.lexsort takes
    them), else of a row hash.
    Rows are compared only where their hashes are equal, and a hash collision
    (not seen in practice) falls back to a lexicographic sort.
    """
    keys = (_row_hash(rows),) if exact_key is None else exact_key if isinstance(exact_key, tuple) else (exact_key,)
    order = np.argsort(keys[0], kind="stable") if len(keys) == 1 else np.lexsort(keys)
    starts = np.zeros(len(rows), dtype=bool)
    starts[:1] = True
    for key in keys:
        sorted_key = key[order]
        starts[1:] |= sorted_key[1:] != sorted_key[:-1]
        del sorted_key
    del keys
    if exact_key is None:
        equal = np.flatnonzero(~starts[1:])
        if (rows[order[equal + 1]] != rows[order[equal]]).any():
            order = np.lexsort(rows.T[::-1])
            ordered = rows[order]
            starts[1:] = (ordered[1:] != ordered[:-1]).any(axis=1)
    group_starts = np.flatnonzero(starts)
    del starts
    first = np.minimum.reduceat(order, group_starts)
    rep = np.empty(len(rows), dtype=np.int64)
    rep[order] = np.repeat(first, np.diff(np.r_[group_starts, len(rows)]))
    return rep


def winding(faces: np.ndarray) -> np.ndarray:
    """(m,) +1 or -1: the parity of the permutation that sorts each face's corners (m, 3): two faces on
    the same corners wound oppositely differ."""
    a, b, c = (faces[:, k].astype(np.int64) for k in range(3))
    return np.sign((b - a) * (c - a) * (c - b))


def drop_flaps(faces: np.ndarray) -> np.ndarray:
    """faces (m, 3) without the back-to-back pairs that MeshLab's collapses leave: faces on the same three
    corners wound both ways, a flap of no area hinged on the surface (it adds a non-manifold edge and
    false 180° angles). Both sides go; a duplicate wound alike is clean_mesh's to merge."""
    corners = _sorted_corners(faces)
    group = first_occurrence(corners, exact_key=_packed_key(corners, int(faces.max()) + 1))
    sides = np.zeros(len(faces), dtype=np.int8)
    np.bitwise_or.at(sides, group, np.where(winding(faces) > 0, 1, 2).astype(np.int8))
    return faces[sides[group] != 3]


def clean_mesh(vertices: np.ndarray, faces: np.ndarray) -> Tuple[np.ndarray, np.ndarray, CleanReport]:
    """Merge duplicate vertices, drop degenerate and duplicate faces and unused vertices.

    vertices (n, 3) float64, faces (m, 3) int; returns (vertices (n', 3), faces
    (m', 3) int32 where it fits, CleanReport). The survivors keep their input
    order, so face numbers stay comparable.
    """
    n_in, m_in = len(vertices), len(faces)
    rep = first_occurrence(vertices)
    merged = int((rep != np.arange(n_in)).sum())
    if merged:
        faces = rep[faces]

    _, local = local_frame(vertices)
    cross, longest2 = face_cross(local, faces, longest=True)
    del local
    # |cross| = |a||b| sin(angle): below 1e-12 of the longest edge squared the face has no area
    degenerate = (cross**2).sum(axis=1) <= (1e-12 * longest2) ** 2
    degenerate |= (faces[:, 0] == faces[:, 1]) | (faces[:, 1] == faces[:, 2]) | (faces[:, 2] == faces[:, 0])
    del cross, longest2
    keep = ~degenerate
    if not keep.any():
        raise MeshError(Message("All {:,} faces are degenerate (zero area); nothing is left to measure", m_in))
    faces = faces[keep]

    corners = _sorted_corners(faces)
    face_rep = first_occurrence(corners, exact_key=_packed_key(corners, n_in))
    del corners
    unique_faces = face_rep == np.arange(len(faces))
    faces = faces[unique_faces]

    used = np.zeros(n_in, dtype=bool)
    used[faces.ravel()] = True
    kept_vertices = int(used.sum())
    new_index = np.cumsum(used) - 1
    report = CleanReport(
        vertices_in=n_in,
        faces_in=m_in,
        merged_vertices=merged,
        degenerate_faces=int(degenerate.sum()),
        duplicate_faces=int((~unique_faces).sum()),
        unreferenced_vertices=n_in - merged - kept_vertices,
        vertices_out=kept_vertices,
        faces_out=len(faces),
    )
    return vertices[used], new_index.astype(index_dtype(kept_vertices))[faces], report


def read_clean_mesh(
    path: str,
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
    bytes_per_face: int = BYTES_PER_FACE_DETECT,
) -> Tuple[np.ndarray, np.ndarray, CleanReport]:
    """read_mesh then clean_mesh: (vertices, faces, CleanReport), as every algorithm measures meshes.

    The memory the following work needs (bytes_per_face) is checked first, from the
    face count the file declares (once that is known to fit the file), or else right after reading.
    """
    declared = declared_faces(path)

    def what(faces):
        return Message("{} ({:,} faces)", os.path.basename(path), faces)

    if declared:
        check_memory(declared, bytes_per_face, what(declared))
    vertices, faces, short_faces = read_mesh_records(path)
    if not declared:
        check_memory(len(faces), bytes_per_face, what(len(faces)))
    if progress is not None:
        progress(0.5)
    check_canceled(is_canceled)
    vertices, faces, report = clean_mesh(vertices, faces)
    return vertices, faces, replace(report, short_faces=short_faces)
