"""Desktop smoke test: each algorithm's Processing dialog and the shipped model in the modeler build with a
widget for every parameter, and are saved as screenshots (QT_QPA_PLATFORM=offscreen renders widgets without a
display): into a temporary folder, or where TINEDGES_SCREENSHOTS says (`make figures` renews docs/screenshots)."""

import os
import re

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
    assert [sum(isinstance(i, kind) for i in items) for kind in kinds] == [3, 2, 5]  # triangulate, hierarchy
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


def desktop(action, tmp_path, arguments=(), settings="", environment=None):
    """Start the QGIS desktop under Xvfb with a fresh profile that has the plugin enabled, run
    tests/desktop_qgis.py's ACTION in it and return its answer (screenshots where TINEDGES_SCREENSHOTS says)."""
    import json
    import shutil
    import subprocess

    from tests.helpers import PLUGIN_PATH, ROOT

    if shutil.which("xvfb-run") is None or shutil.which("qgis") is None:
        pytest.skip("the QGIS desktop under Xvfb needs qgis and xvfb-run")
    profile = tmp_path / "profiles" / "default" / "QGIS"
    profile.mkdir(parents=True)
    (profile / "QGIS3.ini").write_text("[PythonPlugins]\ntin_edge_detection=true\n" + settings, encoding="utf-8")
    out = tmp_path / "answer.json"
    env = {
        **os.environ,
        "QT_QPA_PLATFORM": "xcb",
        "LIBGL_ALWAYS_SOFTWARE": "1",
        "QGIS_PLUGINPATH": PLUGIN_PATH,
        "TINEDGES_DESKTOP_ROOT": ROOT,
        "TINEDGES_DESKTOP_ACTION": action,
        "TINEDGES_DESKTOP_OUT": str(out),
        **(environment or {}),
    }
    command = ["xvfb-run", "-a", "-s", "-screen 0 1600x1200x24", "qgis", "--nologo", "--noversioncheck"]
    command += [*arguments, "--profiles-path", str(tmp_path), "--code", os.path.join(ROOT, "tests", "desktop_qgis.py")]
    proc = subprocess.run(command, env=env, capture_output=True, text=True, timeout=300)
    assert out.is_file(), f"QGIS exited with {proc.returncode}: {proc.stderr[-2000:]}"
    answer = json.loads(out.read_text(encoding="utf-8"))
    assert "error" not in answer, answer.get("error")
    return {**answer, "stderr": proc.stderr}


@pytest.mark.parametrize(
    "arguments, settings, environment",
    [
        (["--lang", "sk"], "", {"LANG": "C.UTF-8"}),  # qgis --lang sk
        # Settings > Options; the screenshot is the command line's
        ([], "[locale]\noverrideFlag=true\nuserLocale=sk_SK\n", {"LANG": "C.UTF-8", "TINEDGES_SCREENSHOTS": ""}),
        ([], "", {"LANG": "sk_SK.UTF-8", "LC_ALL": "sk_SK.UTF-8", "TINEDGES_SCREENSHOTS": ""}),  # the system's
    ],
    ids=["command-line", "settings", "system"],
)
def test_the_plugin_speaks_the_language_qgis_shows(tmp_path, arguments, settings, environment):
    answer = desktop("language", tmp_path, arguments, settings, environment)
    assert answer["translation"].startswith("sk")
    assert answer["provider"] == "Detekcia hrán v TIN"
    assert answer["algorithm"] == "Detekcia hrán (uhol normál)"


def test_english_stays_english_on_a_slovak_system(tmp_path):
    system = {"LANG": "sk_SK.UTF-8", "LC_ALL": "sk_SK.UTF-8", "TINEDGES_SCREENSHOTS": ""}
    answer = desktop("language", tmp_path, ["--lang", "en"], "", system)
    assert (answer["translation"], answer["algorithm"]) == ("en", "Detect edges (dihedral angle)")


