"""tinedges:triangulateground through processing.run, the modeler and qgis_process."""

import os

import numpy as np
import pytest

from synthetic import write_las, write_synthetic_las
from tests.helpers import SJTSK, run_qgis_process, shared_sample
from tin_edge_detection.core.mesh_io import read_mesh, read_ply_crs
from tin_edge_detection.core.pointcloud import read_class_points
from tin_edge_detection.core.triangulate import triangulate


@pytest.fixture(scope="module")
def survey(tmp_path_factory):
    """The terrace-and-quarry survey in S-JTSK (EPSG:5514), ground plus vegetation."""
    path = str(tmp_path_factory.mktemp("las") / "survey.laz")
    ground, vegetation = write_synthetic_las(path, size=120.0, spacing=2.0, origin=SJTSK, epsg=5514)
    return path, ground, vegetation


def run(params, **kwargs):
    import processing

    return processing.run("tinedges:triangulateground", params, **kwargs)


def mesh_layer(path):
    from qgis.core import QgsMeshLayer

    layer = QgsMeshLayer(path, "tin", "mdal")
    assert layer.isValid(), path
    return layer


def crs_authid(wkt):
    from qgis.core import QgsCoordinateReferenceSystem

    return QgsCoordinateReferenceSystem.fromWkt(wkt).authid()


def test_point_cloud_file_to_ply_mesh(provider, survey, tmp_path):
    path, ground, vegetation = survey
    output = str(tmp_path / "tin.ply")
    result = run({"INPUT": path, "OUTPUT": output})
    tin = triangulate(ground)
    assert result["OUTPUT"] == output
    assert result["POINTS_READ"] == len(ground) + len(vegetation)
    assert result["POINTS_KEPT"] == len(ground)
    assert result["VERTICES"] == len(tin.vertices) == len(ground)
    assert result["FACES"] == len(tin.faces)
    assert result["DUPLICATES_MERGED"] == result["LONG_FACES_REMOVED"] == 0
    layer = mesh_layer(output)
    assert layer.dataProvider().vertexCount() == result["VERTICES"]
    assert layer.dataProvider().faceCount() == result["FACES"]
    vertices, _faces = read_mesh(output)
    assert np.array_equal(np.unique(vertices, axis=0), np.unique(ground, axis=0))
    assert not [n for n in os.listdir(tmp_path) if n.startswith(".")]


def test_many_points_are_triangulated_on_two_cores(provider, survey, tmp_path, monkeypatch):
    from qgis.core import QgsProcessingFeedback

    from tin_edge_detection.algorithms import triangulate_ground
    from tin_edge_detection.core import triangulate as triangulate_module

    messages = []

    class Recorder(QgsProcessingFeedback):
        def pushInfo(self, text):
            messages.append(text)

    path, _ground, _ = survey
    outputs = {}
    for threshold in (0, 10**9):  # split, then one process
        monkeypatch.setattr(triangulate_module, "SPLIT_MIN_POINTS", threshold)
        monkeypatch.setattr(triangulate_ground, "SPLIT_MIN_POINTS", threshold)
        outputs[threshold] = read_mesh(
            run({"INPUT": path, "OUTPUT": str(tmp_path / f"tin{threshold}.ply")}, feedback=Recorder())["OUTPUT"]
        )
        assert (str(triangulate_module.TWO_CORES) in messages) == (threshold == 0)
        messages.clear()
    (split_vertices, split_faces), (one_vertices, one_faces) = outputs[0], outputs[10**9]
    assert len(split_faces) == len(one_faces)

    def corners(vertices, faces):
        return {tuple(sorted(map(tuple, face))) for face in vertices[faces][:, :, :2].tolist()}

    assert corners(split_vertices, split_faces) == corners(one_vertices, one_faces)


def test_crs_reaches_the_loaded_mesh_layer_and_the_ply(provider, survey, tmp_path):
    import processing
    from qgis.core import QgsMapLayerType, QgsProject

    output = str(tmp_path / "loaded.ply")
    result = processing.runAndLoadResults("tinedges:triangulateground", {"INPUT": survey[0], "OUTPUT": output})
    try:
        loaded = [layer for layer in QgsProject.instance().mapLayers().values() if layer.source() == result["OUTPUT"]]
        assert len(loaded) == 1
        assert loaded[0].type() == QgsMapLayerType.MeshLayer and loaded[0].providerType() == "mdal"
        assert loaded[0].crs().authid() == "EPSG:5514"
    finally:
        QgsProject.instance().removeAllMapLayers()
    assert crs_authid(read_ply_crs(output)) == "EPSG:5514"


