"""The 'tinedges' Processing provider, with an explicit list of its algorithms."""
import configparser
import os

from qgis.core import QgsProcessingProvider
from qgis.PyQt.QtGui import QIcon

from ..algorithms.base import tr
from ..algorithms.detect_edges import DetectEdgesAlgorithm

PLUGIN_DIR = os.path.dirname(os.path.dirname(__file__))


def plugin_version():
    parser = configparser.ConfigParser()
    parser.read(os.path.join(PLUGIN_DIR, "metadata.txt"), encoding="utf-8")
    return parser.get("general", "version", fallback="0")


class TinEdgesProvider(QgsProcessingProvider):
    def loadAlgorithms(self):  # noqa: N802 (QGIS API name)
        for algorithm in (DetectEdgesAlgorithm(),):
            self.addAlgorithm(algorithm)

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
