"""The plugin against WhiteboxTools' BreaklineMapping on the same ground points (issue 14).

The plugin: ground points → TIN (hull peeled, the default) → dihedral angles → edges above 30°
(the default), timed from the LAZ. WhiteboxTools (`whitebox-workflows`, its binary inside): a 1 m
DEM made by TIN-linear interpolation of the same points (scipy's LinearNDInterpolator), then
`breakline_mapping` with its default threshold, both timed. Reported both ways: the share of one
tool's line length within one point spacing (the median TIN edge) of the other's lines; the slope
change across the lines (planes fitted to the ground points either side, core of bench/lines.py)
where both tools agree, where only one has a line, and at random places. A picture of both on a
hillshade goes to docs/peer_<sample>.png (`BENCH_FIGURES=1`). Then, with WhiteboxTools' lines at
its length-matched threshold as the reference, the F1 (of completeness and correctness within one
point spacing, core.evaluate) of every threshold method of bench_breaklines on the TIN, by which
the defaults are chosen beside the synthetic truth.
"""

import os
import tempfile
import time

import numpy as np

from .common import ROOT, available_samples, row, run_measured
from .lines import distance_to_segments, plan_lengths, share_within, slope_change

SAMPLES = ("isprs_samp53_quarry_utm32.laz", "ignlidarhd_0292_6833_decimated_LA93.laz")
EPSG = {"isprs_samp53_quarry_utm32.laz": 32632, "ignlidarhd_0292_6833_decimated_LA93.laz": 2154}
FIGURE = {"isprs_samp53_quarry_utm32.laz": "peer_quarry.png", "ignlidarhd_0292_6833_decimated_LA93.laz": "peer_ign.png"}
THRESHOLD = 30.0
CELL = 1.0
RANDOM_PLACES = 2000
# WhiteboxTools' documented default (whitebox-workflows' 0.8 marks as much), and the threshold at which its
# lines on the quarry are as long as the plugin's at 30° (measured: 2 → 41.9 km, 4 → 18.0 km, plugin 16.9 km)
WHITEBOX_THRESHOLDS = (2.0, 4.0)


def plugin_lines(path):
    """(ground points, TIN, (s, 2, 2) plan segments of the edges above THRESHOLD, spacing, seconds from the LAZ)."""
    from tin_edge_detection.core.dihedral import dihedral_angles
    from tin_edge_detection.core.hull import PEEL_ALPHA
    from tin_edge_detection.core.pointcloud import read_class_points
    from tin_edge_detection.core.polylines import merge_segments
    from tin_edge_detection.core.triangulate import triangulate

    start = time.perf_counter()
    ground = read_class_points(path).xyz
    tin = triangulate(ground)
    table = dihedral_angles(tin.vertices, tin.faces)
    pick = table.select(THRESHOLD)
    merge_segments(table.edge_vertices[pick], len(table.vertices))
    seconds = time.perf_counter() - start
    return ground, tin, tin.vertices[table.edge_vertices[pick]][:, :, :2], tin.peel_radius / PEEL_ALPHA, seconds


def tin_linear_dem(ground):
    """(heights (rows, cols) with NaN outside the hull, west edge, north edge) on a CELL grid."""
    from scipy.interpolate import LinearNDInterpolator

    west, north = np.floor(ground[:, 0].min()), np.ceil(ground[:, 1].max())
    cols = int(np.ceil((ground[:, 0].max() - west) / CELL))
    rows = int(np.ceil((north - ground[:, 1].min()) / CELL))
    x = (np.arange(cols) + 0.5) * CELL
    y = -(np.arange(rows) + 0.5) * CELL
    heights = LinearNDInterpolator(ground[:, :2] - [west, north], ground[:, 2])(*np.meshgrid(x, y))
    return heights, west, north


