"""The children's temporary folders: removed with their run, with a dead parent, or by the next run."""

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

from probes import alive, worker_descendants
from tests.helpers import PLUGIN_PATH, ROOT
from tin_edge_detection.core.processes import process_alive
from tin_edge_detection.core.workers.job_folder import job_folder, remove_stale_folders


def dead_pid():
    done = subprocess.Popen([sys.executable, "-c", "pass"])
    done.wait()
    return done.pid


def test_the_next_run_removes_only_the_folders_of_dead_owners(tmp_path):
    stale = tmp_path / f"tinedges-decimate-{dead_pid()}-abc"
    (stale / "sub").mkdir(parents=True)
    (stale / "sub" / "input.npz").write_bytes(b"x" * 100)
    live = tmp_path / f"tinedges-tin-{os.getpid()}-def"
    live.mkdir()
    other = tmp_path / "tinedges-notes"
    other.mkdir()
    with job_folder("decimate", str(tmp_path)) as folder:
        assert os.path.basename(folder).startswith(f"tinedges-decimate-{os.getpid()}-")
        assert sorted(os.listdir(tmp_path)) == sorted([live.name, other.name, os.path.basename(folder)])
    assert sorted(os.listdir(tmp_path)) == sorted([live.name, other.name])
    assert remove_stale_folders(str(tmp_path)) == []


def test_the_next_run_removes_the_staging_folder_a_dead_run_noted_and_never_a_users(tmp_path):
    """A staging folder in a user's folder, noted in the temporary folder (algorithms/run_outputs.py)."""
    temp_dir, user = tmp_path / "tmp", tmp_path / "levels"
    temp_dir.mkdir()
    user.mkdir()
    dead = dead_pid()
    staging = user / f".tinedges-tmp-{dead}-1a2b-staging"
    staging.mkdir()
    kept = user / "my levels"  # a note that names a user's folder (edited by hand): the folder stays
    kept.mkdir()
    live_staging = user / f".tinedges-tmp-{os.getpid()}-3c4d-staging"
    live_staging.mkdir()
    notes = {
        f"tinedges-staged-{dead}-x1.txt": staging,
        f"tinedges-staged-{dead}-x2.txt": kept,
        f"tinedges-staged-{os.getpid()}-x3.txt": live_staging,
    }
    for name, folder in notes.items():
        (temp_dir / name).write_text(str(folder))
    assert sorted(remove_stale_folders(str(temp_dir))) == sorted(list(notes)[:2])
    assert sorted(os.listdir(user)) == sorted([kept.name, live_staging.name])
    assert os.listdir(temp_dir) == [list(notes)[2]]


def test_process_alive():
    assert process_alive(os.getpid())
    assert not process_alive(dead_pid())
    assert not process_alive(0)


PARENT = textwrap.dedent("""
    import sys
    sys.path[:0] = [{plugins!r}, {root!r}]
    from synthetic import terrace_quarry_terrain
    from tin_edge_detection.core.decimate import decimate_in_worker
    from tin_edge_detection.core.workers.interpreter import find_interpreter
    from tin_edge_detection.core.levels import DecimationStep
    vertices, faces = terrace_quarry_terrain(size=400.0, spacing=1.0)
    decimate_in_worker(find_interpreter(), vertices, faces, [DecimationStep(share=0.3)] * 4, temp_dir={temp!r})
""")


@pytest.mark.slow
@pytest.mark.skipif(not os.path.isdir("/proc"), reason="finds the worker in Linux's /proc")
@pytest.mark.parametrize("signal_number", [signal.SIGTERM, signal.SIGKILL], ids=["SIGTERM", "SIGKILL"])
def test_a_worker_dies_with_its_parent_and_removes_its_folder(tmp_path, signal_number):
    parent = subprocess.Popen([sys.executable, "-c", PARENT.format(plugins=PLUGIN_PATH, root=ROOT, temp=str(tmp_path))])
    deadline = time.monotonic() + 60
    while not worker_descendants(parent.pid) and time.monotonic() < deadline:
        time.sleep(0.02)
    workers = worker_descendants(parent.pid)
    assert workers and os.listdir(tmp_path), "the worker did not start"
    time.sleep(0.5)  # inside MeshLab
    parent.send_signal(signal_number)
    parent.wait()
    killed = time.monotonic()
    while (any(map(alive, workers)) or os.listdir(tmp_path)) and time.monotonic() - killed < 1.0:
        time.sleep(0.02)
    assert not any(map(alive, workers))
    assert os.listdir(tmp_path) == []
