"""The tiled workflow over a synthetic 5 km x 5 km survey of 25 tiles: throughput and the QGIS process's memory.

The survey (generated here, in build/bench/tiles-<n>/) lies at Lambert-93 coordinates (EPSG:2154)
as 25 LAZ tiles of 1 km², ground points (class 2) on a jittered grid: vineyard terraces whose
risers run diagonally across the whole survey, and a quarry whose circular benches are centred
on a tile corner, so both cross tile borders. By default a tile holds 40,000 ground points (5 m
spacing); BENCH_LARGE=1 gives the issue's 1,000,000 (1 m). BENCH_LEVELS overrides the levels ("" for
detection only); BENCH_DASK_RATIO=1 runs only the local/Dask pair, twice, alternated.

Every run is `tinedges:tiledworkflow` through processing.run in a fresh QGIS process (its peak RSS
is the QGIS side alone: the tiles run in worker children or on the cluster's processes; the largest
worker child's peak is given too), each into a new results folder (no tile reused):
- 1 and 2 local worker processes;
- a 2-worker distributed.LocalCluster (processes, loopback) started by this bench, given by its address.
Throughput in tiles per minute; the Dask path's is given as a ratio to the local 2-worker run.

Seams with decimation: per-tile levels differ from a global decimation by nature. At every level the
density of edges (metres of edge per hectare) within two coarse edge lengths of the inner cuts is set
against the density elsewhere (away from the region's outline too), for the tiled run and, by default
size, for one global run on all the points (TIN, the same QECD levels in the worker, detection); the
target is a tiled/global ratio of those two within 1 +- 0.2, for the default halo and a wider one.
"""

import os
import shutil
import time

import numpy as np

from .common import BENCH_DIR, QGIS_PRELUDE, row, run_measured

ORIGIN = (700000.0, 6600000.0)  # Lambert-93 (EPSG:2154), on the national 1 km grid
EPSG = 2154
TILE = 1000.0
TILES_PER_SIDE = 5
SPACING = {False: 5.0, True: 1.0}  # metres between ground points: 40,000 or 1,000,000 per tile
MAX_QGIS_RSS_MIB = 3e9 / 2**20  # 3 GB, whatever the number of tiles
MAX_DASK_RATIO = 1.15
LEVELS = {False: "0.2, 0.2", True: "0.2, 0.2, 0.2, 0.2"}  # levels after each tile's TIN (1M faces: the paper's)
HALOS = (50.0, 100.0)  # the default, and twice it
SEAM_TOLERANCE = 0.2


def survey_height(x, y):
    """Terrain heights (m) at local coordinates (m from the survey's corner): terraces and a quarry."""
    along = (x + y) / np.sqrt(2.0)  # the terraces step up towards the north-east, across every tile
    terraces = 2.5 * np.floor(along / 60.0) + 0.02 * (along % 60.0)
    radius = np.hypot(x - 3000.0, y - 2000.0)  # quarry centred on a tile corner
    benches = np.where(radius < 600.0, -40.0 + 8.0 * np.floor(radius / 120.0) + 0.01 * (radius % 120.0), 0.0)
    return 200.0 + terraces + benches + 0.02 * np.sin(x / 37.0) * np.cos(y / 23.0)


def write_survey(folder, spacing, seed=11):
    """The 25 tiles as LAZ files (skipped when already written); their folder."""
    from synthetic import write_las

    os.makedirs(folder, exist_ok=True)
    rng = np.random.default_rng(seed)
    inner = np.arange(spacing / 2, TILE, spacing)
    gx, gy = np.meshgrid(inner, inner)
    for i in range(TILES_PER_SIDE):
        for j in range(TILES_PER_SIDE):
            path = os.path.join(folder, f"LHD_{int(ORIGIN[0] / 1000) + i:04d}_{int(ORIGIN[1] / 1000) + j + 1:04d}.laz")
            if os.path.isfile(path):
                continue
            x = gx.ravel() + i * TILE + rng.uniform(-0.3, 0.3, gx.size) * spacing
            y = gy.ravel() + j * TILE + rng.uniform(-0.3, 0.3, gx.size) * spacing
            xyz = np.column_stack([x + ORIGIN[0], y + ORIGIN[1], survey_height(x, y)])
            write_las(path, xyz, np.full(len(xyz), 2), epsg=EPSG)
    return folder


