"""Decimation in patches (core/patch_decimate.py) against the single pass, on the same terrace-and-quarry TIN.

Each run is a fresh plain Python (no QGIS) holding the mesh, as tinedges:decimatemesh does, with the
decimation in worker processes. Measured against the single pass of the same run:
- quality: the vertical distance from every input vertex to the result's surface (mean, RMS, max);
  targets: in patches <= 1.1x the single pass's mean and RMS, <= 1.5x its max;
- seams: the density of the result's edges within two median edge lengths of a cut against elsewhere,
  and the same ratio for the edges detected (dihedral angle above DETECTED_DEG) against the single pass's
  (the terrain's own edges crossing the cut are the same in both), both within +-20 %; and the input's cut
  vertices left undecimated in the result, with the result edges that join two of them (a chain along a cut),
  against the single pass's count of the same vertices;
- time and the peak RSS of the parent and of its largest worker (the patches run CORES at once).
Two in patches runs: MeshLab alone in the patches ("patches"), and the patches first reduced by fast-simplification
("patches_fast", what Automatic chooses for large meshes).
Cases: 1M -> 200k faces; BENCH_LARGE=1 adds 8M -> 1M; BENCH_SCALE=1 adds 32M -> 1M (time, in patches only
beside the single pass's recorded 539 s when SINGLE_AT_SCALE is not set). BENCH_PATCHES=patches_fast runs only
that in patches variant.
"""

import os

import numpy as np

from .common import BENCH_DIR, row, run_measured

CASES = [(707, 200_000)]  # grid cells (2 * cells² faces), target faces
LARGE_CASES = [(2000, 1_000_000)]
SCALE_CASES = [(4000, 1_000_000)]
DETECTED_DEG = 10.0
MAX_MEAN_RATIO, MAX_MAX_RATIO, DENSITY_BAND = 1.1, 1.5, 0.2
PATCHES_RUNS = ("patches", "patches_fast")

RUN_CODE = """
import numpy as np
from tin_edge_detection.core.decimate import decimate_in_worker
from tin_edge_detection.core.workers.interpreter import find_interpreter
from tin_edge_detection.core.levels import DecimationStep
from tin_edge_detection.core.patch_decimate import decimate_in_patches
with np.load({path!r}) as data:
    vertices, faces = data["vertices"], data["faces"]
interpreter, logs = find_interpreter(), []
start = time.perf_counter()
if {method!r} == "single":
    (out_vertices, out_faces), = decimate_in_worker(interpreter, vertices, faces, [DecimationStep(faces={target})])
else:
    (out_vertices, out_faces), = decimate_in_patches(interpreter, vertices, faces, [DecimationStep(faces={target})],
                                                log=lambda message: logs.append(str(message)),
                                                fast={method!r} == "patches_fast")
seconds = time.perf_counter() - start
np.savez({output!r}, vertices=out_vertices, faces=out_faces)
RESULT = {{"seconds": seconds, "faces": len(out_faces), "vertices": len(out_vertices), "log": logs,
          "child_rss_mib": resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024}}
"""


def synthetic_npz(cells):
    """The terrace-and-quarry TIN of 2 * cells² faces on a 1 m grid, at national-grid coordinates, made once."""
    path = os.path.join(BENCH_DIR, f"patch_terrace_quarry_{cells}x{cells}.npz")
    if not os.path.isfile(path):
        from synthetic import terrace_quarry_terrain

        os.makedirs(BENCH_DIR, exist_ok=True)
        vertices, faces = terrace_quarry_terrain(size=float(cells), spacing=1.0)
        vertices += (-6.0e5, -1.2e6, 0.0)
        np.savez(path, vertices=vertices, faces=faces.astype(np.int32))
    return path


