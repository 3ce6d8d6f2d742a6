"""The Delaunay triangulation on two cores: a half in each process, then a checked merge.

startinpy holds the GIL while it inserts, so a second core needs a second
process: a child triangulates the points west of a seam (a vertical line a
little west of the median X) while this process triangulates those east of it. A half's triangle
whose circumcircle stays clear of the seam is empty of every point of both
halves, so it is a triangle of the whole TIN ("kept"). The rest of the TIN
(along the seam, along the hull, across gaps in the data) is made of the
vertices the kept triangles leave open (the "band"): it is the band's own
Delaunay triangulation, cut to the region the kept triangles do not cover by a
flood fill that stops at their open edges.

The merge is checked: every open edge met from the other side or lying on the
hull, the face count from Euler's formula, no point merged by the snap
tolerance, and the empty-circle test across every join (with the halves' and
the band's own triangles Delaunay, that makes the whole Delaunay). When a check
fails (cocircular points could make the halves and the band choose different
diagonals; none did in the tests, an exact grid included), the caller
triangulates in one process instead.
"""

import os
import threading
from typing import Optional, Sequence, Tuple

import numpy as np

from .errors import CancelCheck, Canceled, Progress, check_canceled
from .geometry import BLOCK, index_dtype
from .startin import finite_faces, hull_vertices, insert_points, vertex_count
from .workers.job_folder import job_folder
from .workers.launch import OnLevel, WorkerError, run_worker

TASK = "split_delaunay"  # this module, as the worker (core/workers/worker.py) finds it
# a kept triangle's circumcircle stays this share of the data's span away from the seam, so that
# rounding can only move a triangle into the band (costing time), never out of it
SEAM_MARGIN = 1e-7
# the empty-circle test across the joins is in floating point: a violation must exceed this share of
# the quad's size to the 4th power, so exactly cocircular points pass
INCIRCLE_TOLERANCE = 1e-9
# the child's share of the points: a little under half, as it also starts Python and passes files
WEST_SHARE = 0.45


class SplitFailed(Exception):
    """The two-process triangulation could not be used; the message says why."""


def seam_x(vertices: np.ndarray) -> float:
    """The X of the vertical seam, at the WEST_SHARE quantile of the points' X."""
    return float(np.quantile(vertices[:, 0], WEST_SHARE))


def clear_of_seam(
    x: np.ndarray, y: np.ndarray, faces: np.ndarray, seam: float, west: bool, margin: float
) -> np.ndarray:
    """Whether (m,) bool each face's circumcircle lies wholly west (or east) of the seam, by more than margin."""
    clear = np.empty(len(faces), dtype=bool)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for lo in range(0, len(faces), BLOCK):  # blocks bound the memory of the temporaries
            block = faces[lo : lo + BLOCK]
            ax, ay = x[block[:, 0]], y[block[:, 0]]
            bx, by = x[block[:, 1]] - ax, y[block[:, 1]] - ay
            cx, cy = x[block[:, 2]] - ax, y[block[:, 2]] - ay
            b2, c2 = bx * bx + by * by, cx * cx + cy * cy
            twice_area = 2.0 * (bx * cy - by * cx)
            ux = (cy * b2 - by * c2) / twice_area  # circumcentre relative to the first vertex
            uy = (bx * c2 - cx * b2) / twice_area
            radius = np.hypot(ux, uy)
            centre = (ax - seam) + ux
            # NaN (a degenerate face) compares false: into the band
            clear[lo : lo + BLOCK] = (centre + radius < -margin) if west else (centre - radius > margin)
    return clear


def triangulate_half(
    points: np.ndarray,
    seam: float,
    west: bool,
    margin: float,
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
) -> Tuple[np.ndarray, np.ndarray, np.ndarray, int]:
    """startinpy's TIN of one half, split for the merge: (kept, border, band, merged), indices into points.

    kept: the faces whose circumcircle is clear of the seam; band: the vertices
    of the others and of the hull (whose outer side is open too); border: the
    kept faces with two or more band vertices, the only ones that can have an
    open edge. merged counts the points startinpy snapped onto others; when it
    is not 0 the indices do not match the rows of points and the split fails.
    """
    dt = insert_points(points, progress, is_canceled)
    merged = len(points) - vertex_count(dt)
    faces = finite_faces(dt)
    hull = hull_vertices(dt)
    del dt
    clear = clear_of_seam(points[:, 0], points[:, 1], faces, seam, west, margin)
    in_band = np.zeros(len(points), dtype=bool)
    in_band[faces[~clear].ravel()] = True
    in_band[hull] = True
    kept = faces[clear]
    band_corners = sum(in_band[kept[:, k]].astype(np.int8) for k in range(3))
    return kept, kept[band_corners >= 2], np.flatnonzero(in_band), merged


