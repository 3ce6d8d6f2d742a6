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
    assert offer.item.text() == "needs the Python packages laspy 2.7.0, trimesh 5.2.4 (4.0.1 installed)."
    assert clicks == []
    (button,) = offer.item.findChildren(QPushButton)
    assert button.text() == "Install" and button.toolTip().endswith(gui.dependencies.packages_folder())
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
