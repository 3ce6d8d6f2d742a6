"""Finding the Python that runs the worker: QGIS's own executable is QGIS, not a Python.

The provider's setting overrides the search; otherwise the first Python of
QGIS's own version beside it is used, when the pinned pymeshlab has a wheel for
that version, else the newest Python beside it that it has one for (python3.13
beside a Python 3.14 QGIS, say): only the worker imports pymeshlab, and it
gets the packages of its own version (core.workers.packages).
"""

import os
import subprocess
import sys
from functools import cache
from typing import List, Optional, Sequence, Tuple

from ..i18n import Message
from . import packages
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


def worker_versions(version: Optional[Tuple[int, int]] = None) -> List[Tuple[int, int]]:
    """The Python versions a worker may have, best first: QGIS's own (version) when pymeshlab has a wheel for
    it, then the others it has one for, newest first."""
    version = tuple(sys.version_info[:2]) if version is None else tuple(version)
    first, last = packages.PYMESHLAB_PYTHONS
    others = [(first[0], minor) for minor in range(last[1], first[1] - 1, -1) if (first[0], minor) != version]
    return ([version] if packages.holds_pymeshlab(version) else []) + others


def qgis_python() -> str:
    """The Python of QGIS's own version beside it: the one that installs the packages QGIS's process imports."""
    found, tried = _search([tuple(sys.version_info[:2])])
    if found is None:
        raise WorkerError(
            Message(
                "No Python {} interpreter was found beside QGIS's Python (prefix {}; tried {}): set the path of "
                "one in {}.",
                _dotted(sys.version_info[:2]),
                sys.prefix,
                tried,
                INTERPRETER_SETTING_LABEL,
            )
        )
    return found


def find_interpreter(override: str = "") -> str:
    """The Python to run the worker: the override if set, else the first candidate of worker_versions()."""
    if override:
        if python_version(override) is None:
            raise WorkerError(
                f"The Python interpreter set in {INTERPRETER_SETTING_LABEL} does not run: {override}. "
                "Correct the path or clear the setting to use the Python that runs QGIS."
            )
        return override
    versions = worker_versions()
    found, tried = _search(versions)
    if found is None:
        first, last = packages.PYMESHLAB_PYTHONS
        raise WorkerError(
            Message(
                "No Python that can run pymeshlab (Python {} to {}) was found beside QGIS's Python {} (tried {}): "
                "install python{} (on Debian and Ubuntu: apt install python{}), or set the path of a Python with "
                "pymeshlab in {}.",
                _dotted(first),
                _dotted(last),
                _dotted(sys.version_info[:2]),
                tried,
                _dotted(versions[0]),
                _dotted(versions[0]),
                INTERPRETER_SETTING_LABEL,
            )
        )
    return found


def _dotted(version):
    return f"{version[0]}.{version[1]}"


def _search(versions):
    """(the first existing candidate of the first version that has one, or None; what was tried, as text)."""
    tried = {}
    for version in versions:
        for candidate in interpreter_candidates(version=tuple(version)):
            if os.path.isfile(candidate):
                found = python_version(candidate)
                if found == str(tuple(version)):
                    return candidate, ""
                tried[candidate] = "does not run" if found is None else f"Python {found}"
    return None, ", ".join(f"{path}: {how}" for path, how in tried.items()) or "nothing"
