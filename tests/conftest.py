"""Test set-up: the plugin is imported as the package `tin_edge_detection`.

Core tests need no QGIS. Integration tests take the `provider` fixture, which
registers the plugin's provider on pytest-qgis's `qgis_processing`.
"""

import functools
import os
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLUGIN_PATH = os.path.join(ROOT, "build", "qgis-plugins")
# the real samples: ../shared/data beside the repository, or where TINEDGES_SHARED_DATA says
SHARED_DATA = os.environ.get("TINEDGES_SHARED_DATA") or os.path.join(os.path.dirname(ROOT), "shared", "data")

if not os.path.isdir(os.path.join(PLUGIN_PATH, "tin_edge_detection")):
    os.makedirs(PLUGIN_PATH, exist_ok=True)
    os.symlink(ROOT, os.path.join(PLUGIN_PATH, "tin_edge_detection"))
sys.path.insert(0, PLUGIN_PATH)


def shared_sample(name):
    """Path of a real sample in ../shared/data, or skip the test with the reason."""
    path = os.path.join(SHARED_DATA, name)
    if not os.path.isfile(path):
        pytest.skip(f"real sample {name} not available ({SHARED_DATA} is absent)")
    return path


_KEEP_ALIVE = []
WHEELHOUSE = os.path.join(ROOT, "build", "wheelhouse")


@pytest.fixture(scope="session")
def wheelhouse():
    """build/wheelhouse: the wheels of requirements.txt, downloaded once by make setup (here if it has not)."""
    import subprocess

    subprocess.run(["bash", os.path.join(ROOT, "scripts", "setup-debian.sh"), "wheelhouse"], check=True)
    return WHEELHOUSE


@pytest.fixture(scope="session")
def provider(qgis_processing):
    from qgis.core import QgsApplication

    from tin_edge_detection.processing_provider.provider import TinEdgesProvider

    registry = QgsApplication.processingRegistry()
    if registry.providerById("tinedges") is None:
        _KEEP_ALIVE.append(TinEdgesProvider())  # Python must hold the provider it registers
        registry.addProvider(_KEEP_ALIVE[-1])
        _give_iface_a_layer_tree()
    yield registry.providerById("tinedges")


def _give_iface_a_layer_tree():
    """pytest-qgis's iface answers layerTreeView() with a mock; QGIS 3.44's processing.runAndLoadResults hands
    it to C++ (QgsProcessingGuiUtils.addResultLayers), which takes only a real view: the project's tree."""
    from qgis.core import QgsLayerTreeModel, QgsProject
    from qgis.gui import QgsLayerTreeView
    from qgis.utils import iface

    if iface is None or isinstance(iface.layerTreeView(), QgsLayerTreeView):
        return
    view = QgsLayerTreeView()
    view.setModel(QgsLayerTreeModel(QgsProject.instance().layerTreeRoot(), view))
    _KEEP_ALIVE.append(view)
    iface.layerTreeView = lambda: view


@pytest.fixture
def slovak_locale(qgis_processing):
    """QGIS's locale set to Slovak, as a user sets it (Settings > Options > General), and back after the test.

    The plugin's translation (i18n/*.qm, made by make translations) is installed by what the test runs."""
    from qgis.core import QgsSettings

    settings = QgsSettings()
    saved = settings.value("locale/userLocale", ""), settings.value("locale/overrideFlag", False)
    settings.setValue("locale/overrideFlag", True)
    settings.setValue("locale/userLocale", "sk_SK")
    yield
    settings.setValue("locale/userLocale", saved[0])
    settings.setValue("locale/overrideFlag", saved[1])


@pytest.fixture
def slovak(slovak_locale):
    """The Slovak locale with the plugin's translation installed, as the plugin installs it."""
    from qgis.PyQt.QtCore import QCoreApplication

    from tin_edge_detection.plugin import install_translator

    translator = install_translator()
    assert translator is not None, "no i18n/tin_edge_detection_sk.qm: make translations"
    yield translator
    QCoreApplication.removeTranslator(translator)


def qgis_process_env():
    return {**os.environ, "QGIS_PLUGINPATH": PLUGIN_PATH, "QT_QPA_PLATFORM": "offscreen"}


def enable_plugin():
    """Enable the plugin for qgis_process if it is not yet (enabling twice is an error); its environment.

    Asked once per test session: each `qgis_process plugins` call is a QGIS start-up.
    """
    _enable_plugin_once()
    return qgis_process_env()


@functools.cache
def _enable_plugin_once():
    import subprocess

    env = qgis_process_env()
    listing = subprocess.run(["qgis_process", "plugins"], env=env, capture_output=True, text=True).stdout
    if "* tin_edge_detection" not in listing:
        subprocess.run(
            ["qgis_process", "plugins", "enable", "tin_edge_detection"], env=env, check=True, capture_output=True
        )


def run_qgis_process(algorithm, params, timeout=600, memory_limit=None):
    """Run `qgis_process --json run ALGORITHM -- KEY=VALUE…` headless; returns (returncode, results, stderr).

    memory_limit (bytes of address space) keeps a run that would take the machine's memory from doing so.
    """
    import json
    import resource
    import subprocess

    def limit_memory():
        resource.setrlimit(resource.RLIMIT_AS, (memory_limit, memory_limit))

    env = enable_plugin()
    args = [f"{key}={value}" for key, value in params.items()]
    proc = subprocess.run(
        ["qgis_process", "--json", "run", algorithm, "--", *args],
        env=env,
        capture_output=True,
        text=True,
        timeout=timeout,
        preexec_fn=limit_memory if memory_limit else None,
    )
    results = {}
    if proc.returncode == 0:
        results = json.loads(proc.stdout[proc.stdout.index("{") :])["results"]
    return proc.returncode, results, proc.stderr
