"""Dihedral-angle edge detection against the paper's reference script, measured in the same run.

Synthetic terraces and a quarry (synthetic.terrace_quarry_terrain) at 1 m spacing,
as PLY files of about 100k, 1M and 4M faces in build/bench/. Every figure comes from a
fresh process, so each peak RSS is that run's alone:
- the reference script (bench/reference_script.py) at 100k faces, once as published
  (no xxhash: trimesh re-hashes its faces with blake2b) and once with xxhash importable;
- the plugin's core: read_mesh, clean_mesh, peel_hull (as detectedges runs it), dihedral_angles and
  select(30°), best of CORE_REPEATS runs where that is cheap (noise only ever adds time), up to 8M faces;
- the whole tinedges:detectedges algorithm, PLY to GPKG at 1M faces, timed around
  processing.run (QGIS start-up excluded).
"""

import math
import os
import subprocess

from .common import BENCH_DIR, QGIS_PRELUDE, ROOT, row, run_measured

XXHASH_DIR = os.path.join(ROOT, "build", "bench-xxhash")
XXHASH_VERSION = "4.1.0"
SPACING = 1.0
THRESHOLD = 30.0
CRS = "EPSG:5514"
PLUGIN_SIZES = (100_000, 1_000_000, 4_000_000, 8_000_000)
REFERENCE_SIZE = 100_000
END_TO_END_SIZE = 1_000_000
CORE_REPEATS = 3
MIN_SPEEDUP_PUBLISHED = 200
MIN_SPEEDUP_XXHASH = 30
MAX_END_TO_END_SECONDS = 5.0
MAX_RSS_MIB = 1.5e9 / 2**20  # 1.5 GB

CORE_CODE = """
import trimesh  # imported before the clock starts, as in the reference script
from tin_edge_detection.core.dihedral import dihedral_angles
from tin_edge_detection.core.cleaning import clean_mesh
from tin_edge_detection.core.hull import PEEL_FLAT_ANGLE, peel_hull
from tin_edge_detection.core.mesh_io import read_mesh
start = time.perf_counter()
vertices, faces = read_mesh({path!r})
read = time.perf_counter()
vertices, faces, _ = clean_mesh(vertices, faces)
cleaned = time.perf_counter()
faces = faces[peel_hull(vertices, faces, flat_angle=PEEL_FLAT_ANGLE).keep]
peeled = time.perf_counter()
table = dihedral_angles(vertices, faces)
measured = time.perf_counter()
selected = int(table.select({threshold}).sum())
done = time.perf_counter()
RESULT = {{"faces": len(faces), "interior_edges": table.interior_edges, "selected": selected,
          "seconds": {{"read": read - start, "clean": cleaned - read, "peel": peeled - cleaned,
                      "dihedral": measured - peeled,
                      "select": done - measured, "total": done - start}}}}
"""

REFERENCE_CODE = """
{hash_setup}
sys.path.insert(0, {root!r})
from bench.reference_script import main
RESULT = main({path!r}, {shp!r}, {threshold}, {crs!r})
"""

END_TO_END_CODE = (
    QGIS_PRELUDE
    + """
start = time.perf_counter()
outputs = processing.run("tinedges:detectedges", {{"INPUT": {path!r}, "THRESHOLD": {threshold}, "EDGES": {gpkg!r}}})
seconds = time.perf_counter() - start
written = QgsVectorLayer({gpkg!r}, "edges", "ogr").featureCount()
RESULT = {{"seconds": seconds, "selected": int(outputs["SELECTED_EDGES"]), "written": written}}
app.exitQgis()
"""
)


def synthetic_ply(target_faces, shuffled=False):
    """PLY of a terrace-and-quarry grid with about target_faces faces, made once.

    The grid's orderly face numbering makes the core's sorts and gathers cheap; shuffled
    permutes vertices and faces, the worst order a TIN can come in.
    """
    cells = round(math.sqrt(target_faces / 2))
    path = os.path.join(BENCH_DIR, f"terrace_quarry_{cells}x{cells}{'_shuffled' if shuffled else ''}.ply")
    if not os.path.isfile(path):
        import numpy as np

        from synthetic import terrace_quarry_terrain
        from tin_edge_detection.core.mesh_io import write_ply

        os.makedirs(BENCH_DIR, exist_ok=True)
        vertices, faces = terrace_quarry_terrain(size=cells * SPACING, spacing=SPACING)
        if shuffled:
            rng = np.random.default_rng(1)
            order = rng.permutation(len(vertices))
            new_id = np.empty_like(order)
            new_id[order] = np.arange(len(order))
            vertices, faces = vertices[order], new_id[faces][rng.permutation(len(faces))]
        write_ply(path, vertices, faces, CRS)
    return path


