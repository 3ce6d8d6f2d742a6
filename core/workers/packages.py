"""The plugin's pinned Python packages: which are missing, where they go, and the pip run that installs them.

QGIS users have no terminal, so the plugin installs the pins of requirements.txt
itself, with QGIS's own Python, into a folder of the QGIS profile outside the
plugin folder (upgrading or reinstalling the plugin keeps it). The folder's name
carries the Python version and a hash of the pins, so new pins or a new Python
install beside the old ones. Nothing here imports the packages (pymeshlab must
never be loaded where QGIS runs): versions come from their metadata.

The worker may run on another Python than QGIS's (core.workers.interpreter: one
that pymeshlab has a wheel for); it then gets the folder of its own version,
which the same pip run of that Python fills.
"""

import hashlib
import importlib
import importlib.metadata
import os
import re
import shutil
import subprocess
import sys
import tempfile
import threading
from dataclasses import dataclass
from typing import Callable, Dict, Iterable, List, Mapping, Optional, Tuple

from .. import PLUGIN_DIR
from ..errors import CancelCheck, Progress, check_canceled
from ..files import remove_stale

REQUIREMENTS = os.path.join(PLUGIN_DIR, "requirements.txt")
FOLDER_PREFIX = "tinedges-packages-"
WHEELHOUSE_VARIABLE = "TINEDGES_WHEELHOUSE"  # a folder of wheels, for installing offline
# what pip needs beyond what core.workers.launch.clean_environment keeps: proxies, certificates, its own settings
_PIP_VARIABLES = (
    "HTTP_PROXY",
    "HTTPS_PROXY",
    "NO_PROXY",
    "ALL_PROXY",
    "SSL_CERT_FILE",
    "SSL_CERT_DIR",
    "REQUESTS_CA_BUNDLE",
    "PIP_",
)
_FOLDER = re.compile(re.escape(FOLDER_PREFIX) + r"py\d+-([0-9a-f]+)$")
_PIN = re.compile(r"^([A-Za-z0-9][A-Za-z0-9._-]*)==([^\s;#]+)$")
_ACTIVE = []  # the folders activate() put on sys.path, for the worker child's command line


class InstallError(RuntimeError):
    """pip failed; the message says how, and `log` holds pip's whole output."""

    def __init__(self, message, log=""):
        super().__init__(message)
        self.log = log


@dataclass(frozen=True)
class Requirement:
    name: str
    version: str

    def __str__(self):
        return f"{self.name}=={self.version}"


@dataclass(frozen=True)
class Problem:
    """A pinned package that is missing (found is None) or at another version."""

    requirement: Requirement
    found: Optional[str] = None


