"""False breaklines along the data's edge (issue 14), with and without the hull peel, on the real samples.

For each sample: the ground points triangulated as the plugin does (core.triangulate.triangulate)
once with the peel of core/hull.py off and once with it on (the default), and the edges above the
threshold. Reported: the selected length; the share within 5 m of the convex hull (as the issue
counted) and of the data boundary (the peeled TIN's boundary); the share of that near length that
borders a sliver (a plan angle under 5°); the excess: the near length beyond what the interior's
length per area would put in the near strip's area; the slope change across the near lines, from planes
fitted to the ground points on either side (a real break bends them); and whether the selected edges
more than 5 m inside the boundary are the same edges with and without the peel. On the first sample,
the area a peel would take from QECD levels of its TIN, by the radius alone and with the angle limit
that tinedges:detectedges adds for meshes made elsewhere; on every sample, that rule on the unpeeled
TIN, as detection sees a Delaunay TIN made elsewhere.
"""

import numpy as np

from .common import available_samples, row, timed
from .lines import (
    NEAR_BOUNDARY,
    SLIVER_DEG,
    boundary_segments,
    distance_to_segments,
    plan_lengths,
    slope_change,
    smallest_plan_angle,
)

SAMPLES = (
    "isprs_samp53_quarry_utm32.laz",
    "ignlidarhd_0292_6833_decimated_LA93.laz",
    "isprs_samp61_embankment_utm32.laz",
    "isprs_samp11_steepslope_buildings_utm32.laz",
    "pdal_hexbin_crop_mountain.las",
    "lidR_Topography.laz",
    "ahn_small_startinpy.laz",
    "ignlidarhd_dense_field_LA93.laz",
)
THRESHOLDS = (30.0, 35.0)  # the detection's default, and the paper's for its quarry
DECIMATED_FACES = (13_000, 2_600, 520)  # the quarry TIN's 20 %, 4 % and 0.8 %, as the paper's levels shrink
FLAT_CHANGE_DEG = 10.0  # a near line across which the fitted planes bend less is counted as no real break


def convex_hull_segments(xy):
    from scipy.spatial import ConvexHull

    ring = xy[ConvexHull(xy).vertices]
    return np.stack([ring, np.roll(ring, -1, axis=0)], axis=1)


def selected(tin, threshold):
    """(segments (s, 2, 2), plan-sliver flag (s,), endpoint keys) of the edges above the threshold."""
    from tin_edge_detection.core.dihedral import dihedral_angles

    table = dihedral_angles(tin.vertices, tin.faces)
    pick = table.select(threshold)
    ends = tin.vertices[table.edge_vertices[pick]]
    sliver = smallest_plan_angle(tin.vertices, table.faces) < SLIVER_DEG
    borders_sliver = sliver[table.face_a[pick]] | sliver[table.face_b[pick]]
    keys = np.sort(ends[:, :, :2].reshape(len(ends), 4).view(np.complex128), axis=1)
    return ends[:, :, :2], borders_sliver, keys


def edge_set(keys, mask):
    return {tuple(k) for k in keys[mask].tolist()}


def measure(name, threshold, raw, peeled, ground, tree):
    hull = convex_hull_segments(ground[:, :2])
    boundary = boundary_segments(peeled.vertices, peeled.faces)
    spacing = float(np.median(plan_lengths(boundary)))
    figures = {}
    interior = {}
    for label, tin in (("raw", raw), ("peeled", peeled)):
        segments, borders_sliver, keys = selected(tin, threshold)
        middle = segments.mean(axis=1)
        length = plan_lengths(segments)
        near_hull = distance_to_segments(middle, hull) < NEAR_BOUNDARY
        from_boundary = distance_to_segments(middle, boundary) if label == "peeled" else None
        figures[label] = (length.sum(), length[near_hull].sum())
        if label == "peeled":
            near = from_boundary < NEAR_BOUNDARY
            change = slope_change(ground, tree, segments[near], 2.0 * spacing)
            flat = change < FLAT_CHANGE_DEG
            interior[label] = edge_set(keys, ~near)
            share = near_area_share(tin, boundary)
            excess = length[near].sum() - length[~near].sum() * share / (1.0 - share)
            figures["near"] = (
                length[near].sum(),
                length[near][borders_sliver[near]].sum(),
                length[near][flat].sum(),
                float(np.median(change)) if len(change) else 0.0,
                float(np.median(slope_change(ground, tree, segments[~near], 2.0 * spacing))),
                share,
                excess,
            )
        else:
            inside_raw = distance_to_segments(middle, boundary) >= NEAR_BOUNDARY
            inside_raw &= inside_data(peeled, middle)
            interior[label] = edge_set(keys, inside_raw)
    total_raw, hull_raw = figures["raw"]
    total, hull_peeled = figures["peeled"]
    near, near_sliver, near_flat, near_change, inside_change, share, excess = figures["near"]
    row(
        f"{name[:30]} {threshold:g}°",
        f"{total_raw:,.0f} m",
        f"{100 * hull_raw / total_raw:.1f} %",
        f"{total:,.0f} m",
        f"{100 * hull_peeled / total:.1f} %",
        f"{100 * near / total:.1f} %",
        f"{100 * share:.1f} %",
        f"{100 * excess / total:.1f} %",
        f"{100 * near_sliver / total:.2f} %",
        f"{100 * near_flat / total:.2f} %",
        f"{near_change:.0f}° / {inside_change:.0f}°",
        str(interior["raw"] == interior["peeled"]),
    )


