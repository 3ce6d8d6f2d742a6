"""SIGTERM and SIGKILL of `qgis_process run` at several points of a long run of each algorithm with a worker.

After the kill: no worker process is left a second later, no file exists under
the user's output names that was not there before, and no temporary folder of
the run is left once the next run has started (Linux: /proc).
"""

import glob
import os
import re
import signal
import subprocess
import threading
import time

import pytest

from synthetic import write_synthetic_las
from tests.corpus import small_terrain
from tests.helpers import alive, enable_plugin, hundred_k_mesh, qgis_process_env, worker_descendants
from tin_edge_detection.core.mesh_io import write_ply

pytestmark = pytest.mark.skipif(not os.path.isdir("/proc"), reason="finds the processes in Linux's /proc")

TEMPORARY = ".tinedges-tmp-"  # the prefix of a run's staged outputs (algorithms/run_outputs.py)
ORPHAN_GRACE = 1.0  # seconds a worker may outlive its killed parent
START_TIMEOUT = 120.0


class QgisProcessRun:
    """`qgis_process run` in the background, with its progress (the 0...10...20 it prints) followed."""

    def __init__(self, algorithm, params, temp_dir):
        enable_plugin()
        env = {**qgis_process_env(), "TMPDIR": str(temp_dir)}
        args = [f"{key}={value}" for key, value in params.items()]
        self.process = subprocess.Popen(
            ["qgis_process", "run", algorithm, "--", *args],
            env=env,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
        self.output = b""
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()

    def _read(self):
        while True:
            chunk = os.read(self.process.stdout.fileno(), 256)
            if not chunk:
                return
            self.output += chunk

    def progress(self):
        steps = re.findall(rb"(\d+)\.\.\.", self.output)
        return int(steps[-1]) if steps else -1

    def wait_for(self, percent, need_worker, ready=lambda: True):
        """The workers once the progress passes `percent` (and a worker runs, if asked, and ready() holds)."""
        deadline = time.monotonic() + START_TIMEOUT
        while time.monotonic() < deadline and self.process.poll() is None:
            workers = worker_descendants(self.process.pid)
            if self.progress() >= percent and (workers or not need_worker) and ready():
                return workers
            time.sleep(0.02)
        pytest.fail(f"the run ended or stalled before {percent} %: {self.output[-2000:].decode(errors='replace')}")

    def kill(self, signal_number):
        self.process.send_signal(signal_number)
        self.process.wait(timeout=60)
        self.reader.join()


def files_below(folder):
    """The files under the user's names: not the run's temporary ones (.tinedges-tmp-…), which the next run
    writing there removes."""
    return [
        os.path.join(root, name)
        for root, _, names in os.walk(folder)
        for name in names
        if TEMPORARY not in os.path.relpath(os.path.join(root, name), folder)
    ]


def staged_levels(out):
    """Whether the hierarchy's level files are staged: it measures them next, before anything is published."""
    return lambda: bool(glob.glob(os.path.join(str(out), "levels", TEMPORARY + "*", "*.ply")))


def leftover_job_folders(temp_dir):
    return glob.glob(os.path.join(str(temp_dir), "**", "tinedges-*"), recursive=True)


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    folder = tmp_path_factory.mktemp("kill")
    mesh = str(folder / "terrain.ply")
    write_ply(mesh, *hundred_k_mesh(), "EPSG:32632")
    cloud = str(folder / "survey.laz")  # 270k ground points: triangulated on two cores
    write_synthetic_las(cloud, size=600.0, spacing=1.0, origin=(450000.0, 5400000.0), epsg=32632)
    small = str(folder / "small.ply")
    write_ply(small, *small_terrain(), "EPSG:32632")
    return {"mesh": mesh, "cloud": cloud, "small": small}


RUNS = {  # algorithm: (parameters, outputs named by the user)
    "tinedges:decimatemesh": (
        lambda i, o: {
            "INPUT": i["mesh"],
            "LEVELS": "0.3, 0.3, 0.3",
            "OUTPUT_FOLDER": o / "levels",
            "TABLE": o / "levels.csv",
        }
    ),
    "tinedges:edgehierarchy": (
        lambda i, o: {
            "INPUT": i["mesh"],
            "LEVELS": "0.3, 0.3",
            "THRESHOLD": 30.0,
            "LEVELS_FOLDER": o / "levels",
            "EDGES": o / "edges.gpkg",
            "SUMMARY": o / "summary.csv",
        }
    ),
    "tinedges:triangulateground": (lambda i, o: {"INPUT": i["cloud"], "OUTPUT": o / "tin.ply"}),
}
# (algorithm, percent of the progress, whether a worker must be running then, whether the levels must be staged)
KILL_POINTS = [
    ("tinedges:decimatemesh", 0, True, False),  # the worker has just started
    ("tinedges:decimatemesh", 50, True, False),  # between MeshLab's levels
    ("tinedges:edgehierarchy", 0, True, False),
    ("tinedges:edgehierarchy", 0, False, True),  # measuring the levels
    ("tinedges:triangulateground", 0, True, False),  # both halves of the split being triangulated
    ("tinedges:triangulateground", 50, False, False),  # the halves merged, or the TIN being written
]


@pytest.mark.parametrize("signal_number", [signal.SIGTERM, signal.SIGKILL], ids=["SIGTERM", "SIGKILL"])
@pytest.mark.parametrize("algorithm, percent, need_worker, after_staging", KILL_POINTS)
def test_a_killed_run_leaves_no_worker_no_file_and_no_temporary_data(
    provider, inputs, tmp_path, algorithm, percent, need_worker, after_staging, signal_number
):
    out, temp_dir = tmp_path / "out", tmp_path / "tmp"
    out.mkdir()
    temp_dir.mkdir()
    run = QgisProcessRun(algorithm, RUNS[algorithm](inputs, out), temp_dir)
    workers = run.wait_for(percent, need_worker, staged_levels(out) if after_staging else lambda: True)
    run.kill(signal_number)
    killed = time.monotonic()
    while any(map(alive, workers)) and time.monotonic() - killed < ORPHAN_GRACE:
        time.sleep(0.02)
    assert not any(map(alive, workers)), f"workers {workers} outlived their parent"
    assert not need_worker or workers
    assert files_below(out) == [], "a killed run left files under the user's names"

    # the next run removes what the killed one may have left (the kernel kills the split's worker at once),
    # also one that starts no worker
    detect_edges_with_temp_dir(inputs["small"], tmp_path / "next.gpkg", temp_dir)
    assert leftover_job_folders(temp_dir) == []


def detect_edges_with_temp_dir(mesh, edges, temp_dir):
    """A detectedges run through qgis_process, which starts no worker, with temp_dir as its temporary folder."""
    subprocess.run(
        ["qgis_process", "run", "tinedges:detectedges", "--", f"INPUT={mesh}", f"EDGES={edges}"],
        env={**qgis_process_env(), "TMPDIR": str(temp_dir)},
        capture_output=True,
        check=True,
    )


def test_any_run_removes_the_folders_of_dead_runs_and_keeps_the_others(provider, inputs, tmp_path):
    temp_dir = tmp_path / "tmp"
    dead = subprocess.Popen(["true"])
    dead.wait()
    stale = temp_dir / f"tinedges-decimate-{dead.pid}-abc"
    (stale / "level-1.npz").parent.mkdir(parents=True)
    (stale / "level-1.npz").write_bytes(b"left by a killed run")
    live = temp_dir / f"tinedges-tin-{os.getpid()}-def"
    live.mkdir()
    detect_edges_with_temp_dir(inputs["small"], tmp_path / "edges.gpkg", temp_dir)
    assert not stale.exists() and live.exists()
