"""The input parameters as a desktop user meets them: required, preselected, pickable files, sane CRS."""

import numpy as np
import pytest

from tests.corpus import small_terrain
from tests.helpers import project_context
from tin_edge_detection.core.mesh_io import read_ply_crs, write_obj, write_ply

REQUIRED_MESH_INPUTS = [
    ("tinedges:detectedges", "INPUT"),
    ("tinedges:decimatemesh", "INPUT"),
    ("tinedges:anglehistogram", "INPUT"),
]
POINT_CLOUD_INPUTS = [("tinedges:triangulateground", "INPUT"), ("tinedges:edgehierarchy", "POINT_CLOUD")]


def utm_terrain(path):
    vertices, faces = small_terrain()
    write_ply(path, vertices + [450000.0, 5400000.0, 200.0], faces, "EPSG:32632")
    return path


def definition(algorithm, name):
    from qgis.core import QgsApplication

    return QgsApplication.processingRegistry().algorithmById(algorithm).parameterDefinition(name)


@pytest.mark.parametrize("algorithm, name", REQUIRED_MESH_INPUTS)
def test_mesh_inputs_are_required_and_take_the_files_core_reads(provider, tmp_path, algorithm, name):
    from qgis.core import Qgis, QgsProcessingContext

    parameter = definition(algorithm, name)
    assert not parameter.flags() & Qgis.ProcessingParameterFlag.Optional
    assert "[optional]" not in parameter.toolTip()
    context = QgsProcessingContext()
    for copy in (parameter, parameter.clone()):  # the dialog's widgets work on clones
        assert not copy.flags() & Qgis.ProcessingParameterFlag.Optional
        assert copy.checkValueIsAcceptable(str(tmp_path / "terrain.obj"), context)
        assert copy.checkValueIsAcceptable(str(tmp_path / "terrain.STL"), context)
        assert not copy.checkValueIsAcceptable(str(tmp_path / "survey.laz"), context)
        assert not copy.checkValueIsAcceptable(None, context)
        assert copy.createFileFilter().startswith("TIN meshes (*.ply *.obj *.stl *.off)")
        assert copy.help() == parameter.help() != ""


@pytest.mark.parametrize("algorithm, name", POINT_CLOUD_INPUTS)
def test_las_and_laz_files_are_pickable_without_the_pdal_provider(provider, algorithm, name):
    parameter = definition(algorithm, name)
    for copy in (parameter, parameter.clone()):
        assert copy.createFileFilter().startswith("LAS, LAZ and COPC point clouds (*.las *.laz *.copc.laz)")
        assert copy.checkValueIsAcceptable("/data/survey.LAZ")
        assert copy.checkValueIsAcceptable("/data/survey.copc.laz")


def test_a_mesh_layer_in_the_project_is_preselected(provider, tmp_path):
    from qgis.core import QgsMeshLayer, QgsProcessingContext, QgsProject
    from qgis.gui import QgsGui, QgsProcessingGui

    path = str(tmp_path / "terrain.ply")
    write_ply(path, *small_terrain(), "EPSG:32632")
    layer = QgsMeshLayer(path, "terrain", "mdal")
    assert layer.isValid()
    QgsProject.instance().addMapLayer(layer)
    try:
        wrapper = QgsGui.processingGuiRegistry().createParameterWidgetWrapper(
            definition("tinedges:detectedges", "INPUT"), QgsProcessingGui.WidgetType.Standard
        )
        widget = wrapper.createWrappedWidget(QgsProcessingContext())
        assert widget is not None
        assert wrapper.parameterValue() == layer.id()
    finally:
        QgsProject.instance().removeMapLayer(layer.id())


def test_an_obj_file_runs_through_the_required_input(provider, tmp_path):
    import processing

    path = str(tmp_path / "terrain.obj")
    write_obj(path, *small_terrain())
    result = processing.run(
        "tinedges:detectedges", {"INPUT": path, "MESH_CRS": "EPSG:32632", "EDGES": str(tmp_path / "edges.gpkg")}
    )
    assert result["INTERIOR_EDGES"] == 341


@pytest.mark.parametrize("project_crs", ["EPSG:4326", None])
def test_results_keep_the_mesh_crs_when_the_project_is_geographic_or_unset(provider, tmp_path, project_crs):
    import processing
    from qgis.core import QgsProcessingFeedback, QgsVectorLayer

    path = utm_terrain(str(tmp_path / "terrain.ply"))
    context = project_context(project_crs)
    messages = []

    class Recorder(QgsProcessingFeedback):
        def pushInfo(self, text):
            messages.append(text)

    for algorithm, extra in (
        ("tinedges:detectedges", {}),
        (
            "tinedges:edgehierarchy",
            {"LEVELS": "0.5", "LEVELS_FOLDER": str(tmp_path / "lv"), "SUMMARY": "TEMPORARY_OUTPUT"},
        ),
    ):
        edges = str(tmp_path / f"{algorithm.split(':')[1]}.gpkg")
        processing.run(algorithm, {"INPUT": path, "EDGES": edges, **extra}, context=context, feedback=Recorder())
        layer = QgsVectorLayer(edges)
        assert layer.crs().authid() == "EPSG:32632"
        assert layer.extent().xMinimum() >= 450000.0  # metres, not degrees
    said = "geographic (EPSG:4326), in degrees" if project_crs else "not set"
    assert sum(f"The results are in the mesh's CRS, EPSG:32632: the project's is {said}." == m for m in messages) == 2


