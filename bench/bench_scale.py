"""The paper's scale: 32M-face TINs and 16M ground points (BENCH_SCALE=1; several minutes).

- tinedges:detectedges on a 32M-face TIN, PLY to GPKG: target <= 10 GB peak RSS;
- tinedges:triangulateground on 16M ground points (LAZ): target <= 10 GB for both of its processes;
- tinedges:decimatemesh from 32M to 1M faces: completes, with progress (the child's peak RSS is shown).
Each runs in a fresh process that starts QGIS, so each peak RSS is that run's own. The
figures go into bench/RESULTS.md by hand, with the date and the machine.
"""

import os

from .common import QGIS_PRELUDE, ROOT, row, run_measured

BENCH_DIR = os.path.join(ROOT, "build", "bench")
GRID = 4001  # 4001² vertices: 32,000,000 faces
SURVEY = (2000.0, 0.5)  # 4001² = 16M ground points (plus 25 % vegetation) at 0.5 m
MAX_RSS_MIB = 10e9 / 2**20

MAKE_TIN = """
import numpy as np
from tests import synthetic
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
from tests.synthetic import write_synthetic_las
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


def main():
    if os.environ.get("BENCH_SCALE") != "1":
        print("  (the paper's scale: set BENCH_SCALE=1; about 15 minutes, up to 10 GB of memory)")
        return
    tin = made(os.path.join(BENCH_DIR, "scale_32m.ply"), MAKE_TIN, grid=GRID)
    survey = made(os.path.join(BENCH_DIR, "scale_16m_ground.laz"), MAKE_SURVEY, size=SURVEY[0], spacing=SURVEY[1])
    row("run", "seconds", "peak RSS MiB", "child RSS MiB", "result")
    checks = []
    rss, result = measure(
        "tinedges:detectedges", {"INPUT": tin, "THRESHOLD": 30.0, "EDGES": os.path.join(BENCH_DIR, "scale_edges.gpkg")}
    )
    row(
        "detectedges, 32M faces",
        f"{result['seconds']:.1f}",
        f"{rss:.0f}",
        "",
        f"{result['outputs']['SELECTED_EDGES']:,} of {result['outputs']['INTERIOR_EDGES']:,} edges",
    )
    checks.append(("detectedges 32M faces: peak RSS", rss))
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
    checks.append(("triangulateground 16M points: peak RSS, both processes", rss + result["child_rss_mib"]))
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
    print("\nTargets")
    for label, value in checks:
        row(label, f"{value:.0f} MiB", f"<= {MAX_RSS_MIB:.0f} MiB", "PASS" if value <= MAX_RSS_MIB else "FAIL")
