"""The shipped model's English texts, in one place: scripts/make_model.py writes them into
models/tin_edge_workflow.model3, scripts/translations.py collects them (tr_noop), and ShippedModel shows
them in the user's language (a model file holds one language only)."""

from ..core.i18n import tr_noop

NAME = tr_noop("TIN edge workflow (paper)")
GROUP = tr_noop("TIN edge detection")
DESCRIPTION = tr_noop(
    "The paper's workflow in one model: triangulate the ground points of a point cloud, decimate the TIN "
    "into levels (QECD), detect the edges of the last level and draw the angle histograms of every level. "
    "Open it in the graphical modeler to adapt it."
)
FILE_FILTER = tr_noop("LAS/LAZ point clouds (*.las *.laz *.LAS *.LAZ)")
# the model's inputs in the workflow's order: name -> (description, help)
INPUTS = {
    "pointcloud": (
        tr_noop("Point cloud (LAS/LAZ)"),
        tr_noop("A LAS, LAZ or COPC point cloud; its ground points (class 2) are triangulated."),
    ),
    "levels": (
        tr_noop("Level sequence"),
        tr_noop("Decimation levels: target face counts, or shares (below 1) of the previous level."),
    ),
    "threshold": (
        tr_noop("Threshold angle (degrees)"),
        tr_noop("Edges whose dihedral angle is above this are detected, and it is marked in the histograms."),
    ),
}
# the steps: child id -> description (the box's title in the modeler, the step's name in the log)
STEPS = {
    "triangulate": tr_noop("Triangulate"),
    "decimate": tr_noop("Decimate"),
    "detect_edges": tr_noop("Detect edges"),
    "histogram": tr_noop("Histograms"),
}
# the outputs in the workflow's order: name -> description
OUTPUTS = {
    "ground_tin": tr_noop("Ground TIN"),
    "level_meshes": tr_noop("Level meshes"),
    "level_table": tr_noop("Level table"),
    "edges": tr_noop("Edges"),
    "histogram_report": tr_noop("Histogram report"),
    "histogram_summary": tr_noop("Histogram summary"),
}
