"""The shipped graphical model: registered with the provider, and it runs headless end to end."""

import os
from itertools import combinations

from tests.helpers import ROOT, SLOVAK_INPUTS, SLOVAK_OUTPUTS, SLOVAK_STEPS, run_qgis_process

MODEL = os.path.join(ROOT, "models", "tin_edge_workflow.model3")
MODEL_ID = "tinedges:tinedgeworkflow"
OUTPUTS = {
    "ground_tin": "Ground TIN",
    "level_meshes": "Level meshes",
    "level_summary": "Level summary",
    "edges": "Edges",
    "histogram_report": "Histogram report",
}


def test_model_is_registered_and_chains_the_triangulation_and_the_hierarchy(provider):
    algorithm = provider.algorithm("tinedgeworkflow")
    assert algorithm is not None and algorithm.id() == MODEL_ID
    assert algorithm.displayName() == "TIN edge workflow (paper)"
    assert algorithm.svgIconPath().endswith("tin_edge_workflow.svg") and os.path.isfile(algorithm.svgIconPath())
    children = {child.algorithmId() for child in algorithm.childAlgorithms().values()}
    assert children == {"tinedges:triangulateground", "tinedges:edgehierarchy"}


def test_the_registered_model_has_labelled_outputs_that_default_to_temporary_files(provider):
    algorithm = provider.algorithm("tinedgeworkflow")
    assert {o.name(): o.description() for o in algorithm.outputDefinitions()} == OUTPUTS
    destinations = algorithm.destinationParameterDefinitions()
    assert {d.name(): d.description() for d in destinations} == OUTPUTS
    assert {d.defaultValue() for d in destinations} == {"TEMPORARY_OUTPUT"}
    inputs = [d.name() for d in algorithm.parameterDefinitions() if not d.isDestination()]
    assert inputs == ["pointcloud", "levels", "threshold"]
    ordered = [output.name() for output in algorithm.orderedOutputs()]
    assert ordered == list(OUTPUTS)


def test_the_models_boxes_do_not_overlap(provider):
    algorithm = provider.algorithm("tinedgeworkflow")
    components = list(algorithm.parameterComponents().values()) + list(algorithm.childAlgorithms().values())
    components += [output for child in algorithm.childAlgorithms().values() for output in child.modelOutputs().values()]
    assert len(components) == 3 + 2 + 5
    boxes = [(c.position().x(), c.position().y(), c.size().width(), c.size().height()) for c in components]
    for (x1, y1, w1, h1), (x2, y2, w2, h2) in combinations(boxes, 2):  # positions are the boxes' centres
        assert abs(x1 - x2) * 2 >= w1 + w2 or abs(y1 - y2) * 2 >= h1 + h2, ((x1, y1), (x2, y2))


def model_file():
    """The model as the file holds it, untranslated."""
    from qgis.core import QgsProcessingModelAlgorithm

    model = QgsProcessingModelAlgorithm()
    assert model.fromFile(MODEL)
    return model


def test_every_text_of_the_model_file_is_in_the_translated_registry(qgis_processing):
    """The model file shows only model_texts' strings, which the .ts holds (a text edited in the modeler and not
    there would stay English in every language)."""
    from tin_edge_detection.processing_provider import model_texts as texts

    model = model_file()
    inputs = model.parameterDefinitions()[:3]
    assert {d.name(): (d.description(), model.helpContent()[d.name()]) for d in inputs} == texts.INPUTS
    assert (model.displayName(), model.group(), model.helpContent()["ALG_DESC"]) == (
        texts.NAME,
        texts.GROUP,
        texts.DESCRIPTION,
    )
    assert inputs[0].fileFilter() == texts.FILE_FILTER
    assert {child_id: child.description() for child_id, child in model.childAlgorithms().items()} == texts.STEPS
    assert {o.name(): o.description() for o in model.outputDefinitions()} == texts.OUTPUTS == OUTPUTS


