"""The plugin's child process: `python3 core/workers/worker.py [JOB] < JOB`.

pymeshlab cannot be imported where QGIS is loaded, so the decimation runs here,
in a plain Python that imports only the plugin's core package and pymeshlab;
so does the second half of a triangulation on two cores (startinpy holds the
GIL, so a thread would not run beside it). It is started with a clean
environment, so it sets up sys.path itself.

The job is JSON (see core.decimate.decimate_in_worker and
core.split_delaunay.triangulate_split), read from the first argument (the JSON
text, or a file holding it) or else as the first line of stdin; its "task"
names the core module whose run_job does it (the decimation when absent).
`--check PARENT` only imports pymeshlab, for the process PARENT. `--path FOLDER` (repeatable) adds a folder of packages,
such as the QGIS profile's (core.workers.packages). On stdout it prints `PROGRESS <fraction>` and
`LEVEL <number> <counts…>` lines; errors go to stderr and the exit
code is non-zero.

A child never outlives its parent: when the job comes on stdin, the parent
keeps that pipe open until the child ends, and a thread here waits for its end
of file: the parent is gone then (killed, crashed), so the thread removes the
job's "scratch" folder, if it names one (a temporary folder of
core/workers/job_folder.py, never a user's), and ends the process at once. It runs
while the main thread is in MeshLab (pymeshlab releases the GIL); startinpy
holds the GIL for a whole batch, so on Linux the kernel also kills such a
task's child when its parent dies (PR_SET_PDEATHSIG), leaving the scratch
folder to the next run. A check has no job and no stdin from its parent: the
kernel kills it with its parent too, which it names (`--check PARENT`) so that
a parent dead before the check started is seen at once.
"""

import importlib
import json
import os
import shutil
import signal
import sys
import threading
from typing import List

HERE = os.path.dirname(os.path.abspath(__file__))
PLUGIN_DIR = os.path.dirname(os.path.dirname(HERE))  # a script: it cannot import core before its path is set


EXIT_ORPHANED = 4  # the parent died; nobody reads it, but it tells a log what happened
PR_SET_PDEATHSIG, SIGKILL = 1, 9
DECIMATE = "decimate"
MESHLAB_TASKS = (DECIMATE, "patch_decimate")  # the tasks that need pymeshlab
# core modules with a run_job(job, progress, on_level), and whether they hold the GIL for long (startinpy)
TASKS = {DECIMATE: False, "patch_decimate": False, "split_delaunay": True, "region.job": True}


def _add_paths(package_folders):
    """The plugin's package, the package folders and ext-libs (pymeshlab, startinpy) on the path.

    A package folder of QGIS's Python is taken as its sibling of this Python's
    version, which holds the same pins built for this one
    (core.workers.packages.version_folder). The folders go first: a worker on
    another Python than QGIS's takes numpy from its own folder, not from the
    system's, which may be built for QGIS's Python only. ext-libs (a developer's
    folder, for one Python) goes last.
    """
    sys.path[:] = [p for p in sys.path if os.path.realpath(p or os.curdir) != os.path.realpath(HERE)]
    sys.path.append(os.path.dirname(PLUGIN_DIR))
    own = importlib.import_module(f"{os.path.basename(PLUGIN_DIR)}.core.workers.packages").version_folder
    folders, ext_libs = [own(folder) for folder in package_folders], os.path.join(PLUGIN_DIR, "ext-libs")
    rest = [p for p in sys.path if p not in folders and p != ext_libs]  # the package's import added ext-libs
    sys.path[:] = list(dict.fromkeys([*folders, *rest, ext_libs]))


def _import_core(task):
    """The task's core module as part of the plugin's package."""
    return importlib.import_module(f"{os.path.basename(PLUGIN_DIR)}.core.{task}")


