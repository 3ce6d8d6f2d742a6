"""One tile of a region run: its points with a halo, TIN, optional levels, edges, persistence, clipped to its core.

It runs in a plain Python (the plugin's worker child, core/workers/worker.py, or a
Dask worker), never in QGIS's process, since the levels need pymeshlab. Levels,
edges and persistence come from core/hierarchy_run.py, as on every route. The
result is one .npz in the output folder, written atomically, holding the
edges whose midpoint lies in the tile's core and the tile's figures.

Why the result is exact along the cuts: a triangle of the tile's TIN whose
circumcircle lies where the tile sees every point of the region (the box it
read, or beyond the region's bounds, where there are none) is empty of the
region's points too, so it is a triangle of the region's TIN. When every
triangle over the core is such a one, the two TINs are the same over the core
and so are the edges whose midpoint is in it, with the same angles. The tile
counts the triangles over its core for which this is not shown
(`unverified_faces`, a conservative count: it holds the slivers of the
region's outer hull, whose huge circles reach past the halo). The tile's TIN is
cleaned as every route cleans (core/tin_cleaning.py: the maximum edge length, off by
default, and the hull peel), and the peel judges each triangle by the spacing of its own
corners (core/hull.py), so a tile peels its part of the region's outline as the region's
TIN does, and its halo's outline lies where no edge is kept. With the defaults, a 3x3
uneven cut of the quarry sample gives the single default run's edges
(tests/test_core_region.py).
"""

import json
import os
import time
from dataclasses import asdict, dataclass
from typing import Dict, Optional, Sequence, Tuple

import numpy as np

from ..errors import CancelCheck, MeshError, Progress
from ..hysteresis import DEFAULT_THRESHOLD, default_low_threshold
from ..stability import DEFAULT_NOISE, DEFAULT_RUNS, StabilityCheck
from ..tin_cleaning import DEFAULT_CLEANING
from .layout import in_core

# metres: exact detection on IGN's sample cut 2x2, and with levels the edge density near the cuts within 8 % of
# a global decimation's (bench/RESULTS.md)
DEFAULT_HALO = 50.0
RESULT_ARRAYS = ("start", "end", "angle_deg", "convexity", "face_a", "face_b", "level", "persistence")
NO_PERSISTENCE = -1  # coarser levels' edges have no persistence of their own
TASK = "region.job"  # this module, as the worker (core/workers/worker.py) finds it


@dataclass(frozen=True)
class TileParams:
    """What a tile's result depends on besides its points; the manifest is keyed by it."""

    classes: tuple = (2,)
    halo: float = DEFAULT_HALO
    max_edge_length: float = DEFAULT_CLEANING.max_edge_length
    peel_hull: bool = DEFAULT_CLEANING.peel_hull
    threshold: float = DEFAULT_THRESHOLD
    low_threshold: Optional[float] = None  # hysteresis down to it (0 = off); None: core.hysteresis's default rule
    convexity: str = "all"
    levels: str = ""  # decimation steps after the tile's TIN (core.levels.parse_levels); "" = none
    tolerance: float = 0.0  # persistence match distance (XY); 0 = core.hierarchy.default_tolerance
    write_meshes: bool = False
    stability_runs: int = DEFAULT_RUNS  # core/stability.py: the coarse levels decimated again this often (0 = off)
    stability_noise: float = DEFAULT_NOISE  # ± z of those runs

    @property
    def low(self) -> float:
        """The low threshold of hysteresis, 0 for none: the one given, else half the threshold by default."""
        return default_low_threshold(self.threshold) if self.low_threshold is None else self.low_threshold

    def as_job(self) -> dict:
        return {**asdict(self), "classes": list(self.classes)}

    @classmethod
    def from_job(cls, values: dict) -> "TileParams":
        return cls(**{**values, "classes": tuple(values["classes"])})


def read_halo_points(
    sources: Sequence[str],
    classes: Sequence[int],
    box: Sequence[float],
    is_canceled: Optional[CancelCheck] = None,
) -> Tuple[np.ndarray, Tuple[int, int]]:
    """(n, 3) points of the classes inside box from the tile (first) and its neighbours; (own, halo) counts."""
    from ..pointcloud import read_class_points

    parts = []
    for number, path in enumerate(sources):
        parts.append(read_class_points(path, classes, box, is_canceled=is_canceled, allow_empty=number > 0).xyz)
    return np.concatenate(parts), (len(parts[0]), sum(len(p) for p in parts[1:]))


