"""Decimation worker overhead: the plugin's child process against bare pymeshlab in a plain Python.

A terrace-and-quarry TIN of 999,698 faces (1 m grid) goes to 200,000 faces with
boundary preservation on, in both runs, each in a fresh plain Python (no QGIS):
- bare: pymeshlab in a Python that has already imported it and holds the arrays:
  Mesh construction, the filter and the result's arrays;
- worker: core.decimate.decimate_in_worker, as tinedges:decimatemesh calls it: the
  transfer file, starting the child Python, its imports, reading the mesh, the same
  pymeshlab work, writing the level and reading it back.
Best of REPEATS, interleaved (noise on a shared machine only ever adds time).
Target: worker / bare at most 1.10.
"""

import os
import subprocess

from .common import BENCH_DIR, row, run_measured, timed

CELLS = 707  # 2 * 707² = 999,698 faces
TARGET_FACES = 200_000
REPEATS = 3
MAX_RATIO = 1.10

BARE_CODE = """
import numpy as np
import pymeshlab
with np.load({path!r}) as data:
    vertices, faces = data["vertices"], data["faces"]
start = time.perf_counter()
mesh_set = pymeshlab.MeshSet()
mesh_set.add_mesh(pymeshlab.Mesh(vertices, faces.astype(np.int32)))
mesh_set.meshing_decimation_quadric_edge_collapse(targetfacenum={target}, preserveboundary=True)
out_vertices, out_faces = mesh_set.current_mesh().vertex_matrix(), mesh_set.current_mesh().face_matrix()
RESULT = {{"seconds": time.perf_counter() - start, "vertices": len(out_vertices), "faces": len(out_faces)}}
"""

WORKER_CODE = """
import numpy as np
from tin_edge_detection.core.decimate import QecdOptions, decimate_in_worker
from tin_edge_detection.core.workers.interpreter import find_interpreter
from tin_edge_detection.core.levels import DecimationStep
with np.load({path!r}) as data:
    vertices, faces = data["vertices"], data["faces"]
interpreter = find_interpreter()
marks = {{}}
start = time.perf_counter()
(out_vertices, out_faces), = decimate_in_worker(
    interpreter, vertices, faces, [DecimationStep(faces={target})], QecdOptions(preserve_boundary=True),
    progress=lambda fraction: marks.setdefault("in_meshlab", time.perf_counter() - start),
    on_level=lambda *counts: marks.setdefault("level", time.perf_counter() - start),
)
seconds = time.perf_counter() - start
RESULT = {{"seconds": seconds, "vertices": len(out_vertices), "faces": len(out_faces), "interpreter": interpreter,
          "phases": [marks["in_meshlab"], marks["level"] - marks["in_meshlab"], seconds - marks["level"]],
          "child_rss_mib": resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024}}
"""


def synthetic_npz():
    """The 1M-face TIN as plain arrays, made once."""
    path = os.path.join(BENCH_DIR, f"decimate_terrace_quarry_{CELLS}x{CELLS}.npz")
    if not os.path.isfile(path):
        import numpy as np

        from synthetic import terrace_quarry_terrain

        os.makedirs(BENCH_DIR, exist_ok=True)
        vertices, faces = terrace_quarry_terrain(size=float(CELLS), spacing=1.0)
        np.savez(path, vertices=vertices, faces=faces)
    return path


def start_up_seconds(interpreter):
    """The worker's start: Python, its sys.path set-up and the numpy and pymeshlab imports (--check)."""
    from tin_edge_detection.core.workers.launch import WORKER, clean_environment

    def check():
        subprocess.run([interpreter, WORKER, "--check"], check=True, capture_output=True, env=clean_environment())

    return min(timed(check)[0] for _ in range(3))


def transfer_seconds(path):
    """Writing the input's transfer file and reading it back, as the two processes do."""
    import tempfile

    import numpy as np

    from tin_edge_detection.core.decimate import load_arrays, save_arrays

    with np.load(path) as data:
        vertices, faces = data["vertices"], data["faces"]
    with tempfile.TemporaryDirectory() as folder:
        transfer = os.path.join(folder, "input.npz")
        return min(timed(save_arrays, transfer, vertices, faces)[0] + timed(load_arrays, transfer)[0] for _ in range(3))


def main():
    path = synthetic_npz()
    print(
        f"Terrace-and-quarry TIN, {2 * CELLS**2:,} faces, to {TARGET_FACES:,} faces, preserve boundary on; "
        f"best of {REPEATS}, a fresh plain Python per run"
    )
    bare_runs, worker_runs = [], []
    for _ in range(REPEATS):
        bare_runs.append(run_measured(BARE_CODE.format(path=path, target=TARGET_FACES)))
        worker_runs.append(run_measured(WORKER_CODE.format(path=path, target=TARGET_FACES)))
    bare = min((r for _, _, r in bare_runs), key=lambda r: r["seconds"])
    worker = min((r for _, _, r in worker_runs), key=lambda r: r["seconds"])
    bare_rss = max(rss for _, rss, _ in bare_runs)
    worker_rss = max(rss for _, rss, _ in worker_runs)

    row("run (best)", "seconds", "faces", "vertices", "peak RSS MiB")
    row(
        "bare pymeshlab, imported, arrays in memory",
        f"{bare['seconds']:.3f}",
        f"{bare['faces']:,}",
        f"{bare['vertices']:,}",
        f"{bare_rss:.0f}",
    )
    row(
        "decimate_in_worker (RSS: parent + child)",
        f"{worker['seconds']:.3f}",
        f"{worker['faces']:,}",
        f"{worker['vertices']:,}",
        f"{worker_rss:.0f} + {worker['child_rss_mib']:.0f}",
    )
    print(
        "  every run, s: bare "
        + ", ".join(f"{r['seconds']:.2f}" for _, _, r in bare_runs)
        + "; worker "
        + ", ".join(f"{r['seconds']:.2f}" for _, _, r in worker_runs)
    )
    if (worker["faces"], worker["vertices"]) != (bare["faces"], bare["vertices"]):
        print("  WARNING: the worker's level differs in size from bare pymeshlab's")

    to_meshlab, decimating, after = worker["phases"]
    print("\nThe fastest worker run as the parent saw it (info):")
    row("  to the mesh in MeshLab (file, start, read, Mesh)", f"{to_meshlab:.3f} s")
    row("  then to the level written (filter, file)", f"{decimating:.3f} s")
    row("  then to the level read back (exit, reload)", f"{after:.3f} s")
    overhead = worker["seconds"] - bare["seconds"]
    print(f"\nOverhead {overhead:.3f} s; measured apart (info):")
    row("  child start-up and imports (worker --check)", f"{start_up_seconds(worker['interpreter']):.3f} s")
    row("  input transfer file written and read", f"{transfer_seconds(path):.3f} s")
    print(f"  child interpreter: {worker['interpreter']}")

    ratio = worker["seconds"] / bare["seconds"]
    print()
    row("target", "measured", "wanted", "")
    row("worker / bare pymeshlab", f"{ratio:.3f}", f"<= {MAX_RATIO:.2f}", "PASS" if ratio <= MAX_RATIO else "FAIL")
