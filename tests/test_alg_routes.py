"""Every route that builds or reads a TIN cleans it alike (core/tin_cleaning.py): one input, the same edges.

The quarry sample's ground points go through triangulateground + detectedges (the single default
run), tiledworkflow on uneven 3 x 3 tiles, and edgehierarchy from the point cloud; the TIN that
triangulateground wrote goes through detectedges, anglehistogram and edgehierarchy as a mesh; an
unpeeled TIN (a Delaunay TIN made elsewhere) through detectedges, anglehistogram and edgehierarchy.
"""

import pytest

from synthetic import split_las
from tests.helpers import QUARRY, edge_keys, shared_sample

THRESHOLD = 35.0
CRS = "EPSG:32632"


def layer_edges(path, where=None):
    """The edge keys of a line layer's features (each a two-point segment), optionally filtered."""
    from qgis.core import QgsVectorLayer

    layer = QgsVectorLayer(path, "edges", "ogr")
    if where:
        layer.setSubsetString(where)
    keys = []
    for feature in layer.getFeatures():
        line = feature.geometry().constGet()
        keys += edge_keys([[line.xAt(0), line.yAt(0), line.zAt(0)]], [[line.xAt(1), line.yAt(1), line.zAt(1)]])
    return keys


@pytest.fixture(scope="module")
def routes(provider, tmp_path_factory):
    import processing

    folder = tmp_path_factory.mktemp("routes")
    cloud = shared_sample(QUARRY)
    tin = processing.run("tinedges:triangulateground", {"INPUT": cloud, "OUTPUT": str(folder / "tin.ply")})
    raw = processing.run(
        "tinedges:triangulateground", {"INPUT": cloud, "PEEL_HULL": False, "OUTPUT": str(folder / "raw.ply")}
    )
    return folder, cloud, tin, raw


def detect(folder, mesh, name, **options):
    import processing

    return processing.run(
        "tinedges:detectedges",
        {"INPUT": mesh, "THRESHOLD": THRESHOLD, "EDGES": str(folder / f"{name}.gpkg"), **options},
    )


def histogram(folder, mesh, name):
    import processing

    result = processing.run(
        "tinedges:anglehistogram",
        {
            "INPUT": [mesh],
            "THRESHOLD": THRESHOLD,
            "OUTPUT_HTML": str(folder / f"{name}.html"),
            "SUMMARY": "TEMPORARY_OUTPUT",
        },
    )
    layer = result["SUMMARY"]
    return dict(zip(layer.fields().names(), next(iter(layer.getFeatures())).attributes()))


def hierarchy(folder, name, **inputs):
    import processing

    result = processing.run(
        "tinedges:edgehierarchy",
        {
            **inputs,
            "LEVELS": "1000000, 0.5",
            "THRESHOLD": THRESHOLD,
            "LEVELS_FOLDER": str(folder / f"{name}-levels"),
            "EDGES": str(folder / f"{name}.gpkg"),
            "SUMMARY": "TEMPORARY_OUTPUT",
        },
    )
    return layer_edges(result["EDGES"], '"level" = 1')


def test_the_single_default_run_and_the_tiles_give_the_same_edges(routes):
    import processing

    folder, cloud, tin, _ = routes
    single = detect(folder, tin["OUTPUT"], "single")  # on defaults: hysteresis down to half the threshold
    assert single["SELECTED_EDGES"] == 10931
    (folder / "tiles").mkdir()
    tiles = split_las(cloud, str(folder / "tiles"), cuts=((0.23, 0.61), (0.37, 0.72)))
    region = processing.run(
        "tinedges:tiledworkflow",
        {
            "INPUT": ";".join(tiles),
            "THRESHOLD": THRESHOLD,
            "WORKERS": 2,
            "OUTPUT_FOLDER": str(folder / "region"),
            "EDGES": str(folder / "region.gpkg"),
            "SUMMARY": "TEMPORARY_OUTPUT",
        },
    )
    keys = layer_edges(region["EDGES"])
    assert len(keys) == len(set(keys))  # none twice along the seams
    assert set(keys) == set(layer_edges(single["EDGES"]))  # none missing, none extra


def test_detection_histogram_and_hierarchy_measure_the_triangulated_tin_alike(routes):
    folder, cloud, tin, _ = routes
    single = detect(folder, tin["OUTPUT"], "tin", LOW_THRESHOLD=0.0)  # one threshold, as the others count
    row = histogram(folder, tin["OUTPUT"], "tin")
    assert row["interior_edges"] == single["INTERIOR_EDGES"] and row["edges_above"] == single["SELECTED_EDGES"]
    edges = set(layer_edges(detect(folder, tin["OUTPUT"], "tin-default")["EDGES"]))  # defaults, as the hierarchy
    assert set(hierarchy(folder, "from-mesh", INPUT=tin["OUTPUT"])) == edges
    assert set(hierarchy(folder, "from-points", POINT_CLOUD=cloud)) == edges


def test_a_tin_made_elsewhere_is_peeled_alike_by_detection_and_histogram(routes):
    folder, _, _, raw = routes
    single = detect(folder, raw["OUTPUT"], "raw", LOW_THRESHOLD=0.0)
    row = histogram(folder, raw["OUTPUT"], "raw")
    assert row["interior_edges"] == single["INTERIOR_EDGES"] and row["edges_above"] == single["SELECTED_EDGES"]


def test_edge_hierarchy_peels_a_tin_made_elsewhere_as_detection_does(routes):
    folder, _, _, raw = routes
    single = detect(folder, raw["OUTPUT"], "raw-detect")  # the defaults, as the hierarchy
    assert set(hierarchy(folder, "raw-hierarchy", INPUT=raw["OUTPUT"])) == set(layer_edges(single["EDGES"]))
