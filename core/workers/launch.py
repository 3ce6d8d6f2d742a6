"""Running the plugin's child process (core/workers/worker.py) and the words it speaks.

A child gets a clean environment (no QGIS, Qt, GDAL or Python path variables),
its job as one line of JSON on stdin, and reports `PROGRESS <fraction>` and
`LEVEL <number> <vertices> <faces>` lines on stdout; it is killed, and waited
for, as soon as the run is canceled. It never outlives its parent: stdin stays
open while the parent lives, and the child ends itself, removing its job's
"scratch" folder, when that pipe closes (core/workers/worker.py). It runs in a
session of its own, so that a Ctrl+C in the terminal reaches only the parent,
which cancels: the child is killed, not interrupted halfway with a traceback.
"""

import json
import os
import re
import signal
import subprocess
import threading
from typing import Callable, Dict, List, Mapping, Optional

from ..errors import CancelCheck, Canceled, Progress, check_canceled
from .packages import active_folders

WORKER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "worker.py")

# the worker's exit codes and the lines it prints on stdout
EXIT_MESH_ERROR = 2
EXIT_NO_PYMESHLAB = 3
EXIT_NO_FILTERS = 5  # pymeshlab imported without MeshLab's filters; stderr says why, in a sentence
PROGRESS = "PROGRESS"
LEVEL = "LEVEL"
# told a LEVEL line's number and counts (the decimation's: vertices, faces, faces removed, folded faces)
OnLevel = Callable[..., None]


class WorkerError(RuntimeError):
    """The worker process could not start, crashed or failed; the message is meant for the user."""


_KEPT_VARIABLES = {
    "PATH",
    "HOME",
    "LANG",
    "LANGUAGE",
    "TMPDIR",
    "TEMP",
    "TMP",
    "USER",
    "LOGNAME",
    "PYTHONDONTWRITEBYTECODE",
    # Windows cannot start Python without some of these
    "SYSTEMROOT",
    "SYSTEMDRIVE",
    "WINDIR",
    "COMSPEC",
    "PATHEXT",
    "USERPROFILE",
    "APPDATA",
    "LOCALAPPDATA",
}


def clean_environment(environ: Optional[Mapping[str, str]] = None) -> Dict[str, str]:
    """Only what a plain Python needs: no QGIS, Qt, GDAL, PROJ, library or Python path variables.

    PYTHONDONTWRITEBYTECODE stays: without it the child writes .pyc files into the plugin folder.
    """
    environ = os.environ if environ is None else environ
    env = {k: v for k, v in environ.items() if k.upper() in _KEPT_VARIABLES or k.upper().startswith("LC_")}
    env["PYTHONIOENCODING"] = "utf-8"
    return env


def no_console() -> Dict[str, int]:
    """On Windows, keep the child from opening a console window."""
    return {"creationflags": getattr(subprocess, "CREATE_NO_WINDOW", 0)} if os.name == "nt" else {}


# the last line of a traceback of a file that could not be written or read: errno text and file
_OS_ERROR = re.compile(r"^\w*(?:Error|Exception): \[Errno \d+\] ([^:]+): '(.+)'$")


def describe_failure(interpreter: str, returncode: int, stderr: str) -> str:
    """A user's message for a worker that exited non-zero, with its error output; one sentence for a file
    it could not write or read (a full disk), without its traceback."""
    if returncode == EXIT_MESH_ERROR:
        return stderr.strip()
    if returncode == EXIT_NO_FILTERS:  # the worker's sentence comes last, after pymeshlab's own load errors
        return stderr.strip().splitlines()[-1]
    file_error = _OS_ERROR.match((stderr.strip().splitlines() or [""])[-1])
    if file_error:
        return f"The worker process could not write or read {file_error.group(2)}: {file_error.group(1)}"
    if returncode < 0:
        try:
            how = f"killed by signal {signal.Signals(-returncode).name}"
        except ValueError:
            how = f"killed by signal {-returncode}"
    elif returncode > 0xFFFF:  # a Windows exception code such as 0xC0000005
        how = f"exit code {returncode & 0xFFFFFFFF:#010x}"
    else:
        how = f"exit code {returncode}"
    tail = stderr.strip()[-4000:] or "(none)"
    return f"The worker process ({interpreter}) crashed or failed ({how}). Its error output:\n{tail}"


