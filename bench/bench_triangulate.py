"""Ground-point triangulation, LAZ to PLY, against startinpy's bare insertion on the same points.

Synthetic terrace-and-quarry surveys (synthetic.write_synthetic_las: jittered ground
points of class 2 plus 25 % vegetation of class 5, S-JTSK coordinates) as LAZ files in
build/bench/, and the dense IGN field sample from ../shared/data when present. Every figure
comes from a fresh process, so each peak RSS is that run's alone (parent plus child for the
split); best of REPEATS runs where that is cheap (noise only ever adds time), the plugin's and
startinpy's runs taken in turns:
- the plugin's core: read_class_points + triangulate + write_ply, on two cores as the algorithm
  runs it (finding the second process's interpreter included), and, for information, in one;
- startinpy alone: DT.insert of the same deduplicated points, already in Morton order (its
  best case; the sort is not timed), and, for information, the same plus the DT.triangles
  export every use needs, and the insertion in the file's order;
- for information: 100k points inserted in random order against Morton order, and scipy's
  Delaunay (Qhull) on the same 1M points;
- the whole tinedges:triangulateground algorithm at 1M points, timed around processing.run.
BENCH_LARGE=1 adds 10M ground points (about 15 s to generate once, 1.5 minutes to run).
"""

import os

from .common import BENCH_DIR, QGIS_PRELUDE, SHARED_DATA, row, run_measured

ORIGIN = (-600000.0, -1200000.0)  # S-JTSK (EPSG:5514)
EPSG = 5514
REPEATS = 3
SURVEYS = {  # ground points: (size m, spacing m), 1001² and 3163² grid points
    1_000_000: (400.0, 0.4),
    10_000_000: (1000.0, 1000.0 / 3162),
}
DENSE_SAMPLE = "ignlidarhd_dense_field_LA93.laz"
RANDOM_ORDER_POINTS = 100_000
MAX_SECONDS = {1_000_000: 6.0, 10_000_000: 90.0}
MAX_RATIO = 1.5
MAX_RSS_MIB_LARGE = 6e9 / 2**20  # 6 GB

PIPELINE_CODE = """
from tin_edge_detection.core.workers.interpreter import find_interpreter
from tin_edge_detection.core.mesh_io import write_ply
from tin_edge_detection.core.pointcloud import las_file_crs, read_class_points
from tin_edge_detection.core.triangulate import triangulate
import startinpy  # imported before the clock starts, as in the bare run
start = time.perf_counter()
cloud = read_class_points({path!r})
read = time.perf_counter()
tin = triangulate(cloud.xyz, interpreter=find_interpreter() if {split} else None)
triangulated = time.perf_counter()
write_ply({ply!r}, tin.vertices, tin.faces, las_file_crs({path!r}))
done = time.perf_counter()
RESULT = {{"points_read": cloud.points_read, "ground": len(cloud.xyz), "vertices": len(tin.vertices),
          "faces": len(tin.faces), "merged": tin.merged_duplicates, "note": str(tin.note or ""),
          "seconds": {{"read": read - start, "triangulate": triangulated - read, "write": done - triangulated,
                      "total": done - start}},
          "child_rss_mib": resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024}}
"""

BARE_CODE = """
import numpy as np
import startinpy
from tin_edge_detection.core.geometry import local_frame
from tin_edge_detection.core.pointcloud import read_class_points
from tin_edge_detection.core.startin import SNAP_TOLERANCE
from tin_edge_detection.core.triangulate import spatial_order_unique
xyz = read_class_points({path!r}).xyz
keep = spatial_order_unique(xyz)
orders = {{"morton": keep, "file": np.sort(keep)}}
if {random_points}:
    pick = np.random.default_rng(0).choice(keep, {random_points}, replace=False)
    orders["random_subset"] = pick
    orders["morton_subset"] = keep[np.isin(keep, pick)]
RESULT = {{}}
for name in {orders!r}:
    _, local = local_frame(xyz[orders[name]])
    dt = startinpy.DT()
    dt.snap_tolerance = SNAP_TOLERANCE
    start = time.perf_counter()
    dt.insert(local)
    inserted = time.perf_counter()
    faces = len(dt.triangles)
    RESULT[name] = {{"seconds": inserted - start, "export_seconds": time.perf_counter() - inserted,
                    "points": len(local), "faces": faces}}
"""

