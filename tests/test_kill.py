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

from probes import alive, cpu_seconds, worker_descendants
from synthetic import terrace_quarry_terrain, write_synthetic_las
from tests.corpus import small_terrain
from tests.helpers import enable_plugin, hundred_k_mesh, qgis_process_env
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
    """Whether the hierarchy's level files are staged (under temporary names beside their own): it measures the
    levels next, before anything is published."""
    return lambda: bool(glob.glob(os.path.join(str(out), "levels", TEMPORARY + "*.ply")))


def staging_folders(out):
    """The staging folders of runs (algorithms/run_outputs.py) below `out`."""
    return glob.glob(os.path.join(str(out), "**", TEMPORARY + "*-staging"), recursive=True)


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
    assert staging_folders(out) == [], "a staging folder of the killed run outlived the next run"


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


# ---------------------------------------------------------------- a layer copied into the user's GeoPackage

COPY_CHILD = """
import sys
sys.path.insert(0, sys.argv[1])
from tin_edge_detection.algorithms.layer_copy import with_layer, write_lock
from tin_edge_detection.core.files import publish
source, layer, destination = sys.argv[2:5]
lock = write_lock(destination)
publish(with_layer(source, layer, destination), destination)
lock.close()
"""


def copy_into(source, layer, destination):
    """A plain child Python (QGIS's, for GDAL) adding the layer `layer` of `source` to the GeoPackage
    `destination` as a run publishes it (algorithms/layer_copy.py); its output is read only at its end."""
    from tests.helpers import PLUGIN_PATH

    return subprocess.Popen(
        ["/usr/bin/python3", "-c", COPY_CHILD, PLUGIN_PATH, source, layer, destination],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
    )


BIG_LAYER = {"edges": 100_000, "more": 20_000}  # lines in each layer of big_layer


@pytest.fixture(scope="module")
def big_layer(tmp_path_factory):
    """A GeoPackage of two line layers, the first of 100,000 lines: copying it in takes seconds."""
    from osgeo import ogr

    path = str(tmp_path_factory.mktemp("big-layer") / "edges.gpkg")
    data = ogr.GetDriverByName("GPKG").CreateDataSource(path)
    for name, count in BIG_LAYER.items():
        layer = data.CreateLayer(name, None, ogr.wkbLineString)
        layer.StartTransaction()
        for i in range(count):
            feature = ogr.Feature(layer.GetLayerDefn())
            feature.SetGeometry(ogr.CreateGeometryFromWkt(f"LINESTRING ({i} 0, {i} 1, {i + 1} 2)"))
            layer.CreateFeature(feature)
        layer.CommitTransaction()
    data = None
    return path


def user_geopackage(path):
    from tests.corpus import line_geopackage

    return line_geopackage(path, {"roads": ["LINESTRING (0 0, 1 1)"], "rivers": ["LINESTRING (0 1, 1 0)"]})


def geopackage_layers(path):
    from osgeo import ogr

    data = ogr.Open(path)
    assert data is not None, f"{path} does not open"
    return {data.GetLayer(i).GetName(): data.GetLayer(i).GetFeatureCount() for i in range(data.GetLayerCount())}


def _copy_started(folder):
    return lambda: any(n.startswith(TEMPORARY) for n in os.listdir(folder))


def _copy_grown(folder, size):
    def grown():
        copies = [folder / n for n in os.listdir(folder) if n.startswith(TEMPORARY) and n.endswith(".gpkg")]
        try:
            return any(copy.stat().st_size > size for copy in copies)
        except FileNotFoundError:
            return False

    return grown


def _journal_there(folder):
    return lambda: any(n.endswith("-journal") for n in os.listdir(folder))


