"""Build models/tin_edge_workflow.model3: triangulate -> edge hierarchy (levels, edges of all levels, histograms).

The model file is committed; this script is how it was made (run it with QGIS's
python after changing an algorithm's parameters: .venv/bin/python scripts/make_model.py).
Its id, tinedges:tinedgeworkflow, and its icon come from the file name (processing_provider/models.py).
"""

import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "build", "qgis-plugins"))
TARGET = os.path.join(ROOT, "models", "tin_edge_workflow.model3")


def build():
    from qgis.core import (
        QgsProcessingModelAlgorithm,
        QgsProcessingModelChildAlgorithm,
        QgsProcessingModelChildParameterSource,
        QgsProcessingModelOutput,
        QgsProcessingModelParameter,
        QgsProcessingParameterFile,
        QgsProcessingParameterNumber,
        QgsProcessingParameterString,
    )
    from qgis.PyQt.QtCore import QPointF, QSizeF

    from tin_edge_detection.processing_provider import model_texts as texts

    model = QgsProcessingModelAlgorithm(texts.NAME, texts.GROUP, "tinedgeworkflow")
    # the modeler keeps an input's help in the model's help content, under the input's name
    model.setHelpContent({"ALG_DESC": texts.DESCRIPTION, **{name: help for name, (_, help) in texts.INPUTS.items()}})
    label = {name: description for name, (description, _) in texts.INPUTS.items()}
    inputs = [
        # a file, not a point cloud layer: QGIS opens LAS/LAZ as layers only with its PDAL provider
        (QgsProcessingParameterFile("pointcloud", label["pointcloud"], fileFilter=texts.FILE_FILTER), QPointF(190, 60)),
        (QgsProcessingParameterString("levels", label["levels"], "1000000, 0.2, 0.2, 0.2, 0.2"), QPointF(490, 60)),
        (
            QgsProcessingParameterNumber(
                "threshold", label["threshold"], QgsProcessingParameterNumber.Type.Double, 30.0, False, 0.0, 180.0
            ),
            QPointF(890, 60),
        ),
    ]
    for definition, position in inputs:
        component = QgsProcessingModelParameter(definition.name())
        component.setPosition(position)
        component.setSize(QSizeF(*INPUT_SIZE))
        model.addModelParameter(definition, component)
    model.setParameterOrder([definition.name() for definition, _ in inputs])  # the workflow's order

    def child(alg_id, child_id, position, sources, outputs=()):
        """A step at position (its box's centre); its outputs (name, key, offset from it) below it."""
        step = QgsProcessingModelChildAlgorithm(alg_id)
        step.setChildId(child_id)
        step.setDescription(texts.STEPS[child_id])
        step.setPosition(position)
        for name, source in sources.items():
            step.addParameterSources(name, [source])
        step.setModelOutputs(
            {
                key: _model_output(QgsProcessingModelOutput, child_id, name, key, texts.OUTPUTS[key], position + offset)
                for name, key, offset in outputs
            }
        )
        model.addChildAlgorithm(step)

    param = QgsProcessingModelChildParameterSource.fromModelParameter
    output = QgsProcessingModelChildParameterSource.fromChildOutput
    below, left, right = QPointF(0, 80), QPointF(-120, 80), QPointF(120, 80)
    child(
        "tinedges:triangulateground",
        "triangulate",
        QPointF(150, 180),
        {"INPUT": param("pointcloud")},
        [("OUTPUT", "ground_tin", below)],
    )
    child(
        "tinedges:edgehierarchy",
        "hierarchy",
        QPointF(450, 340),
        {"INPUT": output("triangulate", "OUTPUT"), "LEVELS": param("levels"), "THRESHOLD": param("threshold")},
        [
            ("LEVELS_FOLDER", "level_meshes", left),
            ("SUMMARY", "level_summary", right),
            ("EDGES", "edges", left + below),
            ("REPORT", "histogram_report", right + below),
        ],
    )
    model.updateDestinationParameters()
    model.setOutputOrder([f"{child_id}:{name}" for child_id, name in OUTPUT_ORDER])
    return model


# the inputs' boxes: wide enough for "Threshold angle (degrees)" and its Slovak on one line
# (the modeler's default, 200 x 30, wraps it and clips the second line); each left-aligned with its step
INPUT_SIZE = (280, 30)

# the workflow's order of the outputs, as (step, the step's output)
OUTPUT_ORDER = (
    ("triangulate", "OUTPUT"),
    ("hierarchy", "LEVELS_FOLDER"),
    ("hierarchy", "SUMMARY"),
    ("hierarchy", "EDGES"),
    ("hierarchy", "REPORT"),
)


def _model_output(kind, child_id, name, key, label, position):
    """A model output named key (the parameter is `child_id:key`), labelled, a temporary file by default."""
    out = kind(key, label)
    out.setChildOutputName(name)
    out.setChildId(child_id)
    out.setPosition(position)
    out.setDefaultValue("TEMPORARY_OUTPUT")
    out.setMandatory(True)
    return out


def _sorted_attributes(xml):
    """Qt writes an element's attributes in hash order, which changes from run to run: sorted, a regenerated
    file differs only where the model does."""

    def sort(match):
        attributes = sorted(re.findall(r'(\w+)="([^"]*)"', match.group(2)))
        return match.group(1) + "".join(f' {name}="{value}"' for name, value in attributes) + match.group(3)

    return re.sub(r'(<\w+)((?:\s+\w+="[^"]*")+)(\s*/?>)', sort, xml)


def main():
    from qgis.core import QgsApplication

    app = QgsApplication([], False)
    app.initQgis()
    from tin_edge_detection.processing_provider.provider import TinEdgesProvider

    provider = TinEdgesProvider()
    QgsApplication.processingRegistry().addProvider(provider)
    os.makedirs(os.path.dirname(TARGET), exist_ok=True)
    if not build().toFile(TARGET):
        sys.exit(f"could not write {TARGET}")
    with open(TARGET, encoding="utf-8") as handle:
        text = handle.read()
    with open(TARGET, "w", encoding="utf-8") as handle:
        handle.write(_sorted_attributes(text))
    print(f"wrote {os.path.relpath(TARGET, ROOT)}")


if __name__ == "__main__":
    main()
