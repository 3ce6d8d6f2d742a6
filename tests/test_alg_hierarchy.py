"""tinedges:edgehierarchy: persistence on terrain with known rims, agreement with the single algorithms."""

import collections
import csv
import os

import pytest

import synthetic
from tests.helpers import run_qgis_process, shared_sample
from tin_edge_detection.core.hierarchy import level_colour
from tin_edge_detection.core.mesh_io import write_ply

RIM_LINES = synthetic.TERRACE_RIM_LINES
BUMP_HALF_WIDTH = synthetic.BUMP_HALF_WIDTH
LEVELS = "1000000, 0.05, 0.5"  # the input, then 5 %, then half of that


@pytest.fixture(scope="module")
def terraces(tmp_path_factory):
    vertices, faces, bumps = synthetic.terraces_with_bumps()
    path = str(tmp_path_factory.mktemp("terraces") / "terraces.ply")
    write_ply(path, vertices, faces, "EPSG:32632")
    return path, bumps


def run_hierarchy(terraces, folder, **parameters):
    """tinedges:edgehierarchy on the terraces at LEVELS, its levels and summary in `folder`, with `parameters`."""
    import processing

    return processing.run(
        "tinedges:edgehierarchy",
        {
            "INPUT": terraces[0],
            "LEVELS": LEVELS,
            "LEVELS_FOLDER": str(folder / "levels"),
            "EDGES": "TEMPORARY_OUTPUT",
            "SUMMARY": str(folder / "summary.csv"),
            **parameters,
        },
    )


@pytest.fixture(scope="module")
def hierarchy(provider, terraces, tmp_path_factory):
    folder = tmp_path_factory.mktemp("hierarchy")
    edges, report = str(folder / "edges.gpkg"), str(folder / "report.html")
    return run_hierarchy(terraces, folder, THRESHOLD=15.0, EDGES=edges, REPORT=report), folder


def level_files(folder):
    """The level PLYs in a folder, by the level number in their names."""
    paths = (str(p) for p in folder.glob("*_level*faces.ply"))
    return sorted(paths, key=lambda p: int(p.split("_level")[1].split("_")[0]))


def read_summary(path):
    with open(path, newline="", encoding="utf-8") as handle:
        return list(csv.DictReader(handle))


def test_rims_persist_to_the_coarsest_level_and_bumps_do_not(hierarchy, terraces):
    """Every rim and toe edge persists to the coarsest level; the bumps' edges stop at level 1, but for a
    few bumps that overlap into larger ones (two at one place, touching pairs), which the coarse levels
    keep since the outline no longer takes their faces (QecdOptions: 30 of 278 bump edges)."""
    from qgis.core import QgsVectorLayer

    result, _ = hierarchy
    levels = result["LEVEL_COUNT"]
    assert levels == 3
    kinds = collections.Counter()
    for feature in QgsVectorLayer(result["EDGES"]).getFeatures():
        if feature["level"] != 1:
            assert feature["persistence"] is None or str(feature["persistence"]) == "NULL"
            continue
        point = feature.geometry().centroid().asPoint()
        if min(abs(point.x() - line) for line in RIM_LINES) < 1e-6:
            kinds["rim", feature["persistence"]] += 1
        elif min(max(abs(point.x() - bx), abs(point.y() - by)) for bx, by in terraces[1]) <= BUMP_HALF_WIDTH:
            kinds["bump", feature["persistence"]] += 1
    assert kinds["rim", levels] == len(RIM_LINES) * 80  # every rim and toe segment, at every level
    assert sum(n for (kind, p), n in kinds.items() if kind == "rim" and p != levels) == 0
    bumps = sum(n for (kind, p), n in kinds.items() if kind == "bump")
    assert kinds["bump", 1] > 0.85 * bumps > 200
    assert result["PERSISTENT_EDGES"] >= kinds["rim", levels]
    # the baseline: random segments like the detected ones rarely persist
    rows = read_summary(result["SUMMARY"])
    assert next(float(r["persist_percent"]) for r in rows) == float(rows[0]["chance_percent"]) == 100.0
    assert result["CHANCE_PERCENT"] == pytest.approx(float(rows[-1]["chance_percent"]))
    assert 0 < result["CHANCE_PERCENT"] < result["PERSISTENT_PERCENT"] / 5
    # and the two stricter baselines, per level: random level-1 TIN edges and bent level-1 edges
    assert rows[0]["ratio_chance"] in ("", None) and float(rows[-1]["ratio_chance"]) > 5
    assert float(rows[-1]["ratio_tin_edges"]) > 3 and float(rows[-1]["ratio_bent"]) > 1


