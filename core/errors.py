"""Exceptions that carry a message meant for the user, and the callbacks of long work."""

from typing import Callable, Optional

Progress = Callable[[float], None]  # told the fraction done, 0..1
CancelCheck = Callable[[], bool]  # true once the user has canceled


class MeshError(ValueError):
    """The input cannot be used; the message (a str, or a core.i18n.Message the algorithms translate) says why,
    in the user's terms."""


class Canceled(RuntimeError):
    """The user canceled the run."""


def check_canceled(is_canceled: Optional[CancelCheck]) -> None:
    """Raise Canceled once is_canceled() is true; None never cancels."""
    if is_canceled is not None and is_canceled():
        raise Canceled("canceled")


def scaled_progress(progress: Optional[Progress], lo: float, hi: float) -> Optional[Progress]:
    """A part's progress (0..1) reported as lo..hi of the whole; None without a progress."""
    return None if progress is None else (lambda fraction: progress(lo + (hi - lo) * fraction))
