"""The plugin as QGIS and users see it: metadata, lazy imports, provider, package, styles."""

import configparser
import glob
import os
import re
import subprocess
import sys
import zipfile

import pytest

from tests.helpers import PLUGIN_PATH, ROOT


def test_metadata_declares_the_supported_qgis_range():
    parser = configparser.ConfigParser()
    parser.read(os.path.join(ROOT, "metadata.txt"), encoding="utf-8")
    general = parser["general"]
    assert general["qgisMinimumVersion"] == "3.40"
    assert general["qgisMaximumVersion"] == "4.99"
    assert general["supportsQt6"] == "True"
    assert general["hasProcessingProvider"] == "yes"
    assert os.path.isfile(os.path.join(ROOT, general["icon"]))
    assert general["license"] == "GPL-3.0-or-later"
    assert "GPL-3.0-or-later" in general["about"]


def metadata():
    parser = configparser.ConfigParser()
    parser.read(os.path.join(ROOT, "metadata.txt"), encoding="utf-8")
    return parser["general"]


def test_the_description_and_the_install_help_name_every_pinned_package(provider):
    from tin_edge_detection.core.workers.packages import read_requirements

    pinned = [pin.name for pin in read_requirements()]
    named = re.search(r"Needs the Python packages ([^:]+):", metadata()["about"])[1]
    assert re.split(r", | and ", named) == pinned
    help_text = provider.algorithm("installdependencies").shortHelpString()
    assert f"({', '.join(pinned)}, at the versions" in help_text


def test_the_changelog_of_the_metadata_is_changelog_mds_releases():
    subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "metadata_changelog.py"), "--check"], check=True)
    changelog = metadata()["changelog"].strip().splitlines()
    assert changelog[0] == f"{metadata()['version']} (2026-12-18)"  # the newest release is this version
    assert "- The zip leaves out ruff.toml and the translation source (.ts)." in changelog


def test_core_imports_without_qgis():
    code = (
        f"import sys; sys.path.insert(0, {PLUGIN_PATH!r})\n"
        "import importlib, pkgutil, tin_edge_detection.core as core\n"
        "names = [m.name for m in pkgutil.walk_packages(core.__path__, 'tin_edge_detection.core.')]\n"
        "for name in names:\n"
        "    importlib.import_module(name)\n"
        "assert not [m for m in sys.modules if m.startswith(('qgis', 'PyQt'))], 'core pulled in QGIS'\n"
        "print(len(names))\n"
    )
    imported = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True).stdout
    shipped = [
        path
        for path in glob.glob(os.path.join(ROOT, "core", "**", "*.py"), recursive=True)
        if os.path.basename(path) != "__init__.py"
    ]
    sub_packages = glob.glob(os.path.join(ROOT, "core", "*", "__init__.py"))
    assert int(imported) == len(shipped) + len(sub_packages)  # every module of every sub-package was imported


def test_provider_lists_its_algorithms(provider):
    from tin_edge_detection.processing_provider.provider import plugin_version

    assert provider.id() == "tinedges"
    assert provider.name() == "TIN edge detection"
    assert provider.versionInfo() == plugin_version() != "0"
    ids = {a.id() for a in provider.algorithms()}
    assert "tinedges:detectedges" in ids
    for algorithm in provider.algorithms():
        assert algorithm.shortHelpString()
        for parameter in algorithm.parameterDefinitions():
            assert parameter.help(), f"{algorithm.id()}: {parameter.name()} has no help text"


def test_plugin_adds_and_removes_the_provider():
    """In a fresh QGIS (a subprocess), as qgis_process loads it: classFactory(None)."""
    code = f"""
import sys
sys.path.insert(0, {PLUGIN_PATH!r})
from qgis.core import QgsApplication
app = QgsApplication([], False)
app.initQgis()
import tin_edge_detection
plugin = tin_edge_detection.classFactory(None)
registry = QgsApplication.processingRegistry()
plugin.initProcessing()
assert registry.providerById("tinedges") is not None
assert registry.algorithmById("tinedges:detectedges") is not None
plugin.unload()
assert registry.providerById("tinedges") is None
print("ok")
"""
    proc = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env={**os.environ, "QT_QPA_PLATFORM": "offscreen"}
    )
    assert proc.stdout.strip().endswith("ok"), proc.stderr


def test_loaded_edges_are_styled_by_angle(provider, tmp_path):
    import processing
    from qgis.core import QgsGraduatedSymbolRenderer, QgsProject

    import synthetic
    from tin_edge_detection.core.mesh_io import write_ply

    vertices, faces = synthetic.terrace_quarry_terrain(size=100.0, spacing=2.0)
    path = str(tmp_path / "terrain.ply")
    write_ply(path, vertices, faces, "EPSG:32632")
    result = processing.runAndLoadResults(
        "tinedges:detectedges", {"INPUT": path, "THRESHOLD": 30.0, "EDGES": str(tmp_path / "edges.gpkg")}
    )
    layers = [
        layer for layer in QgsProject.instance().mapLayers().values() if layer.source().startswith(result["EDGES"])
    ]
    assert len(layers) == 1
    renderer = layers[0].renderer()
    assert isinstance(renderer, QgsGraduatedSymbolRenderer)
    assert renderer.classAttribute() == "angle_deg"
    assert renderer.ranges()[0].lowerValue() == 30.0
    QgsProject.instance().removeAllMapLayers()


