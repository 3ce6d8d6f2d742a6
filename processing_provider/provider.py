"""The 'tinedges' Processing provider, with an explicit list of its algorithms."""

import configparser
import os

from qgis.core import QgsApplication, QgsProcessingProvider
from qgis.PyQt.QtGui import QIcon

from ..algorithms import dependencies, settings
from ..algorithms.angle_histogram import AngleHistogramAlgorithm
from ..algorithms.base import tr
from ..algorithms.decimate_mesh import DecimateMeshAlgorithm
from ..algorithms.detect_edges import DetectEdgesAlgorithm
from ..algorithms.edge_hierarchy import EdgeHierarchyAlgorithm
from ..algorithms.evaluate_edges import EvaluateEdgesAlgorithm
from ..algorithms.install_dependencies import InstallDependenciesAlgorithm
from ..algorithms.tiled_workflow import TiledWorkflowAlgorithm
from ..algorithms.triangulate_ground import TriangulateGroundAlgorithm
from ..core import ICON, PLUGIN_DIR
from ..core.workers.interpreter import INTERPRETER_SETTING_NAME
from ..core.workers.job_folder import remove_stale_folders
from .models import ShippedModel, edit_model_action, model_files


def plugin_version():
    parser = configparser.ConfigParser()
    parser.read(os.path.join(PLUGIN_DIR, "metadata.txt"), encoding="utf-8")
    return parser.get("general", "version", fallback="0")


class TinEdgesProvider(QgsProcessingProvider):
    def load(self):
        """Puts the profile's packages folder on sys.path; adds the provider's settings to Processing's options
        (Settings > Options > Processing); removes the temporary folders that runs killed with their QGIS left."""
        dependencies.activate()
        remove_stale_folders()
        QgsApplication.processingRegistry().providerAdded.connect(self._reload_models)
        try:
            from processing.core.ProcessingConfig import ProcessingConfig, Setting
            from processing.gui.ProviderActions import ProviderContextMenuActions
        except ImportError:  # QGIS without its Processing plugin: the setting is read from QgsSettings alone
            return super().load()
        self._menu_actions = [action for action in (edit_model_action(),) if action is not None]
        ProviderContextMenuActions.registerProviderContextMenuActions(self._menu_actions)
        ProcessingConfig.settingIcons[self.name()] = self.icon()
        ProcessingConfig.addSetting(
            Setting(
                self.name(),
                INTERPRETER_SETTING_NAME,
                tr(
                    "Python interpreter for the worker processes: decimation, second core of the triangulation "
                    "(empty: the one beside QGIS's Python)"
                ),
                "",
                valuetype=Setting.FILE,
            )
        )
        ProcessingConfig.addSetting(
            Setting(
                self.name(),
                settings.WHEELHOUSE_SETTING_NAME,
                tr(
                    "Folder of wheels to install the Python dependencies from, offline (empty: the package index, "
                    "or the TINEDGES_WHEELHOUSE environment variable)"
                ),
                "",
                valuetype=Setting.FOLDER,
            )
        )
        ProcessingConfig.readSettings()
        self.refreshAlgorithms()
        return True

    def _reload_models(self, provider_id):
        """A model's steps are this provider's algorithms, found only once it is registered (after load()):
        without them the model has no outputs. So its algorithms load again then."""
        if provider_id == self.id():
            self.refreshAlgorithms()

    def unload(self):
        registry = QgsApplication.processingRegistry()
        if registry is not None:  # None when QGIS (3.44) unloads the providers as it deletes the registry, at exit
            registry.providerAdded.disconnect(self._reload_models)
        try:
            from processing.core.ProcessingConfig import ProcessingConfig
            from processing.gui.ProviderActions import ProviderContextMenuActions
        except ImportError:
            return
        ProviderContextMenuActions.deregisterProviderContextMenuActions(getattr(self, "_menu_actions", []))
        for name in (INTERPRETER_SETTING_NAME, settings.WHEELHOUSE_SETTING_NAME):
            if name in ProcessingConfig.settings:
                ProcessingConfig.removeSetting(name)

    def loadAlgorithms(self):
        for algorithm in (
            DetectEdgesAlgorithm(),
            DecimateMeshAlgorithm(),
            AngleHistogramAlgorithm(),
            TriangulateGroundAlgorithm(),
            EdgeHierarchyAlgorithm(),
            TiledWorkflowAlgorithm(),
            EvaluateEdgesAlgorithm(),
            InstallDependenciesAlgorithm(),
        ):
            self.addAlgorithm(algorithm)
        # the shipped graphical models, which users can open and adapt in the modeler
        for model in map(ShippedModel, model_files()):
            if model.loaded:
                self.addAlgorithm(model)

    def id(self):
        return "tinedges"

    def name(self):
        return tr("TIN edge detection")

    def longName(self):
        return f"{self.name()} {self.versionInfo()}"

    def icon(self):
        return QIcon(ICON)

    def svgIconPath(self):
        return ICON

    def versionInfo(self):
        return plugin_version()