WHITEBOX_CODE = """
import numpy as np
sys.path.insert(0, {root!r})
from bench.bench_peer import whitebox_lines
segments, dem_seconds, tool_seconds = whitebox_lines(np.load({ground!r}), {epsg}, {folder!r}, {threshold})
np.save({segments!r}, segments)
RESULT = {{"dem": dem_seconds, "tool": tool_seconds}}
"""


def whitebox_in_child(ground, epsg, folder, threshold):
    """whitebox_lines in a fresh process, so its timing and memory are its own."""
    ground_path, segments_path = os.path.join(folder, "ground.npy"), os.path.join(folder, "segments.npy")
    np.save(ground_path, ground)
    code = WHITEBOX_CODE.format(
        root=ROOT, ground=ground_path, epsg=epsg, folder=folder, segments=segments_path, threshold=threshold
    )
    result = run_measured(code)[2]
    return np.load(segments_path), result["dem"], result["tool"]


def whitebox_lines(ground, epsg, folder, threshold):
    """((s, 2, 2) segments of BreaklineMapping's lines, DEM seconds, BreaklineMapping seconds)."""
    import whitebox_workflows
    from osgeo import gdal, ogr, osr

    start = time.perf_counter()
    heights, west, north = tin_linear_dem(ground)
    dem_path = os.path.join(folder, "dem.tif")
    raster = gdal.GetDriverByName("GTiff").Create(dem_path, heights.shape[1], heights.shape[0], 1, gdal.GDT_Float32)
    raster.SetGeoTransform((west, CELL, 0.0, north, 0.0, -CELL))
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(epsg)
    raster.SetProjection(srs.ExportToWkt())
    band = raster.GetRasterBand(1)
    band.SetNoDataValue(-9999.0)
    band.WriteArray(np.where(np.isnan(heights), -9999.0, heights).astype(np.float32))
    del band, raster
    dem_seconds = time.perf_counter() - start
    environment = whitebox_workflows.WbEnvironment()
    environment.verbose = False
    dem = environment.read_raster(dem_path)
    start = time.perf_counter()
    lines = environment.breakline_mapping(dem, threshold=threshold)
    tool_seconds = time.perf_counter() - start
    lines_path = os.path.join(folder, "lines.shp")
    environment.write_vector(lines, lines_path)
    segments = []
    source = ogr.Open(lines_path)  # held: a layer outlives no data source
    for feature in source.GetLayer():
        points = np.array(feature.GetGeometryRef().GetPoints())[:, :2]
        segments.append(np.stack([points[:-1], points[1:]], axis=1))
    return np.concatenate(segments), dem_seconds, tool_seconds


def split_by_agreement(segments, other, distance):
    """(segments within distance of the other tool's lines, the rest), by their middles."""
    near = distance_to_segments(segments.mean(axis=1), other) <= distance
    return segments[near], segments[~near]


def random_segments(ground, count, length, seed=0):
    rng = np.random.default_rng(seed)
    middle = ground[rng.integers(0, len(ground), count), :2]
    angle = rng.uniform(0.0, np.pi, count)
    half = 0.5 * length * np.column_stack([np.cos(angle), np.sin(angle)])
    return np.stack([middle - half, middle + half], axis=1)


def hillshade(heights):
    """(rows, cols) 0..1 shading of a north-up grid, light from the north-west at 45°."""
    dz_dy, dz_dx = np.gradient(heights, -CELL, CELL)
    light = np.array([-1.0, 1.0, np.sqrt(2.0)]) / 2.0  # towards the north-west and up
    normal = np.dstack([-dz_dx, -dz_dy, np.ones_like(heights)])
    shade = (normal @ light) / np.linalg.norm(normal, axis=2)
    return np.where(np.isnan(shade), 1.0, np.clip(shade, 0.0, 1.0))


