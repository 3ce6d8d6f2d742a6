"""tinedges:detectedges through processing.run and qgis_process."""

import os

import numpy as np
import pytest

import synthetic
from tests.helpers import run_qgis_process
from tin_edge_detection.core.cleaning import clean_mesh
from tin_edge_detection.core.dihedral import dihedral_angles
from tin_edge_detection.core.mesh_io import write_ply

UTM32 = "EPSG:32632"


@pytest.fixture(scope="module")
def terrain_ply(tmp_path_factory):
    """The demo terrain on UTM 32N coordinates, with its CRS in the PLY header."""
    vertices, faces = synthetic.terrace_quarry_terrain(size=200.0, spacing=2.0)
    vertices = vertices + [450000.0, 5400000.0, 0.0]
    path = str(tmp_path_factory.mktemp("mesh") / "terrain.ply")
    from qgis.core import QgsCoordinateReferenceSystem

    write_ply(path, vertices, faces, QgsCoordinateReferenceSystem(UTM32).toWkt())
    return path, vertices, faces


def core_counts(vertices, faces, threshold, kind="all"):
    table = dihedral_angles(*clean_mesh(vertices, faces)[:2])
    return table.interior_edges, int(table.select(threshold, kind).sum())


def run(params):
    import processing

    return processing.run("tinedges:detectedges", params)


@pytest.mark.parametrize("kind_index, kind", [(0, "all"), (1, "convex"), (2, "concave")])
def test_counts_equal_core(provider, terrain_ply, tmp_path, kind_index, kind):
    from qgis.core import QgsVectorLayer

    path, vertices, faces = terrain_ply
    result = run(
        {
            "INPUT": path,
            "THRESHOLD": 30.0,
            "LOW_THRESHOLD": 0.0,
            "EDGE_TYPE": kind_index,
            "EDGES": str(tmp_path / "e.gpkg"),
        }
    )
    interior, selected = core_counts(vertices, faces, 30.0, kind)
    assert result["INTERIOR_EDGES"] == interior
    assert result["SELECTED_EDGES"] == selected > 0
    assert result["SELECTED_PERCENT"] == pytest.approx(100.0 * selected / interior)
    layer = QgsVectorLayer(result["EDGES"])
    assert layer.featureCount() == selected
    assert layer.crs().authid() == UTM32
    assert [f.name() for f in layer.fields()][1:] == ["angle_deg", "convexity", "face_a", "face_b", "length_3d"]
    angles = np.array([f["angle_deg"] for f in layer.getFeatures()])
    assert angles.min() > 30.0
    if kind != "all":
        assert {f["convexity"] for f in layer.getFeatures()} == {kind}


def test_outputs_are_3d_and_match_the_mesh(provider, terrain_ply, tmp_path):
    from qgis.core import Qgis, QgsVectorLayer

    path, vertices, _ = terrain_ply
    result = run(
        {
            "INPUT": path,
            "THRESHOLD": 40.0,
            "LOW_THRESHOLD": 0.0,
            "EDGES": str(tmp_path / "e.gpkg"),
            "FACES": str(tmp_path / "f.gpkg"),
            "OUTPUT_OBJ": str(tmp_path / "faces.obj"),
            "OUTPUT_DXF": str(tmp_path / "edges.dxf"),
        }
    )
    edges = QgsVectorLayer(result["EDGES"])
    assert edges.wkbType() == Qgis.WkbType.LineStringZ
    feature = next(edges.getFeatures())
    points = np.array([[p.x(), p.y(), p.z()] for p in feature.geometry().vertices()])
    assert np.abs(vertices[:, None, :] - points[None]).sum(axis=2).min(axis=0).max() < 1e-6
    assert np.linalg.norm(points[1] - points[0]) == pytest.approx(feature["length_3d"], abs=1e-4)

    faces = QgsVectorLayer(result["FACES"])
    assert faces.wkbType() == Qgis.WkbType.PolygonZ
    ids = {f["face_a"] for f in edges.getFeatures()} | {f["face_b"] for f in edges.getFeatures()}
    assert faces.featureCount() == len(ids)
    assert min(f["max_angle"] for f in faces.getFeatures()) > 40.0

    obj_faces = sum(1 for line in open(result["OUTPUT_OBJ"]) if line.startswith("f "))
    assert obj_faces == faces.featureCount()
    dxf = QgsVectorLayer(result["OUTPUT_DXF"])
    assert dxf.featureCount() == edges.featureCount()
    assert not [n for n in os.listdir(tmp_path) if n.startswith(".")]


