"""core.generalise: Douglas–Peucker over many lines at once, then a bounded smoothing pass."""

import numpy as np

from tin_edge_detection.core.generalise import douglas_peucker, generalise


def zigzag(n=11, amplitude=0.4):
    """A sawtooth along x: vertices at x = 0..n-1, y alternately -amplitude and +amplitude, Z = 10 + x."""
    x = np.arange(float(n))
    return np.column_stack([x, np.where(np.arange(n) % 2, amplitude, -amplitude), 10.0 + x])


def test_a_zigzag_within_the_tolerance_becomes_its_chord():
    (line,) = generalise([zigzag()], tolerance=1.0)
    assert np.array_equal(line, [[0.0, -0.4, 10.0], [10.0, -0.4, 20.0]])  # Z of the TIN vertices kept


def test_a_zigzag_over_the_tolerance_keeps_its_vertices():
    xy = zigzag()[:, :2]
    assert douglas_peucker(xy, np.array([0]), tolerance=0.5).all()  # each tooth is 0.8 off its chord


def test_a_bend_is_kept_and_rounded_by_at_most_half_the_tolerance():
    """A zigzag that turns 90° at (10, 0): Douglas–Peucker keeps the ends and the corner."""
    first = zigzag(11, 0.3)
    up = np.arange(1.0, 11.0)
    second = np.column_stack([10.0 + np.where(np.arange(1, 11) % 2, 0.3, -0.3), up, 20.0 + up])
    bend = np.vstack([first, second])
    bend[10] = [10.0, 0.0, 20.0]
    (line,) = generalise([bend], tolerance=1.0)
    assert len(line) == 3
    assert np.array_equal(line[[0, 2]], bend[[0, -1]])
    # the corner moves a quarter of the ends' sum less twice itself, clamped to 0.5 in plan
    move = (bend[0] - 2 * bend[10] + bend[-1]) / 4.0
    move *= 0.5 / np.linalg.norm(move[:2])
    assert np.allclose(line[1], bend[10] + move)


def test_many_lines_at_once_give_each_line_alone():
    rng = np.random.default_rng(3)
    lines = [
        np.column_stack([np.arange(k, dtype=float), rng.normal(0, 1.0, k), rng.normal(0, 1.0, k)])
        for k in (2, 5, 30, 3, 12)
    ]
    together = generalise(lines, tolerance=0.7)
    alone = [generalise([line], tolerance=0.7)[0] for line in lines]
    assert len(together) == len(lines)
    for a, b in zip(together, alone):
        assert np.array_equal(a, b)
    assert np.array_equal(together[0], lines[0])  # a single segment stays as it is