def parse_requirements(text: str) -> List[Requirement]:
    """The `name==version` pins of a requirements file (comments and blank lines skipped): [Requirement]."""
    pins = []
    for number, line in enumerate(text.splitlines(), 1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        match = _PIN.match(line)
        if match is None:
            raise ValueError(f"requirements line {number} is not an exact pin (name==version): {line}")
        pins.append(Requirement(*match.groups()))
    return pins


def read_requirements(path: str = REQUIREMENTS) -> List[Requirement]:
    with open(path, encoding="utf-8") as handle:
        return parse_requirements(handle.read())


PYTHON_VERSION = tuple(sys.version_info[:2])
# the Python versions the pinned pymeshlab (requirements.txt) has wheels for, oldest and newest
PYMESHLAB_PYTHONS = ((3, 10), (3, 14))
MESHLAB = "pymeshlab"  # imported only in the worker: QGIS's own Python needs it only when it runs the worker too


def holds_pymeshlab(version: Tuple[int, int]) -> bool:
    """Whether the pinned pymeshlab installs on a Python of this (major, minor)."""
    first, last = PYMESHLAB_PYTHONS
    return first <= tuple(version) <= last


def pins_for(requirements: Iterable[Requirement], version: Tuple[int, int] = PYTHON_VERSION) -> List[Requirement]:
    """The pins a Python of this version installs: all of them, but pymeshlab only where it has a wheel."""
    return [pin for pin in requirements if holds_pymeshlab(version) or canonical_name(pin.name) != MESHLAB]


# QGIS's own packages (Debian's python3-numpy & co., OSGeo4W's …), built for QGIS's Python only
QGIS_PACKAGES = ("numpy", "scipy")


def worker_pins(requirements: Iterable[Requirement], paths: Optional[Iterable[str]] = None) -> List[Requirement]:
    """The pins of a worker on another Python than QGIS's: requirements, and numpy and scipy at the versions
    QGIS's Python has along paths (sys.path by default), so that both processes compute alike."""
    versions = installed_versions(sys.path if paths is None else paths)
    return [*requirements, *(Requirement(name, versions[name]) for name in QGIS_PACKAGES if name in versions)]


def folder_name(requirements: Iterable[Requirement], python_version: Tuple[int, int] = PYTHON_VERSION) -> str:
    """tinedges-packages-py311-<hash of the pins>: compiled wheels only fit the Python they were built for."""
    pins = "\n".join(sorted(str(requirement).lower() for requirement in requirements))
    digest = hashlib.sha256(pins.encode("utf-8")).hexdigest()[:12]
    return f"{FOLDER_PREFIX}py{python_version[0]}{python_version[1]}-{digest}"


def packages_folder(
    profile_folder: str,
    requirements: Iterable[Requirement],
    python_version: Tuple[int, int] = PYTHON_VERSION,
) -> str:
    """The folder of a QGIS profile (QgsApplication.qgisSettingsDirPath()) that holds the packages."""
    return os.path.join(profile_folder, "python", folder_name(requirements, python_version))


def version_folder(folder: str, version: Tuple[int, int] = PYTHON_VERSION) -> str:
    """The sibling of a packages folder that holds the same pins for a Python of another version."""
    match = _FOLDER.match(os.path.basename(folder))
    if match is None:
        return folder
    return os.path.join(os.path.dirname(folder), f"{FOLDER_PREFIX}py{version[0]}{version[1]}-{match.group(1)}")


def canonical_name(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def installed_versions(paths: Iterable[str]) -> Dict[str, str]:
    """{canonical name: version} of the first distribution of each name along paths, as import finds them."""
    versions = {}
    for distribution in importlib.metadata.distributions(path=list(paths)):
        name = distribution.metadata["Name"]
        if name:
            versions.setdefault(canonical_name(name), distribution.version)
    return versions


def check(requirements: Iterable[Requirement], paths: Optional[Iterable[str]] = None) -> List[Problem]:
    """[Problem] for each pin not found at its version along paths (sys.path by default)."""
    versions = installed_versions(sys.path if paths is None else paths)
    found = [(requirement, versions.get(canonical_name(requirement.name))) for requirement in requirements]
    return [Problem(requirement, version) for requirement, version in found if version != requirement.version]


def describe(problems: Iterable[Problem]) -> str:
    """'laspy 2.7.0, trimesh 5.2.4 (4.0.1 installed)': the problems in a line."""
    return ", ".join(
        f"{p.requirement.name} {p.requirement.version}" + ("" if p.found is None else f" ({p.found} installed)")
        for p in problems
    )


def activate(folder: str) -> None:
    """Put the packages folder first on sys.path, its pins winning over other versions this Python has.

    Import caches are dropped, so packages installed into it a moment ago are found.
    """
    if folder not in sys.path:
        sys.path.insert(0, folder)
    if folder not in _ACTIVE:
        _ACTIVE.append(folder)
    sys.path_importer_cache.pop(folder, None)
    importlib.invalidate_caches()


def active_folders() -> List[str]:
    """The package folders activate() put on this process's path, for a child Python's."""
    return list(_ACTIVE)


def pip_command(python: str, target: str, pins: Iterable[Requirement], wheelhouse: str = "") -> List[str]:
    """pip installing the exact pins into target, without their dependencies (numpy stays this Python's).

    With a wheelhouse it never reaches the network: --no-index --find-links.
    """
    command = [
        python,
        "-m",
        "pip",
        "install",
        "--disable-pip-version-check",
        "--no-input",
        "--progress-bar",
        "off",
        "--no-deps",
        "--target",
        target,
        *(str(pin) for pin in pins),
    ]
    return command + (["--no-index", "--find-links", wheelhouse] if wheelhouse else [])


def pip_environment(base: Mapping[str, str], environ: Optional[Mapping[str, str]] = None) -> Dict[str, str]:
    """The child's environment: `base` (a clean one) plus proxies, certificates and PIP_* settings."""
    environ = os.environ if environ is None else environ
    kept = {key: value for key, value in environ.items() if key.upper().startswith(_PIP_VARIABLES)}
    return {**kept, **base}


def install(
    python: str,
    folder: str,
    environment: Mapping[str, str],
    requirements_path: str = REQUIREMENTS,
    wheelhouse: str = "",
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
    on_line: Optional[Callable[[str], None]] = None,
    pins: Optional[Iterable[Requirement]] = None,
) -> str:
    """Install the pins (those of requirements_path by default) into folder with pip run by python as a child
    process; returns pip's log.

    pip writes into a fresh sibling folder, which replaces folder only once pip
    succeeded: a failed or canceled run leaves the previous state. Progress is
    the share of packages collected. Raises InstallError (with pip's log) or Canceled.
    """
    pins = read_requirements(requirements_path) if pins is None else list(pins)
    parent = os.path.dirname(os.path.abspath(folder))
    os.makedirs(parent, exist_ok=True)
    remove_stale_installs(folder)
    staging = tempfile.mkdtemp(prefix=_aside(folder, "partial"), dir=parent)
    try:
        command = pip_command(python, staging, pins, wheelhouse)
        log = _run_pip(command, environment, len(pins), progress or (lambda fraction: None), is_canceled, on_line)
        _replace_folder(staging, folder)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    return log


def _run_pip(command, environment, count, report, is_canceled, on_line):
    """Run pip until it exits, killing it as soon as is_canceled() is true; returns its output."""
    lines = []
    try:
        process = subprocess.Popen(
            command,
            stdin=subprocess.DEVNULL,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            env=environment,
            text=True,
            encoding="utf-8",
            errors="replace",
            **({"creationflags": getattr(subprocess, "CREATE_NO_WINDOW", 0)} if os.name == "nt" else {}),
        )
    except OSError as exc:
        raise InstallError(f"Cannot start {command[0]}: {exc}") from exc
    with process:
        reader = threading.Thread(target=_collect, args=(process.stdout, lines), daemon=True)
        reader.start()
        seen = collected = 0
        try:
            while True:
                finished = _exited(process, 0.1)
                for line in lines[seen : len(lines)]:
                    seen += 1
                    if on_line is not None:
                        on_line(line.rstrip())
                    if line.startswith(("Collecting ", "Processing ")):
                        collected = min(collected + 1, count)
                        report(collected / (count + 1))
                    elif line.startswith("Installing collected packages"):
                        report(count / (count + 1))
                if finished:
                    break
                check_canceled(is_canceled)
        finally:
            if process.poll() is None:
                process.kill()
            process.wait()
            reader.join()
    log = "".join(lines)
    if process.returncode != 0 and "No module named pip" in log:
        raise InstallError(
            f"{command[0]} has no pip: install pip for QGIS's Python (on Linux its python3-pip "
            "package), or install the packages from a terminal",
            log,
        )
    if process.returncode != 0:
        raise InstallError(f"pip failed (exit code {process.returncode}) running: {' '.join(command)}", log)
    report(1.0)
    return log


def _collect(stream, lines):
    for line in stream:
        lines.append(line)


def _exited(process, seconds):
    try:
        process.wait(timeout=seconds)
        return True
    except subprocess.TimeoutExpired:
        return False


def _aside(folder, kind):
    """The name prefix of a folder beside `folder` that this process owns: <name>.partial-<pid>- (pip's
    target) or <name>.old-<pid>- (the install it replaces, until the new one is in place)."""
    return f"{os.path.basename(folder)}.{kind}-{os.getpid()}-"


def remove_stale_installs(folder):
    """What a killed install left beside `folder`: an old install moved aside while its replacement was
    not yet in place goes back; then every .partial-<pid>- and .old-<pid>- folder of a dead process goes."""
    parent = os.path.dirname(os.path.abspath(folder))
    pattern = re.compile(re.escape(os.path.basename(folder)) + r"\.(?:partial|old)-(\d+)-")
    if not os.path.isdir(folder):
        for name in sorted(os.listdir(parent)) if os.path.isdir(parent) else []:
            old = os.path.join(parent, name, "packages")
            if ".old-" in name and pattern.match(name) and os.path.isdir(old):
                os.rename(old, folder)
                break
    return remove_stale(parent, pattern, folders_only=True)


def _replace_folder(staging, folder):
    """Move the new folder into place: the old one is moved aside first, and removed (as far as it can
    be: on Windows a loaded extension may stay until QGIS restarts) only once the new one is in place."""
    old = None
    if os.path.isdir(folder):
        old = tempfile.mkdtemp(prefix=_aside(folder, "old"), dir=os.path.dirname(os.path.abspath(folder)))
        os.rename(folder, os.path.join(old, "packages"))
    os.rename(staging, folder)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)
