"""Desktop smoke test: each algorithm's Processing dialog and the shipped model in the modeler build with a
widget for every parameter, and are saved as screenshots (QT_QPA_PLATFORM=offscreen renders widgets without a
display): into a temporary folder, or where TINEDGES_SCREENSHOTS says (`make figures` renews docs/screenshots)."""

import os

import pytest

from tests.helpers import SLOVAK_INPUTS, SLOVAK_OUTPUTS, SLOVAK_STEPS

MODEL_ID = "tinedges:tinedgeworkflow"


@pytest.fixture(scope="module")
def screenshots(tmp_path_factory):
    """The folder the screenshots go to: docs/screenshots only when asked, so a test run changes no tracked file."""
    folder = os.environ.get("TINEDGES_SCREENSHOTS") or str(tmp_path_factory.mktemp("screenshots"))
    os.makedirs(folder, exist_ok=True)
    return folder


@pytest.fixture(scope="module")
def dialogs_ready(provider, qgis_iface):
    """The Processing plugin's GUI with qgis.utils.iface set (its dialogs take the main window as parent)."""
    pytest.importorskip("processing.gui.AlgorithmDialog", reason="the Processing plugin is not installed")
    from qgis.gui import QgsBrowserGuiModel
    from qgis.PyQt.QtCore import QSize
    from qgis.PyQt.QtGui import QGuiApplication

    if QGuiApplication.primaryScreen() is None:
        pytest.skip("no screen to draw widgets on (set QT_QPA_PLATFORM=offscreen, or run under xvfb-run)")
    browser = QgsBrowserGuiModel()
    # pytest-qgis's iface stub answers browserModel() with a MagicMock and iconSize() only with an argument
    answers = {"browserModel": lambda: browser, "iconSize": lambda docked=False: QSize(24, 24)}
    stubs = {name: getattr(qgis_iface, name) for name in answers}
    for name, answer in answers.items():
        setattr(qgis_iface, name, answer)
    yield provider
    for name, stub in stubs.items():
        setattr(qgis_iface, name, stub)


def visible_parameters(algorithm):
    from qgis.core import Qgis

    hidden = Qgis.ProcessingParameterFlag.Hidden
    return [p.name() for p in algorithm.parameterDefinitions() if not p.flags() & hidden]


def save(widget, folder, name, size=(900, 680)):
    from qgis.PyQt.QtCore import QSize
    from qgis.PyQt.QtWidgets import QApplication

    widget.show()  # showing restores a saved geometry: resize after it
    widget.resize(widget.sizeHint().expandedTo(QSize(*size)))
    QApplication.processEvents()
    path = os.path.join(folder, f"{name}.png")
    assert widget.grab().save(path, "PNG")
    return path


def save_modeler(dialog, folder, name):
    """The modeler's screenshot with the whole model in view."""
    dialog.resize(1400, 900)
    dialog.show()
    dialog.view().fitInView(dialog.view().scene().itemsBoundingRect().adjusted(-20, -20, 20, 20))
    return save(dialog, folder, name, (1400, 900))


def fits_on_one_line(item):
    """A modeler box's title is not wrapped: QGIS draws it in the box less its icon, margins and buttons (47 px)."""
    from qgis.PyQt.QtGui import QFontMetricsF

    return QFontMetricsF(item.font()).horizontalAdvance(item.label()) <= item.itemRect().width() - 47


def open_dialog(algorithm_id):
    import processing
    from processing.gui.AlgorithmDialog import AlgorithmDialog
    from qgis.utils import iface

    algorithm = processing.QgsApplication.processingRegistry().createAlgorithmById(algorithm_id)
    assert algorithm is not None, algorithm_id
    return algorithm, AlgorithmDialog(algorithm, parent=iface.mainWindow())


