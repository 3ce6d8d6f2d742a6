"""What a user sees in the QGIS desktop itself: run inside `qgis --code` under Xvfb by tests/test_gui_smoke.py
(`desktop` there starts it with a fresh profile in which the plugin is enabled, as a user's would be).

TINEDGES_DESKTOP_ACTION says what to look at; the answer is a JSON object in TINEDGES_DESKTOP_OUT, and
screenshots go to TINEDGES_SCREENSHOTS when it is set:
    language   the language QGIS shows and the plugin's, with the Processing toolbox on screen
    results    the shipped model run on a small survey: the layer tree it leaves (names, order, which are on)
    modeler    the toolbox's context menu of the shipped model, and its Edit Model… action
QGIS runs the file with exec() in its __main__, so it has no __file__ and imports nothing at the top.
"""


def main():
    import json
    import os
    import sys
    import traceback

    from qgis.core import QgsApplication

    sys.path.insert(0, os.environ["TINEDGES_DESKTOP_ROOT"])  # for tests.synthetic
    try:
        answer = ACTIONS[os.environ["TINEDGES_DESKTOP_ACTION"]]()
    except Exception:  # the test shows it: QGIS would only log it
        answer = {"error": traceback.format_exc()}
    with open(os.environ["TINEDGES_DESKTOP_OUT"], "w", encoding="utf-8") as handle:
        json.dump(answer, handle)
    QgsApplication.instance().exit(0)


def screenshot(widget, name):
    """The widget's picture in TINEDGES_SCREENSHOTS (when set) as NAME.png."""
    import os

    from qgis.PyQt.QtWidgets import QApplication

    QApplication.processEvents()
    folder = os.environ.get("TINEDGES_SCREENSHOTS")
    if folder:
        widget.grab().save(os.path.join(folder, f"{name}.png"), "PNG")


def toolbox():
    """The Processing toolbox, shown, with the plugin's provider unfolded."""
    from qgis.PyQt.QtWidgets import QDockWidget
    from qgis.utils import iface

    dock = iface.mainWindow().findChild(QDockWidget, "ProcessingToolbox")
    dock.show()
    dock.raise_()
    dock.searchBox.setText("TIN")  # shows the provider's groups and algorithms unfolded
    return dock


def language():
    from qgis.core import QgsApplication
    from qgis.utils import iface

    from tin_edge_detection.algorithms.detect_edges import DetectEdgesAlgorithm

    provider = QgsApplication.processingRegistry().providerById("tinedges")
    toolbox()
    iface.mainWindow().resize(1200, 800)
    screenshot(iface.mainWindow(), "language_sk")  # the test saves only the run with qgis --lang sk
    return {
        "translation": QgsApplication.instance().translation(),
        "provider": provider.name() if provider else None,
        "algorithm": DetectEdgesAlgorithm().displayName(),
    }


def results():
    """The model run from its dialog, as a user runs it: a survey, the dialog's defaults, Run."""
    import os
    import tempfile
    import time

    from processing.gui.AlgorithmDialog import AlgorithmDialog
    from qgis.core import QgsApplication, QgsProject
    from qgis.PyQt.QtCore import QEventLoop, QTimer
    from qgis.PyQt.QtWidgets import QTextEdit
    from qgis.utils import iface

    from synthetic import write_synthetic_las

    folder = tempfile.mkdtemp(prefix="tinedges-desktop-")
    cloud = os.path.join(folder, "quarry_survey.laz")
    write_synthetic_las(cloud, size=200.0, spacing=2.0, origin=(450000.0, 5400000.0), epsg=32632)
    model = QgsApplication.processingRegistry().createAlgorithmById("tinedges:tinedgeworkflow")
    dialog = AlgorithmDialog(model, parent=iface.mainWindow())
    dialog.show()
    wrappers = dialog.mainWidget().wrappers
    context = dialog.processingContext()
    for name, value in {"pointcloud": cloud, "levels": "0.2, 0.2", "threshold": 30.0}.items():
        wrappers[name].setParameterValue(value, context)
    loop = QEventLoop()
    dialog.algorithmFinished.connect(lambda *_: loop.quit())
    QTimer.singleShot(240_000, loop.quit)
    dialog.runAlgorithm()
    loop.exec()
    log = dialog.findChild(QTextEdit, "txtLog").toPlainText()
    dialog.close()
    root = QgsProject.instance().layerTreeRoot()
    iface.mainWindow().resize(1400, 900)
    canvas = iface.mapCanvas()
    canvas.setDestinationCrs(root.findLayers()[0].layer().crs())
    canvas.zoomToFullExtent()
    for _ in range(30):  # the map draws in threads: give it time before the picture
        canvas.waitWhileRendering()
        QgsApplication.processEvents()
        time.sleep(0.1)
    screenshot(iface.mainWindow(), "results_layers")
    return {
        "layers": [
            {"name": node.name(), "checked": node.isVisible(), "type": node.layer().type().name}
            for node in root.findLayers()
        ],
        "log": log,
    }


