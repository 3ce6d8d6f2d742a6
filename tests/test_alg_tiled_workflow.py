"""tinedges:tiledworkflow: one region layer from 2x2 tiles, equal to the core's per-tile results, and failures."""

import csv
import json
import os

import pytest

from synthetic import split_las
from tests.helpers import IGN, SEAM_PARAMS, edge_keys, shared_sample, single_run_edges
from tin_edge_detection.core.region.manifest import MANIFEST


@pytest.fixture(scope="module")
def tiled(provider, tmp_path_factory):
    import processing

    folder = tmp_path_factory.mktemp("tiled")
    paths = split_las(shared_sample(IGN), str(folder))
    vpc = folder / "region.vpc"  # the tiles by a virtual point cloud whose features give no proj:bbox
    vpc.write_text(
        json.dumps(
            {
                "type": "FeatureCollection",
                "features": [
                    {
                        "type": "Feature",
                        "id": os.path.basename(p),
                        "properties": {},
                        "assets": {"data": {"href": os.path.basename(p), "roles": ["data"]}},
                    }
                    for p in paths
                ],
            }
        )
    )
    result = processing.run(
        "tinedges:tiledworkflow",
        {
            "INPUT": str(vpc),
            "LEVELS": "0.2",
            "WORKERS": 2,
            "OUTPUT_FOLDER": str(folder / "results"),
            "WRITE_MESHES": True,
            "EDGES": str(folder / "edges.gpkg"),
            "SUMMARY": str(folder / "summary.csv"),
        },
    )
    return result, folder, paths


def test_the_region_layer_reopens_with_every_tiles_edges_and_fields(tiled):
    from qgis.core import QgsVectorLayer

    result, folder, _ = tiled
    layer = QgsVectorLayer(result["EDGES"], "edges", "ogr")
    assert layer.isValid() and layer.crs().authid() == "EPSG:2154"
    assert [f.name() for f in layer.fields()][1:] == [
        "tile",
        "level",
        "angle_deg",
        "convexity",
        "face_a",
        "face_b",
        "length_3d",
        "persistence",
    ]
    assert layer.featureCount() == result["EDGE_COUNT"]
    rows = list(csv.DictReader(open(folder / "summary.csv", newline="", encoding="utf-8")))
    assert [r["tile"] for r in rows] == ["tile_0_0", "tile_0_1", "tile_1_0", "tile_1_1"]
    assert sum(int(r["edges_all_levels"]) for r in rows) == result["EDGE_COUNT"] and result["TILES"] == 4
    by_tile_level = {}
    for feature in layer.getFeatures():
        key = (feature["tile"], feature["level"])
        by_tile_level[key] = by_tile_level.get(key, 0) + 1
        assert (feature["persistence"] in (0, 1)) == (feature["level"] == 0)  # NULL on the coarser level
    assert {t: by_tile_level[(t, 0)] for t, _ in by_tile_level} == {r["tile"]: int(r["edges"]) for r in rows}
    assert sorted(os.listdir(folder / "results" / "meshes"))[:2] == ["tile_0_0-level-0.ply", "tile_0_0-level-1.ply"]


def level_zero_keys(edges):
    """The level-0 lines (each tile's TIN) of a region's edges layer as edge_keys, to compare with a single run's."""
    from qgis.core import QgsVectorLayer

    layer = QgsVectorLayer(str(edges), "edges", "ogr")
    assert layer.isValid(), edges
    layer.setSubsetString('"level" = 0')
    keys = []
    for feature in layer.getFeatures():
        line = feature.geometry().constGet()
        keys += edge_keys([[line.xAt(0), line.yAt(0), line.zAt(0)]], [[line.xAt(1), line.yAt(1), line.zAt(1)]])
    return sorted(keys)


def test_level_zero_of_the_region_is_the_single_runs_detection(tiled):
    result, _, _ = tiled
    assert level_zero_keys(result["EDGES"]) == sorted(single_run_edges(shared_sample(IGN), SEAM_PARAMS))


def test_a_tile_without_ground_points_adds_nothing_and_the_others_are_merged(provider, tmp_path):
    """Water: a tile with no point of the ground class is named in the log; the run merges the others
    (a tile that fails otherwise ends the run: tests/test_core_region.py)."""
    import laspy
    import processing
    from qgis.core import QgsProcessingFeedback, QgsVectorLayer

    class Errors(QgsProcessingFeedback):
        def __init__(self):
            super().__init__()
            self.errors = []

        def reportError(self, text, fatal=False):
            self.errors.append(text)

    paths = split_las(shared_sample(IGN), str(tmp_path))
    unclassified = laspy.read(paths[3])
    unclassified.classification[:] = 1  # no ground point left in this tile
    unclassified.write(paths[3])
    feedback = Errors()
    result = processing.run(
        "tinedges:tiledworkflow",
        {
            "INPUT": ";".join(paths),
            "OUTPUT_FOLDER": str(tmp_path / "results"),
            "EDGES": str(tmp_path / "edges.gpkg"),
            "SUMMARY": str(tmp_path / "summary.csv"),
        },
        feedback=feedback,
    )
    assert QgsVectorLayer(result["EDGES"]).featureCount() > 0
    assert [e for e in feedback.errors if "tile_1_1" in e and "has no point of class 2" in e]
    assert (tmp_path / "results" / MANIFEST).exists()