def test_every_dialog_has_a_widget_for_each_parameter(dialogs_ready, screenshots):
    from qgis.gui import QgsAbstractProcessingParameterWidgetWrapper

    ids = [a.id() for a in dialogs_ready.algorithms()]
    assert MODEL_ID in ids and len(ids) >= 7
    for algorithm_id in ids:
        algorithm, dialog = open_dialog(algorithm_id)
        wrappers = dialog.mainWidget().wrappers
        assert sorted(wrappers) == sorted(visible_parameters(algorithm)), algorithm_id
        assert all(
            isinstance(w, QgsAbstractProcessingParameterWidgetWrapper) and w.wrappedWidget() is not None
            for w in wrappers.values()
        ), algorithm_id
        assert os.path.getsize(save(dialog, screenshots, algorithm_id.split(":")[1])) > 10_000
        dialog.close()


def test_the_tiles_have_a_picker_for_layers_files_and_folders(dialogs_ready):
    from qgis.core import QgsFileUtils

    _, dialog = open_dialog("tinedges:tiledworkflow")
    wrapper = dialog.mainWidget().wrappers["INPUT"]
    # the multiple-input panel: the project's point cloud layers, Add File(s)… and Add Directory…
    assert wrapper.wrappedWidget().metaObject().className() == "QgsProcessingMultipleLayerPanelWidget"
    # what both file buttons look for
    extensions = set(QgsFileUtils.extensionsFromFilter(wrapper.parameterDefinition().createFileFilter()))
    assert {"las", "laz", "copc.laz", "vpc"} <= extensions
    dialog.close()


def test_the_model_opens_in_the_modeler_with_every_box(dialogs_ready, screenshots):
    from processing.modeler.ModelerDialog import ModelerDialog
    from qgis.gui import QgsModelChildAlgorithmGraphicItem, QgsModelOutputGraphicItem, QgsModelParameterGraphicItem

    model = dialogs_ready.algorithm("tinedgeworkflow").create()
    dialog = ModelerDialog.create(model)
    items = dialog.view().scene().items()
    kinds = (QgsModelParameterGraphicItem, QgsModelChildAlgorithmGraphicItem, QgsModelOutputGraphicItem)
    assert [sum(isinstance(i, kind) for i in items) for kind in kinds] == [3, 4, 6]
    assert all(fits_on_one_line(i) for i in items if isinstance(i, kinds)), "a box's title wraps"
    assert os.path.getsize(save_modeler(dialog, screenshots, "modeler")) > 10_000
    dialog.close()


def test_the_model_speaks_slovak_in_the_modeler(dialogs_ready, slovak, tmp_path):
    """Every box's title in the user's language, on one line (and a Slovak screenshot to look at)."""
    from processing.modeler.ModelerDialog import ModelerDialog
    from qgis.gui import QgsModelComponentGraphicItem

    dialog = ModelerDialog.create(dialogs_ready.algorithm("tinedgeworkflow"))  # the modeler opens a new instance
    items = [i for i in dialog.view().scene().items() if isinstance(i, QgsModelComponentGraphicItem)]
    inputs = [description for description, _ in SLOVAK_INPUTS.values()]
    assert sorted(i.label() for i in items) == sorted(
        inputs + list(SLOVAK_STEPS.values()) + list(SLOVAK_OUTPUTS.values())
    )
    assert dialog.model().displayName() == "Postup detekcie hrán v TIN (z článku)"
    assert all(fits_on_one_line(i) for i in items), [i.label() for i in items if not fits_on_one_line(i)]
    assert os.path.getsize(save_modeler(dialog, str(tmp_path), "modeler_sk")) > 10_000
    dialog.close()


def test_the_models_dialog_speaks_slovak(dialogs_ready, slovak):
    from qgis.PyQt.QtWidgets import QTextBrowser

    _, dialog = open_dialog(MODEL_ID)  # a new instance, as the toolbox makes
    labels = {name: wrapper.wrappedLabel().text() for name, wrapper in dialog.mainWidget().wrappers.items()}
    assert labels == {**{name: label for name, (label, _) in SLOVAK_INPUTS.items()}, **SLOVAK_OUTPUTS}
    helps = [browser.toPlainText() for browser in dialog.findChildren(QTextBrowser)]  # beside the parameters
    assert any("Postup z článku v jednom modeli" in text for text in helps)
    dialog.close()
