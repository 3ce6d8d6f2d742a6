"""The shipped graphical model: registered with the provider, and it runs headless end to end."""
import os

from tests.conftest import ROOT

MODEL = os.path.join(ROOT, "models", "tin_edge_workflow.model3")


def test_model_is_registered_and_chains_the_four_steps(provider):
    algorithm = provider.algorithm("TIN edge workflow (paper)")
    assert algorithm is not None
    children = {child.algorithmId() for child in algorithm.childAlgorithms().values()}
    assert children == {"tinedges:triangulateground", "tinedges:decimatemesh", "tinedges:detectedges",
                        "tinedges:anglehistogram"}


def test_model_file_runs_through_processing(provider, tmp_path):
    from qgis.core import QgsProcessingModelAlgorithm, QgsVectorLayer

    import processing
    from tests.synthetic import write_synthetic_las

    cloud = str(tmp_path / "survey.laz")
    write_synthetic_las(cloud, size=200.0, spacing=2.0, origin=(450000.0, 5400000.0), epsg=32632)
    model = QgsProcessingModelAlgorithm()
    assert model.fromFile(MODEL)
    outputs = {
        "triangulate:Ground TIN": str(tmp_path / "tin.ply"),
        "decimate:Level meshes": str(tmp_path / "levels"),
        "decimate:Level table": str(tmp_path / "levels.csv"),
        "detect_edges:Edges": str(tmp_path / "edges.gpkg"),
        "histogram:Histogram report": str(tmp_path / "report.html"),
        "histogram:Histogram summary": str(tmp_path / "summary.csv"),
    }
    result = processing.run(model, {"pointcloud": cloud, "levels": "0.2, 0.2", "threshold": 30.0, **outputs})
    edges = QgsVectorLayer(result["detect_edges:Edges"])
    assert edges.featureCount() > 0
    assert edges.crs().authid() == "EPSG:32632"
    assert len([n for n in os.listdir(tmp_path / "levels") if n.endswith(".ply")]) == 2
    summary = open(result["histogram:Histogram summary"], encoding="utf-8").read().splitlines()
    assert len(summary) == 3  # a header and the two levels
    assert "<svg" in open(result["histogram:Histogram report"], encoding="utf-8").read()
