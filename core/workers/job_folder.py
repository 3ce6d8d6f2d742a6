"""Temporary folders of a run's child process, named after the process that owns them.

A folder is removed when its run ends, and by the child when its parent dies
(core/workers/worker.py). When both die at once (a kill of the whole process group,
a power cut) the folder stays; the next run removes every such folder whose
owner is no longer alive, so no run leaves data behind for long.
"""

import os
import re
import tempfile
from contextlib import contextmanager
from typing import Iterator, List, Optional

from ..files import remove_stale

PREFIX = "tinedges-"
_OWNED = re.compile(rf"^{PREFIX}[a-z]+-(\d+)-")


def remove_stale_folders(temp_dir: Optional[str] = None) -> List[str]:
    """Remove the job folders in temp_dir whose owner process is gone; returns their names."""
    return remove_stale(temp_dir or tempfile.gettempdir(), _OWNED, folders_only=True)


@contextmanager
def job_folder(kind: str, temp_dir: Optional[str] = None) -> Iterator[str]:
    """A new folder tinedges-<kind>-<this pid>-<random> in temp_dir, removed on exit, after stale ones are."""
    remove_stale_folders(temp_dir)
    with tempfile.TemporaryDirectory(
        prefix=f"{PREFIX}{kind}-{os.getpid()}-", dir=temp_dir, ignore_cleanup_errors=True
    ) as folder:
        yield folder
