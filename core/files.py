"""Output files that appear whole or not at all: written beside their path, renamed over it on success."""
import os
import tempfile
from contextlib import contextmanager
from typing import IO, Iterator


def temporary_sibling(path: str) -> str:
    """A new, closed temporary file beside `path`, with the same extension."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=os.path.splitext(path)[1], dir=folder)
    os.close(fd)
    return tmp


def publish(tmp: str, path: str) -> None:
    """Rename a finished temporary file over `path`, with the mode a new file gets (not mkstemp's 0600)."""
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)
    os.replace(tmp, path)


@contextmanager
def atomic_output(path: str, mode: str = "wb") -> Iterator[IO]:
    """Write to a temporary file beside `path`, renamed over it only on success."""
    tmp = temporary_sibling(path)
    try:
        with open(tmp, mode) as handle:
            yield handle
        publish(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
