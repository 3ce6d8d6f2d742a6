"""Build models/tin_edge_workflow.model3: triangulate -> decimate -> detect edges -> histogram.

The model file is committed; this script is how it was made (run it with QGIS's
python after changing an algorithm's parameters: .venv/bin/python scripts/make_model.py).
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
        QgsProcessingParameterNumber,
        QgsProcessingParameterFile,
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
    model.setHelpContent({"ALG_DESC": (
        "The paper's workflow in one model: triangulate the ground points of a point cloud, decimate the TIN "
        "into levels (QECD), detect the edges of the last level and draw the angle histograms of every level. "
        "Open it in the graphical modeler to adapt it."
    ), **helps})
    inputs = [
        # a file, not a point cloud layer: QGIS opens LAS/LAZ as layers only with its PDAL provider
        (QgsProcessingParameterFile("pointcloud", "Point cloud (LAS/LAZ)",
                                    fileFilter="LAS/LAZ point clouds (*.las *.laz *.LAS *.LAZ)"), QPointF(120, 60)),
        (QgsProcessingParameterString("levels", "Level sequence", "1000000, 0.2, 0.2, 0.2, 0.2"), QPointF(420, 60)),
        (QgsProcessingParameterNumber("threshold", "Threshold angle (degrees)",
                                      QgsProcessingParameterNumber.Type.Double, 30.0, False, 0.0, 180.0),
         QPointF(720, 60)),
    ]
    for definition, position in inputs:
        component = QgsProcessingModelParameter(definition.name())
        component.setPosition(position)
        model.addModelParameter(definition, component)

    def child(alg_id, child_id, position, sources, outputs=()):
        step = QgsProcessingModelChildAlgorithm(alg_id)
        step.setChildId(child_id)
        step.setDescription(child_id.replace("_", " "))
        step.setPosition(position)
        for name, source in sources.items():
            step.addParameterSources(name, [source])
        step.setModelOutputs({
            label: _model_output(QgsProcessingModelOutput, name, label, child_id) for name, label in outputs
        })
        model.addChildAlgorithm(step)

    param = QgsProcessingModelChildParameterSource.fromModelParameter
    output = QgsProcessingModelChildParameterSource.fromChildOutput
    child("tinedges:triangulateground", "triangulate", QPointF(120, 200),
          {"INPUT": param("pointcloud")}, [("OUTPUT", "Ground TIN")])
    child("tinedges:decimatemesh", "decimate", QPointF(420, 320),
          {"INPUT": output("triangulate", "OUTPUT"), "LEVELS": param("levels")},
          [("OUTPUT_FOLDER", "Level meshes"), ("TABLE", "Level table")])
    child("tinedges:detectedges", "detect_edges", QPointF(720, 440),
          {"INPUT": output("decimate", "LAST_LEVEL"), "THRESHOLD": param("threshold")}, [("EDGES", "Edges")])
    child("tinedges:anglehistogram", "histogram", QPointF(420, 560),
          {"INPUT": output("decimate", "LEVEL_FILES"), "THRESHOLD": param("threshold")},
          [("OUTPUT_HTML", "Histogram report"), ("SUMMARY", "Histogram summary")])
    model.updateDestinationParameters()
    return model


def _model_output(kind, name, label, child_id):
    out = kind(label)
    out.setChildOutputName(name)
    out.setChildId(child_id)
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
