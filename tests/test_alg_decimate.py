"""tinedges:decimatemesh through processing.run, a model and qgis_process.

QGIS is loaded in this process, so pymeshlab only ever runs in children: the
algorithm's worker, or the independent direct call of test_core_decimate.
"""

import os

import numpy as np
import pytest

from synthetic import terrace_quarry_terrain
from tests.helpers import (
    CRASHING_JOB,
    DEFAULT_QECD,
    NO_PYMESHLAB,
    direct_pymeshlab,
    fake_python,
    hundred_k_mesh,
    run_qgis_process,
    scipy_tin,
    shared_sample,
    table_rows,
    worker_children,
)
from tin_edge_detection.algorithms.settings import INTERPRETER_SETTING
from tin_edge_detection.core.cleaning import read_clean_mesh
from tin_edge_detection.core.mesh_io import read_mesh, read_ply_crs, write_ply

KROVAK = "EPSG:5514"
UTM32 = "EPSG:32632"


def write_mesh(path, vertices, faces, authid):
    from qgis.core import QgsCoordinateReferenceSystem

    write_ply(str(path), vertices, faces, QgsCoordinateReferenceSystem(authid).toWkt())
    return str(path)


@pytest.fixture(scope="module")
def krovak_ply(tmp_path_factory):
    """An 80,000-face terrain at S-JTSK (Křovák) coordinates, its CRS in the PLY header."""
    vertices, faces = terrace_quarry_terrain(size=200.0, spacing=1.0)
    folder = tmp_path_factory.mktemp("mesh")
    return write_mesh(folder / "terrain.ply", vertices + [-5.0e5, -1.2e6, 0.0], faces, KROVAK), vertices, faces


@pytest.fixture
def interpreter_setting():
    """Sets the provider's interpreter setting for one test and clears it afterwards."""
    from qgis.core import QgsSettings

    settings = QgsSettings()
    yield lambda path: settings.setValue(INTERPRETER_SETTING, path)
    settings.remove(INTERPRETER_SETTING)


def run(params, **kwargs):
    import processing

    return processing.run("tinedges:decimatemesh", params, **kwargs)


def geos_outline(vertices, faces):
    """(boundary edges (b, 2), their plan QgsGeometry as one multi-line), found without the plugin's code."""
    from qgis.core import QgsGeometry, QgsPointXY

    edges = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    unique, counts = np.unique(edges, axis=0, return_counts=True)
    boundary = unique[counts == 1]
    lines = [[QgsPointXY(*vertices[a, :2]), QgsPointXY(*vertices[b, :2])] for a, b in boundary]
    return boundary, QgsGeometry.fromMultiPolylineXY(lines)


def test_levels_are_written_tabulated_and_loaded_in_order(provider, krovak_ply, tmp_path):
    from qgis.core import (
        QgsCoordinateReferenceSystem,
        QgsMeshLayer,
        QgsProcessingContext,
        QgsProcessingFeedback,
        QgsProject,
        QgsVectorLayer,
    )

    path, vertices, faces = krovak_ply
    context = QgsProcessingContext()
    context.setProject(QgsProject.instance())
    result = run(
        {
            "INPUT": path,
            "LEVELS": "0.2, 0.2",
            "OUTPUT_FOLDER": str(tmp_path / "levels"),
            "TABLE": str(tmp_path / "levels.csv"),
        },
        context=context,
    )
    direct = direct_pymeshlab(
        tmp_path,
        vertices,
        faces,
        [{"targetperc": 0.2}] * 2,
        **DEFAULT_QECD,
    )
    counts = [(len(v), len(f)) for v, f in direct]

    files = result["LEVEL_FILES"]
    assert [os.path.basename(f) for f in files] == [
        f"terrain_level{k}_{n}faces.ply" for k, (_, n) in enumerate(counts, 1)
    ]
    assert result["LAST_LEVEL"] == files[-1]
    assert (result["LEVEL_COUNT"], result["LAST_VERTICES"], result["LAST_FACES"]) == (2, *counts[-1])
    assert sorted(os.listdir(tmp_path / "levels")) == sorted(os.path.basename(f) for f in files)
    for level_path, (n_vertices, n_faces) in zip(files, counts):
        level_vertices, level_faces = read_mesh(level_path)
        assert (len(level_vertices), len(level_faces)) == (n_vertices, n_faces)
        assert level_vertices[:, 1].max() < -1.1e6  # back on the national grid
        assert QgsCoordinateReferenceSystem.fromWkt(read_ply_crs(level_path)).authid() == KROVAK
        layer = QgsMeshLayer(level_path, "level", "mdal")
        assert layer.isValid() and layer.dataProvider().faceCount() == n_faces

    table = QgsVectorLayer(result["TABLE"])
    assert [f.name() for f in table.fields()] == [
        "level",
        "step",
        "decimation",
        "vertices",
        "faces",
        "removed_faces",
        "folded_faces",
        "boundary_edges",
        "outline_deviation",
    ]
    rows = [[int(a), b, c or "", *map(int, rest[:-1]), float(rest[-1])] for a, b, c, *rest in table_rows(table)]
    # the outline columns against GEOS's densified Hausdorff distance of the boundary edges
    outlines = [geos_outline(v, f) for v, f in [(vertices, faces)] + direct]
    assert [row[7] for row in rows] == [len(edges) for edges, _ in outlines]
    assert rows[0][8] == 0.0
    for row, (_, geometry) in zip(rows[1:], outlines[1:]):
        assert row[8] == pytest.approx(outlines[0][1].hausdorffDistanceDensify(geometry, 0.02), abs=0.05)
    # the krovak terrain's levels hold no flap, and nothing folds on the original
    assert [row[:5] for row in rows] == [
        [0, "original", "", len(vertices), len(faces)],
        [1, "0.2", "MeshLab QECD", *counts[0]],
        [2, "0.2", "MeshLab QECD", *counts[1]],
    ]
    assert rows[0][5:7] == [0, 0]
    facing_down = [int((np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])[:, 2] < 0).sum()) for v, f in direct]
    assert [row[6] for row in rows[1:]] == facing_down

    loads = context.layersToLoadOnCompletion()
    assert list(sorted(loads, key=lambda p: -loads[p].layerSortKey)) == files
    assert [loads[f].name for f in files] == [f"Level {k} ({n:,} faces)" for k, (_, n) in enumerate(counts, 1)]
    loaded = QgsMeshLayer(files[0], "level 1", "mdal")
    loads[files[0]].postProcessor().postProcessLayer(loaded, context, QgsProcessingFeedback())
    assert loaded.crs().authid() == KROVAK


