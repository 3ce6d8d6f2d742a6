"""A synthetic survey with known breaklines at any size, and a decimated level scored by its edges against them.

The survey: a square of terraces (2.5 m risers over 2 m, 51°, north-south), a road cut across it (3 m walls
over 3 m, 45°) and a quarry with three benches (6 m walls over 3 m, 63°), on a gently sloping plane with
height noise, as a grid TIN at a given spacing and national-grid coordinates (tests.scenes' features, so the
breaklines are exact: every knot of a profile). Scored: the edges above 10, 20 and 35 degrees, and
completeness and correctness (Heipke, core.evaluate.match_lines) of the edges above 30 and 35 degrees against
the breaklines within a 1 m buffer.
"""

import numpy as np

ANGLES = (10.0, 20.0, 35.0)  # counted
SCORED = (30.0, 35.0)  # scored against the breaklines
BUFFER = 1.0  # m
NOISE = 0.03  # m
SHIFT = np.array([652_000.0, 6_862_000.0, 0.0])


def truth_scene(size):
    """The Scene (tests.scenes) of a size × size m survey: terraces in the west, a quarry in the east, a road
    cut across both."""
    from synthetic.scenes import Feature, Scene

    knots, x, z = [(0.2 * size - 1.0, 0.0)], 0.2 * size, 0.0
    while x < 0.5 * size:  # a riser every 25 m
        knots += [(x, z), (x + 2.0, z + 2.5)]
        x, z = x + 25.0, z + 2.5
    terraces = Feature(centre=(0.0, 0.0), knots=tuple(knots + [(10 * size, z)]))
    quarry_knots = []
    for radius, depth in ((0.08 * size, -12.0), (0.13 * size, -6.0), (0.18 * size, 0.0)):
        quarry_knots += [(radius - 3.0, depth - 6.0), (radius, depth)]
    quarry = Feature(
        centre=(0.72 * size, 0.45 * size),
        knots=tuple(quarry_knots + [(10 * size, 0.0)]),
        radius_from_centre=True,
    )
    road = Feature((0.0, 0.85 * size), ((-8.0, 0.0), (-5.0, -3.0), (5.0, -3.0), (8.0, 0.0)), direction=(1.0, 0.0))
    return Scene("terraces, road cut, quarry", (size, size), (0.002, 0.01), (terraces, quarry, road))


def truth_mesh(size, spacing, seed=5):
    """(vertices (n, 3) at national-grid coordinates, faces (m, 3) int32, breaklines Segments) of the survey as a
    grid TIN at `spacing`: 2 * (size / spacing)² faces."""
    from synthetic import grid_mesh

    scene = truth_scene(size)
    axis = np.arange(0.0, size + spacing / 2, spacing)
    xx, yy = np.meshgrid(axis, axis)
    z = scene.height(np.column_stack([xx.ravel(), yy.ravel()]))
    z += np.random.default_rng(seed).normal(0.0, NOISE, z.shape)
    vertices, faces = grid_mesh(axis, axis, z.reshape(xx.shape))
    return vertices + SHIFT, faces.astype(np.int32), truth_lines(size)


def truth_lines(size):
    """The survey's breaklines as Segments at national-grid coordinates (without making its mesh)."""
    from tin_edge_detection.core.segments import Segments

    lines = truth_scene(size).breaklines()
    shift = SHIFT[:2]
    return Segments(lines.start + shift, lines.end + shift, lines.convexity)


def edge_scores(vertices, faces, breaklines):
    """{"above 10": count, …, "completeness 30": …, "correctness 30": …, …} of one level."""
    from tin_edge_detection.core.dihedral import dihedral_angles
    from tin_edge_detection.core.evaluate import match_lines
    from tin_edge_detection.core.segments import Segments

    table = dihedral_angles(vertices, faces)
    scores = {f"above {a:g}": int((table.angle_deg > a).sum()) for a in ANGLES}
    for angle in SCORED:
        ev = table.edge_vertices[table.select(angle)]
        found = Segments(vertices[ev[:, 0], :2], vertices[ev[:, 1], :2], table.convexity[table.select(angle)])
        match = match_lines(found, breaklines, BUFFER)
        scores[f"completeness {angle:g}"] = match.completeness
        scores[f"correctness {angle:g}"] = match.correctness
    return scores
