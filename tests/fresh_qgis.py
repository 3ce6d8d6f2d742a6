"""A new user's QGIS: the plugin loaded from a fresh profile's plugins folder, as QGIS loads it.

Run by QGIS's own Python (/usr/bin/python3, without the test venv's ext-libs), offscreen, with
QGIS_CUSTOM_CONFIG_PATH naming the profiles' root:
    python3 tests/fresh_qgis.py check     the canExecute() of every algorithm
    python3 tests/fresh_qgis.py install   then the Install button's code path, and canExecute() again
Prints one JSON object on its last line.
"""

import json
import os
import sys

from qgis.core import QgsApplication

PLUGIN = "tin_edge_detection"


def start_qgis(plugins=None):
    """QGIS with its Processing and the plugin started, as QGIS desktop does at start-up: from the plugins folder
    given (as QGIS_PLUGINPATH gives it to qgis_process), else from the profile's."""
    app = QgsApplication([], True)
    app.initQgis()
    sys.path.append(os.path.join(QgsApplication.pkgDataPath(), "python", "plugins"))  # QGIS's own: Processing
    from processing.core.Processing import Processing

    Processing.initialize()
    import qgis.utils

    plugins = plugins or os.path.join(QgsApplication.qgisSettingsDirPath(), "python", "plugins")
    sys.path.insert(0, plugins)
    qgis.utils.plugin_paths[:] = [plugins]
    qgis.utils.updateAvailablePlugins()
    if not (qgis.utils.loadPlugin(PLUGIN) and qgis.utils.startProcessingPlugin(PLUGIN)):
        sys.exit(f"{PLUGIN} did not start from {plugins}")
    return app


def can_execute():
    provider = QgsApplication.processingRegistry().providerById("tinedges")
    return {algorithm.id(): list(algorithm.canExecute()) for algorithm in provider.algorithms()}


def install():
    """What the message bar's Install button runs; a failure's message box is replaced by its text."""
    from tin_edge_detection.gui import install_dependencies

    failures = []
    install_dependencies.show_failure = lambda parent, error: failures.append(f"{error}\n{getattr(error, 'log', '')}")
    return install_dependencies.install_with_progress(), failures


def main(action):
    app = start_qgis()
    from tin_edge_detection.algorithms import dependencies

    result = {
        "profile": QgsApplication.qgisSettingsDirPath(),
        "folder": dependencies.packages_folder(),
        "before": can_execute(),
    }
    if action == "install":
        result["installed"], result["failures"] = install()
        result["after"] = can_execute()
        import laspy  # in QGIS's process now, without a restart

        result["laspy"] = laspy.__file__
    print(json.dumps(result))
    app.exitQgis()


if __name__ == "__main__":
    main(sys.argv[1])
