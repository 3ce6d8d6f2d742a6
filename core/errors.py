"""Exceptions that carry a message meant for the user."""


class MeshError(ValueError):
    """The input cannot be used; the message says why, in the user's terms."""


class Canceled(RuntimeError):
    """The user canceled the run."""


def check_canceled(is_canceled):
    if is_canceled is not None and is_canceled():
        raise Canceled("canceled")
