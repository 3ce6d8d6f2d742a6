"""Finding the Python that runs the worker: QGIS's own executable is QGIS, not a Python.

The provider's setting overrides the search; otherwise the first Python of
QGIS's own version beside it is used.
"""

import os
import subprocess
import sys
from functools import cache
from typing import List, Optional, Sequence, Tuple

from .launch import WorkerError, clean_environment, no_console

# the provider's Processing setting (Settings > Options > Processing > Providers), as stored in QGIS's settings
INTERPRETER_SETTING_NAME = "TINEDGES_PYTHON_INTERPRETER"
INTERPRETER_SETTING_LABEL = (
    "Settings ▸ Options ▸ Processing ▸ Providers ▸ TIN edge detection ▸ Python interpreter for the worker processes"
)


def interpreter_candidates(
    prefixes: Optional[Sequence[str]] = None,
    executable: Optional[str] = None,
    version: Optional[Tuple[int, int]] = None,
    platform: Optional[str] = None,
) -> List[str]:
    """The Python executables that may stand beside QGIS's, best first (sys.executable is QGIS itself there).

    prefixes are QGIS's Python prefixes (sys.prefix & co.), executable the
    running program, platform a sys.platform value; all default to this process's.
    The layouts QGIS ships in:
    - Windows, OSGeo4W and the standalone installer: python3.exe / python.exe in the
      prefix (<root>/apps/Python312), else in <root>/apps/Python3* beside <root>/bin/qgis-bin.exe;
    - macOS: QGIS.app/Contents/MacOS/bin/python3, or a Python.framework in Contents/Frameworks;
    - Linux packages (/usr/bin/python3) and Flatpak (/app/bin/python3): beside the executable or in the prefix.
    """
    prefixes = list(dict.fromkeys((sys.prefix, sys.base_prefix, sys.exec_prefix))) if prefixes is None else prefixes
    executable = sys.executable if executable is None else executable
    major, minor = tuple(sys.version_info[:2]) if version is None else version
    platform = sys.platform if platform is None else platform
    here = os.path.dirname(executable)
    if platform == "win32":
        names = ["python3.exe", "python.exe"]
        folders = [*prefixes, here, *_windows_pythons(os.path.dirname(here), f"python{major}{minor}")]
    else:
        names = [f"python{major}.{minor}", "python3"]
        folders = [os.path.join(prefix, "bin") for prefix in prefixes] + [here, os.path.join(here, "bin")]
        if platform == "darwin":
            folders += _bundle_pythons(executable, f"{major}.{minor}")
    candidates = [os.path.join(folder, name) for folder in folders for name in names]
    if os.path.basename(executable).lower().startswith("python"):
        candidates.append(executable)
    return list(dict.fromkeys(candidates))


def _windows_pythons(root, wanted):
    """<root>/apps/Python3* folders, the one of this Python's version (python312) first, then the newest."""
    apps = os.path.join(root, "apps")
    try:
        found = [name for name in os.listdir(apps) if name.lower().startswith("python3")]
    except OSError:
        return []
    found.sort(key=lambda name: (name.lower() != wanted, -int("".join(filter(str.isdigit, name)) or 0)))
    return [os.path.join(apps, name) for name in found]


def _bundle_pythons(executable, version):
    """The bin folders of a macOS bundle's Python: QGIS.app/Contents/{MacOS/bin, Frameworks/Python.framework}."""
    contents = os.path.dirname(os.path.dirname(executable))  # QGIS.app/Contents/MacOS/QGIS
    framework = os.path.join(contents, "Frameworks", "Python.framework", "Versions")
    return [
        os.path.join(contents, "MacOS", "bin"),
        os.path.join(framework, version, "bin"),
        os.path.join(framework, "Current", "bin"),
    ]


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


@cache
def _python_version(interpreter, stamp):
    try:
        done = subprocess.run(
            [interpreter, "-c", "import sys; print(sys.version_info[:2])"],
            capture_output=True,
            text=True,
            timeout=60,
            env=clean_environment(),
            **no_console(),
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
        + (", ".join(tried) or "nothing")
        + f". Set the path of a Python with pymeshlab in "
        f"{INTERPRETER_SETTING_LABEL}."
    )