def test_options_reach_the_core(provider, tmp_path):
    rng = np.random.default_rng(3)
    xx, yy = np.meshgrid(np.arange(20.0), np.arange(15.0))
    xyz = np.column_stack([xx.ravel() + SJTSK[0], yy.ravel() + SJTSK[1], rng.normal(200.0, 1.0, xx.size)])
    xyz[:, :2] += rng.uniform(-0.3, 0.3, (len(xyz), 2))
    xyz = np.round(np.vstack([xyz, xyz[:25] + [0.0, 0.0, 5.0], [[SJTSK[0] + 60.0, SJTSK[1] + 7.0, 200.0]]]), 2)
    classes = np.r_[np.full(len(xyz) - 5, 2), np.full(5, 9)]  # 5 water points, left out
    path = str(tmp_path / "options.las")
    write_las(path, xyz, classes, epsg=5514)
    ground = xyz[classes == 2]
    for index, rule in enumerate(("lowest", "highest", "first")):
        tin = triangulate(ground, duplicates=rule, max_edge_length=3.0)
        result = run(
            {"INPUT": path, "DUPLICATES": index, "MAX_EDGE_LENGTH": 3.0, "OUTPUT": str(tmp_path / f"{rule}.ply")}
        )
        assert result["POINTS_KEPT"] == len(ground)
        assert result["DUPLICATES_MERGED"] == tin.merged_duplicates > 0
        assert result["LONG_FACES_REMOVED"] == tin.long_faces_removed > 0
        assert result["FACES"] == len(tin.faces)
        vertices, faces = read_mesh(result["OUTPUT"])
        assert np.array_equal(vertices, tin.vertices) and np.array_equal(faces, tin.faces)
    both = run({"INPUT": path, "CLASSES": [2, 9], "OUTPUT": str(tmp_path / "both.ply")})
    assert both["POINTS_KEPT"] == len(xyz)


def test_extent_clips_in_the_input_crs(provider, survey, tmp_path):
    path, ground, _ = survey
    x0, y0 = SJTSK[0] + 10.0, SJTSK[1] + 20.0
    box = f"{x0},{x0 + 50},{y0},{y0 + 40} [EPSG:5514]"
    result = run({"INPUT": path, "EXTENT": box, "OUTPUT": str(tmp_path / "c.ply")})
    inside = (ground[:, 0] >= x0) & (ground[:, 0] <= x0 + 50) & (ground[:, 1] >= y0) & (ground[:, 1] <= y0 + 40)
    assert result["POINTS_KEPT"] == inside.sum() > 200
    assert result["FACES"] == len(triangulate(ground[inside]).faces)


def _point_layer(xyz, with_z=True, crs="EPSG:5514"):
    from qgis.core import QgsFeature, QgsField, QgsGeometry, QgsPoint, QgsVectorLayer
    from qgis.PyQt.QtCore import QMetaType

    layer = QgsVectorLayer(f"{'PointZ' if with_z else 'Point'}?crs={crs}", "points", "memory")
    layer.dataProvider().addAttributes([QgsField("height", QMetaType.Type.Double)])
    layer.updateFields()
    features = []
    for x, y, z in xyz:
        feature = QgsFeature(layer.fields())
        feature.setGeometry(QgsGeometry(QgsPoint(x, y, z) if with_z else QgsPoint(x, y)))
        feature.setAttributes([None if np.isnan(z) else float(z)])
        features.append(feature)
    layer.dataProvider().addFeatures(features)
    return layer


def test_vector_points_with_z_geometry_or_field(provider, survey, tmp_path):
    ground = survey[1][:400]
    tin = triangulate(ground)
    with_z = run({"POINTS": _point_layer(ground), "OUTPUT": str(tmp_path / "z.ply")})
    assert with_z["POINTS_READ"] == with_z["POINTS_KEPT"] == with_z["VERTICES"] == 400
    assert with_z["FACES"] == len(tin.faces)
    assert np.array_equal(read_mesh(with_z["OUTPUT"])[0], tin.vertices)
    assert crs_authid(read_ply_crs(with_z["OUTPUT"])) == "EPSG:5514"

    heights = ground.copy()
    heights[7, 2] = np.nan  # no height: skipped
    by_field = run(
        {"POINTS": _point_layer(heights, with_z=False), "Z_FIELD": "height", "OUTPUT": str(tmp_path / "f.ply")}
    )
    assert by_field["POINTS_READ"] == 400 and by_field["POINTS_KEPT"] == 399
    assert by_field["FACES"] == len(triangulate(np.delete(ground, 7, axis=0)).faces)


