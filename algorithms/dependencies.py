"""The plugin's Python packages inside QGIS: their folder in the QGIS profile, the check behind every
algorithm's canExecute(), and the install that the Install button and tinedges:installdependencies share."""

import os

from qgis.core import QgsApplication

from ..core.workers import packages
from ..core.workers.interpreter import find_interpreter, python_version, running_version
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


def problems():
    """[core.workers.packages.Problem] of the pinned packages, checked once until the next activate()."""
    if not _PROBLEMS:
        _PROBLEMS.append(packages.check(packages.read_requirements()))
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
        return find_interpreter()
    except WorkerError:
        configured = configured_interpreter()
        if configured and python_version(configured) == running_version():
            return configured
        raise


def install(progress=None, is_canceled=None, on_line=None, wheelhouse=None):
    """Install the pins with installer_python() into the profile's folder; returns pip's log.

    wheelhouse: a folder of wheels to install from offline; None: the configured one (configured_wheelhouse()).
    Raises core.workers.packages.InstallError, core.workers.launch.WorkerError (no Python found) or Canceled.
    """
    python = installer_python()
    wheels = configured_wheelhouse() if wheelhouse is None else wheelhouse
    log = packages.install(
        python,
        packages_folder(),
        packages.pip_environment(clean_environment()),
        wheelhouse=wheels,
        progress=progress,
        is_canceled=is_canceled,
        on_line=on_line,
    )
    activate()
    return log
