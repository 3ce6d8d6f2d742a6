"""The input parameters as a desktop user meets them: required, preselected, pickable files, sane CRS."""

import pytest

from tests.corpus import small_terrain
from tin_edge_detection.core.mesh_io import write_obj, write_ply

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


def project_context(crs):
    """A processing context whose project has the CRS `crs` (None: no CRS)."""
    from qgis.core import QgsCoordinateReferenceSystem, QgsProcessingContext, QgsProject

    project = QgsProject()
    project.setCrs(QgsCoordinateReferenceSystem(crs) if crs else QgsCoordinateReferenceSystem())
    context = QgsProcessingContext()
    context.setProject(project)
    context.keep = project  # the context holds a bare pointer to it
    return context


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
    result = processing.run("tinedges:detectedges", {"INPUT": path, "EDGES": str(tmp_path / "edges.gpkg")})
    assert result["INTERIOR_EDGES"] == 341


@pytest.mark.parametrize("project_crs", ["EPSG:4326", None])
def test_results_keep_the_mesh_crs_when_the_project_is_geographic_or_unset(provider, tmp_path, project_crs):
    import processing
    from qgis.core import QgsProcessingFeedback, QgsVectorLayer

    path = utm_terrain(str(tmp_path / "terrain.ply"))
    context = project_context(project_crs)
    messages = []

    class Recorder(QgsProcessingFeedback):
        def pushInfo(self, text):  # noqa: N802 (QGIS API name)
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


def test_a_mesh_without_crs_is_not_labelled_with_a_geographic_project_crs(provider, tmp_path):
    import processing
    from qgis.core import QgsVectorLayer

    path = str(tmp_path / "terrain.obj")
    write_obj(path, *small_terrain())
    result = processing.run(
        "tinedges:detectedges", {"INPUT": path, "EDGES": str(tmp_path / "e.gpkg")}, context=project_context("EPSG:4326")
    )
    # a GeoPackage reads "no CRS" back as an undefined one (GDAL 3.6) or as none (GDAL 3.13), never EPSG:4326
    crs = QgsVectorLayer(result["EDGES"]).crs()
    assert crs.authid() == "" and (not crs.isValid() or "Undefined" in crs.description())
