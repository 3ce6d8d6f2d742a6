"""The edge hierarchy on real samples: persistence against its chance baseline, and what MeshLab leaves.

The pipeline of tinedges:edgehierarchy, in core calls: ground points triangulated,
decimated with the paper's levels (MeshLab's QECD in the worker, each level cleaned),
edges above 35° at every level, persistence (core.hierarchy.edge_persistence) with its
baselines. Once with Preserve normal off (MeshLab's default) and once on (the plugin's), with the
plugin's outline rule (QecdOptions), each level's folded faces and its vertical distance to the
original's points. Then the synthetic terraces of the tests: every rim and toe should
persist to the coarsest level, no noise bump past the finest.
Targets: detected / chance at the coarsest level ≥ 10; the fine length persisting to the
coarsest level ≤ 1.5 × the coarsest level's edge length.
"""

import os

import numpy as np

from .common import SHARED_DATA, row

SAMPLES = (("quarry", "isprs_samp53_quarry_utm32.laz"), ("IGN tile", "ignlidarhd_0292_6833_decimated_LA93.laz"))
LEVELS = "1000000, 0.2, 0.2, 0.2, 0.2"
THRESHOLD = 35.0
TERRACE_LEVELS, TERRACE_THRESHOLD = "1000000, 0.05, 0.5", 15.0  # as tests/test_alg_hierarchy.py
MIN_CHANCE_RATIO = 10.0
MAX_LENGTH_RATIO = 1.5


def decimated_levels(vertices, faces, levels, options):
    """[(vertices, faces, removed, folded)] of the original (level 0) and each level."""
    from tin_edge_detection.core.decimate import decimate_in_worker
    from tin_edge_detection.core.dihedral import folded_faces
    from tin_edge_detection.core.workers.interpreter import find_interpreter

    counts = {}

    def on_level(number, _vertices, _faces, removed, folded):
        counts[number] = (removed, folded)

    meshes = decimate_in_worker(find_interpreter(), vertices, faces, levels, options, on_level=on_level)
    return [(vertices, faces, 0, folded_faces(vertices, faces))] + [
        (v, f, *counts[number]) for number, (v, f) in enumerate(meshes, 1)
    ]


def vertical_offsets(points, vertices, faces, neighbours=24):
    """(n,) largest |dz| from each point to the faces whose plan holds it (folds: several); NaN outside."""
    from scipy.spatial import cKDTree

    corners = vertices[faces]
    _, near = cKDTree(corners[:, :, :2].mean(axis=1)).query(points[:, :2], k=min(neighbours, len(faces)))
    a, b, c = (corners[near, k] for k in range(3))
    e1, e2, p = b[..., :2] - a[..., :2], c[..., :2] - a[..., :2], points[:, None, :2] - a[..., :2]
    det = e1[..., 0] * e2[..., 1] - e1[..., 1] * e2[..., 0]
    with np.errstate(invalid="ignore", divide="ignore"):
        s = (p[..., 0] * e2[..., 1] - p[..., 1] * e2[..., 0]) / det
        t = (e1[..., 0] * p[..., 1] - e1[..., 1] * p[..., 0]) / det
    inside = (s >= -1e-9) & (t >= -1e-9) & (s + t <= 1 + 1e-9) & (det != 0)
    dz = np.abs(a[..., 2] + s * (b[..., 2] - a[..., 2]) + t * (c[..., 2] - a[..., 2]) - points[:, None, 2])
    dz = np.where(inside, dz, -1.0).max(axis=1)
    return np.where(dz >= 0, dz, np.nan)


def hierarchy(meshes, threshold):
    """(Persistence, Segments per level, tolerances) of levels 1.. of decimated_levels' meshes
    (core.hierarchy_run.edge_hierarchy, as tinedges:edgehierarchy)."""
    from tin_edge_detection.core.hierarchy_run import HierarchySettings, edge_hierarchy

    levels = [(v, f) for v, f, *_ in meshes[1:]]
    found = edge_hierarchy(levels, len(levels), HierarchySettings(threshold=threshold))
    return found.persistence, [level.segments() for level in found.levels], [level.tolerance for level in found.levels]