def xxhash_path():
    """A folder holding the pinned xxhash, installed there once; None if it cannot be had."""
    if os.path.isdir(os.path.join(XXHASH_DIR, f"xxhash-{XXHASH_VERSION}.dist-info")):
        return XXHASH_DIR
    proc = subprocess.run(
        [
            "/usr/bin/python3",
            "-m",
            "pip",
            "install",
            "-q",
            "--disable-pip-version-check",
            "--no-deps",
            "--upgrade",
            "--target",
            XXHASH_DIR,
            f"xxhash=={XXHASH_VERSION}",
        ],
        capture_output=True,
        text=True,
    )
    if proc.returncode != 0:
        print(f"  xxhash {XXHASH_VERSION} could not be installed: {proc.stderr.strip()[-400:]}")
        return None
    return XXHASH_DIR


def run_reference(path, xxhash_folder):
    """The reference script in a fresh process, with xxhash from xxhash_folder or (None) blocked.

    Returns (peak RSS MiB, its result); checks which hash trimesh really used.
    """
    if xxhash_folder:
        hash_setup, expected, name = f"sys.path.insert(0, {xxhash_folder!r})", "xxh3_64_intdigest", "xxhash"
    else:
        hash_setup = "sys.modules['xxhash'] = None  # as published: trimesh falls back to blake2b"
        expected, name = "hash_fallback", "published"
    shp = os.path.join(BENCH_DIR, f"reference_{name}.shp")
    code = REFERENCE_CODE.format(hash_setup=hash_setup, root=ROOT, path=path, shp=shp, threshold=THRESHOLD, crs=CRS)
    _, rss, result = run_measured(code)
    if result["hash"] != expected:
        raise RuntimeError(f"trimesh hashed with {result['hash']}, not {expected}")
    return rss, result


def run_core(path, repeats):
    """Best of `repeats` fresh runs: (largest peak RSS MiB, the fastest run's result)."""
    runs = [run_measured(CORE_CODE.format(path=path, threshold=THRESHOLD))[1:] for _ in range(repeats)]
    return max(rss for rss, _ in runs), min((r for _, r in runs), key=lambda r: r["seconds"]["total"])


def run_end_to_end(path):
    gpkg = os.path.join(BENCH_DIR, "edges_end_to_end.gpkg")
    if os.path.exists(gpkg):
        os.remove(gpkg)
    _, rss, result = run_measured(END_TO_END_CODE.format(path=path, threshold=THRESHOLD, gpkg=gpkg))
    if result["written"] != result["selected"]:
        raise RuntimeError(f"GPKG holds {result['written']:,} edges, the algorithm selected {result['selected']:,}")
    return rss, result


def micro(seconds, faces):
    return f"{1e6 * seconds / faces:.3f}"


def verdict(ok):
    return "PASS" if ok else "FAIL"


REFERENCE_RUNS = (  # key, label, the speed-up wanted over it
    ("published", "as published (no xxhash)", MIN_SPEEDUP_PUBLISHED),
    ("xxhash", "with xxhash", MIN_SPEEDUP_XXHASH),
)


def timing_row(label, result, rss):
    """One table row of a core run: read, clean, peel, dihedral and selection in ns a face, µs a face in all,
    peak RSS and that in bytes a face."""
    s, faces = result["seconds"], result["faces"]
    steps = (s["read"], s["clean"], s["peel"], s["dihedral"] + s["select"])
    row(label, *(f"{1e9 * step / faces:.0f}" for step in steps), micro(s["total"], faces), f"{rss:.0f}")
    print(f"{'':>50}{rss * 2**20 / faces:.0f} bytes a face at the peak, total {s['total']:.2f} s")


