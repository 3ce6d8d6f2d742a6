"""The shipped model's English texts, in one place: scripts/make_model.py writes them into
models/tin_edge_workflow.model3, scripts/translations.py collects them (tr_noop), and ShippedModel shows
them in the user's language (a model file holds one language only)."""

from ..core.i18n import tr_noop

NAME = tr_noop("TIN edge workflow (paper)")
GROUP = tr_noop("TIN edge detection")
DESCRIPTION = tr_noop(
    "The paper's workflow in one model: triangulate the ground points of a point cloud, then the edge "
    "hierarchy: decimate the TIN into levels (QECD), detect the edges of every level, give each level-1 edge "
    "its persistence across the levels and draw the angle histograms of every level. The Edges output holds "
    "the edges of all levels with a level field (the TIN is level 0, each step makes the next level) and, "
    "on level 1, the persistence. The paper's sequence '1000000, 0.2, 0.2, 0.2, 0.2' fits a TIN of millions "
    "of faces; a sample of a few hundred thousand points gives levels 4 and 5 of a few hundred and about a "
    "hundred faces, which hold only a few edges: shorten the sequence (for example '1000000, 0.2, 0.2, 0.2') "
    "so that the last level keeps several hundred faces. Open it in the graphical modeler to adapt it."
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
        tr_noop(
            "Decimation levels: target face counts, or shares (below 1) of the previous level. Fit it to the "
            "input's size: the last level should keep several hundred faces (each 0.2 step keeps a fifth)."
        ),
    ),
    "threshold": (
        tr_noop("Threshold angle (degrees)"),
        tr_noop(
            "Edges whose dihedral angle is above this are detected at every level, and it is marked in the histograms."
        ),
    ),
}
# the steps: child id -> description (the box's title in the modeler, the step's name in the log)
STEPS = {
    "triangulate": tr_noop("Triangulate"),
    "hierarchy": tr_noop("Edge hierarchy"),
}
# the outputs in the workflow's order: name -> description
OUTPUTS = {
    "ground_tin": tr_noop("Ground TIN"),
    "level_meshes": tr_noop("Level meshes"),
    "level_summary": tr_noop("Level summary"),
    "edges": tr_noop("Edges"),
    "histogram_report": tr_noop("Histogram report"),
}