def test_cancel_kills_the_child_and_leaves_no_output(provider, tmp_path):
    from qgis.core import QgsProcessingException, QgsProcessingFeedback

    vertices, faces = hundred_k_mesh()
    path = write_mesh(tmp_path / "big.ply", vertices, faces, UTM32)
    feedback = QgsProcessingFeedback()
    killed = []

    def cancel_once_the_worker_decimates(percent):
        # the decimation step spans 33-67 %; above its start, the worker has handed the mesh to MeshLab
        if not killed and 100 / 3 + 0.1 < percent < 200 / 3 and worker_children():
            killed.extend(worker_children())
            feedback.cancel()

    feedback.progressChanged.connect(cancel_once_the_worker_decimates)
    out = tmp_path / "out"
    with pytest.raises(QgsProcessingException, match="^Canceled"):
        run(
            {"INPUT": path, "LEVELS": "0.2", "OUTPUT_FOLDER": str(out / "levels"), "TABLE": str(out / "table.csv")},
            feedback=feedback,
        )
    assert killed, "the worker never started"
    assert not any(os.path.exists(f"/proc/{pid}") for pid in killed)
    assert worker_children() == []
    assert not out.exists()


def test_a_child_crash_becomes_a_clean_error(provider, krovak_ply, tmp_path, interpreter_setting):
    from qgis.core import QgsProcessingException

    interpreter_setting(fake_python(str(tmp_path), "crashing-python", CRASHING_JOB))
    with pytest.raises(QgsProcessingException, match=r"(?s)SIGABRT.*simulated crash inside pymeshlab"):
        run(
            {
                "INPUT": krovak_ply[0],
                "LEVELS": "0.2",
                "OUTPUT_FOLDER": str(tmp_path / "levels"),
                "TABLE": "TEMPORARY_OUTPUT",
            }
        )
    assert not (tmp_path / "levels").exists()


def test_missing_pymeshlab_makes_can_execute_say_how_to_install_it(provider, tmp_path, interpreter_setting):
    from qgis.core import QgsApplication

    algorithm = QgsApplication.processingRegistry().createAlgorithmById("tinedges:decimatemesh")
    assert algorithm.canExecute() == (True, "")
    hiding = fake_python(str(tmp_path), "python-without-pymeshlab", NO_PYMESHLAB, check_too=True)
    interpreter_setting(hiding)
    ok, message = algorithm.canExecute()
    assert not ok
    assert f'"{hiding}" -m pip install --no-deps --target' in message and "pymeshlab==" in message


def test_a_corrupt_input_gives_a_clear_message(provider, tmp_path):
    from qgis.core import QgsProcessingException

    broken = tmp_path / "broken.ply"
    broken.write_bytes(b"ply\nformat binary_little_endian 1.0\nelement vertex 10\n" + os.urandom(64))
    with pytest.raises(QgsProcessingException, match="broken.ply is corrupt: its header has no end_header"):
        run(
            {
                "INPUT": str(broken),
                "LEVELS": "0.2",
                "OUTPUT_FOLDER": str(tmp_path / "levels"),
                "TABLE": "TEMPORARY_OUTPUT",
            }
        )
    assert not (tmp_path / "levels").exists()


