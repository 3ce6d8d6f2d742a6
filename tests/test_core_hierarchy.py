"""core: persistence of edges across levels, and the level colours."""
import numpy as np

from tin_edge_detection.core.hierarchy import default_tolerance, level_colour, near_any_segment, persistence


def test_paper_colours_for_five_levels():
    assert level_colour(2, 5) == "#ffd400"  # yellow
    assert level_colour(3, 5) == "#ff8c00"  # orange
    assert level_colour(4, 5) == "#e31a1c"  # red
    assert level_colour(5, 5) == "#800026"  # burgundy
    light = level_colour(1, 5)
    assert sum(int(light[i : i + 2], 16) for i in (1, 3, 5)) > sum(int("ffd400"[i : i + 2], 16) for i in (0, 2, 4))
    assert level_colour(7, 7) == "#800026" and level_colour(1, 2) == light


def test_point_to_segment_matching_is_exact_at_the_tolerance():
    start = np.array([[0.0, 0.0]])
    end = np.array([[10.0, 0.0]])
    points = np.array([[5.0, 0.99], [5.0, 1.01], [10.9, 0.0], [11.1, 0.0], [-0.5, 0.5]])
    assert near_any_segment(points, start, end, 1.0).tolist() == [True, False, True, False, True]


def test_persistence_is_the_coarsest_matching_level():
    y = np.arange(0.0, 100.0, 2.0) + 1.0
    rim = np.column_stack([np.full_like(y, 50.0), y])  # a rim along x = 50
    bump = np.array([[20.0, 20.0], [80.0, 70.0]])
    midpoints = np.concatenate([rim, bump])
    convexity = np.r_[np.ones(len(rim), int), np.ones(2, int)]
    # coarser levels: the rim drawn with ever longer segments, slightly displaced; no bumps
    levels = []
    for shift, step in ((0.5, 10.0), (1.0, 25.0), (1.5, 50.0)):
        ys = np.arange(0.0, 100.0 + step / 2, step)
        start = np.column_stack([np.full(len(ys) - 1, 50.0 + shift), ys[:-1]])
        end = np.column_stack([np.full(len(ys) - 1, 50.0 + shift), ys[1:]])
        levels.append((start, end, np.ones(len(start), int)))
    result = persistence((midpoints, convexity), levels, [2.0, 2.0, 2.0])
    assert (result[: len(rim)] == 4).all()
    assert (result[len(rim):] == 1).all()
    # a concave edge does not match a convex one at the same place
    concave = persistence((rim[:3], -np.ones(3, int)), levels, [2.0, 2.0, 2.0])
    assert (concave == 1).all()


def test_default_tolerance_follows_the_expected_edge_length():
    assert default_tolerance(2.0, 1_000_000, 1_000_000) == 1.0
    assert default_tolerance(2.0, 1_000_000, 10_000) == 10.0  # 100 times fewer faces, 10 times longer edges
