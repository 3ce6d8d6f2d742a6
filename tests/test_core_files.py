"""core.files: what publishing a finished output may and may not do to what was there."""

import os
import stat
import subprocess
import sys

import pytest

from tin_edge_detection.core.errors import MeshError
from tin_edge_detection.core.files import (
    TEMPORARY_PREFIX,
    atomic_output,
    publish,
    remove_stale_temporaries,
    temporary_name,
    temporary_sibling,
)


def _staged(path, content):
    tmp = temporary_sibling(path)
    with open(tmp, "w", encoding="utf-8") as handle:
        handle.write(content)
    return tmp


def test_a_replaced_file_keeps_its_mode(tmp_path):
    path = tmp_path / "private.ply"
    path.write_text("old")
    path.chmod(0o600)
    publish(_staged(str(path), "new"), str(path))
    assert path.read_text() == "new"
    assert stat.S_IMODE(path.stat().st_mode) == 0o600


def test_a_new_file_gets_the_umask_mode(tmp_path):
    path = tmp_path / "new.ply"
    umask = os.umask(0o027)
    try:
        publish(_staged(str(path), "new"), str(path))
    finally:
        os.umask(umask)
    assert stat.S_IMODE(path.stat().st_mode) == 0o640


def test_a_symlink_is_written_through_to_its_target(tmp_path):
    target = tmp_path / "data" / "real.ply"
    target.parent.mkdir()
    target.write_text("old")
    link = tmp_path / "link.ply"
    link.symlink_to(target)
    with atomic_output(str(link), "w") as handle:
        handle.write("new")
    assert link.is_symlink() and os.readlink(link) == str(target)
    assert target.read_text() == "new"
    assert not [n for n in os.listdir(tmp_path) if n.startswith(TEMPORARY_PREFIX)]


def test_a_fifo_is_never_replaced(tmp_path):
    fifo = tmp_path / "pipe.ply"
    os.mkfifo(fifo)
    with pytest.raises(MeshError, match="not a regular file"), atomic_output(str(fifo), "w") as handle:
        handle.write("new")
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    assert sorted(os.listdir(tmp_path)) == ["pipe.ply"]


def test_temporary_names_carry_the_pid_and_the_name(tmp_path):
    name = os.path.basename(temporary_name(str(tmp_path / "edges.txt"), ".dxf"))
    assert name.startswith(f"{TEMPORARY_PREFIX}{os.getpid()}-") and name.endswith("-edges.txt.dxf")


def test_only_the_temporaries_of_dead_processes_are_removed(tmp_path):
    dead = subprocess.run(
        [sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True, check=True
    ).stdout.strip()
    stale_file = tmp_path / f"{TEMPORARY_PREFIX}{dead}-00ff00ff-edges.gpkg"
    stale_file.write_text("half")
    stale_folder = tmp_path / f"{TEMPORARY_PREFIX}{dead}-00ff00ff-staging"
    (stale_folder / "inner").mkdir(parents=True)
    live = tmp_path / f"{TEMPORARY_PREFIX}{os.getppid()}-00ff00ff-edges.gpkg"  # a live process's
    live.write_text("being written")
    mine = tmp_path / os.path.basename(temporary_name(str(tmp_path / "mine.ply")))
    mine.write_text("being written")
    users = [tmp_path / ".tmp-user.gpkg", tmp_path / "edges.gpkg"]
    for path in users:
        path.write_text("the user's")
    removed = remove_stale_temporaries(str(tmp_path))
    assert sorted(removed) == sorted([stale_file.name, stale_folder.name])
    assert live.exists() and mine.exists() and all(path.exists() for path in users)


@pytest.mark.parametrize("length", [220, 240, 255])
def test_a_file_name_of_up_to_255_bytes_is_written_through_its_temporary_name(tmp_path, length):
    """The temporary name adds its prefix: the name's end (its extension) is kept within the 255 bytes a
    file system allows (less a journal's 8), and the file appears under the user's full name."""
    name = "é" * ((length - 4) // 2) + "x" * ((length - 4) % 2) + ".ply"
    assert len(name.encode()) == length
    path = tmp_path / name
    tmp = temporary_name(str(path), ".dxf")
    assert len(os.path.basename(tmp).encode()) <= 255 - len("-journal") and tmp.endswith(".ply.dxf")
    with atomic_output(str(path), "w") as handle:
        handle.write("new")
    assert os.listdir(tmp_path) == [name] and path.read_text() == "new"