def test_a_bad_level_sequence_is_refused_before_running(provider, krovak_ply, tmp_path):
    from qgis.core import QgsProcessingException

    with pytest.raises(QgsProcessingException, match=r"Level 2 \('abc'\) is not a number"):
        run(
            {
                "INPUT": krovak_ply[0],
                "LEVELS": "0.2, abc",
                "OUTPUT_FOLDER": str(tmp_path / "levels"),
                "TABLE": "TEMPORARY_OUTPUT",
            }
        )


def test_qgis_process_runs_headless(krovak_ply, tmp_path):
    folder, table = tmp_path / "levels", tmp_path / "table.csv"
    code, results, stderr = run_qgis_process(
        "tinedges:decimatemesh",
        {"INPUT": krovak_ply[0], "LEVELS": "4000, 0.5", "OUTPUT_FOLDER": str(folder), "TABLE": str(table)},
    )
    assert code == 0, stderr
    assert results["LEVEL_COUNT"] == 2 and 0.99 * 2000 <= results["LAST_FACES"] <= 2000
    assert [os.path.dirname(p) for p in results["LEVEL_FILES"]] == [str(folder)] * 2
    assert all(os.path.isfile(p) for p in results["LEVEL_FILES"])
    assert (
        table.read_text().splitlines()[0].replace('"', "")
        == "level,step,decimation,vertices,faces,removed_faces,folded_faces,boundary_edges,outline_deviation"
    )


@pytest.mark.realdata
def test_quarry_levels_chain_into_detect_edges_in_a_model(provider, tmp_path):
    from qgis.core import (
        QgsProcessingContext,
        QgsProcessingFeedback,
        QgsProcessingModelAlgorithm,
        QgsProcessingModelChildAlgorithm,
        QgsProcessingModelChildParameterSource,
        QgsProcessingModelOutput,
        QgsProject,
        QgsVectorLayer,
    )

    vertices, faces = scipy_tin(shared_sample("isprs_samp53_quarry_utm32.laz"))
    path = write_mesh(tmp_path / "quarry.ply", vertices, faces, UTM32)

    model = QgsProcessingModelAlgorithm("decimate_then_detect", "tests")
    decimate = QgsProcessingModelChildAlgorithm("tinedges:decimatemesh")
    decimate.setChildId("decimate")
    decimate.addParameterSources("INPUT", [QgsProcessingModelChildParameterSource.fromStaticValue(path)])
    decimate.addParameterSources("LEVELS", [QgsProcessingModelChildParameterSource.fromStaticValue("0.2, 0.2")])
    model.addChildAlgorithm(decimate)
    detect = QgsProcessingModelChildAlgorithm("tinedges:detectedges")
    detect.setChildId("detect")
    detect.addParameterSources(
        "INPUT", [QgsProcessingModelChildParameterSource.fromChildOutput("decimate", "LAST_LEVEL")]
    )
    detect.addParameterSources("THRESHOLD", [QgsProcessingModelChildParameterSource.fromStaticValue(35.0)])
    # the level as it is, every interior edge counted below (the hull peel would take the scipy TIN's slivers)
    detect.addParameterSources("PEEL_HULL", [QgsProcessingModelChildParameterSource.fromStaticValue(False)])
    edges = QgsProcessingModelOutput("edges")
    edges.setChildId("detect")
    edges.setChildOutputName("EDGES")
    detect.setModelOutputs({"edges": edges})
    model.addChildAlgorithm(detect)
    model.updateDestinationParameters()

    project = QgsProject()  # without a CRS, so the edges take the level's, read from its PLY header
    context = QgsProcessingContext()
    context.setProject(project)
    feedback = QgsProcessingFeedback()
    ok, message = model.checkParameterValues({"detect:edges": str(tmp_path / "edges.gpkg")}, context)
    assert ok, message
    results, ok = model.run({"detect:edges": str(tmp_path / "edges.gpkg")}, context, feedback)
    assert ok, feedback.textLog()
    decimated, detected = results["CHILD_RESULTS"]["decimate"], results["CHILD_RESULTS"]["detect"]
    levels = decimated["LEVEL_FILES"]
    assert len(levels) == 2 and decimated["LAST_LEVEL"] == levels[-1] and os.path.isfile(levels[-1])
    aim = int(int(len(faces) * 0.2) * 0.2)
    assert 0.99 * aim <= decimated["LAST_FACES"] <= aim
    _, level_faces, _ = read_clean_mesh(levels[-1])  # as detectedges reads it
    edges = np.sort(np.concatenate([level_faces[:, [0, 1]], level_faces[:, [1, 2]], level_faces[:, [2, 0]]]), axis=1)
    assert detected["INTERIOR_EDGES"] == (np.unique(edges, axis=0, return_counts=True)[1] == 2).sum()
    layer = QgsVectorLayer(detected["EDGES"])
    assert layer.featureCount() == detected["SELECTED_EDGES"] > 0
    assert layer.crs().authid() == UTM32
