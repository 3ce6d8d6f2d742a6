"""The desktop's Install offer: a message bar item only when a package is missing, nothing installed
without the click, and the progress dialog's cancel and failure paths (pip replaced by test doubles)."""

import threading

import pytest

from tin_edge_detection.core.workers.packages import InstallError, Problem, Requirement


@pytest.fixture
def gui(provider):
    from tin_edge_detection.gui import install_dependencies

    return install_dependencies


@pytest.fixture
def bar(qgis_app):
    from qgis.gui import QgsMessageBar

    return QgsMessageBar()  # a real one: pytest-qgis's stub keeps messages, not widgets


def test_nothing_is_offered_when_every_package_is_there(gui, bar):
    assert not gui.InstallOffer(bar).show()
    assert bar.currentItem() is None


def test_the_offer_names_the_packages_and_installs_only_on_the_click(gui, bar, monkeypatch):
    from qgis.PyQt.QtWidgets import QPushButton

    monkeypatch.setattr(
        gui.dependencies,
        "problems",
        lambda: [Problem(Requirement("laspy", "2.7.0")), Problem(Requirement("trimesh", "5.2.4"), "4.0.1")],
    )
    clicks = []
    monkeypatch.setattr(gui, "install_with_progress", lambda parent: clicks.append(parent) or True)
    offer = gui.InstallOffer(bar)
    assert offer.show()
    assert bar.currentItem() is offer.item
    assert offer.item.text() == "needs Python packages that are missing."  # one short line, whatever is missing
    assert offer.item.toolTip() == "laspy 2.7.0, trimesh 5.2.4 (4.0.1 installed)"
    assert clicks == []
    (button,) = offer.item.findChildren(QPushButton)
    assert button.text() == "Install"
    assert button.toolTip() == (
        "Installs laspy 2.7.0, trimesh 5.2.4 (4.0.1 installed) with QGIS's own Python (pip) into "
        + gui.dependencies.packages_folder()
    )
    button.click()
    assert len(clicks) == 1 and offer.item is None
    assert "are installed in" in bar.currentItem().text()


def pending_install(release):
    """A stand-in for dependencies.install that reports progress and runs until canceled or released."""

    def install(progress, is_canceled, on_line):
        on_line("Processing ./laspy-2.7.0-py3-none-any.whl")
        progress(0.5)
        while not is_canceled():
            if release.wait(0.05):
                raise InstallError("pip failed (exit code 1)", log="ERROR: No matching distribution found")
        from tin_edge_detection.core.errors import Canceled

        raise Canceled("canceled")

    return install


def progress_dialog():
    from qgis.PyQt.QtWidgets import QApplication, QProgressDialog

    return next(w for w in QApplication.topLevelWidgets() if isinstance(w, QProgressDialog) and w.isVisible())


def test_cancel_in_the_dialog_stops_the_install_and_shows_no_error(gui, monkeypatch):
    from qgis.PyQt.QtCore import QTimer

    monkeypatch.setattr(gui.dependencies, "install", pending_install(threading.Event()))
    failures, seen = [], []
    monkeypatch.setattr(gui, "show_failure", lambda parent, error: failures.append(error))

    def cancel():
        dialog = progress_dialog()
        seen.append((dialog.value(), dialog.labelText()))
        dialog.cancel()

    QTimer.singleShot(500, cancel)
    assert gui.install_with_progress() is False
    assert failures == [] and seen == [(49, "Processing ./laspy-2.7.0-py3-none-any.whl")]


def test_a_failure_shows_pips_log(gui, monkeypatch):
    release = threading.Event()
    release.set()
    monkeypatch.setattr(gui.dependencies, "install", pending_install(release))
    failures = []
    monkeypatch.setattr(gui, "show_failure", lambda parent, error: failures.append(error))
    assert gui.install_with_progress() is False
    assert [error.log for error in failures] == ["ERROR: No matching distribution found"]


PIP_LOG = (
    "Looking in links: /wheels\n"
    "ERROR: Could not find a version that satisfies the requirement trimesh==5.2.4 (from versions: none)\n"
    "ERROR: No matching distribution found for trimesh==5.2.4\n"
)


def test_a_failures_message_gives_pips_reason_in_one_line_and_keeps_the_log(gui, qgis_app):
    from qgis.PyQt.QtCore import QTimer
    from qgis.PyQt.QtWidgets import QApplication, QMessageBox

    error = InstallError("pip failed (exit code 1) running: /usr/bin/python3 -m pip install …", log=PIP_LOG)
    shown = []

    def read_and_close():
        box = next(w for w in QApplication.topLevelWidgets() if isinstance(w, QMessageBox) and w.isVisible())
        shown.append((box.text(), box.detailedText()))
        box.close()

    QTimer.singleShot(300, read_and_close)
    gui.show_failure(None, error)
    ((text, details),) = shown
    assert text == "The Python packages could not be installed: No matching distribution found for trimesh==5.2.4"
    assert details == str(error) + "\n\n" + PIP_LOG


def test_an_error_without_pips_log_says_its_own_message(gui):
    error = InstallError("Cannot start /usr/bin/python3: [Errno 2] No such file or directory")
    assert gui.dependencies.failure_reason(error) == str(error)


def test_the_progress_dialog_keeps_its_width_with_a_long_line(gui, monkeypatch):
    from qgis.PyQt.QtCore import QTimer

    def install(progress, is_canceled, on_line):
        on_line("Processing ./" + "a_very_long_wheel_name-" * 12 + "py3-none-any.whl")
        while not is_canceled():
            threading.Event().wait(0.05)
        from tin_edge_detection.core.errors import Canceled

        raise Canceled("canceled")

    monkeypatch.setattr(gui.dependencies, "install", install)
    seen = []

    def measure_and_cancel():
        dialog = progress_dialog()
        seen.append((dialog.width(), dialog.labelText()))
        dialog.cancel()

    QTimer.singleShot(500, measure_and_cancel)
    gui.install_with_progress()
    ((width, label),) = seen
    assert width == gui.DIALOG_WIDTH
    assert label.startswith("Processing ./a_very") and label.endswith("py3-none-any.whl") and "…" in label


def test_at_start_up_the_offer_comes_after_qgis_s_own_messages(gui, bar, monkeypatch):
    """Pushed once QGIS has started (its own start-up warnings would cover it); at once when enabled later."""
    from qgis.PyQt.QtCore import QObject, pyqtSignal
    from qgis.PyQt.QtWidgets import QWidget

    from tin_edge_detection.plugin import TinEdgeDetectionPlugin

    class Iface(QObject):
        initializationCompleted = pyqtSignal()  # noqa: N815 (QGIS API name)

        def __init__(self):
            super().__init__()
            self.window = QWidget()

        def mainWindow(self):
            return self.window

        def messageBar(self):
            return bar

    monkeypatch.setattr(gui.dependencies, "problems", lambda: [Problem(Requirement("laspy", "2.7.0"))])
    starting = Iface()
    plugin = TinEdgeDetectionPlugin(starting)
    plugin.initProcessing = lambda: None  # the session's provider stays the only one
    plugin.initGui()
    assert bar.currentItem() is None
    starting.initializationCompleted.emit()
    assert bar.currentItem() is plugin.install_offer.item is not None
    plugin.unload()
    assert bar.currentItem() is None

    running = Iface()
    running.window.show()
    plugin = TinEdgeDetectionPlugin(running)
    plugin.initProcessing = lambda: None
    plugin.initGui()
    assert bar.currentItem() is plugin.install_offer.item is not None
    plugin.unload()