# the moments of the copy a kill comes at: the copy just made, inside the layer's transaction, late in it
COPY_KILL_POINTS = {
    "the backup begun": lambda folder, source: _copy_started(folder),
    "in the transaction": lambda folder, source: _journal_there(folder),
    "the layer half copied": lambda folder, source: _copy_grown(folder, os.path.getsize(source) // 2),
}


@pytest.mark.parametrize("moment", sorted(COPY_KILL_POINTS))
def test_a_kill_while_a_layer_is_copied_in_leaves_the_users_geopackage_byte_identical(big_layer, tmp_path, moment):
    from tin_edge_detection.core.files import remove_stale_temporaries

    folder = tmp_path / "data"
    folder.mkdir()
    gpkg = user_geopackage(folder / "data.gpkg")
    before = open(gpkg, "rb").read()
    child = copy_into(big_layer, "edges", gpkg)
    reached = COPY_KILL_POINTS[moment](folder, big_layer)
    deadline = time.monotonic() + START_TIMEOUT
    while not reached() and child.poll() is None and time.monotonic() < deadline:
        time.sleep(0.002)
    assert child.poll() is None, f"the copy ended before {moment}: {child.stdout.read()[-800:]}"
    child.kill()
    child.wait()
    assert open(gpkg, "rb").read() == before
    assert geopackage_layers(gpkg) == {"roads": 1, "rivers": 1}
    assert not os.path.exists(gpkg + "-journal")
    remove_stale_temporaries(str(folder))  # what the next run writing there does
    assert os.listdir(folder) == ["data.gpkg"]
    # and a copy that is not killed adds the layer beside the user's
    assert copy_into(big_layer, "edges", gpkg).wait() == 0
    assert geopackage_layers(gpkg) == {"roads": 1, "rivers": 1, "edges": BIG_LAYER["edges"]}
    assert os.listdir(folder) == ["data.gpkg"]


def test_two_runs_adding_layers_to_one_geopackage_at_once_keep_both(big_layer, tmp_path):
    """The second waits for the first's write lock, then copies the file that holds the first's layer."""
    folder = tmp_path / "data"
    folder.mkdir()
    gpkg = user_geopackage(folder / "data.gpkg")
    first, second = copy_into(big_layer, "edges", gpkg), copy_into(big_layer, "more", gpkg)
    assert (first.wait(), second.wait()) == (0, 0), (first.stdout.read(), second.stdout.read())
    assert geopackage_layers(gpkg) == {"roads": 1, "rivers": 1, **BIG_LAYER}
    assert os.listdir(folder) == ["data.gpkg"]


# ---------------------------------------------------------------- installdependencies REINSTALL=true

INSTALL_CHILD = """
import sys
sys.path.insert(0, sys.argv[1])
from tin_edge_detection.core.workers.packages import install
install(sys.argv[2], sys.argv[3], {"PATH": "/bin:/usr/bin"}, sys.argv[4])
"""
# stand-ins for `python -m pip install … --target FOLDER`: one writes into the folder and stays, one finishes
SLOW_PIP = '#!/bin/sh\nwhile [ "$1" != --target ]; do shift; done\ntouch "$2/half-installed"\nexec sleep 60\n'
QUICK_PIP = '#!/bin/sh\nwhile [ "$1" != --target ]; do shift; done\necho new > "$2/new-install"\n'


def fake_python(folder, name, script):
    path = folder / name
    path.write_text(script)
    path.chmod(0o755)
    return str(path)


def start_install(python, folder, requirements):
    from tests.helpers import PLUGIN_PATH

    return subprocess.Popen(
        ["/usr/bin/python3", "-c", INSTALL_CHILD, PLUGIN_PATH, python, str(folder), requirements],
        start_new_session=True,
    )


@pytest.mark.parametrize("signal_number", [signal.SIGTERM, signal.SIGKILL], ids=["SIGTERM", "SIGKILL"])
def test_a_reinstall_killed_during_pip_keeps_the_old_install_and_the_next_run_removes_its_folder(
    tmp_path, signal_number
):
    from tin_edge_detection.core.workers.packages import REQUIREMENTS

    tools, profile = tmp_path / "tools", tmp_path / "profile"
    tools.mkdir()
    profile.mkdir()
    folder = profile / "tinedges-packages-py311-abc"
    folder.mkdir()
    (folder / "old-install").write_text("old")
    run = start_install(fake_python(tools, "slow", SLOW_PIP), folder, REQUIREMENTS)
    deadline = time.monotonic() + START_TIMEOUT
    while not glob.glob(str(profile / "*.partial-*" / "half-installed")) and time.monotonic() < deadline:
        assert run.poll() is None, "the install ended before pip ran"
        time.sleep(0.02)
    os.killpg(run.pid, signal_number)  # qgis_process and its pip, as a terminal's Ctrl+\ or a kill of the group
    run.wait(timeout=60)
    assert sorted(os.listdir(folder)) == ["old-install"]  # the old install, usable
    assert [n for n in os.listdir(profile) if ".partial-" in n], "the killed run's pip folder"
    # the next run removes it, and puts its own install in place of the old one
    assert start_install(fake_python(tools, "quick", QUICK_PIP), folder, REQUIREMENTS).wait(timeout=60) == 0
    assert os.listdir(profile) == [folder.name]
    assert os.listdir(folder) == ["new-install"]


def test_an_install_killed_between_its_two_renames_gets_its_old_folder_back(tmp_path):
    from tin_edge_detection.core.workers.packages import remove_stale_installs

    dead = subprocess.Popen(["true"])
    dead.wait()
    folder = tmp_path / "tinedges-packages-py311-abc"
    aside = tmp_path / f"{folder.name}.old-{dead.pid}-x1" / "packages"
    aside.mkdir(parents=True)
    (aside / "old-install").write_text("old")
    (tmp_path / f"{folder.name}.partial-{dead.pid}-x2").mkdir()
    (tmp_path / f"{folder.name}.partial-{os.getpid()}-x3").mkdir()  # a live install's: kept
    remove_stale_installs(str(folder))
    assert os.listdir(folder) == ["old-install"]
    assert sorted(os.listdir(tmp_path)) == sorted([folder.name, f"{folder.name}.partial-{os.getpid()}-x3"])


def test_a_reinstall_killed_while_the_old_install_is_removed_has_the_new_one_in_place(tmp_path):
    """The old folder goes only once the new one is in place: a kill while it is being removed (it can take
    seconds) leaves the new install, and the next run removes the rest of the old."""
    from tin_edge_detection.core.workers.packages import REQUIREMENTS, remove_stale_installs

    tools, profile = tmp_path / "tools", tmp_path / "profile"
    tools.mkdir()
    folder = profile / "tinedges-packages-py311-abc"
    for part in range(40):  # 20,000 files: seconds to remove
        (folder / f"part{part}").mkdir(parents=True)
        for number in range(500):
            (folder / f"part{part}" / f"{number}.py").write_text("")
    run = start_install(fake_python(tools, "quick", QUICK_PIP), folder, REQUIREMENTS)
    deadline = time.monotonic() + START_TIMEOUT
    while not glob.glob(str(profile / "*.old-*")) and time.monotonic() < deadline:
        assert run.poll() is None, "the install ended before the old folder was moved aside"
        time.sleep(0.001)
    os.killpg(run.pid, signal.SIGKILL)
    run.wait(timeout=60)
    remove_stale_installs(str(folder))  # what the next install does first
    assert os.listdir(folder) == ["new-install"]
    assert os.listdir(profile) == [folder.name]


# ---------------------------------------------------------------- Ctrl+C


CTRL_C_LATENCY = 1.0  # seconds from the SIGINT to the worker's end
EXIT_GRACE = 10.0  # and to qgis_process's exit, which closes QGIS first
# whom the SIGINT reaches: qgis_process alone (kill -INT), or, as a kill of the whole session or cgroup, the
# process group and the worker too (a terminal's Ctrl+C reaches only the group: the worker has a session of its own)
CTRL_C_TARGETS = {
    "qgis_process": lambda run, workers: run.process.send_signal(signal.SIGINT),
    "the group and the worker": lambda run, workers: [
        os.killpg(run.process.pid, signal.SIGINT),
        *(os.kill(pid, signal.SIGINT) for pid in workers),
    ],
}


IN_THE_PASS = 3.0  # CPU seconds of the worker: reading the mesh and handing it to MeshLab take under one


@pytest.fixture(scope="module")
def long_pass_mesh(tmp_path_factory):
    """A 500,000-face TIN: MeshLab's pass to 2 % of it takes tens of seconds here."""
    path = str(tmp_path_factory.mktemp("long-pass") / "terrain.ply")
    vertices, faces = terrace_quarry_terrain(size=500.0, spacing=1.0)
    write_ply(path, vertices, faces, "EPSG:32632")
    return path


@pytest.mark.slow
@pytest.mark.parametrize("target", sorted(CTRL_C_TARGETS))
def test_ctrl_c_during_a_meshlab_pass_cancels_within_a_second(provider, long_pass_mesh, tmp_path, target):
    """qgis_process turns a SIGINT into a cancel only when the progress next moves, after MeshLab's pass: the
    run's own handler cancels at once (core/interrupt.py), and the worker is killed, not interrupted."""
    out, temp_dir = tmp_path / "out", tmp_path / "tmp"
    out.mkdir()
    temp_dir.mkdir()
    params = {"INPUT": long_pass_mesh, "LEVELS": "0.02", "OUTPUT_FOLDER": out / "levels", "TABLE": out / "t.csv"}
    run = QgisProcessRun("tinedges:decimatemesh", params, temp_dir)
    in_the_pass = lambda: sum(map(cpu_seconds, worker_descendants(run.process.pid))) > IN_THE_PASS  # noqa: E731
    workers = run.wait_for(0, need_worker=True, ready=in_the_pass)
    assert all(map(alive, workers))
    CTRL_C_TARGETS[target](run, workers)
    sent = time.monotonic()
    while any(map(alive, workers)) and time.monotonic() - sent < EXIT_GRACE:
        time.sleep(0.01)
    stopped = time.monotonic() - sent
    run.process.wait(timeout=60)
    exited = time.monotonic() - sent
    run.reader.join()
    text = run.output.decode(errors="replace")
    assert stopped < CTRL_C_LATENCY and exited < EXIT_GRACE, (stopped, exited)
    assert "Canceled: nothing this run wrote is kept" in text, text[-1500:]
    assert "Traceback" not in text and "SIGINT" not in text, text[-1500:]
    assert files_below(out) == []
