"""Finding the Python that runs the worker: QGIS's own executable is QGIS, not a Python.

The provider's setting overrides the search; otherwise the first Python of
QGIS's own version beside it is used.
"""
import os
import subprocess
import sys
from functools import lru_cache
from typing import List, Optional

from .child import WorkerError, clean_environment, no_console

# the provider's Processing setting (Settings > Options > Processing > Providers), as stored in QGIS's settings
INTERPRETER_SETTING_NAME = "TINEDGES_PYTHON_INTERPRETER"
INTERPRETER_SETTING = "Processing/Configuration/" + INTERPRETER_SETTING_NAME
INTERPRETER_SETTING_LABEL = (
    "Settings ▸ Options ▸ Processing ▸ Providers ▸ TIN edge detection ▸ Python interpreter for the worker processes"
)


def interpreter_candidates() -> List[str]:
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


def running_version() -> str:
    """This Python's (major, minor), as python_version gives another's."""
    return str(tuple(sys.version_info[:2]))


def python_version(interpreter: str) -> Optional[str]:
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
            capture_output=True, text=True, timeout=60, env=clean_environment(), **no_console(),
        )
    except (OSError, subprocess.SubprocessError):
        return None
    return done.stdout.strip() if done.returncode == 0 else None


def find_interpreter(override: str = "") -> str:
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
