"""Quadric Edge Collapse Decimation into levels of detail, with MeshLab's own filter (pymeshlab).

pymeshlab and QGIS cannot share a process (each breaks the other's Qt and curl
symbols), so the plugin decimates in a child Python, core/worker.py (which also
runs half of a triangulation, core/split_delaunay.py). This module holds both
sides and never imports qgis:

- the child's: `decimate_levels` (usable in any plain Python) and `run_job`;
- the parent's: finding the interpreter, a clean environment, and
  `decimate_in_worker`, which passes the mesh as a temporary file, streams
  progress, kills the child on cancel and reads the levels back.
"""
import json
import os
import signal
import subprocess
import sys
import tempfile
import threading
from dataclasses import asdict, dataclass
from functools import lru_cache

import numpy as np

from .errors import MeshError, check_canceled
from .levels import Level, expected_faces
from .geometry import local_frame

CORE_DIR = os.path.dirname(os.path.abspath(__file__))
PLUGIN_DIR = os.path.dirname(CORE_DIR)
EXT_LIBS = os.path.join(PLUGIN_DIR, "ext-libs")
WORKER = os.path.join(CORE_DIR, "worker.py")
# the provider's Processing setting (Settings > Options > Processing > Providers), as stored in QGIS's settings
INTERPRETER_SETTING_NAME = "TINEDGES_PYTHON_INTERPRETER"
INTERPRETER_SETTING = "Processing/Configuration/" + INTERPRETER_SETTING_NAME
INTERPRETER_SETTING_LABEL = (
    "Settings ▸ Options ▸ Processing ▸ Providers ▸ TIN edge detection ▸ Python interpreter for the worker processes"
)

# the worker's exit codes and the lines it prints on stdout
EXIT_MESH_ERROR = 2
EXIT_NO_PYMESHLAB = 3
PROGRESS = "PROGRESS"
LEVEL = "LEVEL"
LOADED = 0.02  # the share of the progress for handing the mesh to MeshLab (0.6 s of 16 s at 1M faces)


@dataclass(frozen=True)
class QecdOptions:
    """MeshLab's QECD parameters with MeshLab's defaults, except boundary preservation (on, as in the paper)."""

    preserve_boundary: bool = True
    quality_threshold: float = 0.3
    boundary_weight: float = 1.0
    preserve_normal: bool = False
    preserve_topology: bool = False
    optimal_placement: bool = True
    planar_quadric: bool = False
    planar_weight: float = 0.001
    quality_weighting: bool = False
    post_clean: bool = True

    def filter_arguments(self):
        """The arguments of pymeshlab's meshing_decimation_quadric_edge_collapse."""
        return dict(
            qualitythr=float(self.quality_threshold),
            preserveboundary=bool(self.preserve_boundary),
            boundaryweight=float(self.boundary_weight),
            preservenormal=bool(self.preserve_normal),
            preservetopology=bool(self.preserve_topology),
            optimalplacement=bool(self.optimal_placement),
            planarquadric=bool(self.planar_quadric),
            planarweight=float(self.planar_weight),
            qualityweight=bool(self.quality_weighting),
            autoclean=bool(self.post_clean),
        )


class WorkerError(RuntimeError):
    """The worker process could not start, crashed or failed; the message is meant for the user."""


# ---------------------------------------------------------------- the child's side


def decimate_levels(vertices, faces, levels, options=QecdOptions(), progress=None, is_canceled=None):
    """Yield (vertices, faces) of each level, each decimated from the one before it.

    pymeshlab gets the mesh relative to its minimum corner and the results are
    moved back: the quadric error metric is badly conditioned at national-grid
    coordinates, so the result would otherwise depend on where the data sits.
    Progress comes once the mesh is in MeshLab, then per level (the filter is
    one blocking call), weighted by the faces each level starts from.
    """
    import pymeshlab

    report = progress or (lambda fraction: None)
    origin, local = local_frame(np.asarray(vertices, dtype=np.float64))
    mesh_set = pymeshlab.MeshSet()
    mesh_set.add_mesh(pymeshlab.Mesh(vertex_matrix=local, face_matrix=np.asarray(faces, dtype=np.int32)))
    del local
    work = np.cumsum([len(faces)] + expected_faces(levels, len(faces))[:-1], dtype=np.float64)
    report(LOADED)
    for number, (level, done) in enumerate(zip(levels, LOADED + (1 - LOADED) * work / work[-1]), 1):
        check_canceled(is_canceled)
        current = mesh_set.current_mesh().face_number()
        try:
            # a non-zero targetperc makes MeshLab itself take that share of the current faces
            mesh_set.meshing_decimation_quadric_edge_collapse(
                targetfacenum=max(level.target(current), 1), targetperc=level.share, **options.filter_arguments()
            )
        except pymeshlab.PyMeshLabException as exc:
            raise MeshError(f"MeshLab's decimation failed at level {number}: {exc}") from exc
        mesh = mesh_set.current_mesh()
        yield mesh.vertex_matrix() + origin, mesh.face_matrix().astype(np.int64)
        report(float(done))  # once the caller has taken the level


