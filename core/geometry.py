"""Geometry shared by the mesh computations: a local frame, face cross products, index types and block sizes."""

from typing import Iterator, Tuple

import numpy as np

BLOCK = 1 << 21  # faces per block where a computation would otherwise hold several (m, 3) temporaries
# rows per block of a chain of per-face arithmetic: its temporaries stay in the CPU cache, which made
# face_cross 2.5-3x faster than 2M-face blocks (bench/RESULTS.md)
CACHE_BLOCK = 1 << 14


def index_dtype(count: int) -> type:
    """int32 indices where they fit: half the memory and faster gathers than int64."""
    return np.int32 if count < 2**31 - 1 else np.int64


def take_rows(array: np.ndarray, rows: np.ndarray, overwrite: bool = False) -> np.ndarray:
    """array[rows] (k, ...); with overwrite, written over array's first k rows and returned as that view,
    so that no second copy outlives the call (the caller gives the array up)."""
    if not overwrite:
        return array[rows]
    array[: len(rows)] = array[rows]
    return array[: len(rows)]


def blocks(count: int, size: int = CACHE_BLOCK) -> Iterator[slice]:
    """Consecutive slices of `size` rows covering `count` rows."""
    return (slice(lo, min(lo + size, count)) for lo in range(0, count, size))


def corners(points: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(k, 3, d) the points (n, d) at each corner of faces (k, 3): np.take, 2-4x faster than points[faces]."""
    return np.take(points, faces, axis=0)


def squared_norms(rows: np.ndarray) -> np.ndarray:
    """(k,) x² + y² + z² of each row (k, 3), summed in that order as (rows**2).sum(axis=1) does, 2x faster."""
    return rows[:, 0] * rows[:, 0] + rows[:, 1] * rows[:, 1] + rows[:, 2] * rows[:, 2]


def dot_rows(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(k,) row-wise dot products of a and b (k, 3), in the order (a * b).sum(axis=1) sums them."""
    return a[:, 0] * b[:, 0] + a[:, 1] * b[:, 1] + a[:, 2] * b[:, 2]


def local_frame(vertices: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """(origin (3,), vertices (n, 3) minus origin): relative to the minimum corner, so national-grid
    coordinates keep their precision."""
    origin = column_min(vertices)
    return origin, vertices - origin


def column_min(values: np.ndarray) -> np.ndarray:
    """The minimum (c,) of each column of values (n, c), taken column by column: 4x faster than min(axis=0)."""
    return np.array([values[:, k].min() for k in range(values.shape[1])])


def cross_rows(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product (n, 3) of a and b (n, 3); column arithmetic is several times faster than np.cross."""
    out = np.empty_like(a)
    out[:, 0] = a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1]
    out[:, 1] = a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2]
    out[:, 2] = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return out


def face_cross(local_vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Un-normalised face normals (m, 3), cross products in the local frame, in cache-sized blocks.

    local_vertices (n, 3) float64, faces (m, 3) int.
    """
    cross = np.empty((len(faces), 3))
    for block in blocks(len(faces)):
        v0, v1, v2 = corners(local_vertices, faces[block]).transpose(1, 0, 2)
        cross[block] = cross_rows(v1 - v0, v2 - v0)
    return cross


def plan_edge_lengths(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(m, 3) plan (XY) lengths of each face's edges: column j joins corners j and j + 1."""
    return plan_measures(vertices, faces)[0]


def plan_circumradius(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(m,) radius of the circle through each face's corners in plan; inf for a face of zero plan area."""
    return plan_measures(vertices, faces)[1]


def plan_measures(vertices, faces):
    """(plan edge lengths (m, 3), plan circumradius (m,)) in one pass of cache-sized blocks."""
    lengths = np.empty((len(faces), 3))
    radius = np.empty(len(faces))
    with np.errstate(divide="ignore", invalid="ignore"):
        for block in blocks(len(faces)):
            a, b, c = corners(vertices, faces[block]).transpose(1, 0, 2)
            for j, (start, end) in enumerate(((a, b), (b, c), (c, a))):
                dx, dy = end[:, 0] - start[:, 0], end[:, 1] - start[:, 1]
                lengths[block, j] = np.sqrt(dx * dx + dy * dy)
            twice_area = np.abs((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))
            side = lengths[block]
            radius[block] = np.where(twice_area > 0, side[:, 0] * side[:, 1] * side[:, 2] / (2.0 * twice_area), np.inf)
    return lengths, radius