def test_breaklines_merge_segments(provider, terrain_ply, tmp_path):
    from qgis.core import QgsVectorLayer

    path, _, _ = terrain_ply
    segments = run({"INPUT": path, "THRESHOLD": 30.0, "EDGES": str(tmp_path / "s.gpkg")})
    lines = run({"INPUT": path, "THRESHOLD": 30.0, "MERGE_LINES": True, "EDGES": str(tmp_path / "l.gpkg")})
    layer = QgsVectorLayer(lines["EDGES"])
    total_segments = sum(f["segments"] for f in layer.getFeatures())
    assert total_segments == segments["SELECTED_EDGES"]
    assert layer.featureCount() < total_segments / 2
    long_only = run(
        {
            "INPUT": path,
            "THRESHOLD": 30.0,
            "MERGE_LINES": True,
            "MIN_LINE_LENGTH": 50.0,
            "EDGES": str(tmp_path / "long.gpkg"),
        }
    )
    kept = QgsVectorLayer(long_only["EDGES"])
    assert 0 < kept.featureCount() < layer.featureCount()
    assert min(f["length_3d"] for f in kept.getFeatures()) >= 50.0


def test_results_go_to_the_project_crs(provider, terrain_ply, tmp_path):
    from qgis.core import QgsCoordinateReferenceSystem, QgsProject, QgsVectorLayer

    path, vertices, _ = terrain_ply
    project = QgsProject.instance()
    project.setCrs(QgsCoordinateReferenceSystem("EPSG:3035"))  # projected: a geographic one keeps the mesh's
    try:
        result = run({"INPUT": path, "THRESHOLD": 30.0, "EDGES": str(tmp_path / "laea.gpkg")})
    finally:
        project.setCrs(QgsCoordinateReferenceSystem())
    layer = QgsVectorLayer(result["EDGES"])
    assert layer.crs().authid() == "EPSG:3035"
    box = layer.extent()  # 8.3° E 48.8° N in the European equal-area grid
    assert 4.0e6 < box.xMinimum() < box.xMaximum() < 4.3e6 and 2.7e6 < box.yMinimum() < box.yMaximum() < 2.9e6
    z = [p.z() for f in layer.getFeatures() for p in f.geometry().vertices()]
    assert vertices[:, 2].min() - 1e-6 <= min(z) <= max(z) <= vertices[:, 2].max() + 1e-6


def test_layer_input_and_crs_override(provider, terrain_ply, tmp_path):
    from qgis.core import QgsMeshLayer, QgsProject, QgsVectorLayer

    path, _, _ = terrain_ply
    mesh = QgsMeshLayer(path, "terrain", "mdal")
    assert mesh.isValid()
    QgsProject.instance().addMapLayer(mesh)
    try:
        result = run(
            {"INPUT": mesh.id(), "THRESHOLD": 30.0, "MESH_CRS": "EPSG:25832", "EDGES": str(tmp_path / "o.gpkg")}
        )
    finally:
        QgsProject.instance().removeMapLayer(mesh.id())
    assert QgsVectorLayer(result["EDGES"]).crs().authid() == "EPSG:25832"


@pytest.mark.parametrize(
    "make_input, message",
    [
        (lambda d: str(d / "missing.ply"), "not found"),
        (lambda d: _write(d / "garbage.ply", b"\x00\xffnot a mesh" * 100), "Cannot read mesh"),
        (
            lambda d: _write(
                d / "points.ply",
                b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                b"property float y\nproperty float z\nend_header\n0 0 0\n",
            ),
            "no faces",
        ),
        (lambda d: _write(d / "mesh.txt", b"hello"), r"Unsupported mesh format: mesh\.txt\. Use PLY, OBJ"),
        (lambda d: "", "No input mesh"),
    ],
)
def test_bad_input_is_a_clear_error_and_leaves_no_output(provider, tmp_path, make_input, message):
    from qgis.core import QgsProcessingException

    output = tmp_path / "edges.gpkg"
    with pytest.raises(QgsProcessingException, match=message):
        run({"INPUT": make_input(tmp_path), "THRESHOLD": 30.0, "EDGES": str(output)})
    assert not output.exists()