def _geotiff(path, values, nodata=-9999.0, left=SJTSK[0], top=SJTSK[1] + 100.0, cell=2.0):
    from osgeo import gdal, osr

    dataset = gdal.GetDriverByName("GTiff").Create(str(path), values.shape[1], values.shape[0], 1, gdal.GDT_Float32)
    dataset.SetGeoTransform((left, cell, 0.0, top, 0.0, -cell))
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(5514)
    dataset.SetProjection(srs.ExportToWkt())
    band = dataset.GetRasterBand(1)
    if nodata is not None:
        band.SetNoDataValue(nodata)
    band.WriteArray(values)
    dataset = None
    return str(path)


def test_dem_cells_become_vertices_and_nodata_is_skipped(provider, tmp_path):
    rng = np.random.default_rng(1)
    values = (250.0 + rng.normal(0.0, 1.0, (30, 40))).astype(np.float32)
    values[5:9, 10:20] = -9999.0
    values[0, 0] = 0.0  # a real height of 0 stays
    dem = _geotiff(tmp_path / "dem.tif", values)
    result = run({"DEM": dem, "BAND": 1, "OUTPUT": str(tmp_path / "dem.ply")})
    assert result["POINTS_READ"] == 30 * 40
    assert result["POINTS_KEPT"] == result["VERTICES"] == 30 * 40 - 40
    vertices, _ = read_mesh(result["OUTPUT"])
    rows, cols = np.nonzero(values != -9999.0)
    centres = [SJTSK[0] + (cols + 0.5) * 2.0, SJTSK[1] + 100.0 - (rows + 0.5) * 2.0]
    expected = np.column_stack([*centres, values[rows, cols]])
    assert np.allclose(np.unique(vertices, axis=0), np.unique(expected, axis=0))
    assert result["FACES"] == len(triangulate(expected).faces)
    assert crs_authid(read_ply_crs(result["OUTPUT"])) == "EPSG:5514"

    x0, y0 = SJTSK[0] + 20.0, SJTSK[1] + 50.0
    box = f"{x0},{x0 + 10},{y0},{y0 + 6} [EPSG:5514]"
    clipped = run({"DEM": dem, "EXTENT": box, "OUTPUT": str(tmp_path / "c.ply")})
    assert clipped["POINTS_READ"] == 5 * 3

    # no-data ranges set on the layer are skipped too, with or without a source no-data value
    from qgis.core import QgsRasterLayer, QgsRasterRange

    for nodata in (-9999.0, None):
        layer = QgsRasterLayer(_geotiff(tmp_path / f"user{nodata}.tif", values, nodata=nodata), "dem")
        layer.dataProvider().setUserNoDataValue(1, [QgsRasterRange(251.0, 260.0)])
        ranged = run({"DEM": layer, "OUTPUT": str(tmp_path / f"user{nodata}.ply")})
        kept = (values < 251.0) & ((values != -9999.0) if nodata is not None else True)
        assert ranged["POINTS_KEPT"] == kept.sum() < 30 * 40 - 100


