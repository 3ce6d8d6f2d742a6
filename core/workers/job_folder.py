"""Temporary folders of a run, named after the process that owns them: its child process's, and notes of the
staging folders it makes in a user's folder.

A folder is removed when its run ends, and by the child when its parent dies
(core/workers/worker.py). When both die at once (a kill of the whole process group,
a power cut) the folder stays; the next run removes every such folder whose
owner is no longer alive, so no run leaves data behind for long. A staging folder
in a user's folder (a LEVELS_FOLDER) is noted here, so that the next run of any
algorithm, wherever it writes, removes it too: a killed process cannot.
"""

import os
import re
import tempfile
from contextlib import contextmanager
from typing import Iterator, List, Optional

from ..files import TEMPORARY_PREFIX, remove_quietly, remove_stale

PREFIX = "tinedges-"
_OWNED = re.compile(rf"^{PREFIX}[a-z]+-(\d+)-")
_NOTE = re.compile(rf"^{PREFIX}staged-(\d+)-.*\.txt$")


def remove_stale_folders(temp_dir: Optional[str] = None) -> List[str]:
    """Remove the job folders in temp_dir whose owner process is gone, and the staging folders its notes name;
    returns their names."""
    temp_dir = temp_dir or tempfile.gettempdir()
    return remove_stale(temp_dir, _OWNED, folders_only=True) + remove_stale(temp_dir, _NOTE, first=_remove_noted_folder)


def note_staging_folder(folder: str, temp_dir: Optional[str] = None) -> str:
    """A note in temp_dir naming `folder`, a staging folder of this process's run elsewhere: the run removes
    both; should the process be killed, the next run removes the folder (remove_stale_folders). Its path."""
    handle, note = tempfile.mkstemp(prefix=f"{PREFIX}staged-{os.getpid()}-", suffix=".txt", dir=temp_dir)
    with os.fdopen(handle, "w", encoding="utf-8") as text:
        text.write(folder)
    return note


def _remove_noted_folder(note, owner):
    """The folder a dead process's note names: only one named after that process as a temporary
    (.tinedges-tmp-<pid>-…), never a user's."""
    try:
        with open(note, encoding="utf-8") as text:
            folder = text.read()
    except (OSError, UnicodeDecodeError):
        return
    if os.path.basename(folder).startswith(f"{TEMPORARY_PREFIX}{owner}-") and not os.path.islink(folder):
        remove_quietly(folder)


@contextmanager
def job_folder(kind: str, temp_dir: Optional[str] = None) -> Iterator[str]:
    """A new folder tinedges-<kind>-<this pid>-<random> in temp_dir, removed on exit, after stale ones are."""
    remove_stale_folders(temp_dir)
    with tempfile.TemporaryDirectory(
        prefix=f"{PREFIX}{kind}-{os.getpid()}-", dir=temp_dir, ignore_cleanup_errors=True
    ) as folder:
        yield folder
