"""The plugin's child process: `python3 core/worker.py [JOB] < JOB`.

pymeshlab cannot be imported where QGIS is loaded, so the decimation runs here,
in a plain Python that imports only the plugin's core package and pymeshlab;
so does the second half of a triangulation on two cores (startinpy holds the
GIL, so a thread would not run beside it). It is started with a clean
environment, so it sets up sys.path itself.

The job is JSON (see core.decimate.decimate_in_worker and
core.split_delaunay.triangulate_split), read from the first argument (the JSON
text, or a file holding it) or else from stdin; its "task" names the core
module whose run_job does it (the decimation when absent). `--check` only
imports pymeshlab. On stdout it prints `PROGRESS <fraction>` and
`LEVEL <number> <vertices> <faces>` lines; errors go to stderr and the exit
code is non-zero.
"""
import importlib
import json
import os
import sys
from typing import List

HERE = os.path.dirname(os.path.abspath(__file__))
PLUGIN_DIR = os.path.dirname(HERE)


DECIMATE = "decimate"
MESHLAB_TASKS = (DECIMATE, "tiled_decimate")  # the tasks that need pymeshlab
TASKS = MESHLAB_TASKS + ("split_delaunay", "tile_job")  # core modules with a run_job(job, progress, on_level)


def _import_core(task):
    """The task's core module as part of the plugin's package, with ext-libs (pymeshlab, startinpy) on the path.

    Both go after the interpreter's own paths, so that a pymeshlab installed
    there wins over an ext-libs one built for another Python.
    """
    sys.path[:] = [p for p in sys.path if os.path.realpath(p or os.curdir) != os.path.realpath(HERE)]
    for folder in (os.path.dirname(PLUGIN_DIR), os.path.join(PLUGIN_DIR, "ext-libs")):
        if folder not in sys.path:
            sys.path.append(folder)
    return importlib.import_module(f"{os.path.basename(PLUGIN_DIR)}.core.{task}")


def _read_job(args):
    if not args:
        return json.load(sys.stdin)
    if args[0].lstrip().startswith("{"):
        return json.loads(args[0])
    with open(args[0], encoding="utf-8") as handle:
        return json.load(handle)


def main(args: List[str]) -> int:
    """Run the job the arguments or stdin give; the process's exit code."""
    job = None if args == ["--check"] else _read_job(args)
    task = DECIMATE if job is None else job.get("task", DECIMATE)
    if task not in TASKS:
        print(f"Unknown task {task!r}: one of {', '.join(TASKS)}", file=sys.stderr)
        return 1
    child = _import_core("child")  # the exit codes and the words of the protocol
    errors = _import_core("errors")
    module = _import_core(task)
    if task in MESHLAB_TASKS:
        try:
            import pymeshlab  # its absence is the one failure with its own exit code
        except ImportError as exc:
            print(f"Python {sys.version.split()[0]} at {sys.executable}: {exc}", file=sys.stderr)
            return child.EXIT_NO_PYMESHLAB
        if job is None:
            print(f"pymeshlab from {os.path.dirname(pymeshlab.__file__)} on Python {sys.version.split()[0]} at {sys.executable}")
            return 0

    def progress(fraction):
        print(f"{child.PROGRESS} {fraction:.6f}", flush=True)

    def on_level(number, vertices, faces):
        print(f"{child.LEVEL} {number} {vertices} {faces}", flush=True)

    try:
        module.run_job(job, progress, on_level)
    except errors.MeshError as exc:
        print(exc, file=sys.stderr)
        return child.EXIT_MESH_ERROR
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