RUN_CODE = (
    QGIS_PRELUDE
    + """
result = processing.run("tinedges:tiledworkflow", {{
    "INPUT": {tiles!r}, "WORKERS": {workers}, "SCHEDULER": {scheduler!r}, "OUTPUT_FOLDER": {out!r},
    "LEVELS": {levels!r}, "HALO": {halo},
    "EDGES": {out!r} + "/edges.gpkg", "SUMMARY": {out!r} + "/summary.csv",
}})
RESULT = {{"tiles": result["TILES"], "edges": result["EDGE_COUNT"],
          "child_rss_mib": resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024}}
"""
)


def run_once(tiles, out, levels, workers=0, scheduler="", halo=50.0):
    shutil.rmtree(out, ignore_errors=True)
    return run_measured(
        RUN_CODE.format(tiles=tiles, out=out, workers=workers, scheduler=scheduler, levels=levels, halo=halo)
    )


def _density(midpoints, lengths, near):
    """Edge metres per hectare near the cuts and elsewhere, for midpoints (k, 2) and lengths (k,)."""
    inside, band = near(midpoints)
    area_band, area_rest = near.areas
    return lengths[band].sum() / area_band * 1e4, lengths[inside & ~band].sum() / area_rest * 1e4


class NearCuts:
    """Which midpoints lie within `width` of an inner cut, and which inside the region away from its outline."""

    def __init__(self, width):
        self.width = width
        cuts = np.arange(1, TILES_PER_SIDE) * TILE
        self.cuts = cuts
        side = TILES_PER_SIDE * TILE - 2 * width
        strip = side * 2 * width * len(cuts) * 2 - (2 * width) ** 2 * len(cuts) ** 2
        self.areas = (strip, side**2 - strip)

    def __call__(self, xy):
        local = xy - ORIGIN
        extent = TILES_PER_SIDE * TILE
        inside = ((local >= self.width) & (local <= extent - self.width)).all(axis=1)
        distance = np.abs(local[:, :, None] - self.cuts[None, None, :]).min(axis=2).min(axis=1)
        return inside, distance < self.width


def tiled_levels(out):
    """Per level: (midpoints (k, 2), lengths (k,)) of the region's edges, from a run's per-tile results."""
    import glob

    from tin_edge_detection.core.region.job import read_result

    arrays = [read_result(path)[1] for path in sorted(glob.glob(os.path.join(out, "*.npz")))]
    levels = []
    for number in range(max(int(a["level"].max()) for a in arrays) + 1):  # the TIN is level 0
        pick = [(a["start"][a["level"] == number], a["end"][a["level"] == number]) for a in arrays]
        start, end = np.concatenate([p[0] for p in pick]), np.concatenate([p[1] for p in pick])
        levels.append((0.5 * (start[:, :2] + end[:, :2]), np.linalg.norm(end - start, axis=1)))
    return levels


def global_levels(folder, levels):
    """The same per level for one run on all the tiles' points: TIN, QECD levels (worker), detection."""
    import glob

    from tin_edge_detection.core.decimate import decimate_in_worker
    from tin_edge_detection.core.dihedral import dihedral_angles
    from tin_edge_detection.core.levels import parse_levels
    from tin_edge_detection.core.pointcloud import read_class_points
    from tin_edge_detection.core.triangulate import triangulate
    from tin_edge_detection.core.workers.interpreter import find_interpreter

    points = np.concatenate([read_class_points(p).xyz for p in sorted(glob.glob(os.path.join(folder, "*.laz")))])
    tin = triangulate(points)  # the defaults, as core.region.job triangulates a tile
    meshes = [(tin.vertices, tin.faces)] + decimate_in_worker(
        find_interpreter(), tin.vertices, tin.faces, parse_levels(levels)
    )
    result = []
    for vertices, faces in meshes:
        table = dihedral_angles(vertices, faces)
        ev = table.edge_vertices[table.select(30.0)]
        start, end = vertices[ev[:, 0]], vertices[ev[:, 1]]
        result.append((0.5 * (start[:, :2] + end[:, :2]), np.linalg.norm(end - start, axis=1)))
    return result


def coarse_lengths(out):
    """Each level's expected edge length (twice the persistence tolerance), from the first tile's figures."""
    import glob

    from tin_edge_detection.core.region.job import read_figures

    figures = read_figures(sorted(glob.glob(os.path.join(out, "*.npz")))[0])
    return [None] + [2 * t for t in figures["tolerances"]]


def seam_rows(label, tiled, reference, lengths):
    """One printed row per coarser level: densities near the cuts and elsewhere, and the tiled/global ratio."""
    worst = 0.0
    for number in range(2, len(tiled) + 1):
        near = NearCuts(2 * lengths[number - 1])
        band, rest = _density(*tiled[number - 1], near)
        text = [f"{band:.1f}", f"{rest:.1f}", f"{band / rest:.3f}"]
        if reference is not None:
            ref_band, ref_rest = _density(*reference[number - 1], near)
            ratio = (band / rest) / (ref_band / ref_rest)
            worst = max(worst, abs(ratio - 1))
            text += [f"{ref_band / ref_rest:.3f}", f"{ratio:.3f}"]
        row(f"{label}, level {number} (band {near.width:.0f} m)", *text)
    return worst