@pytest.mark.skipif(not os.path.exists(os.path.join(ROOT, ".git")), reason="make package archives the git HEAD")
def test_package_holds_the_plugin_without_tests(tmp_path):
    subprocess.run(["make", "-s", "package"], cwd=ROOT, check=True, capture_output=True)
    version = configparser.ConfigParser()
    version.read(os.path.join(ROOT, "metadata.txt"))
    archive = os.path.join(ROOT, "dist", f"tin_edge_detection-{version['general']['version']}.zip")
    names = zipfile.ZipFile(archive).namelist()
    assert all(name.startswith("tin_edge_detection/") for name in names)
    assert "tin_edge_detection/metadata.txt" in names
    # what installs the packages: the pins it reads and the message bar's module
    assert {"tin_edge_detection/requirements.txt", "tin_edge_detection/gui/install_dependencies.py"} <= set(names)
    licence = zipfile.ZipFile(archive).read("tin_edge_detection/LICENSE").decode("utf-8")
    assert "GNU GENERAL PUBLIC LICENSE" in licence and "Version 3, 29 June 2007" in licence
    assert "END OF TERMS AND CONDITIONS" in licence  # the full text, not a notice
    assert "tin_edge_detection/core/dihedral.py" in names
    assert "tin_edge_detection/i18n/tin_edge_detection_sk.qm" in names
    for excluded in (
        "tests/",
        "bench/",
        "synthetic/",
        "probes/",
        "docs/",
        ".ci/",
        ".pre-commit-config.yaml",
        "scripts/",
        "Makefile",
        "pytest.ini",
        "requirements-test.txt",
        "ruff.toml",
    ):
        assert not any(name.startswith("tin_edge_detection/" + excluded) for name in names), excluded
    assert not [name for name in names if name.endswith(".ts")]  # the translation's source: the .qm is shipped


def test_translations_are_up_to_date_with_the_sources():
    subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "translations.py"), "--check"], check=True)


def test_slovak_locale_translates_the_algorithm_names(slovak_locale):
    import tin_edge_detection
    from tin_edge_detection.algorithms.detect_edges import DetectEdgesAlgorithm

    plugin = tin_edge_detection.classFactory(None)
    assert plugin.translator is not None
    assert DetectEdgesAlgorithm().displayName() == "Detekcia hrán (uhol normál)"
    plugin.unload()
    assert DetectEdgesAlgorithm().displayName() == "Detect edges (dihedral angle)"


def test_parameter_reference_is_generated_from_the_definitions():
    subprocess.run(
        [sys.executable, os.path.join(ROOT, "scripts", "docs.py"), "--check"],
        check=True,
        env={**os.environ, "QT_QPA_PLATFORM": "offscreen"},
    )


def test_the_interpreter_override_is_a_processing_setting(provider):
    from processing.core.ProcessingConfig import ProcessingConfig
    from qgis.core import QgsSettings

    from tin_edge_detection.algorithms.settings import INTERPRETER_SETTING
    from tin_edge_detection.core.workers.interpreter import INTERPRETER_SETTING_NAME

    setting = ProcessingConfig.settings[INTERPRETER_SETTING_NAME]
    assert setting.group == provider.name()
    assert setting.qname == INTERPRETER_SETTING
    ProcessingConfig.setSettingValue(INTERPRETER_SETTING_NAME, "/usr/bin/python3")
    try:
        assert QgsSettings().value(INTERPRETER_SETTING) == "/usr/bin/python3"
    finally:
        ProcessingConfig.setSettingValue(INTERPRETER_SETTING_NAME, "")


def test_the_wheelhouse_setting_comes_before_the_environment_variable(provider, monkeypatch, tmp_path):
    from processing.core.ProcessingConfig import ProcessingConfig

    from tin_edge_detection.algorithms import dependencies, settings

    assert ProcessingConfig.settings[settings.WHEELHOUSE_SETTING_NAME].group == provider.name()
    monkeypatch.setenv("TINEDGES_WHEELHOUSE", "/from/the/environment")
    assert dependencies.configured_wheelhouse() == "/from/the/environment"
    ProcessingConfig.setSettingValue(settings.WHEELHOUSE_SETTING_NAME, str(tmp_path))  # it must exist
    try:
        assert dependencies.configured_wheelhouse() == str(tmp_path)
    finally:
        ProcessingConfig.setSettingValue(settings.WHEELHOUSE_SETTING_NAME, "")
    assert dependencies.configured_wheelhouse() == "/from/the/environment"


def test_loaded_results_put_the_lines_on_top_and_switch_on_one_mesh(provider, tmp_path):
    """Edges above the level meshes above the table; only the finest level on; 'Level N (… faces)'."""
    import processing
    from qgis.core import QgsProject

    import synthetic
    from tin_edge_detection.core.mesh_io import write_ply

    path = str(tmp_path / "terrain.ply")
    write_ply(path, *synthetic.terrace_quarry_terrain(size=100.0, spacing=2.0), "EPSG:32632")
    parameters = {"INPUT": path, "LEVELS": "0.3, 0.3", "THRESHOLD": 30.0, "LEVELS_FOLDER": str(tmp_path / "levels")}
    parameters.update(EDGES="TEMPORARY_OUTPUT", SUMMARY="TEMPORARY_OUTPUT")
    processing.runAndLoadResults("tinedges:edgehierarchy", parameters)
    try:
        nodes = QgsProject.instance().layerTreeRoot().findLayers()
        seen = [(node.layer().type().name, node.isVisible(), node.name()) for node in nodes]
        assert [kind for kind, _, _ in seen] == ["Vector", "Mesh", "Mesh", "Vector"], seen
        assert [on for _, on, _ in seen] == [True, True, False, True], seen
        assert re.fullmatch(r"Level 1 \([\d,]+ faces\)", seen[1][2]) and seen[2][2].startswith("Level 2 (")
        assert [seen[0][2], seen[3][2]] == ["Edges of all levels", "Level summary"]
    finally:
        QgsProject.instance().removeAllMapLayers()