def test_threshold_outside_range_is_refused(provider, terrain_ply, tmp_path):
    from qgis.core import QgsProcessingException

    with pytest.raises(QgsProcessingException):
        run({"INPUT": terrain_ply[0], "THRESHOLD": 200.0, "EDGES": str(tmp_path / "e.gpkg")})
    assert not (tmp_path / "e.gpkg").exists()


def test_cancel_leaves_no_output(provider, terrain_ply, tmp_path):
    import processing
    from qgis.core import QgsProcessingException, QgsProcessingFeedback

    feedback = QgsProcessingFeedback()
    feedback.progressChanged.connect(lambda value: feedback.cancel() if value > 50 else None)
    output = tmp_path / "edges.gpkg"
    with pytest.raises(QgsProcessingException, match="^Canceled"):
        processing.run(
            "tinedges:detectedges", {"INPUT": terrain_ply[0], "THRESHOLD": 0.0, "EDGES": str(output)}, feedback=feedback
        )
    assert feedback.isCanceled()
    assert not output.exists()


def _write(path, content):
    path.write_bytes(content)
    return str(path)


def test_qgis_process_writes_a_gpkg_that_reopens(provider, terrain_ply, tmp_path):
    from qgis.core import QgsVectorLayer

    path, vertices, faces = terrain_ply
    output = tmp_path / "edges Rača.gpkg"
    code, results, stderr = run_qgis_process(
        "tinedges:detectedges", {"INPUT": path, "THRESHOLD": 35, "LOW_THRESHOLD": 0, "EDGES": output}
    )
    assert code == 0, stderr
    _, selected = core_counts(vertices, faces, 35.0)
    assert results["SELECTED_EDGES"] == selected
    layer = QgsVectorLayer(str(output))
    assert layer.featureCount() == selected
    assert layer.crs().authid() == UTM32


def test_every_algorithm_dialog_opens(provider, qgis_iface):
    """The toolbox's way in: each algorithm's own dialog, titled with its name, its help beside the parameters."""
    import processing
    from qgis.gui import QgsBrowserGuiModel
    from qgis.PyQt.QtGui import QTextDocumentFragment
    from qgis.PyQt.QtWidgets import QTextBrowser

    browser = QgsBrowserGuiModel()
    qgis_iface.browserModel = lambda: browser
    for algorithm in provider.algorithms():
        dialog = processing.createAlgorithmDialog(algorithm.id())
        assert dialog.algorithm().id() == algorithm.id()
        assert dialog.windowTitle().endswith(algorithm.displayName()), algorithm.id()  # "group - name"
        help_start = QTextDocumentFragment.fromHtml(algorithm.shortHelpString()).toPlainText()[:60]
        assert len(help_start) == 60, algorithm.id()
        assert any(help_start in b.toPlainText() for b in dialog.findChildren(QTextBrowser)), algorithm.id()
        dialog.close()


def test_a_mesh_file_path_is_not_loaded_as_a_layer(provider, terrain_ply):
    """QGIS would parse the whole mesh for a layer that is only asked for its path (2.3 GB at 32M faces)."""
    from qgis.core import QgsProcessingContext

    from tin_edge_detection.algorithms.inputs import resolve_mesh_input

    class NoLayers:
        def parameterAsMeshLayer(self, *args):
            raise AssertionError("a file path was loaded as a mesh layer")

    mesh = resolve_mesh_input(NoLayers(), {"INPUT": terrain_ply[0]}, "INPUT", QgsProcessingContext())
    assert mesh.path == terrain_ply[0]