def worker_command(interpreter: str, *args: str) -> List[str]:
    """The worker's command line: it gets this process's package folders (core.workers.packages.activate) too."""
    return [interpreter, WORKER, *args] + [part for folder in active_folders() for part in ("--path", folder)]


def _pump(stream, sink):
    for line in stream:
        sink(line)


class _Protocol:
    """The child's stdout lines: taken by a reader thread, dispatched in the caller's thread."""

    def __init__(self, progress, on_level):
        self.report = progress or (lambda fraction: None)
        self.on_level = on_level
        self.lines = []
        self.lock = threading.Lock()

    def take(self, line):
        with self.lock:
            self.lines.append(line)

    def dispatch(self):
        with self.lock:
            pending = self.lines[:]
            del self.lines[:]
        for line in pending:
            word, _, rest = line.strip().partition(" ")
            if word == PROGRESS:
                self.report(float(rest))
            elif word == LEVEL and self.on_level is not None:
                self.on_level(*(int(value) for value in rest.split()))


def _start(interpreter, job):
    try:
        return subprocess.Popen(
            worker_command(interpreter),
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            env=clean_environment(),
            cwd=job["folder"],
            text=True,
            encoding="utf-8",
            errors="replace",
            start_new_session=os.name != "nt",
            **no_console(),
        )
    except OSError as exc:
        raise WorkerError(f"Cannot start the worker process {interpreter}: {exc}") from exc


def _hand_over(process, job):
    """The job as one line; the pipe stays open while this process lives (core/workers/worker.py)."""
    try:
        process.stdin.write(json.dumps(job) + "\n")
        process.stdin.flush()
    except OSError:
        pass  # it died at once: its exit code and stderr say why


def _close(process):
    try:
        process.stdin.close()
    except OSError:
        pass  # the job it never read: it died at once


def _wait(process, protocol, is_canceled, poll_seconds):
    """Dispatch the child's lines until it exits; Canceled as soon as is_canceled() is true, or at a Ctrl+C
    (Python's KeyboardInterrupt, where QGIS does not turn it into a cancel itself)."""
    try:
        while True:
            protocol.dispatch()
            check_canceled(is_canceled)
            try:
                process.wait(timeout=poll_seconds)
                return
            except subprocess.TimeoutExpired:
                continue
    except KeyboardInterrupt as exc:
        raise Canceled() from exc


def run_worker(
    interpreter: str,
    job: dict,
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
    on_level: Optional[OnLevel] = None,
    poll_seconds: float = 0.1,
    started: Optional[Callable[[], None]] = None,
    describe: Callable[[str, int, str], str] = describe_failure,
) -> None:
    """Run the worker on a job until it exits; kill it, and wait for it, as soon as is_canceled() is true.

    started() is called once the child runs and has its job; describe(interpreter,
    returncode, stderr) words a failure for the user. The child ends itself, and
    removes job["scratch"] (a temporary folder, if the job has one), when this process dies.

    Raises Canceled after a cancel and WorkerError, with the child's stderr, when it fails.
    """
    protocol, errors = _Protocol(progress, on_level), []
    process = _start(interpreter, job)
    with process:
        readers = [
            threading.Thread(target=_pump, args=(process.stdout, protocol.take), daemon=True),
            threading.Thread(target=_pump, args=(process.stderr, errors.append), daemon=True),
        ]
        for reader in readers:
            reader.start()
        try:
            _hand_over(process, job)
            if started is not None:
                started()
            _wait(process, protocol, is_canceled, poll_seconds)
        finally:
            if process.poll() is None:
                process.kill()
            process.wait()
            _close(process)
            for reader in readers:
                reader.join()
    protocol.dispatch()
    if process.returncode != 0:
        raise WorkerError(describe(interpreter, process.returncode, "".join(errors)))
