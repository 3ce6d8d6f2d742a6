"""Well-known-binary geometries built with numpy, many at once.

Building the bytes here keeps Python work per feature to one slice.
"""

import struct
from typing import List

import numpy as np

LINESTRING_Z = 1002
POLYGON_Z = 1003


def segments_wkb(start: np.ndarray, end: np.ndarray) -> List[bytes]:
    """LineStringZ WKB of each segment start[i] -> end[i] ((k, 3) arrays)."""
    rec = np.empty(len(start), dtype=[("order", "u1"), ("type", "<u4"), ("n", "<u4"), ("xyz", "<f8", (6,))])
    rec["order"], rec["type"], rec["n"] = 1, LINESTRING_Z, 2
    rec["xyz"] = np.hstack([start, end])
    return _split(rec.tobytes(), rec.itemsize, len(rec))


def triangles_wkb(corners: np.ndarray) -> List[bytes]:
    """PolygonZ WKB of each triangle (k, 3, 3), as a closed ring of four points."""
    rec = np.empty(
        len(corners), dtype=[("order", "u1"), ("type", "<u4"), ("rings", "<u4"), ("n", "<u4"), ("xyz", "<f8", (12,))]
    )
    rec["order"], rec["type"], rec["rings"], rec["n"] = 1, POLYGON_Z, 1, 4
    rec["xyz"] = np.concatenate([corners, corners[:, :1]], axis=1).reshape(len(corners), 12)
    return _split(rec.tobytes(), rec.itemsize, len(rec))


def linestring_wkb(points: np.ndarray) -> bytes:
    """LineStringZ WKB of one polyline (p, 3)."""
    return struct.pack("<BII", 1, LINESTRING_Z, len(points)) + np.ascontiguousarray(points, "<f8").tobytes()


def _split(blob, size, count):
    return [blob[i * size : (i + 1) * size] for i in range(count)]
