"""startinpy, the Delaunay triangulation library, behind the few calls the plugin makes of it.

startinpy numbers vertices from 1 in insertion order (its vertex 0 is the one
at infinity), merges a point closer than the snap tolerance in XY to a vertex
into it, and gives every finite triangle counter-clockwise.
"""

from typing import TYPE_CHECKING, Optional

import numpy as np

from .errors import CancelCheck, Progress, check_canceled

if TYPE_CHECKING:
    import startinpy

# points per startinpy call, between progress reports and cancel checks: measured, many small
# calls insert up to 20 % slower at 10M points than one call, 2M-point calls about as fast
INSERT_BATCH = 2_000_000
# startinpy merges points closer than this in XY (it refuses 0); exact duplicates are merged beforehand
SNAP_TOLERANCE = 1e-9


def insert_points(
    points: np.ndarray, progress: Optional[Progress] = None, is_canceled: Optional[CancelCheck] = None
) -> "startinpy.DT":
    """A startinpy DT of the points (n, 3), inserted in batches between progress reports and cancel checks."""
    import startinpy

    report = progress or (lambda fraction: None)
    dt = startinpy.DT()
    dt.snap_tolerance = SNAP_TOLERANCE
    for start in range(0, len(points), INSERT_BATCH):
        dt.insert(points[start : start + INSERT_BATCH])
        report(min(start + INSERT_BATCH, len(points)) / len(points))
        check_canceled(is_canceled)
    return dt


def vertex_count(dt: "startinpy.DT") -> int:
    """The vertices of the DT: fewer than the points inserted when the snap tolerance merged some."""
    return dt.number_of_vertices()


def vertex_points(dt: "startinpy.DT") -> np.ndarray:
    """(k, 3) float64 coordinates of the DT's vertices, in insertion order."""
    return dt.points[1:]


def finite_faces(dt: "startinpy.DT") -> np.ndarray:
    """startinpy's finite triangles (m, 3) as int64 indices from 0 (its vertex 0 is the one at infinity)."""
    faces = dt.triangles.view(np.int64)
    faces -= 1
    return faces


def hull_vertices(dt: "startinpy.DT") -> np.ndarray:
    """Every vertex on the convex hull, collinear ones too, as int64 (h,) indices from 0."""
    return dt.convex_hull().astype(np.int64) - 1