def run_job(job: dict, progress: Progress, on_level: OnLevel) -> None:
    """The worker's task: the west half's TIN from job["input"] into job["output"] (.npz)."""
    points = np.load(job["input"])
    os.remove(job["input"])  # read: should the kernel kill this process with its parent, less is left behind
    kept, border, band, merged = triangulate_half(points, job["seam"], True, job["margin"], progress)
    with open(job["output"], "wb") as handle:  # int32 where it fits: half the transfer file
        np.savez(handle, kept=kept.astype(index_dtype(len(points))), border=border, band=band, merged=merged)


def load_half(path: str) -> Tuple[np.ndarray, np.ndarray, np.ndarray, int]:
    """The child's (kept, border, band, merged), as triangulate_half gives them."""
    with np.load(path) as data:
        return data["kept"], data["border"], data["band"], int(data["merged"])


def _directed_edges(faces):
    """Each face's edges (a, b), (b, c), (c, a) in rows 3i..3i+2, with the vertex opposite each."""
    return faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), faces[:, [2, 0, 1]].ravel()


class _EdgeIndex:
    """Rows of directed edges by (a, b), for vectorised lookup."""

    def __init__(self, edges, count):
        self.count = count
        keys = self.keys(edges)
        self.order = np.argsort(keys)
        self.sorted = keys[self.order]

    def keys(self, edges):
        return edges[:, 0] * self.count + edges[:, 1]

    def find(self, edges):
        """The row of each edge, or -1."""
        if len(self.sorted) == 0:
            return np.full(len(edges), -1, dtype=np.int64)
        keys = self.keys(edges)
        at = np.minimum(np.searchsorted(self.sorted, keys), len(self.sorted) - 1)
        return np.where(self.sorted[at] == keys, self.order[at], -1)


def _violates_empty_circle(vertices, a, b, c, d):
    """Whether d lies clearly inside the circle through a, b, c (counter-clockwise), per row."""
    ad, bd, cd = (vertices[v, :2] - vertices[d, :2] for v in (a, b, c))
    ad2, bd2, cd2 = ((w * w).sum(axis=1) for w in (ad, bd, cd))
    det = (
        ad2 * (bd[:, 0] * cd[:, 1] - cd[:, 0] * bd[:, 1])
        + bd2 * (cd[:, 0] * ad[:, 1] - ad[:, 0] * cd[:, 1])
        + cd2 * (ad[:, 0] * bd[:, 1] - bd[:, 0] * ad[:, 1])
    )
    size = np.maximum(np.maximum(ad2, bd2), cd2)
    return det > INCIRCLE_TOLERANCE * size * size