@pytest.mark.parametrize(
    "make_params, message",
    [
        (lambda d, s: {"INPUT": _truncated(d, s)}, "truncated"),
        (lambda d, s: {"INPUT": _corrupted(d, s)}, "corrupt"),
        (lambda d, s: {"INPUT": _vegetation_only(d)}, r"no point of class 2 \(ground\)"),
        (lambda d, s: {"INPUT": s, "EXTENT": "0,10,0,10 [EPSG:5514]"}, "misses the data"),
        (lambda d, s: {"DEM": _geotiff(d / "empty.tif", np.full((6, 7), -9999.0, np.float32))}, "All 42 cells"),
        (
            lambda d, s: {"DEM": _geotiff(d / "dem.tif", np.ones((6, 7), np.float32)), "EXTENT": "0,1,0,1 [EPSG:5514]"},
            "misses the cells",
        ),
        (lambda d, s: {"POINTS": _point_layer(np.ones((3, 3)), with_z=False)}, "no Z values"),
        (lambda d, s: {"INPUT": str(d / "absent.laz")}, r"Point cloud file not found: .*absent\.laz"),
        (lambda d, s: {}, "exactly one input"),
        (lambda d, s: {"INPUT": s, "DEM": _geotiff(d / "dem.tif", np.ones((6, 7), np.float32))}, "exactly one input"),
    ],
)
def test_bad_input_is_a_clear_error_and_leaves_no_ply(provider, survey, tmp_path, make_params, message):
    from qgis.core import QgsProcessingException

    output = tmp_path / "out" / "tin.ply"
    output.parent.mkdir()
    with pytest.raises(QgsProcessingException, match=message):
        run({**make_params(tmp_path, survey[0]), "OUTPUT": str(output)})
    assert os.listdir(output.parent) == []