def test_one_level_numbering_in_files_tables_and_layers(hierarchy):
    from qgis.core import QgsVectorLayer

    result, folder = hierarchy
    rows = read_summary(result["SUMMARY"])
    names = [os.path.basename(p) for p in level_files(folder / "levels")]
    assert names == [f"terraces_level{r['level']}_{r['faces']}faces.ply" for r in rows]
    assert [int(r["level"]) for r in rows] == [1, 2, 3] and int(rows[0]["faces"]) == 19200  # level 1: the input
    levels = {feature["level"] for feature in QgsVectorLayer(result["EDGES"]).getFeatures()}
    assert levels == {1, 2, 3}


def test_summary_matches_detect_edges_on_every_level(hierarchy, terraces):
    import processing

    result, folder = hierarchy
    rows = read_summary(result["SUMMARY"])
    files = level_files(folder / "levels")
    assert len(rows) == len(files) == 3
    for row, path in zip(rows, files):
        single = processing.run(
            "tinedges:detectedges",
            {"INPUT": path, "THRESHOLD": 15.0, "EDGES": "TEMPORARY_OUTPUT"},  # the same defaults: peel, hysteresis
        )
        assert int(row["interior_edges"]) == single["INTERIOR_EDGES"]
        # the stability check leaves out some of a coarse level's edges, and says how many; none of level 1
        kept, unstable = int(row["edges_above"]), int(row["unstable_edges"])
        assert kept + unstable == single["SELECTED_EDGES"] and (unstable == 0 or row["level"] != "1")
        assert float(row["percent_above"]) == pytest.approx(100.0 * kept / single["INTERIOR_EDGES"])
    faces = [int(r["faces"]) for r in rows]
    assert faces[0] == 19200 and faces[0] > faces[1] > faces[2]
    report = open(result["REPORT"], encoding="utf-8").read()
    assert report.count("<svg") >= 3


def test_with_the_stability_check_off_every_level_has_detections_edges(provider, terraces, tmp_path):
    """STABILITY_RUNS = 0: no edge is left out, and each level's edges are detection's on its file."""
    import processing

    rows = read_summary(run_hierarchy(terraces, tmp_path, THRESHOLD=15.0, STABILITY_RUNS=0)["SUMMARY"])
    for row, path in zip(rows, level_files(tmp_path / "levels")):
        single = processing.run("tinedges:detectedges", {"INPUT": path, "THRESHOLD": 15.0, "EDGES": "TEMPORARY_OUTPUT"})
        assert int(row["edges_above"]) == single["SELECTED_EDGES"] and row["unstable_edges"] == "0"
    assert len(rows) == 3


def test_suggested_thresholds_follow_each_level(provider, terraces, tmp_path):
    import processing

    rows = read_summary(run_hierarchy(terraces, tmp_path, THRESHOLD_MODE=1)["SUMMARY"])
    files = level_files(tmp_path / "levels")
    assert len(files) == len(rows) == 3
    for row, path in zip(rows, files):
        single = processing.run(
            "tinedges:anglehistogram", {"INPUT": [path], "OUTPUT_HTML": "TEMPORARY_OUTPUT"}
        )  # read as the hierarchy reads its levels: the same cleaning pipeline
        assert float(row["threshold"]) == pytest.approx(single["SUGGESTED_THRESHOLD"], abs=1e-6)


