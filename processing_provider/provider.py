"""The 'tinedges' Processing provider, with an explicit list of its algorithms."""
import configparser
import os

from qgis.core import QgsProcessingModelAlgorithm, QgsProcessingProvider
from qgis.PyQt.QtGui import QIcon

from ..algorithms.angle_histogram import AngleHistogramAlgorithm
from ..algorithms.base import tr
from ..algorithms.decimate_mesh import DecimateMeshAlgorithm
from ..algorithms.detect_edges import DetectEdgesAlgorithm
from ..algorithms.edge_hierarchy import EdgeHierarchyAlgorithm
from ..algorithms.tiled_workflow import TiledWorkflowAlgorithm
from ..algorithms.triangulate_ground import TriangulateGroundAlgorithm
from ..core.interpreter import INTERPRETER_SETTING_NAME
from ..core.job_folder import remove_stale_folders

PLUGIN_DIR = os.path.dirname(os.path.dirname(__file__))
MODELS_DIR = os.path.join(PLUGIN_DIR, "models")


def plugin_version():
    parser = configparser.ConfigParser()
    parser.read(os.path.join(PLUGIN_DIR, "metadata.txt"), encoding="utf-8")
    return parser.get("general", "version", fallback="0")


class TinEdgesProvider(QgsProcessingProvider):
    def load(self):
        """Adds the provider's setting to Processing's options (Settings > Options > Processing).

        Also removes the temporary folders that runs killed with their QGIS left behind.
        """
        remove_stale_folders()
        try:
            from processing.core.ProcessingConfig import ProcessingConfig, Setting
        except ImportError:  # QGIS without its Processing plugin: the setting is read from QgsSettings alone
            return super().load()
        ProcessingConfig.settingIcons[self.name()] = self.icon()
        ProcessingConfig.addSetting(Setting(
            self.name(), INTERPRETER_SETTING_NAME,
            tr("Python interpreter for the worker processes: decimation, second core of the triangulation (empty: the one beside QGIS's Python)"), "",
            valuetype=Setting.FILE,
        ))
        ProcessingConfig.readSettings()
        self.refreshAlgorithms()
        return True

    def unload(self):
        try:
            from processing.core.ProcessingConfig import ProcessingConfig
        except ImportError:
            return
        if INTERPRETER_SETTING_NAME in ProcessingConfig.settings:
            ProcessingConfig.removeSetting(INTERPRETER_SETTING_NAME)

    def loadAlgorithms(self):  # noqa: N802 (QGIS API name)
        for algorithm in (DetectEdgesAlgorithm(), DecimateMeshAlgorithm(), AngleHistogramAlgorithm(),
                          TriangulateGroundAlgorithm(), EdgeHierarchyAlgorithm(), TiledWorkflowAlgorithm()):
            self.addAlgorithm(algorithm)
        # the shipped graphical models, which users can open and adapt in the modeler
        for name in sorted(os.listdir(MODELS_DIR)):
            model = QgsProcessingModelAlgorithm()
            if name.endswith(".model3") and model.fromFile(os.path.join(MODELS_DIR, name)):
                # a model input's help lives in the help content; show it in the dialog too
                for definition in model.parameterDefinitions():
                    definition.setHelp(definition.help() or model.helpContent().get(definition.name(), ""))
                self.addAlgorithm(model)

    def id(self):
        return "tinedges"

    def name(self):
        return tr("TIN edge detection")

    def longName(self):  # noqa: N802
        return f"{self.name()} {self.versionInfo()}"

    def icon(self):
        return QIcon(os.path.join(PLUGIN_DIR, "icons", "tin_edges.svg"))

    def svgIconPath(self):  # noqa: N802
        return os.path.join(PLUGIN_DIR, "icons", "tin_edges.svg")

    def versionInfo(self):  # noqa: N802
        return plugin_version()