def test_the_model_speaks_slovak_in_the_dialog_and_the_modeler(provider, slovak):
    from tin_edge_detection.processing_provider.models import ShippedModel

    model = ShippedModel(MODEL)
    assert (model.displayName(), model.group()) == ("Postup detekcie hrán v TIN (z článku)", "Detekcia hrán v TIN")
    # the help beside the dialog: the model's description and its inputs' help
    assert "<p>Postup z článku v jednom modeli" in model.shortHelpString()
    assert all(help in model.shortHelpString() for _, help in SLOVAK_INPUTS.values())
    # the Processing dialog: the inputs' labels and help, the outputs' labels, the file dialog's filter
    inputs = [d for d in model.parameterDefinitions() if not d.isDestination()]
    assert {d.name(): (d.description(), d.help()) for d in inputs} == SLOVAK_INPUTS
    assert inputs[0].fileFilter() == "Mračná bodov LAS/LAZ (*.las *.laz *.LAS *.LAZ)"
    assert {d.name(): d.description() for d in model.destinationParameterDefinitions()} == SLOVAK_OUTPUTS
    assert {o.name(): o.description() for o in model.outputDefinitions()} == SLOVAK_OUTPUTS
    # the outputs' help is their algorithms', which the model takes from them in the user's language
    assert model.parameterDefinition("ground_tin").help().startswith("TIN ako binárny súbor PLY")
    # the modeler: the steps' boxes and their outputs' boxes (the inputs' boxes show the definitions above)
    children = model.childAlgorithms()
    assert {child_id: child.description() for child_id, child in children.items()} == SLOVAK_STEPS
    boxes = {name: out.description() for child in children.values() for name, out in child.modelOutputs().items()}
    assert boxes == SLOVAK_OUTPUTS
    assert model.create().displayName() == model.displayName()  # what the toolbox and the modeler open


def test_qgis_process_runs_the_model_with_only_the_point_cloud_and_the_threshold(tmp_path):
    from synthetic import write_synthetic_las

    cloud = str(tmp_path / "survey.laz")
    write_synthetic_las(cloud, size=200.0, spacing=2.0, origin=(450000.0, 5400000.0), epsg=32632)
    code, results, stderr = run_qgis_process(MODEL_ID, {"pointcloud": cloud, "threshold": 30})
    assert code == 0, stderr
    assert "Traceback" not in stderr
    # files in Processing's temporary folder, which qgis_process removes when it exits
    # a vector output is its file and layer, "….gpkg|layername=edges"
    extensions = {name: os.path.splitext(results[name].split("|")[0])[1] for name in OUTPUTS}
    assert extensions == {
        "ground_tin": ".ply",
        "level_meshes": "",
        "level_summary": ".gpkg",
        "edges": ".gpkg",
        "histogram_report": ".html",
    }


def test_model_file_runs_through_processing(provider, tmp_path):
    import processing
    from qgis.core import QgsProcessingModelAlgorithm, QgsVectorLayer

    from synthetic import write_synthetic_las

    cloud = str(tmp_path / "survey.laz")
    write_synthetic_las(cloud, size=200.0, spacing=2.0, origin=(450000.0, 5400000.0), epsg=32632)
    model = QgsProcessingModelAlgorithm()
    assert model.fromFile(MODEL)
    outputs = {
        "ground_tin": str(tmp_path / "tin.ply"),
        "level_meshes": str(tmp_path / "levels"),
        "level_summary": str(tmp_path / "summary.csv"),
        "edges": str(tmp_path / "edges.gpkg"),
        "histogram_report": str(tmp_path / "report.html"),
    }
    result = processing.run(model, {"pointcloud": cloud, "levels": "0.2, 0.2", "threshold": 30.0, **outputs})
    edges = QgsVectorLayer(result["edges"])
    assert edges.crs().authid() == "EPSG:32632"
    # the edges of both levels, with the persistence on level 1's
    levels = {}
    for feature in edges.getFeatures():
        levels.setdefault(feature["level"], []).append(feature["persistence"])
    assert sorted(levels) == [1, 2] and all(p in (1, 2) for p in levels[1])
    assert all(p is None or str(p) == "NULL" for p in levels[2])
    assert len([n for n in os.listdir(tmp_path / "levels") if n.endswith(".ply")]) == 2
    summary = open(result["level_summary"], encoding="utf-8").read().splitlines()
    assert len(summary) == 3  # a header and the two levels
    assert "<svg" in open(result["histogram_report"], encoding="utf-8").read()