def main():
    print(f"Synthetic terraces + quarry at {SPACING:g} m spacing, threshold {THRESHOLD:g}°, a fresh process per run")
    plys = {size: synthetic_ply(size) for size in sorted({*PLUGIN_SIZES, REFERENCE_SIZE, END_TO_END_SIZE})}

    print("\nReference script (paper), load to written .shp")
    row("run", "faces", "load+clean s", "adjacency s", "loop s", "export s", "total s", "peak RSS MiB")
    references = {}
    for key, label, _ in REFERENCE_RUNS:
        folder = xxhash_path() if key == "xxhash" else None
        if key == "xxhash" and folder is None:
            continue
        rss, result = run_reference(plys[REFERENCE_SIZE], folder)
        references[key] = result
        s = result["seconds"]
        row(
            label,
            f"{result['faces']:,}",
            f"{s['load_clean']:.2f}",
            f"{s['adjacency']:.2f}",
            f"{s['loop']:.2f}",
            f"{s['export']:.2f}",
            f"{sum(s.values()):.2f}",
            f"{rss:.0f}",
        )
    for key, label, _ in REFERENCE_RUNS:
        if key in references:
            r = references[key]
            print(
                f"  {label}: trimesh hash {r['hash']}; {r['adjacent_pairs']:,} adjacent pairs, "
                f"{r['shared_edges']:,} above {THRESHOLD:g}°, each a re-hash of all faces"
            )

    print(f"\nPlugin core: read_mesh, clean_mesh, peel_hull, dihedral_angles, select; best of {CORE_REPEATS} to 1M")
    row(
        "faces (edges selected of interior)",
        "read ns/face",
        "clean ns/face",
        "peel ns/face",
        "dihedral ns/face",
        "µs per face",
        "peak RSS MiB",
    )
    cores = {}
    for size in PLUGIN_SIZES:
        rss, result = run_core(plys[size], CORE_REPEATS if size <= END_TO_END_SIZE else 1)
        cores[size] = (rss, result)
        timing_row(f"{result['faces']:,} ({result['selected']:,} of {result['interior_edges']:,})", result, rss)
    rss, result = run_core(synthetic_ply(END_TO_END_SIZE, shuffled=True), 1)
    timing_row(f"{result['faces']:,}, shuffled order (info)", result, rss)
    if result["selected"] != cores[END_TO_END_SIZE][1]["selected"]:
        print(
            f"  WARNING: the shuffled mesh has {result['selected']:,} edges selected, the grid order "
            f"{cores[END_TO_END_SIZE][1]['selected']:,}"
        )

    print("\nEnd to end: tinedges:detectedges, PLY to written GPKG, timed around processing.run")
    e2e_rss, e2e = run_end_to_end(plys[END_TO_END_SIZE])
    e2e_faces = cores[END_TO_END_SIZE][1]["faces"]
    row("faces", "algorithm s", "µs per face", "edges written", "peak RSS MiB")
    row(
        f"{e2e_faces:,}",
        f"{e2e['seconds']:.3f}",
        micro(e2e["seconds"], e2e_faces),
        f"{e2e['written']:,}",
        f"{e2e_rss:.0f}",
    )

    plugin_selected = cores[REFERENCE_SIZE][1]["selected"]
    for key, label, _ in REFERENCE_RUNS:
        if key in references and references[key]["shared_edges"] != plugin_selected:
            print(
                f"\nWARNING: the reference {label} selected {references[key]['shared_edges']:,} edges, "
                f"the plugin {plugin_selected:,}"
            )

    print("\nTargets: reference per face at 100k (load to end of loop) / plugin core per face")
    row("target", "measured", "wanted", "")
    for key, label, minimum in REFERENCE_RUNS:
        if key not in references:
            row(f"speed-up vs {label}", "not measured", f">= {minimum}x", "SKIP")
            continue
        r = references[key]
        s = r["seconds"]
        per_face = (s["load_clean"] + s["adjacency"] + s["loop"]) / r["faces"]
        for size in (REFERENCE_SIZE, END_TO_END_SIZE):
            core = cores[size][1]
            ratio = per_face / (core["seconds"]["total"] / core["faces"])
            row(f"vs {label}, at {core['faces']:,}", f"{ratio:.0f}x", f">= {minimum}x", verdict(ratio >= minimum))
        whole = sum(s.values()) / r["faces"] / (e2e["seconds"] / e2e_faces)
        row(f"  info: whole script / end to end at {e2e_faces:,}", f"{whole:.0f}x", "", "")
    row(
        f"end to end at {e2e_faces:,} faces",
        f"{e2e['seconds']:.2f} s",
        f"<= {MAX_END_TO_END_SECONDS:g} s",
        verdict(e2e["seconds"] <= MAX_END_TO_END_SECONDS),
    )
    row(
        f"peak RSS end to end at {e2e_faces:,} faces",
        f"{e2e_rss:.0f} MiB",
        f"< {MAX_RSS_MIB:.0f} MiB",
        verdict(e2e_rss < MAX_RSS_MIB),
    )
    core_rss = cores[END_TO_END_SIZE][0]
    row(
        f"peak RSS core at {e2e_faces:,} faces",
        f"{core_rss:.0f} MiB",
        f"< {MAX_RSS_MIB:.0f} MiB",
        verdict(core_rss < MAX_RSS_MIB),
    )
