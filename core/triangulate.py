"""2.5D Delaunay triangulation (TIN) of terrain points with startinpy.

startinpy inserts points one by one and walks from the last triangle to the
next point, so the insertion order decides the speed: in Morton (Z-order)
order a million points take about 2 s, in random order minutes. The Morton
sort also brings equal XY positions together, which makes merging duplicates
exact and cheap.
"""

from dataclasses import dataclass
from typing import List, Optional, Sequence, Tuple

import numpy as np

from .errors import CancelCheck, MeshError, Progress, check_canceled
from .geometry import BLOCK, blocks, take_rows
from .hull import peel_hull
from .i18n import Message
from .split_delaunay import SplitFailed, triangulate_split
from .startin import finite_faces, insert_points, vertex_count, vertex_points
from .tin_cleaning import DEFAULT_CLEANING, peel_line

DUPLICATE_RULES = ("lowest", "highest", "first")
# below this many points the second process's start-up (about 0.15 s) outweighs what the split saves
# (measured: 150k points 0.39 s in one process, 0.45 s split; 490k points 1.54 s, 1.09 s)
SPLIT_MIN_POINTS = 250_000
TWO_CORES = Message("Triangulated on two cores (the western part of the points in a second Python process)")
MORTON_BITS = 16  # per axis: 65,536² cells, ample for an insertion order, and codes fit uint32


@dataclass(frozen=True)
class Tin:
    vertices: np.ndarray  # (n, 3) float64, the input coordinates unchanged
    faces: np.ndarray  # (m, 3) int64, counter-clockwise in XY (normals up), as startinpy gives them
    points_in: int
    merged_duplicates: int  # points dropped because another had the same XY (or lay within SNAP_TOLERANCE)
    long_faces_removed: int  # faces with an XY edge longer than the maximum
    orphaned_vertices: int  # vertices left without a face by the removals, dropped
    note: Optional[Message] = None  # on how many cores it was triangulated, and why on one if a split failed
    hull_faces_removed: int = 0  # slivers and long triangles peeled from the hull (core/hull.py)
    peel_radius: float = 0.0  # the circumradius above which they were peeled; 0: no peel

    def lines(self) -> List[Message]:
        """The TIN's counts as log lines."""
        text = [
            Message("{:,} points; {:,} duplicate XY points merged", self.points_in, self.merged_duplicates),
            Message("TIN: {:,} vertices, {:,} faces", len(self.vertices), len(self.faces)),
        ] + ([self.note] if self.note else [])
        if self.peel_radius:
            text.insert(1, peel_line(self.hull_faces_removed, self.peel_radius))
        if self.long_faces_removed:
            text.insert(1, Message("Removed {:,} faces with an edge over the maximum length", self.long_faces_removed))
        if self.orphaned_vertices:
            text.insert(1, Message("Dropped {:,} vertices left without a face", self.orphaned_vertices))
        return text


def _spread_table():
    """Each 16-bit value with a zero bit inserted between its bits, for Morton interleaving by lookup."""
    v = np.arange(2**MORTON_BITS, dtype=np.uint32)
    for shift, mask in ((8, 0x00FF00FF), (4, 0x0F0F0F0F), (2, 0x33333333), (1, 0x55555555)):
        v = (v | (v << np.uint32(shift))) & np.uint32(mask)
    return v


_SPREAD = _spread_table()


def morton_codes(xyz: np.ndarray) -> np.ndarray:
    """Z-order codes (n,) uint32 of the XY positions of xyz (n, 3), on a 2^16 grid over the larger span
    from the minimum corner.

    Two table lookups a point (measured at 1M points: 0.025 s, against 0.09 s for spreading 32-bit
    cells by shifts after a minimum over axis 0).
    """
    x, y = xyz[:, 0], xyz[:, 1]
    x_low, y_low = x.min(), y.min()  # column by column: a reduction over axis 0 of xyz[:, :2] is 5x slower
    span = float(max(x.max() - x_low, y.max() - y_low))
    scale = (2**MORTON_BITS - 1) / span if span > 0 else 0.0
    codes = _SPREAD[((y - y_low) * scale).astype(np.uint16)]
    codes <<= np.uint32(1)
    codes |= _SPREAD[((x - x_low) * scale).astype(np.uint16)]
    return codes


