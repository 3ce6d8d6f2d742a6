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


def random_lines(count, size, length, seed):
    rng = np.random.default_rng(seed)
    start = rng.uniform(0, size, (count, 2))
    turn = rng.uniform(0, 2 * np.pi, count)
    end = start + length * np.column_stack([np.cos(turn), np.sin(turn)])
    return Segments(start, end, np.zeros(count, int))


def test_measured_a_few_pieces_at_a_time_the_figures_are_those_of_one_go(monkeypatch):
    from tin_edge_detection.core import evaluate

    detected, reference = random_lines(300, 200.0, 8.0, 1), random_lines(200, 200.0, 12.0, 2)
    whole = match_lines(detected, reference, 1.5)
    monkeypatch.setattr(evaluate, "CHUNK_PIECES", 7)
    chunked = match_lines(detected, reference, 1.5)
    monkeypatch.setattr(evaluate, "CHUNK_PAIRS", 20)  # parts of a chunk by their candidate pairs in the other's tree
    parted = match_lines(detected, reference, 1.5)
    assert 0.05 < whole.completeness < 0.95
    for name in ("matched_reference", "matched_detected", "rms_offset"):
        assert getattr(chunked, name) == pytest.approx(getattr(whole, name), rel=1e-12), name
        assert getattr(parted, name) == pytest.approx(getattr(whole, name), rel=1e-12), name


def test_a_wide_buffer_over_thousands_of_lines_stays_within_memory():
    import tracemalloc

    detected, reference = random_lines(2745, 3000.0, 5.0, 3), random_lines(2745, 3000.0, 5.0, 4)
    tracemalloc.start()
    try:
        result = match_lines(detected, reference, 1000.0)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert result.completeness == result.correctness == 1.0
    assert peak < 600e6, f"{peak / 1e6:.0f} MB"


def test_a_buffer_too_fine_for_the_lines_is_refused_with_the_finest_that_fits():
    thirteen_km = lines(*[[0, y, 1300, y] for y in range(10)])
    with pytest.raises(MeshError, match=r"A buffer of 0\.001 cuts the 26,000 map units of lines into 104,000,000 "):
        match_lines(thirteen_km, thirteen_km, 0.001)


def test_shares_never_pass_one_by_a_rounding():
    from tin_edge_detection.core.evaluate import LineMatch

    summed = 0.1 + 0.2  # 0.30000000000000004, the matched pieces of a line of 0.3
    match = LineMatch(1.0, 0.3, 0.3, summed, summed, 0.0)
    assert (match.completeness, match.correctness, match.quality) == (1.0, 1.0, 1.0)
