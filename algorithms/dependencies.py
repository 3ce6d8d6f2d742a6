"""The plugin's Python packages inside QGIS: their folder in the QGIS profile, the check behind every
algorithm's canExecute(), and the install that the Install button and tinedges:installdependencies share.

A worker Python of another version than QGIS's (python3.13 beside a Python 3.14 QGIS, when pymeshlab has
no wheel for QGIS's) gets the same pins in the profile's folder of its own version, installed by its own pip,
with numpy and scipy at QGIS's versions (QGIS's own are built for QGIS's Python only)."""

import os

from qgis.core import QgsApplication

from ..core.workers import packages
from ..core.workers.interpreter import find_interpreter, python_version, qgis_python, running_version
from ..core.workers.launch import WorkerError, clean_environment
from .i18n import tr_format
from .settings import WHEELHOUSE_SETTING, configured_interpreter, setting_text

_PROBLEMS = []  # [the last check's problems], empty until the first check


def packages_folder():
    """<profile>/python/tinedges-packages-py3XX-<hash>: outside the plugin folder, so plugin upgrades keep it."""
    return packages.packages_folder(QgsApplication.qgisSettingsDirPath(), packages.read_requirements())


def activate():
    """Put the profile's packages folder on sys.path and check the pins again."""
    packages.activate(packages_folder())
    _PROBLEMS.clear()


def other_worker():
    """(the worker's Python, its (major, minor)) when it is another version than QGIS's, else None."""
    try:
        python = find_interpreter(configured_interpreter())
    except WorkerError:
        return None  # running a worker says what to install
    found = python_version(python)
    if found is None or found == running_version():
        return None
    return python, tuple(int(part) for part in found.strip("()").split(","))


def problems():
    """[core.workers.packages.Problem] of the pinned packages, checked once until the next activate():
    QGIS's along its path, and an other_worker()'s in its folder."""
    if not _PROBLEMS:
        pins = packages.read_requirements()
        found = packages.check(packages.pins_for(pins))
        worker = other_worker()
        if worker is not None:
            folder = packages.version_folder(packages_folder(), worker[1])
            wanted = packages.worker_pins(packages.pins_for(pins, worker[1]))
            found += [problem for problem in packages.check(wanted, [folder]) if problem not in found]
        _PROBLEMS.append(found)
    return _PROBLEMS[0]


def missing_message():
    """One sentence naming the missing packages and how to install them, or '' when nothing is missing."""
    found = problems()
    if not found:
        return ""
    return tr_format(
        "TIN Edge Detection needs the Python packages {} installed for QGIS: click Install in the message bar "
        "QGIS shows when it starts, or run the algorithm Install Python dependencies "
        "(tinedges:installdependencies, also from qgis_process).",
        packages.describe(found),
    )


def failure_reason(error):
    """Why an install failed, in one line: pip's last ERROR line ('No matching distribution found for
    trimesh==5.2.4'), else the error's own message."""
    lines = [line for line in getattr(error, "log", "").splitlines() if line.startswith("ERROR:")]
    return lines[-1][len("ERROR:") :].strip() if lines else str(error)


def failure_message(error):
    return tr_format("The Python packages could not be installed: {}", failure_reason(error))


def configured_wheelhouse():
    """The folder of wheels to install from offline: the provider setting, else TINEDGES_WHEELHOUSE, else ''."""
    configured = setting_text(WHEELHOUSE_SETTING)
    return configured or os.environ.get(packages.WHEELHOUSE_VARIABLE, "").strip()


def installer_python():
    """QGIS's own Python: the packages are for QGIS's process. The configured one only in its stead, and
    only when it is of QGIS's version (compiled wheels fit one version)."""
    try:
        return qgis_python()
    except WorkerError:
        configured = configured_interpreter()
        if configured and python_version(configured) == running_version():
            return configured
        raise


def install(progress=None, is_canceled=None, on_line=None, wheelhouse=None):
    """Install the pins with installer_python() into the profile's folder, and with an other_worker()'s Python
    into the folder of its version; returns pip's log.

    wheelhouse: a folder of wheels to install from offline; None: the configured one (configured_wheelhouse()).
    Raises core.workers.packages.InstallError, core.workers.launch.WorkerError (no Python found) or Canceled.
    """
    pins = packages.read_requirements()
    runs = [(installer_python(), packages.PYTHON_VERSION, packages.pins_for(pins))]
    worker = other_worker()
    if worker is not None:
        runs.append((*worker, packages.worker_pins(packages.pins_for(pins, worker[1]))))
    wheels = configured_wheelhouse() if wheelhouse is None else wheelhouse
    report = progress or (lambda fraction: None)
    logs = []
    for number, (python, version, wanted) in enumerate(runs):
        logs.append(
            packages.install(
                python,
                packages.version_folder(packages_folder(), version),
                packages.pip_environment(clean_environment()),
                wheelhouse=wheels,
                progress=lambda fraction, number=number: report((number + fraction) / len(runs)),
                is_canceled=is_canceled,
                on_line=on_line,
                pins=wanted,
            )
        )
    activate()
    return "".join(logs)
