"""Cleaning a triangle mesh before it is measured: duplicate vertices and faces, degenerate and unused parts.

Every change is counted in a CleanReport, which the algorithms log.
"""

import os
from dataclasses import dataclass, replace
from typing import List, Optional, Tuple

import numpy as np

from .errors import CancelCheck, MeshError, Progress, check_canceled
from .geometry import BLOCK, blocks, column_min, corners, cross_rows, index_dtype, squared_norms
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


# the weight of y in a vertex's sort key x + w·y: irrational, so that no two points of a grid whose rows are
# under a few million cells long get the same key
VERTEX_KEY_WEIGHT = 0.7548776662466927


def vertex_keys(vertices: np.ndarray) -> np.ndarray:
    """(n,) float64 x + w·y of vertices (n, 3): equal for equal vertices (-0.0 and 0.0 alike), NaN or inf
    for some non-finite ones, and nearly sorted where the vertices are in grid or scan order."""
    keys = np.empty(len(vertices))
    with np.errstate(invalid="ignore", over="ignore"):  # inf - inf is NaN
        for block in blocks(len(vertices)):
            keys[block] = vertices[block, 1] * VERTEX_KEY_WEIGHT
            keys[block] += vertices[block, 0]
    return keys


def face_keys(faces: np.ndarray, n_vertices: int) -> np.ndarray:
    """(m,) int64, equal for faces (m, 3) on the same three vertices in any order, and nearly sorted where the
    faces are in grid or Morton order: (low·n + mid) shifted left, with as many low bits of high as fit
    beside it; exact (one key a face) while n³ < 2⁶³, about 2.1M vertices."""
    shift = max(0, 63 - (n_vertices * n_vertices - 1).bit_length())
    mask = (1 << shift) - 1
    keys = np.empty(len(faces), dtype=np.int64)
    for block in blocks(len(faces)):
        a, b, c = (faces[block, k].astype(np.int64) for k in range(3))
        low = np.minimum(np.minimum(a, b), c)
        high = np.maximum(np.maximum(a, b), c)
        key = low * n_vertices + (a + b + c - low - high)
        key <<= shift
        key |= high & mask
        keys[block] = key
    return keys


def repeated_keys(keys: np.ndarray) -> np.ndarray:
    """Indices (k,) int64 of the keys (m,) that occur more than once (NaN never does), ascending.

    One stable sort of a copy (fast where the keys are nearly sorted, 8x faster than of a random
    hash); most meshes have no repeated vertex or face, and the search ends there.
    """
    ordered = np.sort(keys, kind="stable")
    same = ordered[1:] == ordered[:-1]
    values = np.unique(ordered[1:][same]) if same.any() else ordered[:0]
    del ordered, same
    if len(values) == 0:
        return np.empty(0, dtype=np.int64)
    hit = np.empty(len(keys), dtype=bool)
    for block in blocks(len(keys), BLOCK):
        at = np.minimum(np.searchsorted(values, keys[block]), len(values) - 1)
        hit[block] = values[at] == keys[block]
    return np.flatnonzero(hit)