SCIPY_CODE = """
from scipy.spatial import Delaunay
from tin_edge_detection.core.geometry import local_frame
from tin_edge_detection.core.pointcloud import read_class_points
from tin_edge_detection.core.triangulate import spatial_order_unique
xyz = read_class_points({path!r}).xyz
_, local = local_frame(xyz[spatial_order_unique(xyz), :2])
start = time.perf_counter()
faces = len(Delaunay(local).simplices)
RESULT = {{"seconds": time.perf_counter() - start, "points": len(local), "faces": faces}}
"""

END_TO_END_CODE = (
    QGIS_PRELUDE
    + """
start = time.perf_counter()
outputs = processing.run("tinedges:triangulateground", {{"INPUT": {path!r}, "OUTPUT": {ply!r}}})
RESULT = {{"seconds": time.perf_counter() - start, "faces": int(outputs["FACES"]),
          "child_rss_mib": resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024}}
app.exitQgis()
"""
)


def synthetic_laz(ground_points):
    """The survey LAZ with about ground_points ground points, made once."""
    size, spacing = SURVEYS[ground_points]
    path = os.path.join(BENCH_DIR, f"survey_{ground_points // 1000}k_ground.laz")
    if not os.path.isfile(path):
        from synthetic import write_synthetic_las

        os.makedirs(BENCH_DIR, exist_ok=True)
        tmp = path + ".part.laz"
        write_synthetic_las(tmp, size=size, spacing=spacing, origin=ORIGIN, epsg=EPSG)
        os.replace(tmp, path)
    return path


def _seconds(result):
    return result["seconds"]["total"] if isinstance(result["seconds"], dict) else result["seconds"]


def bare_code(path, orders, random_points=0):
    return BARE_CODE.format(path=path, orders=list(orders), random_points=random_points)


def pipeline_and_bare(path, repeats):
    """Pipeline runs (two processes, and one) and bare runs taken in turns, so that all meet the machine's load alike.

    Returns (largest peak RSS MiB of the two-process pipeline, parent plus child, fastest result of each
    pipeline, fastest bare run of each order).
    """
    codes = {
        split: PIPELINE_CODE.format(path=path, ply=os.path.join(BENCH_DIR, "tin.ply"), split=split)
        for split in (True, False)
    }
    pipelines, bares = {True: [], False: []}, []
    for _ in range(repeats):
        for split, code in codes.items():
            pipelines[split].append(run_measured(code)[1:])
        bares.append(run_measured(bare_code(path, ("morton", "file")))[2])
    fastest = {name: min((run[name] for run in bares), key=_seconds) for name in bares[0]}
    rss = max(parent + result["child_rss_mib"] for parent, result in pipelines[True])
    best = {split: min((r for _, r in runs), key=_seconds) for split, runs in pipelines.items()}
    return rss, best, fastest


def verdict(ok):
    return "PASS" if ok else "FAIL"


def report(label, path, repeats, targets, max_seconds=None, max_rss_mib=None):
    """One survey's rows: two cores (the algorithm's way), one process, bare insertion; appends its targets."""
    rss, best, inserts = pipeline_and_bare(path, repeats)
    result = best[True]
    s = result["seconds"]
    bare = inserts["morton"]["seconds"]
    ratio = s["total"] / bare
    if inserts["morton"]["faces"] != result["faces"]:
        print(f"  WARNING: bare startinpy made {inserts['morton']['faces']:,} faces, the pipeline {result['faces']:,}")
    if result["note"]:
        print(f"  WARNING: {result['note']}")
    row(
        label,
        f"{result['ground']:,}",
        f"{s['read']:.2f}",
        f"{s['triangulate']:.2f}",
        f"{s['write']:.2f}",
        f"{s['total']:.2f}",
        f"{bare:.2f}",
        f"{ratio:.2f}x",
        f"{rss:.0f}",
    )
    one = best[False]["seconds"]
    row(
        "  info: in one process (no second core)",
        "",
        f"{one['read']:.2f}",
        f"{one['triangulate']:.2f}",
        f"{one['write']:.2f}",
        f"{one['total']:.2f}",
        f"{bare:.2f}",
        f"{one['total'] / bare:.2f}x",
    )
    with_export = bare + inserts["morton"]["export_seconds"]
    row(
        "  info: bare insertion + DT.triangles export",
        "",
        "",
        "",
        "",
        "",
        f"{with_export:.2f}",
        f"{s['total'] / with_export:.2f}x",
    )
    file_order = inserts["file"]["seconds"]
    row(
        "  info: bare insertion in the file's order",
        "",
        "",
        "",
        "",
        "",
        f"{file_order:.2f}",
        f"{s['total'] / file_order:.2f}x",
    )
    targets.append((f"{label}: total / bare insertion", f"{ratio:.2f}x", f"<= {MAX_RATIO:g}x", ratio <= MAX_RATIO))
    if max_seconds is not None:
        targets.append(
            (f"{label}: core total", f"{s['total']:.2f} s", f"<= {max_seconds:g} s", s["total"] <= max_seconds)
        )
    if max_rss_mib is not None:
        targets.append(
            (f"{label}: peak RSS (both processes)", f"{rss:.0f} MiB", f"< {max_rss_mib:.0f} MiB", rss < max_rss_mib)
        )


