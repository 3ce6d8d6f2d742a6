"""tinedges:installdependencies — installs the pinned Python packages, for qgis_process users and the toolbox."""

import os

from qgis.core import (
    Qgis,
    QgsProcessingException,
    QgsProcessingOutputFolder,
    QgsProcessingOutputString,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterFile,
)

from ..core.errors import Canceled, MeshError
from ..core.workers import packages
from ..core.workers.launch import WorkerError
from . import dependencies
from .base import TinEdgesAlgorithm
from .i18n import tr_format

LOG_TAIL = 3000  # characters of pip's log in the error message


class InstallDependenciesAlgorithm(TinEdgesAlgorithm):
    NAME = "installdependencies"
    WHEELHOUSE = "WHEELHOUSE"
    REINSTALL = "REINSTALL"
    FOLDER = "FOLDER"
    INSTALLED = "INSTALLED"

    def display_name(self):
        return self.tr("Install Python dependencies")

    def group(self):  # at the provider's top level: it belongs to no step of the workflow
        return ""

    def groupId(self):
        return ""

    def short_help(self):
        return tr_format(
            "Installs the Python packages the plugin needs ({}, at the versions it was tested with) with QGIS's "
            "own Python and pip, into a folder of the QGIS profile that upgrading the plugin keeps. numpy stays "
            "QGIS's. Needs a connection to the Python package index, or a folder of wheels (offline).",
            ", ".join(pin.name for pin in packages.read_requirements()),
        )

    def canExecute(self):  # it is what makes the others executable
        return True, ""

    def initAlgorithm(self, config=None):
        wheelhouse = QgsProcessingParameterFile(
            self.WHEELHOUSE,
            self.tr("Wheelhouse folder (offline install)"),
            behavior=QgsProcessingParameterFile.Behavior.Folder,
            optional=True,
            defaultValue=dependencies.configured_wheelhouse() or None,
        )
        wheelhouse.setHelp(
            self.tr(
                "A folder with the packages' wheel files (made with pip download --no-deps -r requirements.txt); "
                "pip then installs from it alone, without the network. Default: the provider setting, "
                "else the TINEDGES_WHEELHOUSE environment variable."
            )
        )
        reinstall = QgsProcessingParameterBoolean(self.REINSTALL, self.tr("Reinstall"), False)
        reinstall.setHelp(self.tr("Install again even when every package is already there at its version."))
        reinstall.setFlags(reinstall.flags() | Qgis.ProcessingParameterFlag.Advanced)
        for parameter in (wheelhouse, reinstall):
            self.addParameter(parameter)
        self.addOutput(QgsProcessingOutputFolder(self.FOLDER, self.tr("Packages folder")))
        self.addOutput(QgsProcessingOutputString(self.INSTALLED, self.tr("Installed packages")))

    def check_settings(self, parameters, context):
        """A wheelhouse that is not a folder, said before pip runs (pip would only log that it found nothing)."""
        wheels = self.parameterAsFile(parameters, self.WHEELHOUSE, context)
        if wheels and not os.path.isdir(wheels):
            raise MeshError(tr_format("The wheelhouse folder {} does not exist.", wheels))

    def processAlgorithm(self, parameters, context, feedback):
        folder = dependencies.packages_folder()
        pins = ", ".join(str(pin) for pin in packages.read_requirements())
        results = {self.FOLDER: folder, self.INSTALLED: pins}
        if not dependencies.problems() and not self.parameterAsBoolean(parameters, self.REINSTALL, context):
            feedback.pushInfo(tr_format("Every package is installed at its version ({}).", pins))
            return results
        wheels = self.parameterAsFile(parameters, self.WHEELHOUSE, context) or dependencies.configured_wheelhouse()
        feedback.pushInfo(tr_format("Installing {} into {}", pins, folder))
        try:
            dependencies.install(
                lambda fraction: feedback.setProgress(100.0 * fraction),
                feedback.isCanceled,
                feedback.pushConsoleInfo,
                wheelhouse=wheels,
            )
        except Canceled:
            return {}
        except packages.InstallError as exc:
            raise QgsProcessingException(f"{dependencies.failure_message(exc)}\n{exc}\n{exc.log[-LOG_TAIL:]}") from exc
        except WorkerError as exc:
            raise QgsProcessingException(str(exc)) from exc
        except OSError as exc:  # a profile that cannot be written; on Windows, a folder QGIS has loaded
            if os.name == "nt":
                raise QgsProcessingException(
                    tr_format("Cannot replace {}: {}; restart QGIS and run this again.", folder, exc)
                ) from exc
            raise QgsProcessingException(
                tr_format("Cannot write {}: {}.", exc.filename or folder, exc.strerror or exc)
            ) from exc
        left = dependencies.problems()
        if left:  # installed, yet other versions come first on Python's path
            raise QgsProcessingException(
                tr_format(
                    "The packages were installed into {}, but Python still finds {} first; restart QGIS.",
                    folder,
                    packages.describe(left),
                )
            )
        return results
