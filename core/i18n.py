"""Marking core's user-visible strings for translation, while core stays free of QGIS.

Core returns what the user reads as data: a plain English string marked with tr_noop, or a Message
(an English template and its arguments), which the algorithms translate with tr() and format with the
user's locale (algorithms/i18n.py, localise). scripts/translations.py collects both kinds of literal.
"""

from typing import Any, Callable, Tuple, Union


def tr_noop(text: str) -> str:
    """Marks a plain English string for scripts/translations.py; the algorithms translate it with tr() where shown."""
    return text


class Message:
    """A user-visible text as data: `template` is a literal English str.format template, `args` its arguments.

    str() gives the English text (for developers' logs and the worker's stderr); the algorithms show
    localise(message), translated and with the numbers in the user's locale.
    """

    __slots__ = ("args", "template")

    def __init__(self, template: str, *args: Any):
        self.template: str = template
        self.args: Tuple[Any, ...] = args

    def __str__(self) -> str:
        return self.template.format(*self.args) if self.args else self.template

    def __repr__(self) -> str:
        return f"Message({self.template!r}{''.join(', ' + repr(arg) for arg in self.args)})"

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Message) and (self.template, self.args) == (other.template, other.args)


Text = Union[str, Message]  # what core hands the algorithms to show: a tr_noop string or a Message


def shown_number(show: Callable[[Text], str], value: Any, spec: str = "") -> str:
    """format(value, spec) as `show` writes numbers: English by str, the user's locale by the algorithms' localise.

    A bare number is nothing to translate: its template is built here, no literal for scripts/translations.py.
    """
    template = "{:" + spec + "}"
    return show(Message(template, value))
