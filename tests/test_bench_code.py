"""The benchmarks and scripts name what the plugin has, also in the code they run in child processes from strings.

A rename (issue 27 renamed core.levels.Level to DecimationStep) breaks such a string only when a long benchmark
reaches it; this finds it in a second.
"""

import glob
import importlib
import os
import re

import pytest

from tests.helpers import ROOT

IMPORT = re.compile(r"from (tin_edge_detection[\w.]*) import (\([^)]*\)|[^\n]+)")


def imported_names():
    """(file, module, name) of every `from tin_edge_detection… import …` in bench/, scripts/ and probes/."""
    found = set()
    for path in sorted(glob.glob(os.path.join(ROOT, "*", "*.py"))):
        if os.path.basename(os.path.dirname(path)) not in ("bench", "scripts", "probes"):
            continue
        with open(path, encoding="utf-8") as handle:
            text = handle.read()
        for match in IMPORT.finditer(text):
            for name in match.group(2).strip("()").replace("\n", " ").split(","):
                name = name.split("#")[0].split(" as ")[0].strip()
                if name:
                    found.add((os.path.relpath(path, ROOT), match.group(1), name))
    return sorted(found)


def test_the_benchmarks_import_something():
    assert len(imported_names()) > 50  # the pattern still finds the imports


@pytest.mark.parametrize("path, module, name", imported_names())
def test_each_imported_name_exists(path, module, name):
    imported = importlib.import_module(module)
    if not hasattr(imported, name):
        importlib.import_module(f"{module}.{name}")  # a sub-module