def run_on_cluster(tiles, out, levels):
    """run_once through a 2-worker distributed.LocalCluster (processes, loopback) started for it."""
    from distributed import LocalCluster

    with LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
    ) as cluster:
        return run_once(tiles, out, levels, scheduler=cluster.scheduler_address)


def dask_ratio(tiles, out, levels, rounds=2):
    """Local 2 workers and a 2-worker LocalCluster, alternated `rounds` times: the Dask / local time ratio.

    BENCH_DASK_RATIO=1 runs only this (an idle machine's ratio without the other runs around it).
    """
    times = {"local": [], "dask": []}
    row("round", "local 2 workers s", "Dask 2 workers s", "ratio", "edges")
    for number in range(1, rounds + 1):
        local = run_once(tiles, out, levels, workers=2)
        dask = run_on_cluster(tiles, out, levels)
        times["local"].append(local[0])
        times["dask"].append(dask[0])
        same = local[2]["edges"] == dask[2]["edges"]
        row(
            str(number),
            f"{local[0]:.1f}",
            f"{dask[0]:.1f}",
            f"{dask[0] / local[0]:.3f}",
            f"{dask[2]['edges']:,} {same}",
        )
    ratio = min(times["dask"]) / min(times["local"])
    print(f"  Dask / local, best of {rounds} each: {ratio:.3f} (target <= {MAX_DASK_RATIO})")


def main():
    large = bool(os.environ.get("BENCH_LARGE"))
    spacing = SPACING[large]
    per_tile = int(TILE / spacing) ** 2
    tiles = write_survey(os.path.join(BENCH_DIR, f"tiles-{per_tile}"), spacing)
    print(
        f"  {TILES_PER_SIDE**2} tiles of {per_tile:,} ground points, "
        f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, {os.cpu_count()} cores"
    )
    levels, out = os.environ.get("BENCH_LEVELS", LEVELS[large]), os.path.join(BENCH_DIR, "tiles-out")
    print(f"  levels after each tile's TIN: {levels or '(none)'}")
    if os.environ.get("BENCH_DASK_RATIO"):
        return dask_ratio(tiles, out, levels)
    row("run", "seconds", "tiles/min", "QGIS RSS MiB", "worker MiB", "edges")
    figures = {}
    for label, workers in (("local, 1 worker", 1), ("local, 2 workers", 2)):
        seconds, rss, result = run_once(tiles, out, levels, workers=workers)
        figures[label] = (seconds, rss, result)
        row(
            label,
            f"{seconds:.1f}",
            f"{60 * result['tiles'] / seconds:.1f}",
            f"{rss:.0f}",
            f"{result['child_rss_mib']:.0f}",
            f"{result['edges']:,}",
        )
    seams = {HALOS[0]: (tiled_levels(out), coarse_lengths(out))}
    seconds, rss, result = run_on_cluster(tiles, out, levels)
    figures["dask"] = (seconds, rss, result)
    row(
        "Dask LocalCluster, 2 workers",
        f"{seconds:.1f}",
        f"{60 * result['tiles'] / seconds:.1f}",
        f"{rss:.0f}",
        "(cluster)",
        f"{result['edges']:,}",
    )
    ratio = figures["dask"][0] / figures["local, 2 workers"][0]
    peak = max(f[1] for f in figures.values())
    same = len({f[2]["edges"] for f in figures.values()}) == 1
    print(
        f"  Dask / local (2 workers) time: {ratio:.2f} (target <= {MAX_DASK_RATIO}); QGIS process peak {peak:.0f} MiB "
        f"(target <= {MAX_QGIS_RSS_MIB:.0f}); the three runs give the same edges: {same}"
    )
    for halo in HALOS[1:]:
        run_once(tiles, out, levels, workers=2, halo=halo)
        seams[halo] = (tiled_levels(out), coarse_lengths(out))
    reference = None if large else global_levels(tiles, levels)
    row("edge m/ha:", "near cuts", "elsewhere", "near/else", "global n/e", "tiled/global")
    for halo, (tiled, lengths) in seams.items():
        worst = seam_rows(f"halo {halo:g} m", tiled, reference, lengths)
        if reference is not None:
            print(f"  halo {halo:g} m: largest deviation {worst:.3f} (target <= {SEAM_TOLERANCE})")