def vertical_distances(points, vertices, faces, candidates=24, block=20_000):
    """|z| from each point (p, 3) to the result's surface above or below it; NaN where no face of the
    `candidates` with the nearest centroids holds the point."""
    from scipy.spatial import cKDTree

    local = vertices - vertices.min(axis=0)
    points = points - vertices.min(axis=0)
    tree = cKDTree(local[faces, :2].mean(axis=1))
    out = np.full(len(points), np.nan)
    for lo in range(0, len(points), block):
        p = points[lo : lo + block]
        _, near = tree.query(p[:, :2], k=candidates)
        a, b, c = (local[faces[near, k]] for k in range(3))  # (b, k, 3)
        e1, e2, d = b - a, c - a, p[:, None, :] - a
        det = e1[..., 0] * e2[..., 1] - e1[..., 1] * e2[..., 0]
        with np.errstate(divide="ignore", invalid="ignore"):
            u = (d[..., 0] * e2[..., 1] - d[..., 1] * e2[..., 0]) / det
            v = (e1[..., 0] * d[..., 1] - e1[..., 1] * d[..., 0]) / det
        inside = (u >= -1e-9) & (v >= -1e-9) & (u + v <= 1 + 1e-9)
        first = inside.argmax(axis=1)
        rows = np.arange(len(p))
        z = a[rows, first, 2] + u[rows, first] * e1[rows, first, 2] + v[rows, first] * e2[rows, first, 2]
        found = inside.any(axis=1)
        out[lo : lo + block][found] = np.abs(p[found, 2] - z[found])
    return out


def unique_edges(faces):
    return np.unique(np.sort(faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1), axis=0)


def near_cut(xy, cuts, width):
    """Whether (k,) each point (k, 2) lies within width of a cut line."""
    x_cuts, y_cuts = cuts
    near = np.zeros(len(xy), dtype=bool)
    for x in x_cuts:
        near |= np.abs(xy[:, 0] - x) <= width
    for y in y_cuts:
        near |= np.abs(xy[:, 1] - y) <= width
    return near


def band_area(bounds, cuts, width):
    """The area of the bands of width on either side of the cuts, inside the bounds (x0, y0, x1, y1)."""
    x0, y0, x1, y1 = bounds
    nx, ny = len(cuts[0]), len(cuts[1])
    return 2 * width * (nx * (y1 - y0) + ny * (x1 - x0)) - (2 * width) ** 2 * nx * ny


def seam_figures(vertices, faces, cuts, width, bounds, cut_points, boundary_points):
    """The density near the cuts / elsewhere of the edges and of the detected edges, and the cut vertices the
    result kept (outer boundary excepted) with the edges between two of them."""
    from tin_edge_detection.core.dihedral import dihedral_angles

    edges = unique_edges(faces)
    middle = 0.5 * (vertices[edges[:, 0], :2] + vertices[edges[:, 1], :2])
    near = near_cut(middle, cuts, width)
    area = (bounds[2] - bounds[0]) * (bounds[3] - bounds[1])
    band = band_area(bounds, cuts, width)
    table = dihedral_angles(vertices, faces)
    sharp = table.edge_vertices[table.angle_deg > DETECTED_DEG]
    sharp_near = near_cut(0.5 * (vertices[sharp[:, 0], :2] + vertices[sharp[:, 1], :2]), cuts, width)
    density, detected = ((mask.sum() / band) / ((~mask).sum() / (area - band)) for mask in (near, sharp_near))
    kept = np.zeros(len(vertices), dtype=bool)
    kept[_rows_in(vertices, cut_points)] = True
    kept[_rows_in(vertices, boundary_points)] = False
    return density, detected, int(kept.sum()), int(kept[edges].all(axis=1).sum()), len(sharp)


def _rows_in(rows, wanted):
    from tin_edge_detection.core.patch_decimate import matching_rows

    found = matching_rows(rows, wanted)
    return found[found >= 0]


def input_cuts(vertices, faces, patches):
    """The grid cuts of the in patches run and the input's cut and boundary vertices (coordinates)."""
    from tin_edge_detection.core.patch_decimate import assign_patches, cut_vertices, grid_cuts, patch_grid

    grid = patch_grid(patches)
    cut = cut_vertices(faces, assign_patches(vertices, faces, grid), len(vertices))
    edges, counts = np.unique(np.sort(faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1), axis=0, return_counts=True)
    return grid_cuts(vertices, grid), vertices[cut], vertices[np.unique(edges[counts == 1])]