def merge(vertices: np.ndarray, halves: Sequence[tuple], is_canceled: Optional[CancelCheck] = None) -> np.ndarray:
    """The whole TIN's faces (m, 3) int64 from the halves' (offset, kept, border, band), indices from their offset.

    Raises SplitFailed when a check fails.
    """
    count = len(vertices)
    in_band = np.zeros(count, dtype=bool)
    for offset, _, _, band in halves:
        in_band[offset + band] = True
    border = np.concatenate([offset + border for offset, _, border, _ in halves])
    band = np.flatnonzero(in_band)  # in each half's Morton order: a fast insertion
    dt = insert_points(vertices[band])
    if vertex_count(dt) != len(band):
        raise SplitFailed("points along the seam lie within the snap tolerance of each other")
    band_faces = band[finite_faces(dt)]
    hull_count = len(hull_vertices(dt))  # the band holds every hull point of the whole set
    del dt
    check_canceled(is_canceled)

    # open edges of the kept triangles: between two band vertices, no kept triangle on the other side
    edges, opposite = _directed_edges(border)
    between = in_band[edges].all(axis=1)
    edges, opposite = edges[between], opposite[between]
    open_ = _EdgeIndex(edges, count).find(edges[:, ::-1]) < 0
    edges, opposite = edges[open_], opposite[open_]

    band_edges, band_opposite = _directed_edges(band_faces)
    index = _EdgeIndex(band_edges, count)
    near, far = index.find(edges), index.find(edges[:, ::-1])
    if (near < 0).any():
        raise SplitFailed(f"{int((near < 0).sum()):,} open edges of the kept triangles are not in the band's TIN")
    joins = far >= 0  # the others lie on the hull
    if _violates_empty_circle(
        vertices, edges[joins, 0], edges[joins, 1], opposite[joins], band_opposite[far[joins]]
    ).any():
        raise SplitFailed("a triangle across the seam fails the empty-circle test")

    neighbour = index.find(band_edges[:, ::-1])
    passable = neighbour >= 0
    passable[near] = passable[far[joins]] = False
    neighbour_face = neighbour // 3
    filled = np.zeros(len(band_faces), dtype=bool)
    frontier = np.unique(far[joins] // 3)
    while len(frontier):
        filled[frontier] = True
        rows = (frontier[:, None] * 3 + np.arange(3)).ravel()
        rows = rows[passable[rows]]
        frontier = np.unique(neighbour_face[rows][~filled[neighbour_face[rows]]])
        check_canceled(is_canceled)
    faces = _joined([(offset, kept) for offset, kept, _, _ in halves] + [(0, band_faces[filled])])
    expected = 2 * count - 2 - hull_count  # Euler's formula for a triangulated point set
    if len(faces) != expected:
        raise SplitFailed(f"the merge has {len(faces):,} faces where a TIN of these points has {expected:,}")
    return faces


def _joined(parts: Sequence[Tuple[int, np.ndarray]]) -> np.ndarray:
    """(m, 3) int64: the faces of each (offset, faces) part, their indices moved by the offset.

    Filled in place: concatenating offset + kept.astype(int64) held two int64
    copies of a half next to the whole (about 0.8 GB more at 32M faces).
    """
    faces = np.empty((sum(len(part) for _, part in parts), 3), dtype=np.int64)
    start = 0
    for offset, part in parts:
        stop = start + len(part)
        faces[start:stop] = part
        faces[start:stop] += offset
        start = stop
    return faces


def triangulate_split(
    vertices: np.ndarray,
    interpreter: str,
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
    temp_dir: Optional[str] = None,
) -> np.ndarray:
    """faces (m, 3) int64 of the TIN of vertices (n, 3), its west half made by a child process.

    vertices are reordered in place, the west half's first, each half in its
    former order: a reordered copy would live on beside them while both halves
    triangulate (384 MB at 16M points). A failed split leaves them reordered.
    faces are counter-clockwise. vertices must be distinct in XY and in a
    spatially coherent order. Raises SplitFailed when the child cannot run or a
    check of the merge fails, and Canceled when is_canceled() turns true (the
    child is killed then).
    """
    report = progress or (lambda fraction: None)
    seam = seam_x(vertices)
    west = vertices[:, 0] < seam
    west_count = int(west.sum())
    if min(west_count, len(vertices) - west_count) < 3:
        raise SplitFailed("the points do not spread on both sides of a seam")
    vertices[:] = vertices[np.concatenate([np.flatnonzero(west), np.flatnonzero(~west)])]
    del west
    margin = SEAM_MARGIN * max(np.ptp(vertices[:, 0]), np.ptp(vertices[:, 1]))
    try:
        west_half, east = _halves(vertices, west_count, seam, margin, interpreter, report, is_canceled, temp_dir)
    except OSError as exc:  # the temporary files: a full or unwritable temporary folder
        raise SplitFailed(f"the files for the second process: {exc}") from exc
    if west_half[3] or east[3]:
        raise SplitFailed("startinpy merged points within the snap tolerance")
    report(0.85)
    return merge(vertices, [(0, *west_half[:3]), (west_count, *east[:3])], is_canceled)


def _halves(vertices, west_count, seam, margin, interpreter, report, is_canceled, temp_dir):
    """triangulate_half of the west part in the child and of the east part here, at the same time."""
    stop = threading.Event()
    launched = threading.Event()
    outcome = {}
    with job_folder("tin", temp_dir) as folder:
        job = {
            "task": TASK,
            "folder": folder,
            "scratch": folder,
            "input": os.path.join(folder, "west.npy"),
            "output": os.path.join(folder, "west.npz"),
            "seam": seam,
            "margin": margin,
        }
        np.save(job["input"], vertices[:west_count])

        def child():
            try:
                run_worker(interpreter, job, is_canceled=stop.is_set, started=launched.set)
            except (WorkerError, Canceled) as exc:
                outcome["error"] = exc
            finally:
                launched.set()

        runner = threading.Thread(target=child, name="tinedges-west-half", daemon=True)
        runner.start()
        launched.wait()  # before this process holds the GIL in startinpy for seconds
        try:
            east = triangulate_half(vertices[west_count:], seam, False, margin, lambda f: report(0.8 * f), is_canceled)
            while runner.is_alive():
                runner.join(0.1)
                check_canceled(is_canceled)
        except BaseException:
            stop.set()
            raise
        finally:
            runner.join()
        if "error" in outcome:
            raise SplitFailed(f"the second process failed: {outcome['error']}")
        return load_half(job["output"]), east