def test_a_projected_project_crs_still_receives_the_results(provider, tmp_path):
    import processing
    from qgis.core import QgsVectorLayer

    path = utm_terrain(str(tmp_path / "terrain.ply"))
    result = processing.run(
        "tinedges:detectedges",
        {"INPUT": path, "EDGES": str(tmp_path / "e.gpkg")},
        context=project_context("EPSG:25832"),
    )
    assert QgsVectorLayer(result["EDGES"]).crs().authid() == "EPSG:25832"


NO_CRS = "The data has no CRS and the project's is not projected: give the data's CRS in '{}'"


@pytest.mark.parametrize("project_crs", ["EPSG:4326", None])
def test_a_mesh_without_crs_stops_in_one_sentence_where_the_project_has_no_projected_crs(
    provider, tmp_path, project_crs
):
    """Not a GeoPackage in srs_id 0, its undefined geographic SRS: metres would be measured as degrees."""
    import processing
    from qgis.core import QgsProcessingException

    path = str(tmp_path / "terrain.obj")
    write_obj(path, *small_terrain())
    edges = tmp_path / "e.gpkg"
    with pytest.raises(QgsProcessingException, match=NO_CRS.format("Mesh CRS \\(override\\)")):
        processing.run(
            "tinedges:detectedges", {"INPUT": path, "EDGES": str(edges)}, context=project_context(project_crs)
        )
    assert not edges.exists()


def test_a_mesh_without_crs_takes_the_given_crs_else_the_projected_project_crs_and_says_so(provider, tmp_path):
    import processing
    from qgis.core import QgsProcessingFeedback, QgsVectorLayer

    path = str(tmp_path / "terrain.obj")
    write_obj(path, *small_terrain())
    messages = []

    class Recorder(QgsProcessingFeedback):
        def pushInfo(self, text):
            messages.append(text)

    given = processing.run(
        "tinedges:detectedges",
        {"INPUT": path, "MESH_CRS": "EPSG:32632", "EDGES": str(tmp_path / "given.gpkg")},
        context=project_context("EPSG:4326"),
    )
    assert QgsVectorLayer(given["EDGES"]).crs().authid() == "EPSG:32632"
    project = processing.run(
        "tinedges:detectedges",
        {"INPUT": path, "EDGES": str(tmp_path / "project.gpkg")},
        context=project_context("EPSG:2154"),
        feedback=Recorder(),
    )
    assert QgsVectorLayer(project["EDGES"]).crs().authid() == "EPSG:2154"
    assert "The data has no CRS: the project's, EPSG:2154, is used." in messages


def test_a_las_without_crs_is_triangulated_in_the_given_crs_or_stops(provider, tmp_path):
    """triangulateground has a CRS parameter for points that carry none."""
    import processing
    from qgis.core import QgsCoordinateReferenceSystem, QgsProcessingException

    from synthetic import terrace_quarry_terrain, write_las

    las = str(tmp_path / "no_crs.las")
    xyz = terrace_quarry_terrain(size=60.0)[0]
    write_las(las, xyz, np.full(len(xyz), 2))
    tin = tmp_path / "tin.ply"
    with pytest.raises(QgsProcessingException, match=NO_CRS.format("CRS of the points \\(override\\)")):
        processing.run("tinedges:triangulateground", {"INPUT": las, "OUTPUT": str(tin)}, context=project_context(None))
    assert not tin.exists()
    processing.run(
        "tinedges:triangulateground",
        {"INPUT": las, "CRS": "EPSG:32632", "OUTPUT": str(tin)},
        context=project_context("EPSG:4326"),
    )
    stored = QgsCoordinateReferenceSystem.fromWkt(read_ply_crs(str(tin)))
    assert stored.authid() == "EPSG:32632"


@pytest.mark.parametrize(
    "algorithm, name",
    [
        ("tinedges:triangulateground", "CRS"),
        ("tinedges:detectedges", "MESH_CRS"),
        ("tinedges:anglehistogram", "MESH_CRS"),
        ("tinedges:decimatemesh", "MESH_CRS"),
        ("tinedges:tiledworkflow", "CRS"),
    ],
)
def test_every_algorithm_that_takes_points_or_a_mesh_has_a_crs_parameter(provider, algorithm, name):
    assert definition(algorithm, name).type() == "crs"
