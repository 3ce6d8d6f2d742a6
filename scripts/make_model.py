"""Build models/tin_edge_workflow.model3: triangulate -> decimate -> detect edges -> histogram.

The model file is committed; this script is how it was made (run it with QGIS's
python after changing an algorithm's parameters: .venv/bin/python scripts/make_model.py).
Its id, tinedges:tinedgeworkflow, and its icon come from the file name (processing_provider/models.py).
"""

import os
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
    from qgis.PyQt.QtCore import QPointF

    model = QgsProcessingModelAlgorithm("TIN edge workflow (paper)", "TIN edge detection", "tinedgeworkflow")
    helps = {
        "pointcloud": "A LAS, LAZ or COPC point cloud; its ground points (class 2) are triangulated.",
        "levels": "Decimation levels: target face counts, or shares (below 1) of the previous level.",
        "threshold": "Edges whose dihedral angle is above this are detected, and it is marked in the histograms.",
    }
    # the modeler keeps an input's help in the model's help content, under the input's name
    model.setHelpContent(
        {
            "ALG_DESC": (
                "The paper's workflow in one model: triangulate the ground points of a point cloud, decimate the TIN "
                "into levels (QECD), detect the edges of the last level and draw the angle histograms of every level. "
                "Open it in the graphical modeler to adapt it."
            ),
            **helps,
        }
    )
    inputs = [
        # a file, not a point cloud layer: QGIS opens LAS/LAZ as layers only with its PDAL provider
        (
            QgsProcessingParameterFile(
                "pointcloud", "Point cloud (LAS/LAZ)", fileFilter="LAS/LAZ point clouds (*.las *.laz *.LAS *.LAZ)"
            ),
            QPointF(150, 60),
        ),
        (QgsProcessingParameterString("levels", "Level sequence", "1000000, 0.2, 0.2, 0.2, 0.2"), QPointF(450, 60)),
        (
            QgsProcessingParameterNumber(
                "threshold",
                "Threshold angle (degrees)",
                QgsProcessingParameterNumber.Type.Double,
                30.0,
                False,
                0.0,
                180.0,
            ),
            QPointF(850, 60),
        ),
    ]
    for definition, position in inputs:
        component = QgsProcessingModelParameter(definition.name())
        component.setPosition(position)
        model.addModelParameter(definition, component)
    model.setParameterOrder([definition.name() for definition, _ in inputs])  # the workflow's order

    def child(alg_id, child_id, position, sources, outputs=()):
        """A step at position (its box's centre); its outputs (name, label, offset from it) below it."""
        step = QgsProcessingModelChildAlgorithm(alg_id)
        step.setChildId(child_id)
        step.setDescription(child_id.replace("_", " "))
        step.setPosition(position)
        for name, source in sources.items():
            step.addParameterSources(name, [source])
        step.setModelOutputs(
            {
                key: _model_output(QgsProcessingModelOutput, child_id, name, key, label, position + offset)
                for name, key, label, offset in outputs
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
        [("OUTPUT", "ground_tin", "Ground TIN", below)],
    )
    child(
        "tinedges:decimatemesh",
        "decimate",
        QPointF(450, 340),
        {"INPUT": output("triangulate", "OUTPUT"), "LEVELS": param("levels")},
        [("OUTPUT_FOLDER", "level_meshes", "Level meshes", left), ("TABLE", "level_table", "Level table", right)],
    )
    child(
        "tinedges:detectedges",
        "detect_edges",
        QPointF(850, 500),
        {"INPUT": output("decimate", "LAST_LEVEL"), "THRESHOLD": param("threshold")},
        [("EDGES", "edges", "Edges", below)],
    )
    child(
        "tinedges:anglehistogram",
        "histogram",
        QPointF(450, 580),
        {"INPUT": output("decimate", "LEVEL_FILES"), "THRESHOLD": param("threshold")},
        [
            ("OUTPUT_HTML", "histogram_report", "Histogram report", left),
            ("SUMMARY", "histogram_summary", "Histogram summary", right),
        ],
    )
    model.updateDestinationParameters()
    model.setOutputOrder([f"{child_id}:{name}" for child_id, name in OUTPUT_ORDER])
    return model


# the workflow's order of the outputs, as (step, the step's output)
OUTPUT_ORDER = (
    ("triangulate", "OUTPUT"),
    ("decimate", "OUTPUT_FOLDER"),
    ("decimate", "TABLE"),
    ("detect_edges", "EDGES"),
    ("histogram", "OUTPUT_HTML"),
    ("histogram", "SUMMARY"),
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
    print(f"wrote {os.path.relpath(TARGET, ROOT)}")


if __name__ == "__main__":
    main()
