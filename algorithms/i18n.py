"""The plugin's one translation context: scripts/translations.py collects every tr() string into it."""

from qgis.PyQt.QtCore import QCoreApplication

TRANSLATION_CONTEXT = "TinEdgeDetection"


def tr(text):
    return QCoreApplication.translate(TRANSLATION_CONTEXT, text)