def spatial_order_unique(xyz: np.ndarray, duplicates: str = "lowest") -> np.ndarray:
    """Indices (k,) of one point of xyz (n, 3) per distinct XY, in Morton order.

    Among points with the same XY the rule keeps the lowest Z, the highest Z or
    the first in input order. Points of one Morton cell sit together after the
    sort; only those cells are sorted again by exact X, Y and the rule.
    """
    if duplicates not in DUPLICATE_RULES:
        raise MeshError(Message("Unknown duplicate rule '{}': use one of {}", duplicates, ", ".join(DUPLICATE_RULES)))
    codes = morton_codes(xyz)
    order = np.argsort(codes, kind="stable")  # measured faster than the default on uint32 codes
    codes = codes[order]
    same_cell = np.flatnonzero(codes[1:] == codes[:-1])
    keep = np.ones(len(order), dtype=bool)
    if len(same_cell):
        slots = np.union1d(same_cell, same_cell + 1)
        rows = order[slots]
        rule_key = {"lowest": xyz[rows, 2], "highest": -xyz[rows, 2], "first": rows}[duplicates]
        rows = rows[np.lexsort((rule_key, xyz[rows, 1], xyz[rows, 0], codes[slots]))]
        order[slots] = rows
        # within a cell, a point repeats the one before it when its X and Y are equal
        xy = xyz[rows, :2]
        repeat = np.zeros(len(rows), dtype=bool)
        repeat[1:] = (codes[slots[1:]] == codes[slots[:-1]]) & (xy[1:] == xy[:-1]).all(axis=1)
        keep[slots[repeat]] = False
    return order[keep]


def _as_complex(xy):
    """Each exact (x, y) as one complex number, for vectorised row matching."""
    return np.ascontiguousarray(xy[:, :2]).view(np.complex128).ravel()


def _insert(points, progress, is_canceled):
    """(vertices, faces) of the Delaunay triangulation in this process.

    The snap tolerance can merge distinct points (core/startin.py); the
    vertices are then the first of each, in order.
    """
    dt = insert_points(points, progress, is_canceled)
    if vertex_count(dt) != len(points):
        points = points[np.isin(_as_complex(points), _as_complex(vertex_points(dt)))]
    return points, finite_faces(dt)


def _delaunay(vertices, interpreter, progress, is_canceled):
    """(vertices, faces, note): on two cores when an interpreter is given and the points are many.

    The note says that two cores did the work, or why one did it after all
    (the split's checks failed, or its child could not run); "" when no split
    was tried.
    """
    if interpreter and len(vertices) >= SPLIT_MIN_POINTS:
        try:
            return vertices, triangulate_split(vertices, interpreter, progress, is_canceled), TWO_CORES
        except SplitFailed as exc:
            note = Message("Triangulated in one process: the split over two cores failed ({})", str(exc))
        return (*_insert(vertices, progress, is_canceled), note)
    return (*_insert(vertices, progress, is_canceled), "")


def _long_faces(vertices, faces, max_edge_length):
    """Faces with an edge longer than max_edge_length in plan view (XY)."""
    x, y = vertices[:, 0], vertices[:, 1]
    limit = max_edge_length**2
    long_edge = np.zeros(len(faces), dtype=bool)
    for block in blocks(len(faces), BLOCK):  # blocks bound the temporaries of the gathers
        for i in range(3):
            a, b = faces[block, i], faces[block, (i + 1) % 3]
            long_edge[block] |= (x[a] - x[b]) ** 2 + (y[a] - y[b]) ** 2 > limit
    return long_edge