def circumcircles(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """Centres (k, 2) and radii (k,) of the triangles' circumcircles in XY; infinite for degenerate ones."""
    u, v = b - a, c - a
    d = 2.0 * (u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0])
    uu, vv = (u**2).sum(axis=1), (v**2).sum(axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        centre = np.column_stack([v[:, 1] * uu - u[:, 1] * vv, u[:, 0] * vv - v[:, 0] * uu]) / d[:, None]
    radius = np.where(d != 0, np.hypot(centre[:, 0], centre[:, 1]), np.inf)
    return a + np.nan_to_num(centre), radius


def _box_distance(centre, box):
    """(k,) XY distance from points (k, 2) to a box (x0, y0, x1, y1)."""
    gap = np.maximum(np.maximum(box[:2] - centre, centre - box[2:]), 0.0)
    return np.hypot(gap[:, 0], gap[:, 1])


def unverified_faces(
    vertices: np.ndarray,
    faces: np.ndarray,
    core: Sequence[float],
    read_box: Sequence[float],
    region: Sequence[float],
) -> int:
    """How many faces over the core have a circumcircle reaching where the tile did not read the points.

    That is the region's bounds outside the box the tile read: up to four
    strips, each tested against the circles exactly (beyond the region's
    bounds there are no points).
    """
    origin = vertices[:, :2].min(axis=0)
    xy = vertices[:, :2] - origin
    shift = np.r_[origin, origin]
    core, read_box, region = (np.asarray(box, dtype=np.float64) - shift for box in (core, read_box, region))
    a, b, c = xy[faces[:, 0]], xy[faces[:, 1]], xy[faces[:, 2]]
    low, high = np.minimum(np.minimum(a, b), c), np.maximum(np.maximum(a, b), c)
    over = (high[:, 0] >= core[0]) & (low[:, 0] <= core[2]) & (high[:, 1] >= core[1]) & (low[:, 1] <= core[3])
    centre, radius = circumcircles(a[over], b[over], c[over])
    leaves = np.zeros(len(centre), dtype=bool)
    for axis in (0, 1):
        for side, box in ((0, region.copy()), (1, region.copy())):
            edge = read_box[axis + 2 * side]
            box[axis + 2 * (1 - side)] = edge  # the strip of the region beyond that side of the read box
            if box[axis] < box[axis + 2]:
                leaves |= _box_distance(centre, box) <= radius
    return int(leaves.sum())


def _decimate_from(params):
    """The tile's decimation, MeshLab's QECD in this process (a tile already runs in a worker): the levels
    after level `number` (0: the tile's TIN) from that level, held to `reference` (None: its own outline), a
    hierarchy_run.Redecimate; none without levels after it."""
    from ..levels import parse_levels

    steps = parse_levels(params.levels) if params.levels else ()

    def decimate_from(number, vertices, faces, reference, progress, is_canceled):
        if not steps[number:]:
            return []
        from ..decimate import decimate_levels

        try:
            found = decimate_levels(
                vertices, faces, steps[number:], progress=progress, is_canceled=is_canceled, reference=reference
            )
            return [(v, f) for v, f, _ in found]
        except ImportError as exc:
            raise MeshError(f"The decimation levels need pymeshlab in the Python that runs the tiles: {exc}") from exc

    return decimate_from


def _hierarchy(vertices, faces, params, progress, is_canceled):
    """The tile's TIN (level 0) and levels measured, and the TIN's edges' persistence (hierarchy_run, as every
    route runs the hierarchy), without the summary's figures."""
    from ..hierarchy_run import HierarchySettings, hierarchy_workflow

    settings = HierarchySettings(
        threshold=params.threshold,
        convexity=params.convexity,
        low=params.low,
        tolerance=params.tolerance,
        stability=StabilityCheck(params.stability_runs, params.stability_noise),
    )
    decimate_from = _decimate_from(params)
    return hierarchy_workflow(
        vertices,
        faces,
        lambda v, f, report, canceled: decimate_from(0, v, f, None, report, canceled),
        settings,
        first=0,
        summary=False,
        progress=progress,
        is_canceled=is_canceled,
        redecimate=decimate_from,
    )


def _edges(found):
    """Each level's edges as RESULT_ARRAYS, with their level number (the TIN is level 0, as in the paper's
    Tab. 3); the TIN's have their persistence across the levels, when there are levels."""
    coarser = len(found.levels) > 1
    edges = []
    for level in found.levels:
        count = len(level.angle)
        persistence = found.persistence.levels if level.number == 0 and coarser else np.full(count, NO_PERSISTENCE)
        edges.append(
            {
                "start": level.start,
                "end": level.end,
                "angle_deg": level.angle,
                "convexity": level.convexity,
                "face_a": level.face_a,
                "face_b": level.face_b,
                "level": np.full(count, level.number),
                "persistence": persistence,
            }
        )
    return edges


def _clip(edges, core):
    """The edges whose XY midpoint lies in the half-open core."""
    keep = in_core(0.5 * (edges["start"][:, :2] + edges["end"][:, :2]), core)
    return {name: values[keep] for name, values in edges.items()}


def _write_meshes(job, meshes):
    """Each level's faces whose centroid lies in the core, as PLY files named after the tile and level."""
    from ..mesh_io import write_ply

    names = []
    for number, (vertices, faces) in enumerate(meshes):
        centroid = vertices[faces].mean(axis=1)
        kept = faces[in_core(centroid[:, :2], job["core"])]
        used, kept = np.unique(kept, return_inverse=True)
        name = f"{job['name']}-level-{number}.ply"
        write_ply(os.path.join(job["meshes"], name), vertices[used], kept.reshape(-1, 3), job.get("crs") or None)
        names.append(name)
    return names


def cut_vertices(vertices: np.ndarray, read_box: Sequence[float], region: Sequence[float], halo: float):
    """(n,) uint8: a bit for each side of the read box that cuts through the region that the vertex lies
    within half the halo of.

    A tile's hull along a cut is no data edge: the peel starts from no hull edge whose ends lie along the
    same cut, or a gap the cut runs through would be peeled into the core, where the region's TIN spans
    it. A hull edge from one cut to another runs along the region's outline, and starts one.
    """
    near = np.zeros(len(vertices), dtype=np.uint8)
    for axis in (0, 1):
        if read_box[axis] > region[axis]:
            near |= np.where(vertices[:, axis] < read_box[axis] + 0.5 * halo, 1 << axis, 0).astype(np.uint8)
        if read_box[axis + 2] < region[axis + 2]:
            near |= np.where(vertices[:, axis] > read_box[axis + 2] - 0.5 * halo, 4 << axis, 0).astype(np.uint8)
    return near


def _peeled(vertices, faces, job, params):
    """(vertices, faces) of the tile's TIN peeled as core/tin_cleaning.py peels a triangulation, from the
    region's outline only."""
    from ..hull import peel_hull
    from ..triangulate import drop_unused_vertices

    if not params.peel_hull:
        return vertices, faces
    cut = cut_vertices(vertices, job["read_box"], job["region"], params.halo)
    faces = faces[peel_hull(vertices, faces, cut=cut).keep]
    return drop_unused_vertices(vertices, faces)[:2]


def run_tile(job: dict, progress: Optional[Progress] = None, is_canceled: Optional[CancelCheck] = None) -> dict:
    """Process one tile job (see core.region.run.tile_job) into its result file; returns the tile's figures."""
    from ..files import atomic_output
    from ..triangulate import triangulate

    report = progress or (lambda fraction: None)
    started = time.perf_counter()
    params = TileParams.from_job(job["params"])
    points, (own, halo) = read_halo_points(job["sources"], params.classes, job["read_box"], is_canceled)
    report(0.2)
    tin = triangulate(
        points,
        max_edge_length=params.max_edge_length,
        is_canceled=is_canceled,
        peel_hull_faces=False,
        overwrite_points=True,
    )
    del points
    vertices, faces = _peeled(tin.vertices, tin.faces, job, params)
    report(0.4)
    found = _hierarchy(vertices, faces, params, lambda fraction: report(0.4 + 0.55 * fraction), is_canceled)
    clipped = [_clip(edges, job["core"]) for edges in _edges(found)]
    figures = {
        "tile": job["name"],
        "points": own,
        "halo_points": halo,
        "vertices": len(vertices),
        "faces": [level.faces for level in found.levels],
        "interior_edges": [level.interior_edges for level in found.levels],
        "edges": [len(c["angle_deg"]) for c in clipped],
        "tolerances": [level.tolerance for level in found.levels[1:]],
        "unverified_faces": unverified_faces(vertices, faces, job["core"], job["read_box"], job["region"]),
        "meshes": _write_meshes(job, [(vertices, faces), *found.meshes])
        if params.write_meshes and job.get("meshes")
        else [],
    }
    arrays = {name: np.concatenate([c[name] for c in clipped]) for name in RESULT_ARRAYS}
    figures["seconds"] = round(time.perf_counter() - started, 3)
    with atomic_output(job["output"]) as handle:
        np.savez(handle, figures=np.array(json.dumps(figures)), **arrays)
    report(1.0)
    return figures


def read_result(path: str) -> Tuple[dict, Dict[str, np.ndarray]]:
    """(figures, {array name: array}) of a tile's result file."""
    with np.load(path) as data:
        return json.loads(str(data["figures"])), {name: data[name] for name in RESULT_ARRAYS}


def read_figures(path: str) -> dict:
    with np.load(path) as data:
        return json.loads(str(data["figures"]))


def run_job(job: dict, progress: Progress, on_level) -> None:
    """The worker child's task (core/workers/worker.py): one tile.

    The child's clean environment has no PROJ data, which pyproj (imported by
    laspy, and not needed to read points) warns about on every import.
    """
    import warnings

    warnings.filterwarnings("ignore", message="Valid PROJ data directory not found")
    run_tile(job, progress)
