"""core.hysteresis: weak edges kept only when joined to a strong one along edges of the same convexity."""

import numpy as np

from synthetic import grid_mesh, step_profile
from tin_edge_detection.core.dihedral import dihedral_angles
from tin_edge_detection.core.hysteresis import hysteresis_mask, low_threshold, select_hysteresis


def test_weak_edges_follow_a_strong_one_of_the_same_convexity():
    edges = np.array([[0, 1], [1, 2], [2, 3], [3, 4], [10, 11], [11, 12], [1, 5], [5, 6]])
    angle = np.array([40, 20, 20, 5, 20, 20, 25, 20.0])
    convexity = np.array([1, 1, 1, 1, 1, 1, -1, -1])
    mask = hysteresis_mask(edges, angle > 30, angle > 15, convexity)
    # the chain from the strong edge, not past the 5° edge, not the weak chain alone, not the concave branch
    assert mask.tolist() == [True, True, True, False, False, False, False, False]
    convexity[6] = 1  # the branch turns convex: it joins at vertex 1, its concave neighbour still does not
    assert hysteresis_mask(edges, angle > 30, angle > 15, convexity).tolist() == [
        True,
        True,
        True,
        False,
        False,
        False,
        True,
        False,
    ]


def test_a_rim_of_varying_sharpness_is_kept_whole_and_a_weak_bump_is_not():
    x, y = np.arange(0.0, 41.0), np.arange(0.0, 21.0)
    xx, yy = np.meshgrid(x, y)
    # a riser from x = 20 to 22 whose height grows northwards: a sharp rim in the north, a faint one south
    z = step_profile(xx, [(20.0, 22.0, 1.0)]) * (0.2 + yy / 20.0)
    z[10, 5] += 0.2  # a lone bump, its edges up to 16°: between the two thresholds
    vertices, faces = grid_mesh(x, y, z)
    table = dihedral_angles(vertices, faces)
    high, low = 20.0, low_threshold(20.0)
    rim = np.isin(vertices[table.edge_vertices, 0], [20.0, 22.0]).all(axis=1)
    bump = (np.abs(vertices[table.edge_vertices, :2] - [5.0, 10.0]).max(axis=2) <= 1).all(axis=1)
    assert 0 < (table.select(high) & rim).sum() < (table.select(low) & rim).sum()
    assert (table.select(low) & bump).any() and not (table.select(high) & bump).any()
    both = select_hysteresis(table, high, low)
    assert np.array_equal(both, table.select(low) & rim)
