"""The plugin object QGIS loads: it adds the Processing provider."""
from qgis.core import QgsApplication

from .processing_provider.provider import TinEdgesProvider


class TinEdgeDetectionPlugin:
    def __init__(self, iface):
        self.iface = iface  # None under qgis_process
        self.provider = None

    def initProcessing(self):  # noqa: N802 (QGIS API name)
        self.provider = TinEdgesProvider()
        QgsApplication.processingRegistry().addProvider(self.provider)

    def initGui(self):  # noqa: N802
        self.initProcessing()

    def unload(self):
        if self.provider is not None:
            QgsApplication.processingRegistry().removeProvider(self.provider)
            self.provider = None
