"""Pure-Python core of TIN Edge Detection.

Nothing here imports qgis: the decimation worker imports this package beside
pymeshlab, which cannot share a process with QGIS. Functions take plain arrays
and paths, a ``progress(fraction)`` callback and an ``is_canceled()`` check.
"""

import os

PLUGIN_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))  # the plugin folder, computed once
ICON = os.path.join(PLUGIN_DIR, "icons", "tin_edges.svg")  # the provider's and every algorithm's icon
