"""Marking core's user-visible strings for translation, while core stays free of QGIS."""


def tr_noop(text: str) -> str:
    """Marks a plain English string for scripts/translations.py; the algorithms translate it with tr() where shown."""
    return text
