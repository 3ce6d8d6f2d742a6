"""A Ctrl+C during one long MeshLab pass, through qgis_process (BENCH_CTRL_C=1; Linux /proc).

tinedges:decimatemesh takes a 2,000,000-face synthetic TIN to 2 % in a single pass; once the worker has used
5 s of CPU (well inside the pass), SIGINT goes to qgis_process alone, or to its process group and the worker
(as a kill of the whole session). Seconds from the SIGINT to the worker's end and to qgis_process's exit, and
whether the log ends with the cancel message and no traceback. Target: the worker ends within a second.
"""

import os
import shutil
import signal
import subprocess
import tempfile
import time

from probes import alive, cpu_seconds, worker_descendants

from .common import row

FACES_SIZE = 1000.0  # metres of the terrain at 1 m spacing: 2,000,000 faces
IN_THE_PASS = 5.0  # CPU seconds of the worker
CANCELED = "Canceled: nothing this run wrote is kept"


def interrupt(mesh, folder, whom):
    """(seconds to the worker's end, to qgis_process's exit, its log) of one run interrupted as `whom` says."""
    from tests.helpers import enable_plugin

    params = {"INPUT": mesh, "LEVELS": "0.02", "OUTPUT_FOLDER": os.path.join(folder, "levels")}
    params["TABLE"] = os.path.join(folder, "levels.csv")
    args = ["qgis_process", "run", "tinedges:decimatemesh", "--", *(f"{k}={v}" for k, v in params.items())]
    log = tempfile.TemporaryFile()
    run = subprocess.Popen(args, env=enable_plugin(), stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    workers = []
    while run.poll() is None and sum(map(cpu_seconds, workers)) <= IN_THE_PASS:
        workers = worker_descendants(run.pid)
        time.sleep(0.05)
    sent = time.monotonic()
    if whom == "qgis_process":
        run.send_signal(signal.SIGINT)
    else:
        os.killpg(run.pid, signal.SIGINT)
        for pid in workers:
            os.kill(pid, signal.SIGINT)
    while any(map(alive, workers)):
        time.sleep(0.01)
    stopped = time.monotonic() - sent
    run.wait()
    log.seek(0)
    return stopped, time.monotonic() - sent, log.read().decode("utf-8", "replace")


def main():
    if not os.environ.get("BENCH_CTRL_C"):
        print("  (a Ctrl+C during one MeshLab pass of 2M faces: set BENCH_CTRL_C=1, about a minute)")
        return
    from synthetic import terrace_quarry_terrain
    from tin_edge_detection.core.mesh_io import write_ply

    folder = tempfile.mkdtemp(prefix="bench-ctrl-c-")
    try:
        mesh = os.path.join(folder, "terrain.ply")
        vertices, faces = terrace_quarry_terrain(size=FACES_SIZE, spacing=1.0)
        write_ply(mesh, vertices, faces, "EPSG:32632")
        row("SIGINT to", "worker ends, s", "exit, s", "cancel message", "traceback")
        for whom in ("qgis_process", "the group and the worker"):
            out = os.path.join(folder, whom.replace(" ", "-"))
            stopped, exited, text = interrupt(mesh, out, whom)
            row(whom, f"{stopped:.2f}", f"{exited:.2f}", str(CANCELED in text), str("Traceback" in text))
    finally:
        shutil.rmtree(folder, ignore_errors=True)
