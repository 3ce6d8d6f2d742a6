"""The paper's scale: 32M-face TINs and 16M ground points (BENCH_SCALE=1; several minutes).

- tinedges:detectedges on 4M- and 32M-face TINs, PLY to GPKG: targets <= 6 GB peak RSS at 32M, and linear in the
  mesh size: the time a face at 32M at most 1.25 times that at 4M (BENCH_DETECT=1 runs only these);
- tinedges:triangulateground on 16M ground points (LAZ): target <= 10 GB for both of its processes;
- tinedges:decimatemesh from 32M to 1M faces: completes, with progress (the child's peak RSS is shown);
- the paper's own sizes and levels (Tab. 3: 997393, 0.2, 0.2, 0.2, 0.2) on terrace-and-quarry TINs at
  national-grid coordinates: tinedges:decimatemesh on 49.5M faces, target <= 8 GB for all its processes
  together; tinedges:edgehierarchy on 32M faces, targets <= 5 minutes and <= 8 GB (BENCH_PAPER=1 runs only these).
Each runs in a fresh process that starts QGIS, so each peak RSS is that run's own (for the paper's sizes, the
peak of the process and all its worker children together, sampled). The
figures go into bench/RESULTS.md by hand, with the date and the machine.
"""

import os
import re
import shutil

from .common import BENCH_DIR, QGIS_PRELUDE, row, run_measured, run_measured_tree

GRID = 4001  # 4001² vertices: 32,000,000 faces
SURVEY = (2000.0, 0.5)  # 4001² = 16M ground points (plus 25 % vegetation) at 0.5 m
MAX_RSS_MIB = 10e9 / 2**20
PAPER_LEVELS = "997393, 0.2, 0.2, 0.2, 0.2"  # the paper's Tab. 3
PAPER_SIZES = {"quarry": 4975, "raca": 4012}  # 1 m grids: 49,501,250 and 32,192,288 faces (the paper: 49.5M, 32.2M)
MAX_TREE_MIB, MAX_HIERARCHY_SECONDS = 8e9 / 2**20, 300.0
DETECT_GRIDS = (1415, GRID)  # 4,000,000 and 32,000,000 faces
MAX_DETECT_MIB, MAX_DETECT_GROWTH = 6e9 / 2**20, 1.25

MAKE_TERRACES = """
from synthetic import terrace_quarry_terrain
from tin_edge_detection.core.mesh_io import write_ply
vertices, faces = terrace_quarry_terrain(size={size}.0, spacing=1.0)
write_ply({path!r}, vertices + [-600000.0, -1200000.0, 0.0], faces, "EPSG:5514")
RESULT = len(faces)
"""

MAKE_TIN = """
import numpy as np
import synthetic
from tin_edge_detection.core.mesh_io import write_ply
x = np.arange({grid}, dtype=float)
rng = np.random.default_rng(0)
xx = np.broadcast_to(x, ({grid}, {grid}))
z = synthetic.step_profile(xx, [({grid} / 3, {grid} / 3 + 2, 3.0), (2 * {grid} / 3, 2 * {grid} / 3 + 2, 3.0)])
z = z + rng.normal(0.0, 0.05, z.shape)
vertices, faces = synthetic.grid_mesh(x, x, z)
del z
write_ply({path!r}, vertices + [-600000.0, -1200000.0, 0.0], faces, "EPSG:5514")
RESULT = len(faces)
"""

MAKE_SURVEY = """
from synthetic import write_synthetic_las
ground, vegetation = write_synthetic_las({path!r}, size={size}, spacing={spacing}, origin=(-600000.0, -1200000.0),
                                         epsg=5514)
RESULT = len(ground)
"""

RUN = (
    QGIS_PRELUDE
    + """
import resource
start = time.perf_counter()
outputs = processing.run({algorithm!r}, {params!r})
RESULT = {{"seconds": time.perf_counter() - start,
          "child_rss_mib": resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024,
          "outputs": {{k: v for k, v in outputs.items() if isinstance(v, (int, float))}}}}
app.exitQgis()
"""
)


def made(path, code, **values):
    if not os.path.isfile(path):
        os.makedirs(BENCH_DIR, exist_ok=True)
        tmp = path + ".part" + os.path.splitext(path)[1]
        run_measured(code.format(path=tmp, **values))
        os.replace(tmp, path)
    return path


def measure(algorithm, params):
    _, rss, result = run_measured(RUN.format(algorithm=algorithm, params=params))
    return rss, result


def detection():
    """tinedges:detectedges at 4M and 32M faces: rows, and the checks of its memory and of its growth."""
    per_face = {}
    row("run", "seconds", "peak RSS MiB", "µs a face", "result")
    for grid in DETECT_GRIDS:
        tin = made(
            os.path.join(BENCH_DIR, "scale_32m.ply" if grid == GRID else f"scale_{grid}.ply"), MAKE_TIN, grid=grid
        )
        edges = os.path.join(BENCH_DIR, "scale_edges.gpkg")
        rss, result = measure("tinedges:detectedges", {"INPUT": tin, "THRESHOLD": 30.0, "EDGES": edges})
        faces = 2 * (grid - 1) ** 2
        per_face[grid] = result["seconds"] / faces
        row(
            f"detectedges, {faces / 1e6:.0f}M faces",
            f"{result['seconds']:.1f}",
            f"{rss:.0f}",
            f"{1e6 * per_face[grid]:.2f}",
            f"  {result['outputs']['SELECTED_EDGES']:,} of {result['outputs']['INTERIOR_EDGES']:,} edges",
        )
    growth = per_face[GRID] / per_face[DETECT_GRIDS[0]]
    return [
        ("detectedges 32M faces: peak RSS", rss, MAX_DETECT_MIB, "MiB"),
        ("detectedges: time a face, 32M over 4M", growth, MAX_DETECT_GROWTH, "x"),
    ]