def near_area_share(tin, boundary):
    """Share of the TIN's plan area whose faces have their centre within NEAR_BOUNDARY of the boundary."""
    corners = tin.vertices[tin.faces][:, :, :2]
    e1, e2 = corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]
    area = 0.5 * np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    near = distance_to_segments(corners.mean(axis=1), boundary) < NEAR_BOUNDARY
    return float(area[near].sum() / area.sum())


def inside_data(tin, points):
    """Which points lie on a face of the TIN (the peel removes faces, so the raw TIN reaches further)."""
    from matplotlib.tri import Triangulation

    finder = Triangulation(tin.vertices[:, 0], tin.vertices[:, 1], tin.faces).get_trifinder()
    return finder(points[:, 0], points[:, 1]) >= 0


def made_elsewhere(raw, ground):
    """The detection's rule (flat triangles only) on the unpeeled TIN, as on a Delaunay TIN made elsewhere."""
    from types import SimpleNamespace

    from tin_edge_detection.core.hull import PEEL_FLAT_ANGLE, peel_hull

    keep = peel_hull(raw.vertices, raw.faces, flat_angle=PEEL_FLAT_ANGLE).keep
    segments = selected(SimpleNamespace(vertices=raw.vertices, faces=raw.faces[keep]), THRESHOLDS[0])[0]
    length = plan_lengths(segments)
    near = distance_to_segments(segments.mean(axis=1), convex_hull_segments(ground[:, :2])) < NEAR_BOUNDARY
    print(
        f"    as a TIN made elsewhere (detection's rule): peeled {int((~keep).sum()):,} faces; at "
        f"{THRESHOLDS[0]:g}° {100 * length[near].sum() / length.sum():.1f} % within 5 m of the hull"
    )


def plan_areas(vertices, faces):
    corners = vertices[faces][:, :, :2]
    e1, e2 = corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]
    return 0.5 * np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])


def decimated_levels(tin):
    """The detection's rule (flat triangles only) against the radius alone, on QECD levels of the TIN.

    Decimated with the plugin's own worker, boundary preserved, as tinedges:decimatemesh does.
    """
    from tin_edge_detection.core.decimate import QecdOptions, decimate_in_worker
    from tin_edge_detection.core.hull import PEEL_FLAT_ANGLE, peel_hull
    from tin_edge_detection.core.levels import DecimationStep
    from tin_edge_detection.core.workers.interpreter import find_interpreter

    levels = [DecimationStep(faces=faces) for faces in DECIMATED_FACES]
    for vertices, faces in decimate_in_worker(
        find_interpreter(), tin.vertices, tin.faces, levels, QecdOptions(preserve_boundary=True)
    ):
        area = plan_areas(vertices, faces)
        shares = [
            100 * area[~peel_hull(vertices, faces, flat_angle=angle).keep].sum() / area.sum()
            for angle in (None, PEEL_FLAT_ANGLE)
        ]
        row(f"  level of {len(faces):,} faces", f"{shares[0]:.2f} %", f"{shares[1]:.2f} %")


def main():
    from scipy.spatial import cKDTree

    from tin_edge_detection.core.pointcloud import read_class_points
    from tin_edge_detection.core.triangulate import triangulate

    print("Selected edges (plan length) near the data's edge, without the hull peel (raw) and with it (default)")
    row(
        "sample, threshold",
        "raw total",
        "raw ≤5 m hull",
        "total",
        "≤5 m hull",
        "≤5 m bound.",
        "area ≤5 m",
        "excess",
        "sliver",
        "flat",
        "Δslope near/in",
        "interior same",
    )
    for name, path in available_samples(SAMPLES):
        ground = read_class_points(path).xyz
        raw = triangulate(ground, peel_hull_faces=False)
        seconds, peeled = timed(triangulate, ground)
        tree = cKDTree(ground[:, :2])
        print(
            f"  {name}: {len(ground):,} ground points; peeled {peeled.hull_faces_removed:,} of "
            f"{len(raw.faces):,} faces (radius over {peeled.peel_radius:.2f} m); triangulation {seconds:.2f} s"
        )
        for threshold in THRESHOLDS:
            measure(name, threshold, raw, peeled, ground, tree)
        made_elsewhere(raw, ground)
        if name == SAMPLES[0]:
            print("  Area peeled from decimated levels of that TIN: radius alone / with the detection's angle limit")
            decimated_levels(peeled)