def cancel():
    """A decimation run from its dialog, canceled with its Cancel button: its log, the message bar and
    QGIS's message log (what reads as failed there)."""
    import os
    import tempfile
    import time

    from processing.gui.AlgorithmDialog import AlgorithmDialog
    from qgis.core import QgsApplication
    from qgis.PyQt.QtCore import QEventLoop, QTimer
    from qgis.PyQt.QtWidgets import QTextEdit
    from qgis.utils import iface

    import synthetic
    from tin_edge_detection.core.mesh_io import write_ply

    folder = tempfile.mkdtemp(prefix="tinedges-desktop-")
    mesh = os.path.join(folder, "terrain.ply")
    write_ply(mesh, *synthetic.terrace_quarry_terrain(size=600.0, spacing=1.0), "EPSG:32632")
    messages = []
    QgsApplication.messageLog().messageReceived.connect(lambda text, tag, level: messages.append([tag, level.name]))
    algorithm = QgsApplication.processingRegistry().createAlgorithmById("tinedges:decimatemesh")
    dialog = AlgorithmDialog(algorithm, parent=iface.mainWindow())
    dialog.show()
    context = dialog.processingContext()
    dialog.mainWidget().wrappers["INPUT"].setParameterValue(mesh, context)
    dialog.mainWidget().wrappers["LEVELS"].setParameterValue("0.2, 0.2", context)
    dialog.mainWidget().wrappers["OUTPUT_FOLDER"].setParameterValue(os.path.join(folder, "levels"), context)
    log = dialog.findChild(QTextEdit, "txtLog")
    QTimer.singleShot(6000, dialog.cancelButton().click)
    dialog.runAlgorithm()
    deadline = time.monotonic() + 60
    while "Execution" not in log.toPlainText() and time.monotonic() < deadline:
        QgsApplication.processEvents(QEventLoop.ProcessEventsFlag.AllEvents, 100)
    for _ in range(20):  # the task manager's and the message bar's reactions
        QgsApplication.processEvents()
        time.sleep(0.05)
    screenshot(dialog, "cancel_log")
    bar = [item.text() for item in iface.messageBar().items()]
    return {
        "log": log.toHtml(),
        "text": log.toPlainText(),
        "bar": bar,
        "messages": messages,
        "files": os.listdir(folder),
    }


def laz_dialog():
    """The triangulation run from its dialog with a .laz file: what QGIS's message log received meanwhile."""
    import os
    import sys
    import tempfile

    from processing.gui.AlgorithmDialog import AlgorithmDialog
    from qgis.core import QgsApplication
    from qgis.PyQt.QtCore import QEventLoop, QTimer
    from qgis.utils import iface

    from synthetic import write_synthetic_las

    folder = tempfile.mkdtemp(prefix="tinedges-desktop-")
    cloud = os.path.join(folder, "survey.laz")
    write_synthetic_las(cloud, size=100.0, spacing=2.0, origin=(450000.0, 5400000.0), epsg=32632)
    messages = []
    QgsApplication.messageLog().messageReceived.connect(lambda text, tag, level: messages.append(f"[{tag}] {text}"))
    algorithm = QgsApplication.processingRegistry().createAlgorithmById("tinedges:triangulateground")
    dialog = AlgorithmDialog(algorithm, parent=iface.mainWindow())
    dialog.show()
    context = dialog.processingContext()
    dialog.mainWidget().wrappers["INPUT"].setParameterValue(cloud, context)
    dialog.mainWidget().wrappers["OUTPUT"].setParameterValue(os.path.join(folder, "tin.ply"), context)
    loop = QEventLoop()
    dialog.algorithmFinished.connect(lambda *_: loop.quit())
    QTimer.singleShot(120_000, loop.quit)
    print("TINEDGES-RUN-STARTS", file=sys.stderr, flush=True)  # the test reads QGIS's stderr from here
    dialog.runAlgorithm()
    loop.exec()
    QgsApplication.processEvents()
    print("TINEDGES-RUN-ENDS", file=sys.stderr, flush=True)
    return {"messages": messages, "files": sorted(os.listdir(folder))}


def modeler():
    """Right-click the shipped model in the toolbox and choose Edit Model…: the modeler that opens."""
    from processing.modeler.ModelerDialog import ModelerDialog
    from qgis.PyQt.QtCore import QTimer
    from qgis.PyQt.QtWidgets import QApplication

    dock = toolbox()
    tree = dock.algorithmTree
    QApplication.processEvents()
    index = next(
        index
        for index in all_indexes(tree.model())
        if (algorithm := tree.algorithmForIndex(index)) is not None and algorithm.id() == "tinedges:tinedgeworkflow"
    )
    tree.setCurrentIndex(index)
    seen = {}

    def choose():
        menu = QApplication.activePopupWidget()
        seen["menu"] = [action.text() for action in menu.actions() if action.text()]
        screenshot(menu, "model_context_menu")
        action = next(action for action in menu.actions() if action.text() == seen["menu"][-1])
        menu.close()
        action.trigger()

    QTimer.singleShot(500, choose)
    dock.showPopupMenu(tree.visualRect(index).center())
    dialog = next(w for w in QApplication.topLevelWidgets() if isinstance(w, ModelerDialog) and w.isVisible())
    dialog.resize(1400, 900)
    dialog.view().fitInView(dialog.view().scene().itemsBoundingRect().adjusted(-20, -20, 20, 20))
    screenshot(dialog, "model_edit")
    return {"menu": seen["menu"], "title": dialog.windowTitle(), "source": dialog.model().sourceFilePath()}


def all_indexes(model, parent=None):
    from qgis.PyQt.QtCore import QModelIndex

    parent = parent or QModelIndex()
    for row in range(model.rowCount(parent)):
        index = model.index(row, 0, parent)
        yield index
        yield from all_indexes(model, index)


ACTIONS = {"language": language, "results": results, "modeler": modeler, "cancel": cancel, "laz_dialog": laz_dialog}

if __name__ == "__main__":
    from qgis.PyQt.QtCore import QTimer

    QTimer.singleShot(0, main)  # once QGIS has started its plugins