def save_arrays(path, vertices, faces):
    """The transfer file between the two processes: an uncompressed .npz, written in one pass."""
    with open(path, "wb") as handle:
        np.savez(handle, vertices=np.asarray(vertices, dtype="<f8"), faces=np.asarray(faces, dtype="<i4"))


def load_arrays(path):
    with np.load(path) as data:
        return data["vertices"], data["faces"].astype(np.int64)


def level_path(folder, number):
    return os.path.join(folder, f"level-{number}.npz")


def run_job(job, progress, on_level):
    """The worker's task: decimate the job's input into one transfer file per level, in the job's folder."""
    vertices, faces = load_arrays(job["input"])
    levels = [Level(**spec) for spec in job["levels"]]
    options = QecdOptions(**job["options"])
    for number, (level_vertices, level_faces) in enumerate(decimate_levels(vertices, faces, levels, options, progress), 1):
        save_arrays(level_path(job["folder"], number), level_vertices, level_faces)
        on_level(number, len(level_vertices), len(level_faces))


# ---------------------------------------------------------------- the parent's side

_KEPT_VARIABLES = {
    "PATH", "HOME", "LANG", "LANGUAGE", "TMPDIR", "TEMP", "TMP", "USER", "LOGNAME",
    # Windows cannot start Python without some of these
    "SYSTEMROOT", "SYSTEMDRIVE", "WINDIR", "COMSPEC", "PATHEXT", "USERPROFILE", "APPDATA", "LOCALAPPDATA",
}


def clean_environment(environ=None):
    """Only what a plain Python needs: no QGIS, Qt, GDAL, PROJ, library or Python path variables."""
    environ = os.environ if environ is None else environ
    env = {k: v for k, v in environ.items() if k.upper() in _KEPT_VARIABLES or k.upper().startswith("LC_")}
    env["PYTHONIOENCODING"] = "utf-8"
    return env


def _no_console():
    """On Windows, keep the child from opening a console window."""
    return {"creationflags": getattr(subprocess, "CREATE_NO_WINDOW", 0)} if os.name == "nt" else {}


def interpreter_candidates():
    """The Python executables beside the Python QGIS runs (sys.executable is QGIS itself there)."""
    version = f"{sys.version_info[0]}.{sys.version_info[1]}"
    candidates = []
    for prefix in dict.fromkeys((sys.prefix, sys.base_prefix, sys.exec_prefix)):
        if os.name == "nt":
            candidates += [os.path.join(prefix, "python3.exe"), os.path.join(prefix, "python.exe")]
        else:
            candidates += [os.path.join(prefix, "bin", f"python{version}"), os.path.join(prefix, "bin", "python3")]
    if os.path.basename(sys.executable).lower().startswith("python"):
        candidates.append(sys.executable)
    return list(dict.fromkeys(candidates))


def running_version():
    return str(tuple(sys.version_info[:2]))


def python_version(interpreter):
    """The (major, minor) an interpreter reports, as text, or None when it does not run."""
    try:
        stamp = os.stat(interpreter).st_mtime_ns
    except OSError:
        return None
    return _python_version(interpreter, stamp)


@lru_cache(maxsize=None)
def _python_version(interpreter, stamp):
    try:
        done = subprocess.run(
            [interpreter, "-c", "import sys; print(sys.version_info[:2])"],
            capture_output=True, text=True, timeout=60, env=clean_environment(), **_no_console(),
        )
    except (OSError, subprocess.SubprocessError):
        return None
    return done.stdout.strip() if done.returncode == 0 else None


def find_interpreter(override=""):
    """The Python to run the worker: the override if set, else the first candidate of QGIS's own version."""
    if override:
        if python_version(override) is None:
            raise WorkerError(
                f"The Python interpreter set in {INTERPRETER_SETTING_LABEL} does not run: {override}. "
                "Correct the path or clear the setting to use the Python that runs QGIS."
            )
        return override
    tried = []
    for candidate in interpreter_candidates():
        if os.path.isfile(candidate):
            version = python_version(candidate)
            if version == running_version():
                return candidate
            tried.append(f"{candidate} ({'does not run' if version is None else 'Python ' + version})")
    raise WorkerError(
        f"No Python {running_version()} interpreter was found beside QGIS's Python (prefix {sys.prefix}); tried: "
        + (", ".join(tried) or "nothing") + f". Set the path of a Python with pymeshlab in "
        f"{INTERPRETER_SETTING_LABEL}."
    )