def patch_runs():
    """The patch variants to run: both, or those BENCH_PATCHES names (comma-separated)."""
    wanted = os.environ.get("BENCH_PATCHES")
    return [m for m in PATCHES_RUNS if not wanted or m in wanted.split(",")]


def run_case(cells, target, single=True):
    path = synthetic_npz(cells)
    results = {}
    for method in (["single"] if single else []) + patch_runs():
        output = os.path.join(BENCH_DIR, f"patch_result_{cells}_{method}.npz")
        seconds, rss, result = run_measured(RUN_CODE.format(path=path, method=method, target=target, output=output))
        results[method] = (seconds, rss, result, output)
    faces_in = 2 * cells * cells
    print(f"\n{faces_in:,} faces -> {target:,}")
    row("run", "seconds", "faces", "parent MiB", "largest child MiB")
    for method, (seconds, rss, result, _) in results.items():
        row(method, f"{seconds:.1f}", f"{result['faces']:,}", f"{rss:.0f}", f"{result['child_rss_mib']:.0f}")
    for method in patch_runs():
        for line in results[method][2]["log"]:
            print(f"  {method}: " + line)
    if single:
        quality(path, results)


def quality(path, results):
    with np.load(path) as data:
        vertices, faces = data["vertices"], data["faces"].astype(np.int64)
    patches = int(results[patch_runs()[0]][2]["log"][0].split()[0])
    cuts, cut_points, boundary_points = input_cuts(vertices, faces, patches)
    bounds = (*vertices[:, :2].min(axis=0), *vertices[:, :2].max(axis=0))
    figures = {}
    for method, (_, _, _, output) in results.items():
        with np.load(output) as data:
            rv, rf = data["vertices"], data["faces"].astype(np.int64)
        distance = vertical_distances(vertices, rv, rf)
        found = distance[np.isfinite(distance)]
        edges = unique_edges(rf)
        width = 2 * float(np.median(np.linalg.norm(rv[edges[:, 0]] - rv[edges[:, 1]], axis=1)))
        seams = seam_figures(rv, rf, cuts, width, bounds, cut_points, boundary_points)
        figures[method] = (found.mean(), np.sqrt((found**2).mean()), found.max(), len(found) / len(distance), *seams)
    row("vertical distance, input to result (m)", "mean", "RMS", "max", "points found", "detected")
    for method, f in figures.items():
        row(method, f"{f[0]:.4f}", f"{f[1]:.4f}", f"{f[2]:.3f}", f"{f[3]:.4%}", f"{f[8]:,}")
    row("seams: near cuts / elsewhere", "edges", "detected edges", "cut kept", "chain edges")
    for method, f in figures.items():
        row(method, f"{f[4]:.3f}", f"{f[5]:.3f}", f"{f[6]:,}", f"{f[7]:,}")
    for method in patch_runs():
        checks(method, figures["single"], figures[method])


def checks(method, single, patched):
    """The targets of one run in patches against the single pass, printed."""
    rows = [
        ("mean distance / single", patched[0] / single[0], MAX_MEAN_RATIO),
        ("RMS distance / single", patched[1] / single[1], MAX_MEAN_RATIO),
        ("max distance / single", patched[2] / single[2], MAX_MAX_RATIO),
        ("edge density near cuts / elsewhere", abs(patched[4] - 1), DENSITY_BAND),
        ("detected edges near cuts / elsewhere, / single", abs(patched[5] / single[5] - 1), DENSITY_BAND),
    ]
    row(f"{method} targets (|ratio - 1| for densities)", "measured", "wanted", "")
    for name, value, limit in rows:
        row(name, f"{value:.3f}", f"<= {limit:.2f}", "PASS" if value <= limit else "FAIL")
    print(f"  {method}: edges above {DETECTED_DEG:g} degrees / single: {patched[8] / single[8]:.2f} (information)")


def main():
    for cells, target in CASES:
        run_case(cells, target)
    if os.environ.get("BENCH_LARGE"):
        for cells, target in LARGE_CASES:
            run_case(cells, target)
    if os.environ.get("BENCH_SCALE"):
        for cells, target in SCALE_CASES:
            run_case(cells, target, single=bool(os.environ.get("SINGLE_AT_SCALE")))
