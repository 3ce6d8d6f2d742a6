"""core.segments: sampling segments and finding the segments near points, exactly at the distance."""

import numpy as np

from tin_edge_detection.core.segments import Segments, near_pairs, piece_centres, pieces_of


def test_pieces_cover_each_segment_in_equal_parts():
    segments = Segments(np.array([[0.0, 0.0], [0.0, 0.0]]), np.array([[10.0, 0.0], [0.0, 1.0]]), np.ones(2, int))
    assert pieces_of(segments, 4.0).tolist() == [3, 1]
    points, owner = piece_centres(segments, [4, 1])
    assert points.tolist() == [[1.25, 0.0], [3.75, 0.0], [6.25, 0.0], [8.75, 0.0], [0.0, 0.5]]
    assert owner.tolist() == [0, 0, 0, 0, 1]


def test_near_pairs_are_exact_at_the_distance():
    segments = Segments(np.array([[0.0, 0.0], [20.0, 0.0]]), np.array([[10.0, 0.0], [20.0, 10.0]]), np.ones(2, int))
    points = np.array([[5.0, 0.99], [5.0, 1.01], [10.9, 0.0], [11.1, 0.0], [-0.5, 0.5], [19.2, 5.0], [15.0, 0.0]])
    point, segment, gap = near_pairs(points, segments, 1.0)
    assert list(zip(point.tolist(), segment.tolist())) == [(0, 0), (2, 0), (4, 0), (5, 1)]
    np.testing.assert_allclose(gap, [0.99, 0.9, np.sqrt(0.5), 0.8])
