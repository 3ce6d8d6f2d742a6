"""Geometry shared by the mesh computations: a local frame, face cross products, index types and block size."""

from typing import Tuple, Union

import numpy as np

BLOCK = 1 << 21  # faces per block where a computation would otherwise hold several (m, 3) temporaries


def index_dtype(count: int) -> type:
    """int32 indices where they fit: half the memory and faster gathers than int64."""
    return np.int32 if count < 2**31 - 1 else np.int64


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


def face_cross(
    local_vertices: np.ndarray, faces: np.ndarray, longest: bool = False
) -> Union[np.ndarray, Tuple[np.ndarray, np.ndarray]]:
    """Un-normalised face normals (m, 3), cross products in the local frame, in blocks to bound memory.

    local_vertices (n, 3) float64, faces (m, 3) int. With longest=True also the
    squared length (m,) of each face's longest edge.
    """
    cross = np.empty((len(faces), 3))
    longest2 = np.empty(len(faces)) if longest else None
    for lo in range(0, len(faces), BLOCK):
        block = faces[lo : lo + BLOCK]
        v0, v1, v2 = (local_vertices[block[:, i]] for i in range(3))
        e01, e02 = v1 - v0, v2 - v0
        cross[lo : lo + BLOCK] = cross_rows(e01, e02)
        if longest:
            longest2[lo : lo + BLOCK] = np.maximum(
                np.maximum((e01**2).sum(axis=1), (e02**2).sum(axis=1)), ((v2 - v1) ** 2).sum(axis=1)
            )
    return (cross, longest2) if longest else cross
