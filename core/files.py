"""Output files that appear whole or not at all: written beside their path, renamed over it on success.

A temporary name is `.tinedges-tmp-<pid>-<token>-<name>`: recognisable, and tied to the
process that writes it, so that the next run removes what a killed run left behind.
"""

import os
import re
import secrets
import shutil
import stat
from contextlib import contextmanager

from .errors import MeshError
from .i18n import Message
from .processes import process_alive

TEMPORARY_PREFIX = ".tinedges-tmp-"
NAME_MAX = 255  # bytes of a file name on the usual file systems
SIDE_FILE = len("-journal")  # what SQLite adds to a GeoPackage's name for its journal
_TEMPORARY = re.compile(re.escape(TEMPORARY_PREFIX) + r"(\d+)-")


def real_target(path):
    """The file a path names, through symbolic links: what an output writes to."""
    return os.path.realpath(os.path.abspath(path))


def temporary_name(path, suffix=""):
    """A fresh, unused name beside the file `path` names (beside a link's target), ending in
    `path`'s own name and then `suffix` (for writers that insist on an extension). Within the 255
    bytes of a file name, with room for a journal's "-journal": a long name keeps its end (its extension)."""
    folder, name = os.path.split(real_target(path))
    head = f"{TEMPORARY_PREFIX}{os.getpid()}-{secrets.token_hex(4)}-"
    room = NAME_MAX - SIDE_FILE - len(head.encode()) - len(suffix.encode())
    return os.path.join(folder, head + _name_end(name, room) + suffix)


def _name_end(name, room):
    """The end of `name` in at most `room` bytes of UTF-8, in whole characters."""
    encoded = name.encode()
    return name if len(encoded) <= room else encoded[len(encoded) - room :].decode("utf-8", errors="ignore")


def temporary_sibling(path):
    """A new, empty temporary file beside `path`, with the same extension."""
    tmp = temporary_name(path)
    with open(tmp, "xb"):
        pass
    return tmp


def check_replaceable(path):
    """Refuse a destination that a file must not replace: a folder, a FIFO, a device, a socket."""
    target = real_target(path)
    if os.path.exists(target) and not os.path.isfile(target):
        what = (
            Message("a folder") if os.path.isdir(target) else Message("not a regular file (a FIFO, device or socket)")
        )
        raise MeshError(Message("{} is {}: an output file cannot replace it", path, what))


def publish(tmp, path):
    """Rename a finished temporary file over `path` (over a link's target).

    A file that is replaced keeps its mode; a new one gets the mode the umask gives
    (not mkstemp's 0600). Anything but a regular file is refused, never replaced.
    """
    target = real_target(path)
    check_replaceable(target)
    if os.path.isfile(target):
        mode = stat.S_IMODE(os.stat(target).st_mode)
    else:
        umask = os.umask(0)
        os.umask(umask)
        mode = 0o666 & ~umask
    os.chmod(tmp, mode)
    os.replace(tmp, target)


def remove_quietly(path):
    """Remove a temporary file or folder of this run, if it is there."""
    if os.path.isdir(path) and not os.path.islink(path):
        shutil.rmtree(path, ignore_errors=True)
    elif os.path.lexists(path):
        os.remove(path)


def remove_stale(folder, pattern=_TEMPORARY, folders_only=False, first=None):
    """Remove what runs of processes no longer alive left in `folder`: the entries whose name `pattern`
    matches from its start, with the owner's process id as its first group. Returns their names.
    first(path, pid), if given, removes what an entry stands for before the entry goes (a note's folder).

    The one remover of a run's leftovers: staged outputs (.tinedges-tmp-<pid>-…), a worker's job folders
    (core/workers/job_folder.py) and a package install's folders (core/workers/packages.py).
    """
    try:
        names = os.listdir(folder)
    except OSError:
        return []
    stale = []
    for name in names:
        match = pattern.match(name)
        path = os.path.join(folder, name)
        if not match or int(match.group(1)) == os.getpid() or process_alive(int(match.group(1))):
            continue
        if folders_only and (os.path.islink(path) or not os.path.isdir(path)):
            continue
        if first is not None:
            first(path, int(match.group(1)))
        remove_quietly(path)
        stale.append(name)
    return stale


def remove_stale_temporaries(folder):
    """Remove the temporary files and folders that runs of processes no longer alive left in `folder`."""
    return remove_stale(folder)


@contextmanager
def atomic_output(path, mode="wb"):
    """Write to a temporary file beside `path`, renamed over it only on success."""
    tmp = temporary_sibling(path)
    try:
        with open(tmp, mode) as handle:
            yield handle
        publish(tmp, path)
    except BaseException:
        remove_quietly(tmp)
        raise
