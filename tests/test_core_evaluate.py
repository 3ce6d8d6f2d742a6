"""core.evaluate: completeness, correctness, quality and RMS offset on lines with known answers."""

import numpy as np
import pytest

from tin_edge_detection.core.errors import MeshError
from tin_edge_detection.core.evaluate import match_lines
from tin_edge_detection.core.segments import Segments


def lines(*rows):
    rows = np.array(rows, float)
    return Segments(rows[:, :2], rows[:, 2:], np.zeros(len(rows), int))


def test_half_found_half_false():
    reference = lines([0, 0, 100, 0])
    # 0.3 beside the reference over x 0..50, and a false line 10 m away
    detected = lines([0, 0.3, 50, 0.3], [0, 10, 50, 10])
    result = match_lines(detected, reference, 0.5)
    step = 0.5 / 4
    # the reference is within 0.5 of the first line up to x = 50 + sqrt(0.5² - 0.3²) = 50.4
    assert result.matched_reference == pytest.approx(50.4, abs=step)
    assert (result.reference_length, result.detected_length, result.matched_detected) == (100.0, 100.0, 50.0)
    assert result.completeness == pytest.approx(0.504, abs=step / 100)
    assert result.correctness == 0.5
    assert result.quality == pytest.approx(50 / (100 + 100 - 50.4), abs=1e-3)
    assert result.rms_offset == pytest.approx(0.3)


def test_identical_lines_match_fully_and_nothing_matches_nothing():
    reference = lines([0, 0, 10, 0], [10, 0, 10, 10])
    result = match_lines(reference, reference, 1.0)
    assert (result.completeness, result.correctness, result.quality, result.rms_offset) == (1.0, 1.0, 1.0, 0.0)
    far = match_lines(lines([0, 50, 10, 50]), reference, 1.0)
    assert (far.completeness, far.correctness, far.quality) == (0.0, 0.0, 0.0) and np.isnan(far.rms_offset)
    with pytest.raises(MeshError, match="buffer"):
        match_lines(reference, reference, 0.0)