def test_edges_are_styled_by_level_in_2d_and_3d(provider, terraces, tmp_path):
    import processing
    from qgis.core import QgsCategorizedSymbolRenderer, QgsMeshLayer, QgsProject

    result = processing.runAndLoadResults(
        "tinedges:edgehierarchy",
        {
            "INPUT": terraces[0],
            "LEVELS": LEVELS,
            "THRESHOLD": 15.0,
            "LEVELS_FOLDER": str(tmp_path / "levels"),
            "EDGES": str(tmp_path / "edges.gpkg"),
            "SUMMARY": "TEMPORARY_OUTPUT",
        },
    )
    project = QgsProject.instance()
    try:
        edges = next(layer for layer in project.mapLayers().values() if layer.source().startswith(result["EDGES"]))
        renderer = edges.renderer()
        assert isinstance(renderer, QgsCategorizedSymbolRenderer) and renderer.classAttribute() == "level"
        colours = {int(c.value()): c.symbol().color().name() for c in renderer.categories()}
        assert colours == {n: level_colour(n, 3) for n in (1, 2, 3)}
        assert edges.renderer3D() is not None and edges.renderer3D().type() == "rulebased"
        meshes = [layer for layer in project.mapLayers().values() if isinstance(layer, QgsMeshLayer)]
        assert len(meshes) == 3
        for mesh in meshes:
            assert mesh.crs().authid() == "EPSG:32632"
            assert mesh.renderer3D() is not None and mesh.renderer3D().type() == "mesh"
            assert mesh_3d_settings(mesh) == ("1", "1", "absolute")  # drawn, at the vertices' own heights
    finally:
        project.removeAllMapLayers()


def mesh_3d_settings(mesh):
    """(renderer-3d-enabled, vertical-scale, alt-clamping) of a mesh layer's 3D symbol, as QGIS saves them."""
    from qgis.core import QgsReadWriteContext
    from qgis.PyQt.QtXml import QDomDocument

    document = QDomDocument()
    element = document.createElement("renderer-3d")
    mesh.renderer3D().writeXml(element, QgsReadWriteContext())
    symbol = element.firstChildElement("symbol")
    advanced = symbol.firstChildElement("advanced-settings")
    return (
        advanced.attribute("renderer-3d-enabled"),
        advanced.attribute("vertical-scale"),
        symbol.firstChildElement("data").attribute("alt-clamping"),
    )


def test_cancel_stops_the_run_and_the_child(provider, terraces, tmp_path):
    import processing
    from qgis.core import QgsProcessingException, QgsProcessingFeedback

    feedback = QgsProcessingFeedback()
    feedback.progressChanged.connect(lambda value: feedback.cancel() if value > 20 else None)
    with pytest.raises(QgsProcessingException, match="^Canceled"):
        processing.run(
            "tinedges:edgehierarchy",
            {
                "INPUT": terraces[0],
                "LEVELS": LEVELS,
                "THRESHOLD": 15.0,
                "LEVELS_FOLDER": str(tmp_path / "levels"),
                "EDGES": str(tmp_path / "edges.gpkg"),
                "SUMMARY": str(tmp_path / "summary.csv"),
            },
            feedback=feedback,
        )
    assert feedback.isCanceled()
    assert not (tmp_path / "edges.gpkg").exists() and not (tmp_path / "summary.csv").exists()


def test_qgis_process_runs_the_hierarchy(provider, terraces, tmp_path):
    code, results, stderr = run_qgis_process(
        "tinedges:edgehierarchy",
        {
            "INPUT": terraces[0],
            "LEVELS": LEVELS,
            "THRESHOLD": 15,
            "LEVELS_FOLDER": tmp_path / "levels",
            "EDGES": tmp_path / "edges.gpkg",
            "SUMMARY": tmp_path / "summary.csv",
        },
    )
    assert code == 0, stderr
    assert results["LEVEL_COUNT"] == 3
    rows = read_summary(tmp_path / "summary.csv")
    assert len(rows) == 3
    assert results["CHANCE_PERCENT"] == pytest.approx(float(rows[-1]["chance_percent"]), abs=1e-4)


