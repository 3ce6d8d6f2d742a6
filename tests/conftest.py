"""Test set-up: the fixtures. Shared helpers are in tests/helpers.py (this module exports nothing).

Core tests need no QGIS. Integration tests take the `provider` fixture, which
registers the plugin's provider on pytest-qgis's `qgis_processing`.
"""

import os
import subprocess

import pytest

from tests.helpers import ROOT, WHEELHOUSE

_KEEP_ALIVE = []


@pytest.fixture(scope="session")
def wheelhouse():
    """build/wheelhouse: the wheels of requirements.txt, downloaded once by make setup (here if it has not)."""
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