@pytest.mark.parametrize(
    "settings, message",
    [
        ({"INPUT": ""}, "No tiles were given"),
        ({"LEVELS": "0.2, x"}, "Level 2 ('x') is not a number"),
        ({"CLASSES": "2, ground"}, "Point classes must be whole numbers"),
        ({"SCHEDULER": "host:8786"}, "must look like tcp://host:8786"),
    ],
)
def test_bad_settings_are_refused_in_words_before_any_tile_runs(provider, tmp_path, settings, message):
    from qgis.core import QgsApplication, QgsProcessingContext

    algorithm = QgsApplication.processingRegistry().createAlgorithmById("tinedges:tiledworkflow")
    parameters = {"INPUT": str(tmp_path), "OUTPUT_FOLDER": str(tmp_path / "results"), **settings}
    ok, text = algorithm.checkParameterValues(parameters, QgsProcessingContext())
    assert not ok and message in text


def test_tile_paths_holding_semicolons_are_read_whole(provider, tmp_path):
    import processing

    from synthetic import write_synthetic_las

    folder = tmp_path / "survey;2024"
    folder.mkdir()
    whole = str(tmp_path / "whole.laz")
    write_synthetic_las(whole, size=60.0, spacing=1.0, origin=(450000.0, 5400000.0), epsg=32632)
    paths = split_las(whole, str(folder))
    single = sorted(single_run_edges(whole, SEAM_PARAMS))
    for given in (";".join(paths), str(folder)):
        out = tmp_path / f"out{len(given)}"
        result = processing.run(
            "tinedges:tiledworkflow",
            {
                "INPUT": given,
                "WORKERS": 1,
                "OUTPUT_FOLDER": str(out / "results"),
                "EDGES": str(out / "edges.gpkg"),
                "SUMMARY": str(out / "summary.csv"),
            },
        )
        assert result["TILES"] == 4 and len(single) > 100
        assert level_zero_keys(result["EDGES"]) == single, given  # every tile read whole, each edge once


def stac_vpc(path, tiles, epsg):
    """A virtual point cloud with the STAC fields QGIS's vpc provider needs to open it as a layer."""
    import laspy

    features = []
    for tile in tiles:
        header = laspy.open(tile).header
        (x0, y0, z0), (x1, y1, z1) = header.mins, header.maxs
        properties = {"datetime": "2024-01-01T00:00:00Z", "pc:count": int(header.point_count), "pc:type": "lidar"}
        properties.update({"pc:encoding": "?", "pc:schemas": [], "proj:bbox": [x0, y0, z0, x1, y1, z1]})
        features.append(
            {
                "type": "Feature",
                "stac_version": "1.0.0",
                "id": os.path.basename(tile),
                "geometry": {"type": "Polygon", "coordinates": [[[9, 48], [9.1, 48], [9.1, 48.1], [9, 48.1], [9, 48]]]},
                "bbox": [9, 48, z0, 9.1, 48.1, z1],
                "properties": {**properties, "proj:epsg": epsg},
                "links": [],
                "assets": {"data": {"href": "./" + os.path.basename(tile), "roles": ["data"]}},
            }
        )
    with open(path, "w", encoding="utf-8") as handle:
        json.dump({"type": "FeatureCollection", "features": features}, handle)
    return path


def test_the_pickers_values_run_a_layer_by_its_file_and_a_folders_files_once(provider, tmp_path):
    """The dialog's picker gives a project layer's id, or a folder's tile and .vpc files (Add Directory)."""
    import processing
    from qgis.core import QgsPointCloudLayer, QgsProject

    from synthetic import write_synthetic_las

    whole = str(tmp_path / "whole.laz")
    write_synthetic_las(whole, size=60.0, spacing=1.0, origin=(450000.0, 5400000.0), epsg=32632)
    (tmp_path / "tiles").mkdir()
    paths = split_las(whole, str(tmp_path / "tiles"))
    vpc = stac_vpc(str(tmp_path / "tiles" / "region.vpc"), paths, 32632)
    layer = QgsPointCloudLayer(vpc, "region", "vpc")
    assert layer.isValid()
    QgsProject.instance().addMapLayer(layer)
    try:
        for name, given in (("layer", [layer.id()]), ("folder", [*paths, vpc])):
            out = tmp_path / name
            parameters = {"INPUT": given, "WORKERS": 1, "OUTPUT_FOLDER": str(out / "results")}
            result = processing.run(
                "tinedges:tiledworkflow",
                {**parameters, "EDGES": str(out / "edges.gpkg"), "SUMMARY": str(out / "summary.csv")},
            )
            assert result["TILES"] == 4 and result["EDGE_COUNT"] > 0, name
    finally:
        QgsProject.instance().removeMapLayer(layer.id())
