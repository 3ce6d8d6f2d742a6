"""Generalised breaklines (core/generalise.py) against the raw merged ones, on the real samples.

The ground points triangulated as the plugin does, edges above 30° merged per convexity as
tinedges:detectedges merges them, then generalised within one median edge length. Reported: the
vertices and plan length before and after, the turning (sum of absolute direction changes per
100 m, the zigzag), and the largest plan distance of a generalised line from its raw line.
"""

import numpy as np

from .common import available_samples, row, timed
from .lines import distance_to_segments, sample_segments

SAMPLES = ("isprs_samp53_quarry_utm32.laz", "ignlidarhd_0292_6833_decimated_LA93.laz")
THRESHOLD = 30.0


def merged_lines(path):
    """(list of (k, 3) raw lines, median plan edge length)."""
    from tin_edge_detection.core.dihedral import CONCAVE, CONVEX, dihedral_angles
    from tin_edge_detection.core.geometry import plan_edge_lengths
    from tin_edge_detection.core.pointcloud import read_class_points
    from tin_edge_detection.core.polylines import merge_segments
    from tin_edge_detection.core.triangulate import triangulate

    tin = triangulate(read_class_points(path).xyz)
    table = dihedral_angles(tin.vertices, tin.faces)
    selected = table.select(THRESHOLD)
    lines = []
    for convexity in (CONVEX, CONCAVE):
        pick = np.flatnonzero(selected & (table.convexity == convexity))
        lines += [tin.vertices[ids] for ids in merge_segments(table.edge_vertices[pick], len(tin.vertices)).vertex_ids]
    return lines, float(np.median(plan_edge_lengths(tin.vertices, tin.faces)))


def segments_of(lines):
    return np.concatenate([np.stack([line[:-1, :2], line[1:, :2]], axis=1) for line in lines])


def turning_per_100m(lines):
    """Sum of absolute changes of plan direction (degrees) per 100 m of line."""
    turning = length = 0.0
    for line in lines:
        step = np.diff(line[:, :2], axis=0)
        heading = np.arctan2(step[:, 1], step[:, 0])
        turn = np.angle(np.exp(1j * np.diff(heading)))
        turning += np.degrees(np.abs(turn)).sum()
        length += np.linalg.norm(step, axis=1).sum()
    return 100.0 * turning / length


def largest_departure(raw, simplified):
    """The largest plan distance of a generalised line's points from its own raw line, over all lines."""
    worst = 0.0
    for before, after in zip(raw, simplified):
        if len(after) > 1:
            points = sample_segments(segments_of([after]))[0]
            worst = max(worst, float(distance_to_segments(points, segments_of([before])).max()))
    return worst


def plan_length(lines):
    return float(sum(np.linalg.norm(np.diff(line[:, :2], axis=0), axis=1).sum() for line in lines))


def main():
    from tin_edge_detection.core.generalise import GENERALISE_TOLERANCE, generalise

    row(
        "sample",
        "lines",
        "vertices raw",
        "vertices gen.",
        "length raw",
        "length gen.",
        "turn/100 m raw",
        "turn gen.",
        "max departure",
        "seconds",
    )
    for name, path in available_samples(SAMPLES):
        raw, spacing = merged_lines(path)
        tolerance = GENERALISE_TOLERANCE * spacing
        seconds, simplified = timed(generalise, raw, tolerance)
        row(
            name[:30],
            f"{len(raw):,}",
            f"{sum(map(len, raw)):,}",
            f"{sum(map(len, simplified)):,}",
            f"{plan_length(raw):,.0f} m",
            f"{plan_length(simplified):,.0f} m",
            f"{turning_per_100m(raw):,.0f}",
            f"{turning_per_100m(simplified):,.0f}",
            f"{largest_departure(raw, simplified):.2f} m",
            f"{seconds:.3f}",
        )
        print(f"    tolerance {tolerance:.2f} m (one median edge length)")
