"""A worker on another Python than QGIS's, end to end: found by the plugin, its packages checked in its own
folder, and a real decimation through processing.run.

QGIS's own version is taken out of pymeshlab's range for the test, as where pymeshlab has no wheel for it
(QGIS on Python 3.14 with python3.13 beside it). It runs where /usr/bin holds a second Python pymeshlab has
a wheel for, whose folder the plugin's Install filled: the root of make test-qgis-latest.
"""

import os
import sys

import pytest

from synthetic import terrace_quarry_terrain
from tin_edge_detection.core.mesh_io import read_mesh, write_ply
from tin_edge_detection.core.workers import interpreter, packages

QGIS_VERSION = tuple(sys.version_info[:2])


@pytest.fixture
def qgis_python_without_pymeshlab(monkeypatch, provider):
    """pymeshlab's range up to the Python before QGIS's; the second Python that is then the worker's."""
    from tin_edge_detection.algorithms import dependencies

    monkeypatch.setattr(packages, "PYMESHLAB_PYTHONS", ((3, 10), (3, QGIS_VERSION[1] - 1)))
    second = [f"/usr/bin/python{major}.{minor}" for major, minor in interpreter.worker_versions()]
    second = [path for path in second if os.path.isfile(path)]
    if not second:
        pytest.skip(f"no second Python beside QGIS's {QGIS_VERSION} in /usr/bin")
    folder = packages.version_folder(dependencies.packages_folder(), interpreter.worker_versions()[0])
    if not os.path.isdir(folder):
        pytest.skip(f"the plugin's Install has not filled {folder} (make test-qgis-latest does)")
    dependencies._PROBLEMS.clear()
    yield second[0]
    dependencies._PROBLEMS.clear()


def test_the_second_python_is_found_checked_and_decimates(qgis_python_without_pymeshlab, tmp_path):
    import processing
    from qgis.core import QgsCoordinateReferenceSystem, QgsProcessingFeedback

    from tin_edge_detection.algorithms import dependencies

    assert interpreter.find_interpreter() == qgis_python_without_pymeshlab
    assert dependencies.other_worker()[0] == qgis_python_without_pymeshlab
    assert dependencies.problems() == []
    vertices, faces = terrace_quarry_terrain(size=60.0, spacing=1.0)
    path = str(tmp_path / "terrain.ply")
    write_ply(path, vertices, faces, QgsCoordinateReferenceSystem("EPSG:32633").toWkt())
    infos = []

    class Feedback(QgsProcessingFeedback):
        def pushInfo(self, info):
            infos.append(info)

    result = processing.run(
        "tinedges:decimatemesh",
        {"INPUT": path, "LEVELS": "0.5", "OUTPUT_FOLDER": str(tmp_path / "levels"), "TABLE": str(tmp_path / "t.csv")},
        feedback=Feedback(),
    )
    assert f"Decimating with pymeshlab in {qgis_python_without_pymeshlab}" in infos
    level_vertices, level_faces = read_mesh(result["LEVEL_FILES"][0])
    assert 0.45 * len(faces) <= len(level_faces) <= 0.5 * len(faces) and len(level_vertices) < len(vertices)


def test_a_pymeshlab_without_its_filters_is_one_sentence_not_a_traceback(tmp_path):
    """As pymeshlab on a system without libOpenGL.so.0: it imports, but MeshLab's filters did not load."""
    import subprocess

    from tin_edge_detection.core.workers.launch import EXIT_NO_FILTERS, WORKER, clean_environment, describe_failure

    fake = tmp_path / "pymeshlab"
    fake.mkdir()
    (fake / "__init__.py").write_text(
        "import sys\nprint('Cannot load library libfilter_meshing.so', file=sys.stderr)\nclass MeshSet:\n    pass\n"
    )
    done = subprocess.run(
        [sys.executable, WORKER, "--check", "--path", str(tmp_path)],
        capture_output=True,
        text=True,
        env=clean_environment(),
    )
    assert done.returncode == EXIT_NO_FILTERS, done.stderr
    message = describe_failure(sys.executable, done.returncode, done.stderr)
    assert message.startswith(f"pymeshlab in {fake} (Python {sys.version.split()[0]})")
    assert "MeshLab's filters" in message and "\n" not in message and "Traceback" not in done.stderr