def triangulate(
    points: np.ndarray,
    duplicates: str = "lowest",
    max_edge_length: float = DEFAULT_CLEANING.max_edge_length,
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
    interpreter: Optional[str] = None,
    peel_hull_faces: bool = DEFAULT_CLEANING.peel_hull,
    overwrite_points: bool = False,
) -> Tin:
    """2.5D Delaunay TIN of (n, 3) points; max_edge_length > 0 drops faces with a longer XY edge.

    peel_hull_faces removes the hull's slivers and long triangles by the data's
    own point spacing (core/hull.py), after the maximum edge length; both are
    core.tin_cleaning.CleaningOptions, whose defaults these are.

    The output vertices are the input rows themselves, so national-grid
    coordinates keep every digit; startinpy's exact predicates need no shift
    to a local origin (measured: the same triangles, no slower). With a Python
    interpreter (core.workers.interpreter.find_interpreter), many points are triangulated
    on two cores (core/split_delaunay.py). overwrite_points lets the vertices
    be written over the rows of points (as scipy's overwrite_a): a caller that
    needs points no more saves a copy of them (384 MB at 16M points).
    """
    report = progress or (lambda fraction: None)
    points = np.asarray(points, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 3:
        raise MeshError(Message("Points must be an (n, 3) array of X, Y, Z, not of shape {}", points.shape))
    if not np.isfinite(points).all():
        bad = int((~np.isfinite(points).all(axis=1)).sum())
        raise MeshError(Message("{:,} points have NaN or infinite coordinates", bad))
    if max_edge_length < 0:
        raise MeshError(Message("The maximum edge length must be 0 (off) or positive, not {}", max_edge_length))
    keep = spatial_order_unique(points, duplicates)
    report(0.1)
    check_canceled(is_canceled)
    if len(keep) < 3:
        raise MeshError(Message("A TIN needs at least 3 points at distinct XY positions; there are {}", len(keep)))

    vertices = take_rows(points, keep, overwrite_points)
    del keep
    vertices, faces, note = _delaunay(vertices, interpreter, lambda f: report(0.1 + 0.8 * f), is_canceled)
    if len(faces) == 0:
        raise MeshError(Message("All {:,} points lie on one line in XY: they form no triangle", len(vertices)))

    long_edge = _long_faces(vertices, faces, max_edge_length) if max_edge_length > 0 else np.zeros(len(faces), bool)
    if long_edge.all():
        raise MeshError(
            Message("Every triangle has an edge longer than {:g}: raise the maximum edge length", max_edge_length)
        )
    faces = faces[~long_edge]
    peel = peel_hull(vertices, faces) if peel_hull_faces else None
    if peel is not None:
        faces = faces[peel.keep]
    merged = len(points) - len(vertices)
    vertices, faces, orphaned = drop_unused_vertices(vertices, faces)
    report(1.0)
    return Tin(
        vertices=vertices,
        faces=faces,
        points_in=len(points),
        merged_duplicates=merged,
        long_faces_removed=int(long_edge.sum()),
        orphaned_vertices=orphaned,
        note=note,
        hull_faces_removed=peel.removed if peel else 0,
        peel_radius=peel.radius if peel else 0.0,
    )


def drop_unused_vertices(vertices: np.ndarray, faces: np.ndarray) -> Tuple[np.ndarray, np.ndarray, int]:
    """(vertices, faces, dropped): the vertices no face uses removed, the faces renumbered."""
    used = np.zeros(len(vertices), dtype=bool)
    used[faces.ravel()] = True
    dropped = int((~used).sum())
    if dropped:
        vertices = vertices[used]
        faces = (np.cumsum(used) - 1)[faces]
    return vertices, faces, dropped


def grid_points(
    values: np.ndarray,
    valid: np.ndarray,
    transform: Sequence[float],
    first_row: int = 0,
    first_col: int = 0,
) -> np.ndarray:
    """(k, 3) points of the valid cells of a height grid values (rows, cols), at their centres.

    transform is GDAL's geotransform of the whole grid, (x0, x per column, x per row, y0, y per column,
    y per row), so a rotated grid's cells land where they are; values starts at first_row, first_col of it.
    """
    rows, cols = np.nonzero(valid)
    row, col = rows + (first_row + 0.5), cols + (first_col + 0.5)
    x = transform[0] + col * transform[1] + row * transform[2]
    y = transform[3] + col * transform[4] + row * transform[5]
    return np.column_stack([x, y, values[rows, cols]])
