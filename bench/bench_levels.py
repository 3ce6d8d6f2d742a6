"""Coarse levels on the default route (issue #21): every level at its target, its outline near the TIN's,
its edges on real structure, stable under ±1 cm of jitter, and persistence against three baselines.

The default route in core calls: a LAS/LAZ's ground points triangulated with the defaults of
tinedges:triangulateground (hull peeled), the plugin's QecdOptions, the paper's levels
'1000000, 0.2, 0.2, 0.2, 0.2' in MeshLab's single pass, edges above 35° at every level
(core.hierarchy_run.edge_hierarchy, as tinedges:edgehierarchy). The OBJ sample is a mesh, read and cleaned as
the algorithms read meshes; the DEM raster is not on this route and is left out.
Targets (issue #21): every level within 1 % of its target (2 faces on levels of under 200); the outline
deviation within the level's tolerance; at every level of 500 faces or more at least 75 % of the selected
length within 3 m of a level-1 edge; with ±1 cm of z jitter at least 80 % of each level's length within
the level's tolerance of the unjittered run; at level 5 of the quarry and the IGN tile detected ÷ uniform
chance ≥ 10, ÷ random level-1 TIN edges ≥ 5, ÷ bent level-1 edges ≥ 3.
"""

import os

import numpy as np

from .common import SHARED_DATA, row

LEVELS = "1000000, 0.2, 0.2, 0.2, 0.2"
THRESHOLD = 35.0
STRUCTURE_DISTANCE = 3.0  # metres from a level-1 edge
STRUCTURE_MIN_FACES, STRUCTURE_SHARE = 500, 0.75
JITTER, STABLE_SHARE = 0.01, 0.8
TARGET_SLACK, TARGET_SLACK_FACES = 0.01, 2
RATIO_TARGETS = {"chance": 10.0, "tin_edges": 5.0, "bent": 3.0}
RATIO_SAMPLES = ("isprs_samp53_quarry_utm32.laz", "ignlidarhd_0292_6833_decimated_LA93.laz")
SAMPLES = (
    "isprs_samp53_quarry_utm32.laz",
    "ignlidarhd_0292_6833_decimated_LA93.laz",
    "isprs_samp11_steepslope_buildings_utm32.laz",
    "isprs_samp61_embankment_utm32.laz",
    "pdal_hexbin_crop_mountain.las",
    "lidR_Topography.laz",
    "ahn_small_startinpy.laz",
    "ignlidarhd_dense_field_LA93.laz",
    "pdal_autzen_1.2-with-color_tin.obj",
)


def ground_tin(path):
    """(vertices, faces) of the default route's level 0: the ground TIN of a point cloud, or a mesh as read."""
    from tin_edge_detection.core.cleaning import clean_mesh, read_clean_mesh
    from tin_edge_detection.core.pointcloud import read_class_points
    from tin_edge_detection.core.triangulate import triangulate

    if path.endswith(".obj"):
        return read_clean_mesh(path)[:2]
    tin = triangulate(read_class_points(path).xyz)
    return clean_mesh(tin.vertices, tin.faces)[:2]


def levels_of(vertices, faces, options=None):
    """The levels 1…n of the paper's sequence (MeshLab's single pass in the worker)."""
    from tin_edge_detection.core.decimate import QecdOptions, decimate_in_worker
    from tin_edge_detection.core.levels import parse_levels
    from tin_edge_detection.core.workers.interpreter import find_interpreter

    return decimate_in_worker(find_interpreter(), vertices, faces, parse_levels(LEVELS), options or QecdOptions())


def hierarchy_of(meshes):
    from tin_edge_detection.core.hierarchy_run import HierarchySettings, edge_hierarchy

    return edge_hierarchy(meshes, len(meshes), HierarchySettings(threshold=THRESHOLD))


