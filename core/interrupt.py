"""A Ctrl+C (SIGINT) as a cancel of the run, at once.

qgis_process catches SIGINT itself, but turns it into a cancel only when it next
processes Qt's events, which it does only while the progress moves: during a
MeshLab pass, that is when the pass has ended. So while a run is in the main
thread, its own handler cancels it (the run's cancel polls see it within a poll)
and the handler that was there before is put back, as it was, when the run
ends. Elsewhere (a run in a thread of QGIS desktop, Windows) nothing changes.
"""

import ctypes
import os
import signal
import threading
from contextlib import contextmanager
from typing import Callable, Iterator

_SIGACTION_BYTES = 1024  # more than any libc's struct sigaction: it is saved and restored unread


@contextmanager
def sigint_cancels(cancel: Callable[[], None]) -> Iterator[None]:
    """Within the block, a SIGINT calls cancel() (in the main thread, between two Python steps)."""
    if os.name != "posix" or threading.current_thread() is not threading.main_thread():
        yield
        return
    libc = ctypes.CDLL(None, use_errno=True)
    before = ctypes.create_string_buffer(_SIGACTION_BYTES)
    libc.sigaction(signal.SIGINT, None, before)  # the handler as the C side has it (qgis_process's own)
    python_before = signal.getsignal(signal.SIGINT)
    signal.signal(signal.SIGINT, lambda number, frame: cancel())
    try:
        yield
    finally:
        mask = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})  # one coming now waits for the old handler
        try:
            signal.signal(signal.SIGINT, signal.SIG_DFL if python_before is None else python_before)
            libc.sigaction(signal.SIGINT, before, None)
        finally:
            signal.pthread_sigmask(signal.SIG_SETMASK, mask)