def show_targets(checks):
    print("\nTargets")
    for label, value, limit, unit in checks:
        digits = 2 if unit == "x" else 0
        row(label, f"{value:.{digits}f} {unit}", f"<= {limit:.{digits}f} {unit}", "PASS" if value <= limit else "FAIL")


def level_faces(folder):
    """The face count each level file in folder declares, in level order (#21: within 1 % of the paper's)."""
    from tin_edge_detection.core.mesh_io import declared_faces

    numbered = []
    for name in os.listdir(folder):
        match = re.search(r"_level(\d+)_\d+faces\.ply$", name)
        if match:
            numbered.append((int(match.group(1)), name))
    return [declared_faces(os.path.join(folder, name)) for _, name in sorted(numbered)]


def paper_sizes():
    """The paper's two cases at their own sizes: peak memory of all processes together, and time."""
    tins = {
        name: made(os.path.join(BENCH_DIR, f"paper_{name}_{size}.ply"), MAKE_TERRACES, size=size)
        for name, size in PAPER_SIZES.items()
    }
    row("run (the paper's levels)", "seconds", "peak MiB, all", "result", "")
    levels = os.path.join(BENCH_DIR, "paper_levels")
    edges = os.path.join(BENCH_DIR, "paper_edges.gpkg")
    # (label, algorithm, input, its outputs, the result shown, the time limit or None)
    cases = [
        (
            "decimatemesh, 49.5M faces",
            "tinedges:decimatemesh",
            tins["quarry"],
            {"OUTPUT_FOLDER": levels, "TABLE": "TEMPORARY_OUTPUT"},
            "LAST_FACES",
            None,
        ),
        (
            "edgehierarchy, 32.2M faces",
            "tinedges:edgehierarchy",
            tins["raca"],
            {"LEVELS_FOLDER": levels, "EDGES": edges, "SUMMARY": "TEMPORARY_OUTPUT"},
            "LEVEL_COUNT",
            MAX_HIERARCHY_SECONDS,
        ),
    ]
    checks = []
    for label, algorithm, tin, outputs, shown, max_seconds in cases:
        shutil.rmtree(levels, ignore_errors=True)
        params = {"INPUT": tin, "LEVELS": PAPER_LEVELS, **outputs}
        _, peak, result = run_measured_tree(RUN.format(algorithm=algorithm, params=params))
        row(label, f"{result['seconds']:.1f}", f"{peak:.0f}", f"{shown} {result['outputs'][shown]:,}", "")
        print(f"  levels' faces (their files): {', '.join(f'{n:,}' for n in level_faces(levels))}")
        checks.append((f"{label}: peak of all processes", peak, MAX_TREE_MIB, "MiB"))
        if max_seconds is not None:
            checks.append((f"{label}: seconds", result["seconds"], max_seconds, "s"))
    show_targets(checks)


def main():
    if os.environ.get("BENCH_PAPER") == "1":
        return paper_sizes()
    if os.environ.get("BENCH_DETECT") == "1":
        return show_targets(detection())
    if os.environ.get("BENCH_SCALE") != "1":
        print(
            "  (the paper's scale: set BENCH_SCALE=1, about 15 minutes, up to 10 GB of memory; BENCH_PAPER=1, "
            "BENCH_DETECT=1)"
        )
        return
    survey = made(os.path.join(BENCH_DIR, "scale_16m_ground.laz"), MAKE_SURVEY, size=SURVEY[0], spacing=SURVEY[1])
    checks = detection()
    row("run", "seconds", "peak RSS MiB", "child RSS MiB", "result")
    tin = os.path.join(BENCH_DIR, "scale_32m.ply")
    rss, result = measure(
        "tinedges:triangulateground", {"INPUT": survey, "OUTPUT": os.path.join(BENCH_DIR, "scale_tin.ply")}
    )
    row(
        "triangulateground, 16M ground points",
        f"{result['seconds']:.1f}",
        f"{rss:.0f}",
        f"{result['child_rss_mib']:.0f}",
        f"{result['outputs']['FACES']:,} faces",
    )
    # the second process (half of the points) runs beside this one: both count
    checks.append(
        ("triangulateground 16M points: peak RSS, both processes", rss + result["child_rss_mib"], MAX_RSS_MIB, "MiB")
    )
    rss, result = measure(
        "tinedges:decimatemesh",
        {
            "INPUT": tin,
            "LEVELS": "1000000",
            "OUTPUT_FOLDER": os.path.join(BENCH_DIR, "scale_levels"),
            "TABLE": "TEMPORARY_OUTPUT",
        },
    )
    row(
        "decimatemesh, 32M -> 1M faces",
        f"{result['seconds']:.1f}",
        f"{rss:.0f}",
        f"{result['child_rss_mib']:.0f}",
        f"{result['outputs']['LAST_FACES']:,} faces",
    )
    show_targets(checks)
