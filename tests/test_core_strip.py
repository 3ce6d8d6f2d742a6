"""core.strip: a rim rounded over three triangle widths, found across a strip and not edge by edge."""

import numpy as np
import pytest

from synthetic import grid_mesh, rounded_rim
from tin_edge_detection.core.dihedral import CONVEX, dihedral_angles
from tin_edge_detection.core.strip import select_across_strip, strip_angles


def vertical_edges_at(table, x):
    ends = table.vertices[table.edge_vertices]
    return (ends[:, 0, 0] == x) & (ends[:, 1, 0] == x)


def test_the_rounded_rim_turns_by_its_three_bends_at_its_middle():
    table = dihedral_angles(*rounded_rim())
    assert np.allclose(table.angle_deg[vertical_edges_at(table, 11.0)], 10.0)
    accumulated = strip_angles(table, half_width=1.5)
    assert np.allclose(accumulated[vertical_edges_at(table, 11.0)], 30.0)
    assert np.allclose(accumulated[vertical_edges_at(table, 10.0)], 20.0)
    assert np.allclose(accumulated[vertical_edges_at(table, 5.0)], 0.0)


def test_across_a_strip_the_rim_is_one_line_where_single_edges_find_nothing():
    table = dihedral_angles(*rounded_rim())
    assert table.select(25.0).sum() == 0
    chosen = select_across_strip(table, 25.0)
    assert chosen.sum() == 20  # the 20 cell rows' edges on x = 11
    assert chosen[vertical_edges_at(table, 11.0)].all()
    assert (table.convexity[chosen] == CONVEX).all()
    assert select_across_strip(table, 25.0, "concave").sum() == 0


def test_a_sharp_edge_is_found_either_way():
    x, y = np.arange(31.0), np.arange(21.0)
    z = -np.clip(x - 10.0, 0.0, None) * np.tan(np.radians(40.0))
    table = dihedral_angles(*grid_mesh(x, y, np.tile(z, (len(y), 1))))
    assert np.array_equal(select_across_strip(table, 35.0), table.select(35.0))
    with pytest.raises(Exception, match="between 0 and 180"):
        select_across_strip(table, 200.0)
