"""TIN Edge Detection: QGIS plugin entry point.

Nothing heavy is imported here, so that ``core`` can be imported without QGIS.
"""

import os
import sys

_EXT_LIBS = os.path.join(os.path.dirname(__file__), "ext-libs")
if os.path.isdir(_EXT_LIBS) and _EXT_LIBS not in sys.path:
    sys.path.append(_EXT_LIBS)


def classFactory(iface):
    from .plugin import TinEdgeDetectionPlugin

    return TinEdgeDetectionPlugin(iface)
