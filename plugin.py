"""The plugin object QGIS loads: it adds the Processing provider and the translation, and in QGIS desktop
offers to install missing Python packages."""

import os

from qgis.core import QgsApplication
from qgis.PyQt.QtCore import QCoreApplication, QTranslator

from .algorithms.i18n import qgis_language
from .gui.install_dependencies import InstallOffer
from .processing_provider.provider import TinEdgesProvider

I18N_DIR = os.path.join(os.path.dirname(__file__), "i18n")


def install_translator():
    """Install the .qm for the language QGIS shows (qgis_language()), if there is one."""
    language = qgis_language()
    path = os.path.join(I18N_DIR, f"tin_edge_detection_{language}.qm")
    if not os.path.isfile(path):
        return None
    translator = QTranslator()
    if not translator.load(path):
        return None
    QCoreApplication.installTranslator(translator)
    return translator


class TinEdgeDetectionPlugin:
    def __init__(self, iface):
        self.iface = iface  # None under qgis_process
        self.provider = None
        self.install_offer = None
        self.translator = install_translator()

    def initProcessing(self):
        self.provider = TinEdgesProvider()
        QgsApplication.processingRegistry().addProvider(self.provider)

    def initGui(self):
        self.initProcessing()
        self.install_offer = InstallOffer(self.iface.messageBar())
        if self.iface.mainWindow().isVisible():  # enabled while QGIS runs
            self.install_offer.show()
        else:  # at start-up: after QGIS's own messages, which would push it out of sight
            self.iface.initializationCompleted.connect(self.install_offer.show)

    def unload(self):
        if self.install_offer is not None:
            try:
                self.iface.initializationCompleted.disconnect(self.install_offer.show)
            except TypeError:  # shown already
                pass
            self.install_offer.close()
            self.install_offer = None
        if self.provider is not None:
            QgsApplication.processingRegistry().removeProvider(self.provider)
            self.provider = None
        if self.translator is not None:
            QCoreApplication.removeTranslator(self.translator)
            self.translator = None