def _pymeshlab_requirement():
    """pymeshlab as pinned in the plugin's requirements.txt."""
    try:
        with open(os.path.join(PLUGIN_DIR, "requirements.txt"), encoding="utf-8") as handle:
            for line in handle:
                if line.strip().lower().startswith("pymeshlab"):
                    return line.split("#")[0].strip()
    except OSError:
        pass
    return "pymeshlab"


def install_instructions(interpreter):
    return (
        f"pymeshlab is not installed for the Python that runs the decimation ({interpreter}). "
        f"Install it into the plugin's ext-libs folder with:\n"
        f'"{interpreter}" -m pip install --no-deps --target "{EXT_LIBS}" {_pymeshlab_requirement()}\n'
        "(--no-deps keeps the numpy this Python already has) and run the algorithm again; QGIS need not "
        f"restart. To use another Python that has pymeshlab, set its path in {INTERPRETER_SETTING_LABEL}."
    )


_WORKING = set()


def check_pymeshlab(interpreter):
    """Import pymeshlab in the child interpreter (never here); WorkerError says how to install it."""
    if interpreter in _WORKING:
        return
    try:
        done = subprocess.run(
            [interpreter, WORKER, "--check"],
            capture_output=True, text=True, encoding="utf-8", errors="replace", timeout=120,
            env=clean_environment(), **_no_console(),
        )
    except (OSError, subprocess.SubprocessError) as exc:
        raise WorkerError(f"Cannot run {interpreter} to check for pymeshlab: {exc}") from exc
    if done.returncode != 0:
        raise WorkerError(describe_failure(interpreter, done.returncode, done.stderr))
    _WORKING.add(interpreter)


def describe_failure(interpreter, returncode, stderr):
    """A user's message for a worker that exited non-zero, with its error output."""
    if returncode == EXIT_NO_PYMESHLAB:
        return install_instructions(interpreter) + f"\n({stderr.strip()})"
    if returncode == EXIT_MESH_ERROR:
        return stderr.strip()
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


def _pump(stream, sink):
    for line in stream:
        sink(line)


def run_worker(interpreter, job, progress=None, is_canceled=None, on_level=None, poll_seconds=0.1, started=None):
    """Run the worker on a job until it exits; kill it, and wait for it, as soon as is_canceled() is true.

    started() is called once the child runs and has its job.

    Raises Canceled after a cancel and WorkerError, with the child's stderr, when it fails.
    """
    report = progress or (lambda fraction: None)
    lines, errors = [], []
    lock = threading.Lock()

    def take_line(line):
        with lock:
            lines.append(line)

    def dispatch():
        with lock:
            pending = lines[:]
            del lines[:]
        for line in pending:
            word, _, rest = line.strip().partition(" ")
            if word == PROGRESS:
                report(float(rest))
            elif word == LEVEL and on_level is not None:
                on_level(*(int(value) for value in rest.split()))

    try:
        process = subprocess.Popen(
            [interpreter, WORKER], stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
            env=clean_environment(), cwd=job["folder"], text=True, encoding="utf-8", errors="replace",
            **_no_console(),
        )
    except OSError as exc:
        raise WorkerError(f"Cannot start the worker process {interpreter}: {exc}") from exc
    with process:
        readers = [
            threading.Thread(target=_pump, args=(process.stdout, take_line), daemon=True),
            threading.Thread(target=_pump, args=(process.stderr, errors.append), daemon=True),
        ]
        for reader in readers:
            reader.start()
        try:
            try:
                process.stdin.write(json.dumps(job))
                process.stdin.close()
            except OSError:
                pass  # it died at once: its exit code and stderr say why
            if started is not None:
                started()
            while True:
                dispatch()
                check_canceled(is_canceled)
                try:
                    process.wait(timeout=poll_seconds)
                    break
                except subprocess.TimeoutExpired:
                    continue
        finally:
            if process.poll() is None:
                process.kill()
            process.wait()
            for reader in readers:
                reader.join()
    dispatch()
    if process.returncode != 0:
        raise WorkerError(describe_failure(interpreter, process.returncode, "".join(errors)))


def decimate_in_worker(
    interpreter, vertices, faces, levels, options=QecdOptions(), progress=None, is_canceled=None, on_level=None,
    temp_dir=None,
):
    """decimate_levels in a child process: a list of (vertices, faces), one per level.

    The mesh travels in a temporary folder that is removed afterwards, also after
    a cancel or a crash, so nothing half-written is left behind.
    """
    with tempfile.TemporaryDirectory(prefix="tinedges-decimate-", dir=temp_dir) as folder:
        job = {
            "input": os.path.join(folder, "input.npz"),
            "folder": folder,
            "levels": [asdict(level) for level in levels],
            "options": asdict(options),
        }
        save_arrays(job["input"], vertices, faces)
        run_worker(interpreter, job, progress, is_canceled, on_level)
        return [load_arrays(level_path(folder, number)) for number in range(1, len(levels) + 1)]