def main():
    large = os.environ.get("BENCH_LARGE") == "1"
    print(
        f"LAZ (class 2 of EPSG:{EPSG}) to PLY: read_class_points + triangulate + write_ply, "
        f"best of {REPEATS} fresh runs{' (10M: one run)' if large else ''}"
    )
    print(
        "the plugin triangulates on two cores "
        "(the western 45 % of the points in a second process, core/split_delaunay.py)"
    )
    print("bare = startinpy DT.insert alone on the same deduplicated points in Morton order (sort not timed)")
    row(
        "survey",
        "ground points",
        "read s",
        "triangulate s",
        "write s",
        "total s",
        "bare s",
        "total/bare",
        "peak RSS MiB",
    )
    targets = []
    one_million = synthetic_laz(1_000_000)
    report("synthetic 1M", one_million, REPEATS, targets, max_seconds=MAX_SECONDS[1_000_000])
    dense = os.path.join(SHARED_DATA, DENSE_SAMPLE)
    if os.path.isfile(dense):
        report(f"real {DENSE_SAMPLE}", dense, REPEATS, targets)
    else:
        print(f"  (real sample {DENSE_SAMPLE} not available: {SHARED_DATA} is absent)")
    if large:
        report(
            "synthetic 10M",
            synthetic_laz(10_000_000),
            1,
            targets,
            max_seconds=MAX_SECONDS[10_000_000],
            max_rss_mib=MAX_RSS_MIB_LARGE,
        )
    else:
        print("  (10M points: set BENCH_LARGE=1)")

    print(f"\nWhy sorted insertion and startinpy: {RANDOM_ORDER_POINTS:,} points of the 1M survey, and scipy on all")
    orders = run_measured(bare_code(one_million, ("morton_subset", "random_subset"), RANDOM_ORDER_POINTS))[2]
    row("order", "points", "insert s")
    for name in ("morton_subset", "random_subset"):
        row(f"  startinpy, {name.split('_')[0]} order", f"{orders[name]['points']:,}", f"{orders[name]['seconds']:.2f}")
    _, qhull = run_measured(SCIPY_CODE.format(path=one_million))[1:]
    row("  scipy Delaunay (Qhull), Morton order", f"{qhull['points']:,}", f"{qhull['seconds']:.2f}")

    print("\nEnd to end: tinedges:triangulateground, LAZ to PLY, timed around processing.run (QGIS start-up excluded)")
    ply = os.path.join(BENCH_DIR, "tin_end_to_end.ply")
    e2e_rss, e2e = run_measured(END_TO_END_CODE.format(path=one_million, ply=ply))[1:]
    row("survey", "faces", "algorithm s", "peak RSS MiB", "child's MiB")
    row("synthetic 1M", f"{e2e['faces']:,}", f"{e2e['seconds']:.2f}", f"{e2e_rss:.0f}", f"{e2e['child_rss_mib']:.0f}")
    targets.insert(
        0,
        (
            "synthetic 1M: end to end (processing.run)",
            f"{e2e['seconds']:.2f} s",
            f"<= {MAX_SECONDS[1_000_000]:g} s",
            e2e["seconds"] <= MAX_SECONDS[1_000_000],
        ),
    )

    print("\nTargets")
    row("target", "measured", "wanted", "")
    for label, measured, wanted, ok in targets:
        row(label, measured, wanted, verdict(ok))
