"""Probes of the plugin's processes in Linux's /proc, for the tests and the benchmarks (a kill, a Ctrl+C).

A package of its own beside the plugin's, as synthetic/ is, so that tests/ and bench/ both use it without
importing each other, and `make package` leaves it out of the zip.
"""

import os


def _stat(pid):
    """The fields of /proc/PID/stat after the command name (state, parent pid, …), or None when it is gone."""
    try:
        with open(f"/proc/{pid}/stat") as handle:
            return handle.read().rsplit(")", 1)[1].split()
    except (OSError, IndexError):
        return None


def alive(pid):
    """Whether the process runs: a zombie has ended, only its exit status waits."""
    fields = _stat(pid)
    return fields is not None and fields[0] != "Z"


def cpu_seconds(pid):
    """The CPU time the process has used, 0 once it is gone."""
    fields = _stat(pid)
    return 0.0 if fields is None else (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def worker_descendants(root):
    """PIDs of the processes below `root` that run core/workers/worker.py."""
    children = {}
    for entry in filter(str.isdigit, os.listdir("/proc")):
        fields = _stat(entry)
        if fields:
            children.setdefault(int(fields[1]), []).append(int(entry))
    found, stack = [], [root]
    while stack:
        for pid in children.get(stack.pop(), []):
            stack.append(pid)
            try:
                with open(f"/proc/{pid}/cmdline", "rb") as handle:
                    if b"worker.py" in handle.read():
                        found.append(pid)
            except OSError:
                pass
    return found