def test_hysteresis_follows_a_fading_rim_and_leaves_a_weak_bump(provider, tmp_path):
    x, y = np.arange(0.0, 41.0), np.arange(0.0, 21.0)
    xx, yy = np.meshgrid(x, y)
    z = synthetic.step_profile(xx, [(20.0, 22.0, 1.0)]) * (0.2 + yy / 20.0)  # sharp in the north, faint south
    z[10, 5] += 0.2  # a lone bump, its edges up to 16°
    vertices, faces = synthetic.grid_mesh(x, y, z)
    path = str(tmp_path / "rim.ply")
    write_ply(path, vertices, faces, UTM32)
    table = dihedral_angles(vertices, faces)
    rim = np.isin(vertices[table.edge_vertices, 0], [20.0, 22.0]).all(axis=1)
    single = run({"INPUT": path, "THRESHOLD": 20.0, "LOW_THRESHOLD": 0.0, "EDGES": "TEMPORARY_OUTPUT"})
    both = run({"INPUT": path, "THRESHOLD": 20.0, "LOW_THRESHOLD": 10.0, "EDGES": "TEMPORARY_OUTPUT"})
    assert single["SELECTED_EDGES"] == int((table.angle_deg > 20.0).sum())
    assert both["SELECTED_EDGES"] == int((rim & (table.angle_deg > 10.0)).sum()) > single["SELECTED_EDGES"]
    by_default = run({"INPUT": path, "THRESHOLD": 20.0, "EDGES": "TEMPORARY_OUTPUT"})  # low: half the threshold
    assert by_default["SELECTED_EDGES"] == both["SELECTED_EDGES"]
    assert int((table.angle_deg > 10.0).sum()) > both["SELECTED_EDGES"]  # the bump's edges stay out


def test_generalised_breaklines_keep_each_line_and_its_ends(provider, terrain_ply, tmp_path):
    from qgis.core import QgsVectorLayer

    path, _, _ = terrain_ply
    params = {"INPUT": path, "THRESHOLD": 30.0, "MERGE_LINES": True}
    raw = QgsVectorLayer(run({**params, "EDGES": str(tmp_path / "raw.gpkg")})["EDGES"])
    simple = QgsVectorLayer(run({**params, "GENERALISE": True, "EDGES": str(tmp_path / "g.gpkg")})["EDGES"])
    assert simple.featureCount() == raw.featureCount() > 0
    raw_lines = {f["line_id"]: list(f.geometry().vertices()) for f in raw.getFeatures()}
    dropped = 0
    for feature in simple.getFeatures():
        points = list(feature.geometry().vertices())
        before = raw_lines[feature["line_id"]]
        assert [(p.x(), p.y(), p.z()) for p in (points[0], points[-1])] == [
            (p.x(), p.y(), p.z()) for p in (before[0], before[-1])
        ]
        dropped += len(before) - len(points)
    assert dropped > 0


def test_the_hull_peel_removes_a_sliver_fan_from_a_mesh_made_elsewhere(provider, tmp_path):
    """synthetic.sliver_fan in a PLY: the peel leaves 2 of its 20 slivers, and their edges."""
    from tin_edge_detection.core.triangulate import triangulate

    tin = triangulate(synthetic.sliver_fan(), peel_hull_faces=False)
    path = str(tmp_path / "fan.ply")
    write_ply(path, tin.vertices, tin.faces)
    params = {"INPUT": path, "THRESHOLD": 1.0, "MESH_CRS": UTM32}
    kept = run({**params, "PEEL_HULL": False, "EDGES": str(tmp_path / "raw.gpkg")})
    peeled = run({**params, "EDGES": str(tmp_path / "peeled.gpkg")})
    # of the 20 grid edges under the fan and its 19 inner edges, 2 and 1 stay interior
    assert kept["INTERIOR_EDGES"] - peeled["INTERIOR_EDGES"] == 18 + 18
    # the fan is one plane (its apex and the line z = 0.1 x along the grid's edge): only its hinge bends
    assert (kept["SELECTED_EDGES"], peeled["SELECTED_EDGES"]) == (20, 2)


def test_across_a_strip_finds_the_rounded_rim(provider, tmp_path):
    path = str(tmp_path / "rim.ply")
    write_ply(path, *synthetic.rounded_rim())
    params = {"INPUT": path, "THRESHOLD": 25.0, "LOW_THRESHOLD": 0.0, "MESH_CRS": UTM32}
    assert run({**params, "EDGES": str(tmp_path / "edge.gpkg")})["SELECTED_EDGES"] == 0
    assert run({**params, "ACROSS_STRIP": True, "EDGES": str(tmp_path / "strip.gpkg")})["SELECTED_EDGES"] == 20