def figure(name, ours, theirs, dem, threshold):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection

    heights, west, north = dem
    extent = (west, west + heights.shape[1] * CELL, north - heights.shape[0] * CELL, north)
    fig, ax = plt.subplots(figsize=(8, 8), dpi=100)
    ax.imshow(hillshade(heights), cmap="gray", extent=extent, vmin=0, vmax=1)
    ax.add_collection(
        LineCollection(
            theirs, colors="#1f77b4", linewidths=0.7, label=f"WhiteboxTools BreaklineMapping, threshold {threshold:g}"
        )
    )
    ax.add_collection(LineCollection(ours, colors="#d62728", linewidths=0.7, label=f"this plugin, {THRESHOLD:g}°"))
    ax.set_xlim(extent[:2])
    ax.set_ylim(extent[2:])
    ax.set_aspect("equal")
    ax.legend(loc="lower right")
    ax.set_title(name)
    path = os.path.join(ROOT, "docs", FIGURE[name])
    fig.savefig(path, bbox_inches="tight")
    plt.close(fig)
    return path


def main():
    from importlib.util import find_spec

    from scipy.spatial import cKDTree

    if find_spec("whitebox_workflows") is None:
        print("  whitebox-workflows is not installed (requirements-test.txt): skipped")
        return
    print(f"Plugin at {THRESHOLD:g}° against WhiteboxTools; near: within one point spacing; Δ: median slope change")
    row(
        "sample, Whitebox threshold",
        "plugin s",
        "DEM s",
        "Whitebox s",
        "ours near them",
        "theirs near us",
        "Δ both",
        "Δ only ours",
        "Δ only theirs",
        "Δ random",
    )
    for name, path in available_samples(SAMPLES):
        ground, tin, ours, spacing, plugin_seconds = plugin_lines(path)
        tree = cKDTree(ground[:, :2])
        for threshold in WHITEBOX_THRESHOLDS:
            with tempfile.TemporaryDirectory() as folder:
                theirs, dem_seconds, tool_seconds = whitebox_in_child(ground, EPSG[name], folder, threshold)
            compare(name, ground, tree, ours, theirs, spacing, (plugin_seconds, dem_seconds, tool_seconds), threshold)
        f1_against(name, tin, theirs, spacing, threshold)
        if os.environ.get("BENCH_FIGURES"):  # with the last (length-matched) Whitebox threshold
            print(f"  figure: {figure(name, ours, theirs, tin_linear_dem(ground), threshold)}")


def compare(name, ground, tree, ours, theirs, spacing, seconds, threshold):
    both, only_ours = split_by_agreement(ours, theirs, spacing)
    _, only_theirs = split_by_agreement(theirs, ours, spacing)
    change = [
        np.median(slope_change(ground, tree, s, 2.0 * spacing))
        for s in (both, only_ours, only_theirs, random_segments(ground, RANDOM_PLACES, spacing))
    ]
    row(
        f"{name[:24]}, Whitebox {threshold:g}",
        *(f"{s:.2f}" for s in seconds),
        f"{100 * share_within(ours, theirs, spacing):.0f} %",
        f"{100 * share_within(theirs, ours, spacing):.0f} %",
        *(f"{c:.0f}°" for c in change),
    )
    print(
        f"    spacing {spacing:.2f} m; plugin {plan_lengths(ours).sum():,.0f} m of lines, "
        f"WhiteboxTools {plan_lengths(theirs).sum():,.0f} m"
    )


def f1_against(name, tin, theirs, spacing, threshold):
    """Each threshold method's F1 on the TIN with WhiteboxTools' lines (at `threshold`) as the reference."""
    from tin_edge_detection.core.evaluate import match_lines
    from tin_edge_detection.core.segments import Segments

    from .bench_breaklines import f1, level_selections, methods

    reference = Segments(theirs[:, 0], theirs[:, 1], np.zeros(len(theirs), dtype=np.int8))
    selections, _ = level_selections(tin.vertices, tin.faces)
    print(f"  {name}: F1 against WhiteboxTools at {threshold:g} (completeness / correctness / F1), the TIN")
    for method in methods():
        match = match_lines(selections[method], reference, spacing)
        row(f"    {method}", f"{match.completeness:.2f}", f"{match.correctness:.2f}", f"{f1(match):.3f}")
