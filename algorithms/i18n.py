"""The plugin's one translation context, and its one way to show text with numbers: translated with tr(),
the numbers in the user's locale (number_locale(): QLocale(), which QGIS sets from its locale setting).

scripts/translations.py collects every literal tr(), tr_format() and core Message() template into the context.
"""

import math
import numbers
import re
import string

from qgis.core import QgsApplication
from qgis.PyQt.QtCore import QCoreApplication, QLocale

from ..core.i18n import Message, Text

TRANSLATION_CONTEXT = "TinEdgeDetection"

# the format specs QLocale renders: [[fill]align][sign][width][,][.precision][type]
NUMBER_SPEC = re.compile(
    r"(?P<align>(?:.?[<>^])?)(?P<sign>[+ -]?)(?P<width>[1-9]\d*)?(?P<group>,?)"
    r"(?:\.(?P<precision>\d+))?(?P<type>[dnfFeEgG%]?)\Z"
)
FLOAT_FORMATS = {"f": "f", "F": "f", "e": "e", "E": "e", "g": "g", "G": "g", "n": "g", "%": "f", "": "g"}


def tr(text):
    return QCoreApplication.translate(TRANSLATION_CONTEXT, text)


def qgis_language():
    """The language QGIS's own menus are in, e.g. 'sk': QGIS desktop sets its translation from --lang, else from
    the override in its settings, else from the system; qgis_process and scripts set none, and then the
    override or the system's locale (QgsApplication.locale()) is what QGIS would use."""
    application = QgsApplication.instance()
    return ((application.translation() if application else "") or QgsApplication.locale() or "en")[:2]


def number_locale():
    """How numbers are written: QLocale(), QGIS's 'Locale (numbers, date and currency formats)' or the
    system's; where that is the C locale (no locale at all, as `qgis --lang sk` on a bare system leaves it),
    the language QGIS shows, so that Slovak text does not carry English numbers."""
    locale = QLocale()
    if locale.language() != QLocale.Language.C:
        return locale
    shown = QLocale(qgis_language())
    return locale if shown.language() == QLocale.Language.C else shown


class LocaleFormatter(string.Formatter):
    """str.format with QLocale's digits, group separator and decimal point for ints and floats; anything else
    (strings, specs such as 'x' or '08') is formatted as Python does."""

    def format_field(self, value, format_spec):
        if isinstance(value, Message):
            return format(localise(value), format_spec)
        spec = NUMBER_SPEC.match(format_spec)
        number = isinstance(value, numbers.Real) and not isinstance(value, bool)
        integral = isinstance(value, numbers.Integral)
        if not number or spec is None or not math.isfinite(value) or (spec["type"] == "d" and not integral):
            return super().format_field(value, format_spec)  # Python's text, or its error for 'd' on a float
        text = _locale_number(value, spec["type"], spec["precision"], bool(spec["group"]))
        if spec["sign"] in ("+", " ") and not text.startswith(number_locale().negativeSign()):
            text = (number_locale().positiveSign() if spec["sign"] == "+" else " ") + text
        if spec["width"]:
            text = format(text, (spec["align"] or ">") + spec["width"])
        return text


def _locale_number(value, kind="", precision=None, group=False):
    """value in number_locale(): an int as digits, a float by kind ('f', 'e', 'g', '%' as in Python's format specs)
    to `precision` (Python's defaults when None), with group separators when `group`."""
    locale, omit = number_locale(), QLocale.NumberOption.OmitGroupSeparator
    # as the spec says, whatever the locale's own option (the C locale omits them)
    locale.setNumberOptions(locale.numberOptions() & ~omit if group else locale.numberOptions() | omit)
    if isinstance(value, numbers.Integral) and kind in ("", "d", "n"):
        return locale.toString(int(value))
    digits = QLocale.FloatingPointPrecisionOption.FloatingPointShortest if kind == "" else 6
    if precision is not None:
        digits = max(int(precision), 1 if FLOAT_FORMATS[kind] == "g" else 0)
    text = locale.toString(float(value) * (100 if kind == "%" else 1), FLOAT_FORMATS[kind], digits)
    if kind == "%":
        return text + locale.percent()
    return text.upper() if kind in ("E", "G") else text


FORMATTER = LocaleFormatter()


def tr_format(template, *args, **kwargs):
    """template translated with tr(), then formatted like str.format with the numbers in the user's locale."""
    return FORMATTER.format(tr(template), *args, **kwargs)


def format_number(value, spec=""):
    """format(value, spec) with the user's locale, as in tr_format's templates."""
    return FORMATTER.format_field(value, spec)


def number_list(values, spec=","):
    """Numbers as a comma-separated list, each formatted to `spec` in the user's locale."""
    return ", ".join(format_number(value, spec) for value in values)


def error_text(exc):
    """A core exception's message (MeshError, WorkerError: a str or a Message) for the user."""
    return localise(exc.args[0]) if len(exc.args) == 1 and isinstance(exc.args[0], (str, Message)) else str(exc)


def language():
    """The user's language as HTML's lang attribute names it (BCP 47, e.g. 'sk-SK'): as the numbers."""
    return number_locale().bcp47Name()


def localise(text: Text):
    """What core hands over to show (a tr_noop string or a Message), translated and formatted."""
    if isinstance(text, Message):
        return tr_format(text.template, *text.args) if text.args else tr(text.template)
    return tr(text)
