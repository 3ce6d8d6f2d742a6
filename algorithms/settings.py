"""The provider's Processing settings as QGIS stores them: the worker's Python and the offline wheelhouse.

QGIS keeps a provider's settings under "Processing/Configuration/<name>"; the key is built here only.
"""

from qgis.core import QgsSettings

from ..core.workers.interpreter import INTERPRETER_SETTING_NAME
from ..core.workers.packages import WHEELHOUSE_VARIABLE

PROCESSING_SETTINGS = "Processing/Configuration/"
INTERPRETER_SETTING = PROCESSING_SETTINGS + INTERPRETER_SETTING_NAME
WHEELHOUSE_SETTING_NAME = WHEELHOUSE_VARIABLE
WHEELHOUSE_SETTING = PROCESSING_SETTINGS + WHEELHOUSE_SETTING_NAME


def setting_text(key):
    """A setting's text, stripped; '' when unset."""
    return str(QgsSettings().value(key, "", type=str) or "").strip()


def configured_interpreter():
    """The Python set in the provider setting, or '' to use the one beside QGIS's Python."""
    return setting_text(INTERPRETER_SETTING)
