"""A Ctrl+C during a run cancels it (core/interrupt.py), and the handler that was there before comes back as it
was, also one that only the C side knows (as qgis_process's own)."""

import os
import subprocess
import sys

import pytest

from tests import PLUGIN_PATH

pytestmark = pytest.mark.skipif(os.name != "posix", reason="POSIX signals")

CHILD = """
import ctypes, os, signal, sys, threading, time
sys.path.insert(0, sys.argv[1])
from tin_edge_detection.core.interrupt import sigint_cancels

libc = ctypes.CDLL(None)
libc.signal.argtypes, libc.signal.restype = [ctypes.c_int, ctypes.c_void_p], ctypes.c_void_p
libc.signal(signal.SIGINT, 1)  # SIG_IGN on the C side only: Python still records its default_int_handler
canceled = []
with sigint_cancels(lambda: canceled.append("main")):
    os.kill(os.getpid(), signal.SIGINT)
    time.sleep(0.2)
os.kill(os.getpid(), signal.SIGINT)  # ignored again: a Python-side restore would raise KeyboardInterrupt
time.sleep(0.2)

def in_a_thread():  # a run in a thread (QGIS desktop's tasks) leaves the signals alone
    with sigint_cancels(lambda: canceled.append("thread")):
        pass

thread = threading.Thread(target=in_a_thread)
thread.start()
thread.join()
print(canceled, signal.getsignal(signal.SIGINT) is signal.default_int_handler)
"""


def test_a_sigint_in_the_block_cancels_and_the_c_sides_handler_comes_back():
    done = subprocess.run([sys.executable, "-c", CHILD, PLUGIN_PATH], capture_output=True, text=True, timeout=60)
    assert (done.returncode, done.stdout.strip(), done.stderr) == (0, "['main'] True", "")