def _die_with_parent(scratch, holds_gil):
    """Remove the scratch folder (if any) and exit as soon as stdin, the pipe from the parent, reaches its end.

    A task that holds the GIL could keep the watch from running: on Linux the
    kernel kills it with its parent instead.
    """

    def watch():
        pipe = sys.stdin.fileno()  # the raw descriptor: a buffered read would hold a lock at shutdown
        while os.read(pipe, 4096):  # blocks, without the GIL, until the parent closes the pipe or dies
            pass
        if scratch:
            shutil.rmtree(scratch, ignore_errors=True)
        os._exit(EXIT_ORPHANED)

    threading.Thread(target=watch, name="tinedges-parent-watch", daemon=True).start()
    if holds_gil and sys.platform.startswith("linux"):
        import ctypes

        try:
            ctypes.CDLL(None).prctl(PR_SET_PDEATHSIG, SIGKILL, 0, 0, 0)
        except (OSError, AttributeError):
            pass  # the watch still works, between startinpy's batches


def _check_dies_with(parent):
    """--check: ended by the kernel with its parent on Linux (elsewhere it ends within seconds anyway)."""
    if not sys.platform.startswith("linux"):
        return
    import ctypes

    try:
        ctypes.CDLL(None).prctl(PR_SET_PDEATHSIG, SIGKILL, 0, 0, 0)
    except (OSError, AttributeError):
        return
    if os.getppid() != parent:  # it died before the call: nobody waits for this check
        os._exit(EXIT_ORPHANED)


def _read_job(args):
    if not args:
        job = json.loads(sys.stdin.readline())
        _die_with_parent(job.get("scratch"), TASKS.get(job.get("task", DECIMATE), False))
        signal.signal(signal.SIGINT, signal.SIG_IGN)  # a Ctrl+C cancels the parent's run, which kills this child
        return job
    if args[0].lstrip().startswith("{"):
        return json.loads(args[0])
    with open(args[0], encoding="utf-8") as handle:
        return json.load(handle)


def _split_paths(args):
    """(the --path folders, the other arguments)."""
    folders, rest = [], list(args)
    while "--path" in rest[:-1]:
        at = rest.index("--path")
        folders.append(rest.pop(at + 1))
        del rest[at]
    return folders, rest


def _no_filters(pymeshlab):
    """The sentence for a pymeshlab whose filter libraries did not load (it printed each failure before it)."""
    import ctypes.util

    where = f"pymeshlab in {os.path.dirname(pymeshlab.__file__)} (Python {sys.version.split()[0]})"
    if sys.platform.startswith("linux") and ctypes.util.find_library("OpenGL") is None:
        return (
            f"{where} cannot load MeshLab's filters without the system's OpenGL library (libOpenGL.so.0): "
            "install it (on Debian and Ubuntu: apt install libopengl0) and run the algorithm again."
        )
    return f"{where} has not loaded MeshLab's filters: install it again (tinedges:installdependencies, Reinstall)."


def main(args: List[str]) -> int:
    """Run the job the arguments or stdin give; the process's exit code."""
    package_folders, args = _split_paths(args)
    checking = args[:1] == ["--check"]
    if checking:
        _check_dies_with(int(args[1]) if len(args) > 1 else os.getppid())
    _add_paths(package_folders)
    job = None if checking else _read_job(args)
    task = DECIMATE if job is None else job.get("task", DECIMATE)
    if task not in TASKS:
        print(f"Unknown task {task!r}: one of {', '.join(TASKS)}", file=sys.stderr)
        return 1
    child = _import_core("workers.launch")  # the exit codes and the words of the protocol
    errors = _import_core("errors")
    module = _import_core(task)
    if task in MESHLAB_TASKS:
        try:
            import pymeshlab  # its absence is the one failure with its own exit code
        except ImportError as exc:
            print(f"Python {sys.version.split()[0]} at {sys.executable}: {exc}", file=sys.stderr)
            return child.EXIT_NO_PYMESHLAB
        if not hasattr(pymeshlab.MeshSet, "meshing_decimation_quadric_edge_collapse"):
            print(_no_filters(pymeshlab), file=sys.stderr)
            return child.EXIT_NO_FILTERS
        if job is None:
            print(
                f"pymeshlab from {os.path.dirname(pymeshlab.__file__)} "
                f"on Python {sys.version.split()[0]} at {sys.executable}"
            )
            return 0

    def progress(fraction):
        print(f"{child.PROGRESS} {fraction:.6f}", flush=True)

    def on_level(number, *counts):
        print(child.LEVEL, number, *counts, flush=True)

    try:
        module.run_job(job, progress, on_level)
    except errors.MeshError as exc:
        print(exc, file=sys.stderr)
        return child.EXIT_MESH_ERROR
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