def duplicate_groups(candidate_rows: np.ndarray, candidates: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """(members (k,), first (k,)) int64: the rows that equal an earlier row, and that row's index.

    candidates (c,) ascending: the only rows that may equal another (their keys repeat), and
    candidate_rows (c, d) those rows; first_occurrence compares them exactly.
    """
    if len(candidates) == 0:
        return candidates, candidates
    first = candidates[first_occurrence(candidate_rows)]
    merged = first != candidates
    return candidates[merged], first[merged]


def first_occurrence(rows: np.ndarray) -> np.ndarray:
    """For each row, the index (k,) int64 of the first row equal to it (rows (k, c), any dtype); NaN equals
    nothing, -0.0 equals 0.0.

    One stable sort of a row hash. Rows are compared only where their hashes are equal, and a hash collision
    (not seen in practice) falls back to a lexicographic sort.
    """
    hashes = _row_hash(rows)
    order = np.argsort(hashes, kind="stable")
    sorted_hash = hashes[order]
    starts = np.r_[True, sorted_hash[1:] != sorted_hash[:-1]]
    del hashes, sorted_hash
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


def duplicate_vertices(vertices: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """(members, first) of duplicate_groups: the vertices (n, 3) equal to an earlier one, and that one."""
    keys = vertex_keys(vertices)
    candidates = np.union1d(repeated_keys(keys), np.flatnonzero(~np.isfinite(keys)))
    return duplicate_groups(vertices[candidates], candidates)


def duplicate_faces(faces: np.ndarray, n_vertices: int) -> Tuple[np.ndarray, np.ndarray]:
    """(members, first) of duplicate_groups: the faces (m, 3) on the same three vertices as an earlier one."""
    candidates = repeated_keys(face_keys(faces, n_vertices))
    return duplicate_groups(_sorted_corners(faces[candidates]), candidates)


def winding(faces: np.ndarray) -> np.ndarray:
    """(m,) +1 or -1: the parity of the permutation that sorts each face's corners (m, 3): two faces on
    the same corners wound oppositely differ."""
    a, b, c = (faces[:, k].astype(np.int64) for k in range(3))
    return np.sign((b - a) * (c - a) * (c - b))


def drop_flaps(faces: np.ndarray) -> np.ndarray:
    """faces (m, 3) without the back-to-back pairs that MeshLab's collapses leave: faces on the same three
    corners wound both ways, a flap of no area hinged on the surface (it adds a non-manifold edge and
    false 180° angles). Both sides go; a duplicate wound alike is clean_mesh's to merge."""
    candidates = repeated_keys(face_keys(faces, int(faces.max()) + 1))
    if len(candidates) == 0:
        return faces
    group = candidates[first_occurrence(_sorted_corners(faces[candidates]))]
    sides = np.zeros(len(faces), dtype=np.int8)
    np.bitwise_or.at(sides, group, np.where(winding(faces[candidates]) > 0, 1, 2).astype(np.int8))
    flap = np.zeros(len(faces), dtype=bool)
    flap[candidates] = sides[group] == 3
    return faces[~flap]


def degenerate_faces(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(m,) bool: faces (m, 3) of no area, a repeated corner or a cross product below 1e-12 of the longest
    edge squared (|cross| = |a||b| sin(angle)); in the local frame, a cache-sized block at a time."""
    origin = column_min(vertices)
    degenerate = np.empty(len(faces), dtype=bool)
    for block in blocks(len(faces)):
        f = faces[block]
        local = corners(vertices, f).astype(np.float64, copy=False)
        local -= origin
        v0, v1, v2 = local.transpose(1, 0, 2)
        e01, e02 = v1 - v0, v2 - v0
        longest2 = np.maximum(np.maximum(squared_norms(e01), squared_norms(e02)), squared_norms(v2 - v1))
        flat = squared_norms(cross_rows(e01, e02)) <= (1e-12 * longest2) ** 2
        degenerate[block] = flat | (f[:, 0] == f[:, 1]) | (f[:, 1] == f[:, 2]) | (f[:, 2] == f[:, 0])
    return degenerate


def clean_mesh(vertices: np.ndarray, faces: np.ndarray) -> Tuple[np.ndarray, np.ndarray, CleanReport]:
    """Merge duplicate vertices, drop degenerate and duplicate faces and unused vertices.

    vertices (n, 3) float64, faces (m, 3) int; returns (vertices (n', 3), faces
    (m', 3) int32 where it fits, CleanReport). The survivors keep their input
    order, so face numbers stay comparable; where nothing is dropped the input arrays come back.
    """
    n_in, m_in = len(vertices), len(faces)
    faces = faces.astype(index_dtype(n_in), copy=False)
    members, first = duplicate_vertices(vertices)
    if len(members):
        rep = np.arange(n_in, dtype=faces.dtype)
        rep[members] = first
        faces = np.take(rep, faces)
        del rep

    degenerate = degenerate_faces(vertices, faces)
    n_degenerate = int(degenerate.sum())
    if n_degenerate == m_in:
        raise MeshError(Message("All {:,} faces are degenerate (zero area); nothing is left to measure", m_in))
    if n_degenerate:
        faces = faces[~degenerate]
    del degenerate

    duplicates = duplicate_faces(faces, n_in)[0]
    if len(duplicates):
        faces = np.delete(faces, duplicates, axis=0)

    vertices, faces = _drop_unused(vertices, faces)
    report = CleanReport(
        vertices_in=n_in,
        faces_in=m_in,
        merged_vertices=len(members),
        degenerate_faces=n_degenerate,
        duplicate_faces=len(duplicates),
        unreferenced_vertices=n_in - len(members) - len(vertices),
        vertices_out=len(vertices),
        faces_out=len(faces),
    )
    return vertices, faces, report


def _drop_unused(vertices, faces):
    """(vertices, faces) without the vertices no face uses, the faces renumbered (int32 where it fits)."""
    used = np.zeros(len(vertices), dtype=bool)
    used[faces.ravel()] = True
    kept = int(used.sum())
    if kept == len(vertices):
        return vertices, faces
    new_index = np.cumsum(used, dtype=index_dtype(kept))
    new_index -= 1
    return vertices[used], np.take(new_index, faces)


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