def _truncated(directory, survey_path):
    data = open(survey_path, "rb").read()
    (directory / "truncated.laz").write_bytes(data[: len(data) // 2])
    return str(directory / "truncated.laz")


def _corrupted(directory, survey_path):
    data = bytearray(open(survey_path, "rb").read())
    middle = len(data) // 2
    data[middle : middle + 4000] = np.random.default_rng(0).integers(0, 256, 4000, dtype=np.uint8).tobytes()
    (directory / "corrupt.laz").write_bytes(bytes(data))
    return str(directory / "corrupt.laz")


def _vegetation_only(directory):
    path = str(directory / "trees.las")
    write_las(path, np.random.default_rng(0).uniform(0, 10, (30, 3)), np.full(30, 5))
    return path


def test_cancel_leaves_no_ply(provider, survey, tmp_path):
    from qgis.core import QgsProcessingException, QgsProcessingFeedback

    feedback = QgsProcessingFeedback()
    feedback.progressChanged.connect(lambda value: feedback.cancel() if value > 40 else None)
    output = tmp_path / "tin.ply"
    with pytest.raises(QgsProcessingException, match="^Canceled"):
        run({"INPUT": survey[0], "OUTPUT": str(output)}, feedback=feedback)
    assert feedback.isCanceled()
    assert os.listdir(tmp_path) == []


def test_tin_chains_into_edge_detection(provider, survey, tmp_path):
    import processing

    tin = run({"INPUT": survey[0], "OUTPUT": str(tmp_path / "tin.ply")})
    edges = processing.run("tinedges:detectedges", {"INPUT": tin["OUTPUT"], "THRESHOLD": 30.0, "EDGES": "memory:"})
    assert edges["SELECTED_EDGES"] > 100
    assert edges["EDGES"].crs().authid() == "EPSG:5514"


def test_tin_chains_in_the_modeler(provider, survey, tmp_path):
    import processing
    from qgis.core import (
        QgsProcessingModelAlgorithm,
        QgsProcessingModelChildAlgorithm,
        QgsProcessingModelChildParameterSource,
        QgsProcessingModelOutput,
    )

    model = QgsProcessingModelAlgorithm("ground to edges", "tests")
    triangulation = QgsProcessingModelChildAlgorithm("tinedges:triangulateground")
    triangulation.setChildId("tin")
    triangulation.addParameterSources("INPUT", [QgsProcessingModelChildParameterSource.fromStaticValue(survey[0])])
    triangulation.addParameterSources(
        "OUTPUT", [QgsProcessingModelChildParameterSource.fromStaticValue(str(tmp_path / "tin.ply"))]
    )
    model.addChildAlgorithm(triangulation)
    # the mesh inputs of the next algorithms offer the TIN output in the modeler
    for algorithm_id in ("tinedges:detectedges", "tinedges:decimatemesh"):
        child = QgsProcessingModelChildAlgorithm(algorithm_id)
        child.setChildId(algorithm_id)
        model.addChildAlgorithm(child)
        sources = model.availableSourcesForChild(algorithm_id, ["mesh"], ["outputFile"], [])
        assert [(s.outputChildId(), s.outputName()) for s in sources] == [("tin", "OUTPUT")]
        model.removeChildAlgorithm(algorithm_id)
    detection = QgsProcessingModelChildAlgorithm("tinedges:detectedges")
    detection.setChildId("edges")
    detection.addParameterSources("INPUT", [QgsProcessingModelChildParameterSource.fromChildOutput("tin", "OUTPUT")])
    detection.addParameterSources("THRESHOLD", [QgsProcessingModelChildParameterSource.fromStaticValue(30.0)])
    output = QgsProcessingModelOutput("edges", "edges")
    output.setChildId("edges")
    output.setChildOutputName("EDGES")
    detection.setModelOutputs({"edges": output})
    model.addChildAlgorithm(detection)
    result = processing.run(model, {"edges": "memory:"})
    assert result["CHILD_RESULTS"]["edges"]["SELECTED_EDGES"] > 100
    assert result["CHILD_RESULTS"]["tin"]["FACES"] == len(triangulate(survey[1]).faces)


def test_qgis_process_writes_a_ply_that_reopens(provider, survey, tmp_path):
    path, ground, _ = survey
    output = tmp_path / "tin Rača.ply"
    code, results, stderr = run_qgis_process(
        "tinedges:triangulateground", {"INPUT": path, "MAX_EDGE_LENGTH": 0, "OUTPUT": output}
    )
    assert code == 0, stderr
    assert results["FACES"] == len(triangulate(ground).faces)
    layer = mesh_layer(str(output))
    assert layer.dataProvider().faceCount() == results["FACES"]
    assert crs_authid(read_ply_crs(str(output))) == "EPSG:5514"


@pytest.mark.realdata
def test_real_sample_chains_into_edge_detection(provider, tmp_path):
    import processing

    path = shared_sample("isprs_samp53_quarry_utm32.laz")
    tin = run({"INPUT": path, "OUTPUT": str(tmp_path / "quarry.ply")})
    assert tin["POINTS_KEPT"] == 32989
    assert tin["VERTICES"] == len(triangulate(read_class_points(path).xyz).vertices)
    edges = processing.run("tinedges:detectedges", {"INPUT": tin["OUTPUT"], "THRESHOLD": 35.0, "EDGES": "memory:"})
    assert edges["SELECTED_EDGES"] > 100
    assert edges["EDGES"].crs().authid() == "EPSG:32632"


@pytest.mark.realdata
def test_real_dem_window_matches_scipy_delaunay(provider, tmp_path):
    from osgeo import gdal
    from scipy.spatial import Delaunay

    path = shared_sample("granger_yukon_lidar_dem_1m.tif")
    dataset = gdal.Open(path)
    left, cell, _, top, _, _ = dataset.GetGeoTransform()
    x0, y0 = left + 300.0, top - 400.0
    window = dataset.GetRasterBand(1).ReadAsArray(300, 300, 150, 100)
    nodata = dataset.GetRasterBand(1).GetNoDataValue()
    result = run(
        {"DEM": path, "EXTENT": f"{x0},{x0 + 150 * cell},{y0},{y0 + 100 * cell}", "OUTPUT": str(tmp_path / "dem.ply")}
    )
    assert result["POINTS_READ"] == 150 * 100
    assert result["VERTICES"] == int((window != np.float32(nodata)).sum())
    vertices, faces = read_mesh(result["OUTPUT"])
    assert len(faces) == len(Delaunay(vertices[:, :2] - vertices[:, :2].min(axis=0)).simplices)
    assert crs_authid(read_ply_crs(result["OUTPUT"])) == "EPSG:32608"


def test_the_hull_peel_is_on_by_default_and_can_be_turned_off(provider, tmp_path):
    """synthetic.sliver_fan: 18 of the fan's 20 slivers go (tests/test_core_hull.py), the grid stays."""
    from synthetic import sliver_fan

    path = str(tmp_path / "fan.las")
    points = sliver_fan() + [*SJTSK, 100.0]
    write_las(path, points, np.full(len(points), 2), epsg=5514)
    peeled = run({"INPUT": path, "OUTPUT": str(tmp_path / "peeled.ply")})
    assert (peeled["HULL_FACES_REMOVED"], peeled["FACES"]) == (18, 2 * 20 * 20 + 2)
    kept = run({"INPUT": path, "PEEL_HULL": False, "OUTPUT": str(tmp_path / "kept.ply")})
    assert (kept["HULL_FACES_REMOVED"], kept["FACES"]) == (0, 2 * 20 * 20 + 20)
