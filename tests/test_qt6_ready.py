"""The plugin's sources use no Qt 5-only API, so that QGIS 4 (Qt 6, not in Debian) loads them: Qt only
through qgis.PyQt, no exec_(), no QVariant field types (QMetaType instead), and every enum value by its scope
(Qt.AlignmentFlag.AlignLeft, Qgis.MessageLevel.Info), which Qt 6's bindings require.

The enum check is static over the syntax tree, resolving each `Class.Member` against the classes the module
imports from qgis (as loaded here): a member that is an enum value, taken without its enum, is unscoped.
"""

import ast
import enum
import importlib
import os

from tests.helpers import ROOT

SOURCE_FOLDERS = ("", "algorithms", "core", "gui", "processing_provider", "scripts", "tests", "bench")


def sources():
    """(relative path, syntax tree) of every Python file of the plugin."""
    for folder in SOURCE_FOLDERS:
        top = os.path.join(ROOT, folder)
        for name in sorted(os.listdir(top)) if os.path.isdir(top) else []:
            if name.endswith(".py"):
                path = os.path.join(top, name)
                with open(path, encoding="utf-8") as handle:
                    yield os.path.relpath(path, ROOT), ast.parse(handle.read(), path)


SOURCES = list(sources())


def test_there_are_sources_to_check():
    names = {path for path, _ in SOURCES}
    assert {"plugin.py", os.path.join("algorithms", "base.py"), os.path.join("gui", "install_dependencies.py")} <= names


def found(predicate):
    return [f"{path}:{node.lineno}" for path, tree in SOURCES for node in ast.walk(tree) if predicate(node)]


def test_qt_is_imported_only_through_qgis_pyqt():
    def direct(node):
        names = (
            [alias.name for alias in node.names]
            if isinstance(node, ast.Import)
            else [node.module or ""]
            if isinstance(node, ast.ImportFrom)
            else []
        )
        return any(name.split(".")[0] in ("PyQt5", "PyQt6", "sip") for name in names)

    assert found(direct) == []


def test_no_exec_underscore():
    assert found(lambda node: isinstance(node, ast.Attribute) and node.attr in ("exec_", "print_")) == []


def test_no_qvariant_field_types():
    def qvariant_type(node):
        return (
            isinstance(node, ast.Attribute)
            and isinstance(node.value, ast.Name)
            and node.value.id == "QVariant"
            and node.attr[:1].isupper()
        )

    assert found(qvariant_type) == []


def imported_classes(tree):
    """{local name: object} of the names a module imports from qgis (qgis.core, qgis.PyQt.QtCore …)."""
    classes = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and (node.module or "").split(".")[0] == "qgis" and node.level == 0:
            module = importlib.import_module(node.module)
            for alias in node.names:
                value = getattr(module, alias.name, None)
                if isinstance(value, type) and not issubclass(value, (enum.Enum, int)):  # an enum's own members
                    classes[alias.asname or alias.name] = value
    return classes


def enum_value(value):
    """An enum member (Python's or sip's, which subclass int), not an enum type or a plain number."""
    if isinstance(value, type):
        return False
    return isinstance(value, enum.Enum) or (isinstance(value, int) and type(value) not in (int, bool))


def unscoped(path, tree):
    """['path:line: Class.Member'] of the enum values taken without their enum."""
    classes = imported_classes(tree)
    return [
        f"{path}:{node.lineno}: {node.value.id}.{node.attr}"
        for node in ast.walk(tree)
        if isinstance(node, ast.Attribute)
        and isinstance(node.value, ast.Name)
        and node.value.id in classes
        and enum_value(getattr(classes[node.value.id], node.attr, None))
    ]


def test_every_enum_value_is_named_with_its_enum(qgis_app):
    assert [line for path, tree in SOURCES for line in unscoped(path, tree)] == []


def test_the_enum_check_catches_unscoped_values_and_passes_scoped_ones(qgis_app):
    imports = "from qgis.core import Qgis, QgsProcessing\nfrom qgis.PyQt.QtCore import Qt\n"
    bad = ["Qgis.Info", "Qt.AlignLeft", "QgsProcessing.TypeVectorLine"]
    good = ["Qgis.MessageLevel.Info", "Qt.AlignmentFlag.AlignLeft", "QgsProcessing.SourceType.TypeVectorLine"]
    assert unscoped("m.py", ast.parse(imports + "\n".join(bad + good))) == [
        f"m.py:{line}: {name}" for line, name in enumerate(bad, 3)
    ]
