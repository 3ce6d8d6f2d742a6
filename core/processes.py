"""Whether a process still runs: runs leave files and folders named after their process id, removed once it is gone.

On Windows os.kill(pid, 0) would end the process, so the check asks the kernel for a handle instead.
"""

import os


def process_alive(pid: int) -> bool:
    """Whether a process with this id runs (a reused id counts as alive: its folder is kept)."""
    if pid <= 0:
        return False
    if os.name == "nt":
        return _windows_process_alive(pid)
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True  # another user's process
    return True


def _windows_process_alive(pid):
    import ctypes

    synchronize, query_limited, wait_timeout = 0x00100000, 0x1000, 0x102
    kernel = ctypes.windll.kernel32
    handle = kernel.OpenProcess(synchronize | query_limited, False, pid)
    if not handle:
        return ctypes.GetLastError() == 5  # access denied: it exists
    try:
        return kernel.WaitForSingleObject(handle, 0) == wait_timeout
    finally:
        kernel.CloseHandle(handle)