def test_the_models_results_show_the_edges_above_one_mesh(tmp_path):
    """Lines above meshes above tables; of the meshes only the finest (the TIN) is on; the dialog's labels
    and 'Level N (… faces)' as names, the TIN after its point cloud (Slovak, as item 4 of issue #25 asks)."""
    answer = desktop("results", tmp_path, ["--lang", "sk"])
    layers = answer["layers"]
    # the log: sentences and final paths, no step's dictionary of results, no temporary name
    assert "Results: {" not in answer["log"] and ".tinedges-tmp-" not in answer["log"]
    assert "Zapísané:" in answer["log"]
    assert [(layer["type"], layer["checked"]) for layer in layers] == [
        ("Vector", True),  # edges
        ("Mesh", True),  # the TIN
        ("Mesh", False),
        ("Mesh", False),
        ("Vector", True),  # the level summary
    ]
    names = [layer["name"] for layer in layers]
    assert names[0] == "Hrany" and names[1] == "quarry_survey (TIN)"
    assert all(name.startswith(("Úroveň 1 (", "Úroveň 2 (")) for name in names[2:4]), names
    assert names[4:] == ["Súhrn úrovní"]


def test_the_shipped_model_opens_in_the_modeler_from_its_context_menu(tmp_path):
    answer = desktop("modeler", tmp_path)
    assert answer["menu"][-1] == "Edit Model…"
    assert answer["source"] == ""  # saving asks where, in the user's models folder: the plugin's file stays


@pytest.mark.parametrize(
    "algorithm_id, alternatives, refusal",
    [
        ("tinedges:triangulateground", ["INPUT", "POINTS", "DEM"], "a point cloud, a vector point layer or a DEM"),
        ("tinedges:edgehierarchy", ["INPUT", "POINT_CLOUD"], "give a TIN mesh or a point cloud to triangulate"),
    ],
)
def test_alternative_inputs_say_they_are_a_choice(dialogs_ready, algorithm_id, alternatives, refusal):
    """QGIS marks each alternative [optional]: their labels say that one of them is needed, and the message
    for none names every one."""
    from qgis.core import QgsProcessingContext

    algorithm, dialog = open_dialog(algorithm_id)
    count = {2: "two", 3: "three"}[len(alternatives)]
    labels = [dialog.mainWidget().wrappers[name].wrappedLabel().text() for name in alternatives]
    assert all(label.startswith(f"Input, one of {count}: ") for label in labels), labels
    ready, message = algorithm.checkParameterValues({}, QgsProcessingContext())
    assert not ready and refusal in message
    dialog.close()


def test_a_cancel_in_the_dialog_reads_as_canceled(tmp_path):
    """Cancel clicked mid-run: the plugin's sentence is a warning, not an error (QGIS itself still says
    'Execution failed', as for its own algorithms), and the run left nothing."""
    answer = desktop("cancel", tmp_path)
    sentence = "Canceled: nothing this run wrote is kept, and what was there before is unchanged."
    assert sentence in answer["text"] and "Traceback" not in answer["text"]
    errors = re.findall(r'color:#ff0000;">([^<]*)', answer["log"])  # the log's red lines
    assert errors and all(line.startswith("Execution failed") for line in errors), errors
    assert answer["files"] == ["terrain.ply"]  # no level folder, no table


def test_a_laz_input_runs_from_the_dialog_without_noise(tmp_path):
    """On a QGIS without PDAL, QGIS itself would open the .laz to write the run's history (as a mesh and with
    OGR): none of its errors reach the terminal or the message log."""
    answer = desktop("laz_dialog", tmp_path)
    run = answer["stderr"].split("TINEDGES-RUN-STARTS")[1].split("TINEDGES-RUN-ENDS")[0]
    assert "Unable to load mesh" not in run and "ERROR" not in run, run
    assert not [message for message in answer["messages"] if ".laz" in message], answer["messages"]
    assert answer["files"] == ["survey.laz", "tin.ply"]
