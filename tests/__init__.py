"""The plugin's tests. Importing the package makes the plugin importable as `tin_edge_detection`.

The repository root is the plugin folder; QGIS and the tests find it as build/qgis-plugins/tin_edge_detection,
a link back to the root (made here when absent, as `make` does).
"""

import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLUGIN_PATH = os.path.join(ROOT, "build", "qgis-plugins")

if not os.path.isdir(os.path.join(PLUGIN_PATH, "tin_edge_detection")):
    os.makedirs(PLUGIN_PATH, exist_ok=True)
    os.symlink(ROOT, os.path.join(PLUGIN_PATH, "tin_edge_detection"))
if PLUGIN_PATH not in sys.path:
    sys.path.insert(0, PLUGIN_PATH)
