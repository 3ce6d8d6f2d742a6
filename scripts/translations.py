"""Collect every translatable string into i18n/*.ts, keeping the translations already made.

Strings are the literal first arguments of tr(...), self.tr(...), tr_format(...),
tr_noop(...) and Message(...) calls; the plugin translates them all in one context
(see algorithms/i18n.py). Core, which cannot import QGIS, marks its user-visible
strings with core.i18n.tr_noop or returns them as a core.i18n.Message, and the
algorithms translate them where shown.
Usage: python3 scripts/translations.py [--check]
--check exits 1 when a .ts file is not up to date with the sources.
"""

import ast
import glob
import os
import sys
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CONTEXT = "TinEdgeDetection"
MARKERS = ("tr", "tr_format", "tr_noop", "Message")  # the calls whose first argument is a translatable literal
SOURCES = ("plugin.py", "processing_provider/*.py", "algorithms/*.py", "core/**/*.py", "gui/*.py")
LANGUAGES = {"sk": "sk_SK"}


def collect():
    """{source text: [(relative path, line)]} in first-seen order."""
    found = {}
    for pattern in SOURCES:
        for path in sorted(glob.glob(os.path.join(ROOT, pattern), recursive=True)):
            tree = ast.parse(open(path, encoding="utf-8").read(), path)
            for node in ast.walk(tree):
                if not isinstance(node, ast.Call) or not node.args:
                    continue
                func = node.func
                name = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", None)
                if name not in MARKERS:
                    continue
                arg = node.args[0]
                if isinstance(arg, ast.Constant) and isinstance(arg.value, str):
                    found.setdefault(arg.value, []).append((os.path.relpath(path, ROOT), node.lineno))
                elif isinstance(arg, (ast.JoinedStr, ast.BinOp)):
                    sys.exit(f"{path}:{node.lineno}: tr() needs a plain string literal, formatted afterwards")
    return found


def read_translations(path):
    if not os.path.exists(path):
        return {}
    done = {}
    for message in ET.parse(path).getroot().iter("message"):
        translation = message.find("translation")
        if translation is not None and translation.text and translation.get("type") not in ("obsolete", "vanished"):
            done[message.findtext("source")] = (translation.text, translation.get("type"))
    return done


def build(language, strings, done):
    ts = ET.Element("TS", version="2.1", language=language, sourcelanguage="en")
    context = ET.SubElement(ts, "context")
    ET.SubElement(context, "name").text = CONTEXT
    for source, places in sorted(strings.items(), key=lambda item: item[1][0]):
        message = ET.SubElement(context, "message")
        # file names only: line numbers would make the .ts change with every edit
        for filename in dict.fromkeys(filename for filename, _ in places):
            ET.SubElement(message, "location", filename="../" + filename)
        ET.SubElement(message, "source").text = source
        text, kind = done.get(source, (None, "unfinished"))
        translation = ET.SubElement(message, "translation")
        translation.text = text
        if kind:
            translation.set("type", kind)
    ET.indent(ts)
    return '<?xml version="1.0" encoding="utf-8"?>\n<!DOCTYPE TS>\n' + ET.tostring(ts, encoding="unicode") + "\n"


def main(check):
    strings = collect()
    stale = []
    for short, language in LANGUAGES.items():
        path = os.path.join(ROOT, "i18n", f"tin_edge_detection_{short}.ts")
        text = build(language, strings, read_translations(path))
        current = open(path, encoding="utf-8").read() if os.path.exists(path) else ""
        if text != current:
            stale.append(path)
            if not check:
                with open(path, "w", encoding="utf-8") as handle:
                    handle.write(text)
        done = read_translations(path)  # the file as it now is: written, or checked
        missing = sum(1 for source in strings if source not in done)
        print(f"{os.path.relpath(path, ROOT)}: {len(strings)} strings, {missing} untranslated")
    if check and stale:
        sys.exit(f"out of date (run make translations): {', '.join(stale)}")


if __name__ == "__main__":
    main("--check" in sys.argv[1:])
