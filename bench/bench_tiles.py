"""The tiled workflow over a synthetic 5 km x 5 km survey of 25 tiles: throughput and the QGIS process's memory.

The survey (generated here, in build/bench/tiles-<n>/) lies at Lambert-93 coordinates (EPSG:2154)
as 25 LAZ tiles of 1 km², ground points (class 2) on a jittered grid: vineyard terraces whose
risers run diagonally across the whole survey, and a quarry whose circular benches are centred
on a tile corner, so both cross tile borders. By default a tile holds 40,000 ground points (5 m
spacing); BENCH_LARGE=1 gives the issue's 1,000,000 (1 m).

Every run is `tinedges:tiledworkflow` through processing.run in a fresh QGIS process (its peak RSS
is the QGIS side alone: the tiles run in worker children or on the cluster's processes), each into
a new results folder (no tile reused):
- 1 and 2 local worker processes;
- a 2-worker distributed.LocalCluster (processes, loopback) started by this bench, given by its address.
Throughput in tiles per minute; the Dask path's is given as a ratio to the local 2-worker run.
"""
import os
import shutil
import time

import numpy as np

from .common import QGIS_PRELUDE, ROOT, row, run_measured

BENCH_DIR = os.path.join(ROOT, "build", "bench")
ORIGIN = (700000.0, 6600000.0)  # Lambert-93 (EPSG:2154), on the national 1 km grid
EPSG = 2154
TILE = 1000.0
TILES_PER_SIDE = 5
SPACING = {False: 5.0, True: 1.0}  # metres between ground points: 40,000 or 1,000,000 per tile
MAX_QGIS_RSS_MIB = 3e9 / 2**20  # 3 GB, whatever the number of tiles
MAX_DASK_RATIO = 1.15


def survey_height(x, y):
    """Terrain heights (m) at local coordinates (m from the survey's corner): terraces and a quarry."""
    along = (x + y) / np.sqrt(2.0)  # the terraces step up towards the north-east, across every tile
    terraces = 2.5 * np.floor(along / 60.0) + 0.02 * (along % 60.0)
    radius = np.hypot(x - 3000.0, y - 2000.0)  # quarry centred on a tile corner
    benches = np.where(radius < 600.0, -40.0 + 8.0 * np.floor(radius / 120.0) + 0.01 * (radius % 120.0), 0.0)
    return 200.0 + terraces + benches + 0.02 * np.sin(x / 37.0) * np.cos(y / 23.0)


def write_survey(folder, spacing, seed=11):
    """The 25 tiles as LAZ files (skipped when already written); their folder."""
    from tests.synthetic import write_las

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


RUN_CODE = QGIS_PRELUDE + """
result = processing.run("tinedges:tiledworkflow", {{
    "INPUT": {tiles!r}, "WORKERS": {workers}, "SCHEDULER": {scheduler!r}, "OUTPUT_FOLDER": {out!r},
    "EDGES": {out!r} + "/edges.gpkg", "SUMMARY": {out!r} + "/summary.csv",
}})
RESULT = {{"tiles": result["TILES"], "edges": result["EDGE_COUNT"]}}
"""


def run_once(tiles, out, workers=0, scheduler=""):
    shutil.rmtree(out, ignore_errors=True)
    seconds, rss, result = run_measured(RUN_CODE.format(tiles=tiles, out=out, workers=workers, scheduler=scheduler))
    return seconds, rss, result


def main():
    from distributed import LocalCluster

    large = bool(os.environ.get("BENCH_LARGE"))
    spacing = SPACING[large]
    per_tile = int(TILE / spacing) ** 2
    tiles = write_survey(os.path.join(BENCH_DIR, f"tiles-{per_tile}"), spacing)
    print(f"  {TILES_PER_SIDE ** 2} tiles of {per_tile:,} ground points, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, "
          f"{os.cpu_count()} cores")
    row("run", "seconds", "tiles/min", "QGIS RSS MiB", "edges")
    figures = {}
    for label, workers in (("local, 1 worker", 1), ("local, 2 workers", 2)):
        seconds, rss, result = run_once(tiles, os.path.join(BENCH_DIR, "tiles-out"), workers=workers)
        figures[label] = (seconds, rss, result)
        row(label, f"{seconds:.1f}", f"{60 * result['tiles'] / seconds:.1f}", f"{rss:.0f}", f"{result['edges']:,}")
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster:
        seconds, rss, result = run_once(tiles, os.path.join(BENCH_DIR, "tiles-out"), scheduler=cluster.scheduler_address)
    figures["dask"] = (seconds, rss, result)
    row("Dask LocalCluster, 2 workers", f"{seconds:.1f}", f"{60 * result['tiles'] / seconds:.1f}", f"{rss:.0f}",
        f"{result['edges']:,}")
    ratio = figures["dask"][0] / figures["local, 2 workers"][0]
    peak = max(f[1] for f in figures.values())
    same = len({f[2]["edges"] for f in figures.values()}) == 1
    print(f"  Dask / local (2 workers) time: {ratio:.2f} (target <= {MAX_DASK_RATIO}); QGIS process peak {peak:.0f} MiB "
          f"(target <= {MAX_QGIS_RSS_MIB:.0f}); the three runs give the same edges: {same}")
