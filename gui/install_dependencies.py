"""The desktop's way to the Python dependencies: a message bar offering Install, and its progress dialog.

Nothing is installed without the click. pip runs as a child process (in a
thread, so QGIS stays responsive) through algorithms.dependencies.install, the
code tinedges:installdependencies runs too.
"""

import threading

from qgis.core import Qgis
from qgis.PyQt import sip
from qgis.PyQt.QtCore import QEventLoop, Qt, QTimer
from qgis.PyQt.QtWidgets import QLabel, QMessageBox, QProgressDialog, QPushButton

from ..algorithms import dependencies
from ..algorithms.base import tr
from ..algorithms.i18n import tr_format
from ..core.errors import Canceled
from ..core.workers import packages
from ..core.workers.launch import WorkerError
from ..core.workers.packages import InstallError

POLL_MS = 100
DIALOG_WIDTH = 560  # pixels: the progress dialog keeps it whatever pip's line says


class InstallRun:
    """One pip run in a thread; the GUI thread polls its fraction, last line and outcome."""

    def __init__(self):
        self.fraction = 0.0
        self.line = ""
        self.error = None  # the exception that ended the run
        self.canceled = threading.Event()
        self.finished = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def start(self):
        self._thread.start()

    def _run(self):
        try:
            dependencies.install(self._progress, self.canceled.is_set, self._line)
        except (InstallError, WorkerError, Canceled, OSError) as exc:
            self.error = exc
        finally:
            self.finished.set()

    def _progress(self, fraction):
        self.fraction = fraction

    def _line(self, line):
        self.line = line


def install_with_progress(parent=None):
    """Run the install behind a progress dialog with Cancel; shows pip's log on failure. True once installed."""
    dialog = QProgressDialog(tr("Installing the Python packages of TIN Edge Detection…"), tr("Cancel"), 0, 100, parent)
    dialog.setWindowTitle(tr("TIN Edge Detection"))
    label = QLabel(dialog.labelText(), dialog)
    dialog.setLabel(label)
    dialog.setFixedWidth(DIALOG_WIDTH)
    dialog.setWindowModality(Qt.WindowModality.WindowModal)
    dialog.setAutoClose(False)
    dialog.setMinimumDuration(0)
    run = InstallRun()
    loop = QEventLoop()
    timer = QTimer()

    def poll():
        if dialog.wasCanceled():  # its button, Escape or closing it
            run.canceled.set()
        dialog.setValue(int(99 * run.fraction))
        if run.line:  # elided to the dialog's width: a long line would widen it
            width = DIALOG_WIDTH - 40
            dialog.setLabelText(label.fontMetrics().elidedText(run.line, Qt.TextElideMode.ElideMiddle, width))
        if run.finished.is_set():
            loop.quit()

    timer.timeout.connect(poll)
    run.start()
    timer.start(POLL_MS)
    loop.exec()
    timer.stop()
    dialog.close()
    if run.error is not None and not isinstance(run.error, Canceled):
        show_failure(parent, run.error)
    return run.error is None


def show_failure(parent, error):
    """pip's reason in one line; Show Details holds what failed and pip's whole log."""
    box = QMessageBox(
        QMessageBox.Icon.Critical, tr("TIN Edge Detection"), dependencies.failure_message(error), parent=parent
    )
    box.setDetailedText("\n\n".join(filter(None, (str(error), getattr(error, "log", "")))))
    box.exec()


class InstallOffer:
    """The message bar item naming the missing packages, with its Install button."""

    def __init__(self, message_bar):
        self.bar = message_bar
        self.item = None

    def show(self):
        """Push the item when a package is missing; returns whether it did."""
        missing = dependencies.problems()
        if not missing:
            return False
        # short, so that it fits on one line beside the docked panels: the packages are in the tooltips
        self.item = self.bar.createMessage(tr("TIN Edge Detection"), tr("needs Python packages that are missing."))
        self.item.setToolTip(packages.describe(missing))
        button = QPushButton(tr("Install"), self.item)
        button.setToolTip(
            tr_format(
                "Installs {} with QGIS's own Python (pip) into {}",
                packages.describe(missing),
                dependencies.packages_folder(),
            )
        )
        button.clicked.connect(self.install)
        self.item.layout().addWidget(button)
        self.bar.pushWidget(self.item, Qgis.MessageLevel.Warning)
        return True

    def install(self):
        if not install_with_progress(self.bar.window()):
            return
        self.close()
        self.bar.pushMessage(
            tr("TIN Edge Detection"),
            tr_format("The Python packages are installed in {}.", dependencies.packages_folder()),
            Qgis.MessageLevel.Success,
            10,
        )

    def close(self):
        if self.item is not None and not sip.isdeleted(self.item):  # the user may have closed it
            self.bar.popWidget(self.item)
        self.item = None