@pytest.mark.realdata
def test_quarry_hierarchy_matches_the_single_algorithms(provider, tmp_path):
    import processing

    from tests.helpers import scipy_tin

    vertices, faces = scipy_tin(shared_sample("isprs_samp53_quarry_utm32.laz"))
    path = str(tmp_path / "quarry.ply")
    write_ply(path, vertices, faces, "EPSG:32632")
    result = processing.run(
        "tinedges:edgehierarchy",
        {
            "INPUT": path,
            "LEVELS": "1000000, 0.2, 0.2, 0.2",
            "THRESHOLD": 35.0,
            "LEVELS_FOLDER": str(tmp_path / "levels"),
            "EDGES": "TEMPORARY_OUTPUT",
            "SUMMARY": str(tmp_path / "summary.csv"),
        },
    )
    rows = read_summary(result["SUMMARY"])
    assert len(rows) == result["LEVEL_COUNT"] == 4
    files = level_files(tmp_path / "levels")
    above = []
    for row, level_path in zip(rows, files):
        single = processing.run(  # the TIN is peeled before the decimation, its levels are not peeled again
            "tinedges:detectedges",
            {
                "INPUT": level_path,
                "THRESHOLD": 35.0,
                "PEEL_HULL": False,
                "EDGES": "TEMPORARY_OUTPUT",
            },
        )
        # each level's edges are detection's on its file, less those the stability check left out
        assert int(row["edges_above"]) + int(row["unstable_edges"]) == single["SELECTED_EDGES"]
        assert int(row["interior_edges"]) == single["INTERIOR_EDGES"]
        above.append(single["SELECTED_EDGES"])
    assert above == sorted(above, reverse=True) and above[0] > above[-1]
    unstable = [int(row["unstable_edges"]) for row in rows]
    assert unstable[0] == 0 and all(0 < n < 0.2 * a for n, a in zip(unstable[1:], above[1:])), unstable


def log_feedback():
    """A feedback that keeps the lines the run writes to its log (QGIS calls its methods, also through the
    run's multi-step feedback: a subclass's, not an instance's attributes)."""
    from qgis.core import QgsProcessingFeedback

    class LogFeedback(QgsProcessingFeedback):
        def __init__(self):
            super().__init__()
            self.lines = []

        def pushInfo(self, text):
            self.lines.append(text)

        def pushWarning(self, text):
            self.lines.append(text)

    return LogFeedback()


def test_the_log_explains_the_numbering_once_and_names_only_final_paths(provider, tmp_path):
    """From a point cloud, whose TIN is staged first: one sentence says what 'Level 1' means, each level
    measured is named once, and no line holds a temporary path or a Python dictionary."""
    import processing

    from tin_edge_detection.algorithms.edge_hierarchy import LEVEL_NUMBERING

    cloud = str(tmp_path / "survey.laz")
    synthetic.write_synthetic_las(cloud, size=200.0, spacing=2.0, origin=(450000.0, 5400000.0), epsg=32632)
    log = log_feedback()
    processing.run(
        "tinedges:edgehierarchy",
        {
            "POINT_CLOUD": cloud,
            "LEVELS": "0.5, 0.5",
            "LEVELS_FOLDER": str(tmp_path / "levels"),
            "EDGES": str(tmp_path / "edges.gpkg"),
            "SUMMARY": "TEMPORARY_OUTPUT",
        },
        feedback=log,
    )
    ours = [line for line in log.lines if not line.startswith("Results: ")]  # QGIS's own, after the run
    assert ours.count(LEVEL_NUMBERING) == 1 and ours[0] == LEVEL_NUMBERING
    assert [line for line in ours if line.startswith("Measuring level")] == [
        f"Measuring level {n}, cleaned as its file is read (not peeled again):" for n in (1, 2)
    ]
    assert f"Reading {tmp_path / 'levels' / 'ground_tin.ply'}" in ours
    assert not [line for line in ours if ".tinedges-tmp" in line or "staging" in line or "{'" in line]
