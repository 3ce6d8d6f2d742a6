"""Weak rims (issue 14): the quarry's north-west benches, edge by edge and across a strip.

The benches in the north-west of the ISPRS quarry sample go from 3–6° to 34–36° of slope, but
their steepest TIN angle within 2.5 m is only 24–35°. Reference: WhiteboxTools' BreaklineMapping
(bench_peer's DEM and threshold 4) inside the box below. For the plugin's edge angle and for the
angle accumulated across a strip (core/strip.py), at 35°, 25° and 20°: the share of the reference
length within one point spacing of a plugin line (recovery), the share of the plugin's length in
the box near a reference line, the plugin's length in the box, and the distance from the rim at
RIM to the nearest plugin line.
"""

import os
import tempfile

import numpy as np

from .bench_peer import EPSG, whitebox_in_child
from .common import SHARED_DATA, row
from .lines import distance_to_segments, plan_lengths, share_within

SAMPLE = "isprs_samp53_quarry_utm32.laz"
BOX = (494680.0, 5420600.0, 494820.0, 5420780.0)  # west, south, east, north: the north-west benches
RIM = (494744.0, 5420691.0)
THRESHOLDS = (35.0, 25.0, 20.0)
REFERENCE_THRESHOLD = 4.0


def in_box(segments):
    middle = segments.mean(axis=1)
    west, south, east, north = BOX
    return segments[(middle[:, 0] >= west) & (middle[:, 0] <= east) & (middle[:, 1] >= south) & (middle[:, 1] <= north)]


def main():
    from tin_edge_detection.core.dihedral import dihedral_angles
    from tin_edge_detection.core.hull import PEEL_ALPHA
    from tin_edge_detection.core.pointcloud import read_class_points
    from tin_edge_detection.core.strip import select_across_strip
    from tin_edge_detection.core.triangulate import triangulate

    path = os.path.join(SHARED_DATA, SAMPLE)
    if not os.path.isfile(path):
        print(f"  {SAMPLE}: not available, skipped")
        return
    ground = read_class_points(path).xyz
    tin = triangulate(ground)
    table = dihedral_angles(tin.vertices, tin.faces)
    spacing = tin.peel_radius / PEEL_ALPHA
    with tempfile.TemporaryDirectory() as folder:
        reference = in_box(whitebox_in_child(ground, EPSG[SAMPLE], folder, REFERENCE_THRESHOLD)[0])
    print(
        f"  reference: WhiteboxTools at {REFERENCE_THRESHOLD:g}, {plan_lengths(reference).sum():,.0f} m in the box; "
        f"one spacing = {spacing:.2f} m"
    )
    row("angle, threshold", "recovery", "near reference", "length in box", "rim to line")
    for label, select in (("edge", table.select), ("across strip", lambda t: select_across_strip(table, t))):
        for threshold in THRESHOLDS:
            ours = in_box(tin.vertices[table.edge_vertices[select(threshold)]][:, :, :2])
            rim = distance_to_segments(np.array([RIM]), ours)[0]
            row(
                f"{label}, {threshold:g}°",
                f"{100 * share_within(reference, ours, spacing):.0f} %",
                f"{100 * share_within(ours, reference, spacing):.0f} %",
                f"{plan_lengths(ours).sum():,.0f} m",
                f"{rim:.1f} m",
            )