def outline_touching_share(vertices, faces, level):
    """The share of a level's selected length on edges with an end on the outline (fans from the outline)."""
    from scipy.spatial import cKDTree

    from tin_edge_detection.core.outline import outline

    edge = outline(vertices, faces)
    lengths = level.segments().lengths()
    if len(edge) == 0 or len(lengths) == 0:
        return 0.0
    ends = cKDTree(np.concatenate([edge.start, edge.end]))
    touches = (ends.query(level.start[:, :2])[0] == 0) | (ends.query(level.end[:, :2])[0] == 0)
    return float(lengths[touches].sum() / max(lengths.sum(), 1e-12))


def stability(reference, jittered):
    """Per level: the share of the jittered run's selected length within the level's tolerance of the
    unjittered run's edges (issue #21: the edges keep their length near the unjittered ones)."""
    from tin_edge_detection.core.hierarchy import length_near

    return [length_near(b.segments(), a.segments(), a.tolerance) for a, b in zip(reference.levels, jittered.levels)]


def targets(input_faces):
    from tin_edge_detection.core.levels import expected_faces, parse_levels

    return expected_faces(parse_levels(LEVELS), input_faces)


def on_target(faces, target):
    return abs(faces - target) <= max(TARGET_SLACK * target, TARGET_SLACK_FACES)


def sample(name):
    from tin_edge_detection.core.hierarchy import BASELINES, length_near
    from tin_edge_detection.core.outline import outline, outline_deviation

    vertices, faces = ground_tin(os.path.join(SHARED_DATA, name))
    meshes = levels_of(vertices, faces)
    result = hierarchy_of(meshes)
    rng = np.random.default_rng(0)
    shaken = vertices + np.column_stack([np.zeros((len(vertices), 2)), rng.uniform(-JITTER, JITTER, len(vertices))])
    stable = stability(result, hierarchy_of(levels_of(shaken, faces)))
    original = outline(vertices, faces)
    finest = result.levels[0].segments()
    print(f"\n  {name}: {len(faces):,} faces at level 0, {len(original):,} boundary edges; {LEVELS}, {THRESHOLD:g}°")
    row(
        "level: faces / target",
        "outline edges",
        "outline dev m",
        "tolerance m",
        "edges",
        "≤3 m of L1 %",
        "on outline %",
        "jitter-stable %",
        "persist %",
        *(f"÷ {key}" for key in BASELINES),
    )
    failures = []
    for k, ((v, f), level, target, steady) in enumerate(zip(meshes, result.levels, targets(len(faces)), stable), 1):
        deviation = outline_deviation(original, outline(v, f))
        near = length_near(level.segments(), finest, STRUCTURE_DISTANCE)
        ratios = [result.persistence.ratio(key)[k - 1] for key in BASELINES]
        row(
            f"{k}: {len(f):,} / {target:,}",
            f"{len(outline(v, f)):,}",
            f"{deviation:.2f}",
            f"{level.tolerance:.2f}",
            f"{len(level.angle):,}",
            f"{100 * near:.0f}",
            f"{100 * outline_touching_share(v, f, level):.0f}",
            f"{100 * steady:.0f}",
            f"{100 * result.persistence.detected[k - 1]:.2f}",
            *(f"{r:.1f}" for r in ratios) if k > 1 else ("",) * len(ratios),
        )
        failures += [f"level {k} misses its target"] * (not on_target(len(f), target))
        failures += [f"level {k}'s outline strays past its tolerance"] * (deviation > level.tolerance)
        failures += [f"level {k}: edges off structure"] * (len(f) >= STRUCTURE_MIN_FACES and near < STRUCTURE_SHARE)
        failures += [f"level {k} unstable under jitter"] * (steady < STABLE_SHARE)
    if name in RATIO_SAMPLES:
        failures += [
            f"level {len(meshes)}: detected ÷ {key} below {goal:g}"
            for key, goal in RATIO_TARGETS.items()
            if result.persistence.ratio(key)[-1] < goal
        ]
    row("targets", "met" if not failures else "NOT MET: " + "; ".join(failures))


def main():
    for name in SAMPLES:
        if not os.path.isfile(os.path.join(SHARED_DATA, name)):
            print(f"  {name} not in {SHARED_DATA}; skipped")
            continue
        sample(name)