def sample(label, name, options_label, options):
    from tin_edge_detection.core.cleaning import clean_mesh
    from tin_edge_detection.core.levels import parse_levels
    from tin_edge_detection.core.pointcloud import read_class_points
    from tin_edge_detection.core.triangulate import triangulate

    tin = triangulate(read_class_points(os.path.join(SHARED_DATA, name)).xyz)
    vertices, faces, _ = clean_mesh(tin.vertices, tin.faces)
    meshes = decimated_levels(vertices, faces, parse_levels(LEVELS), options)
    result, segments, tolerances = hierarchy(meshes, THRESHOLD)
    print(f"\n  {label}, {options_label}: levels {LEVELS}, {THRESHOLD:g}°")
    row("level: faces / removed / folded", "edges", "tolerance m", "persist %", "chance %", "dz RMS m", "dz p99 m")
    for k, (v, f, removed, folded) in enumerate(meshes):
        dz = vertical_offsets(vertices, v, f) if k > 1 else np.zeros(1)
        dz = dz[np.isfinite(dz)]
        cells = (
            ("", "", "", "", "", "")
            if k == 0
            else (
                f"{len(segments[k - 1]):,}",
                f"{tolerances[k - 1]:.2f}",
                f"{100 * result.detected[k - 1]:.1f}",
                f"{100 * result.chance[k - 1]:.2f}",
                f"{np.sqrt((dz**2).mean()):.3f}",
                f"{np.percentile(dz, 99):.3f}",
            )
        )
        row(f"{k}: {len(f):,} / {removed:,} / {folded:,}", *cells)
    coarsest = len(meshes) - 1
    ratio = result.detected[-1] / max(result.chance[-1], 1e-12)
    fine_length = segments[0].lengths()[result.levels == coarsest].sum()
    length_ratio = fine_length / segments[-1].lengths().sum()
    row(
        f"detected / chance at level {coarsest}",
        f"{ratio:.1f}",
        "",
        f"(≥ {MIN_CHANCE_RATIO:g})",
        "met" if ratio >= MIN_CHANCE_RATIO else "NOT MET",
    )
    row(
        f"fine length to level {coarsest} / its edges",
        f"{length_ratio:.2f}",
        f"{fine_length:,.0f} m",
        f"(≤ {MAX_LENGTH_RATIO:g})",
        "met" if length_ratio <= MAX_LENGTH_RATIO else "NOT MET",
    )


def terraces():
    import synthetic
    from tin_edge_detection.core.decimate import QecdOptions
    from tin_edge_detection.core.levels import parse_levels

    vertices, faces, bumps = synthetic.terraces_with_bumps()
    meshes = decimated_levels(vertices, faces, parse_levels(TERRACE_LEVELS), QecdOptions())
    result, segments, _ = hierarchy(meshes, TERRACE_THRESHOLD)
    centre = 0.5 * (segments[0].start + segments[0].end)
    rim = np.min([np.abs(centre[:, 0] - x) for x in synthetic.TERRACE_RIM_LINES], axis=0) < 1e-6
    bump = np.min([np.max(np.abs(centre - b), axis=1) for b in bumps], axis=0) <= synthetic.BUMP_HALF_WIDTH
    coarsest = len(meshes) - 1
    print(f"\n  synthetic terraces: levels {TERRACE_LEVELS}, {TERRACE_THRESHOLD:g}°")
    row(
        "rim and toe edges persisting to the coarsest level",
        f"{(result.levels[rim] == coarsest).sum():,}",
        f"of {rim.sum():,}",
        "met" if (result.levels[rim] == coarsest).all() else "NOT MET",
    )
    row(
        "bump edges past the finest level",
        f"{(result.levels[bump] > 1).sum():,}",
        f"of {bump.sum():,}",
        "met" if (result.levels[bump] == 1).all() else "NOT MET",
    )
    row(
        "chance at the coarsest level %",
        f"{100 * result.chance[-1]:.2f}",
        "detected %",
        f"{100 * result.detected[-1]:.1f}",
    )


def main():
    from tin_edge_detection.core.decimate import QecdOptions

    for label, name in SAMPLES:
        if not os.path.isfile(os.path.join(SHARED_DATA, name)):
            print(f"  {label}: {name} not in {SHARED_DATA}; skipped")
            continue
        for options_label, options in (
            ("Preserve normal off (MeshLab's default)", QecdOptions(preserve_normal=False)),
            ("Preserve normal (the plugin's default)", QecdOptions()),
        ):
            sample(label, name, options_label, options)
    terraces()
