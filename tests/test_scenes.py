"""synthetic/scenes.py, the benchmark's terrains: breaklines where the profiles bend, points as surveyed."""

import numpy as np
import pytest

from synthetic.scenes import NATIONAL_GRID, SCENES, Survey, sample


def scene(name):
    return next(s for s in SCENES if s.name == name)


@pytest.mark.parametrize(
    "name, lines, length",
    [
        ("vineyard terraces", 10, 10 * 120.0),  # 5 risers: a toe and a rim each, across the scene
        ("quarry benches", 6 * 720, 2 * np.pi * (27 + 30 + 42 + 45 + 57 + 60) * np.sin(np.pi / 720) * 720 / np.pi),
        ("road cut", 4, 4 * 150.0),
    ],
)
def test_breaklines_are_the_bends_of_the_profiles(name, lines, length):
    reference = scene(name).breaklines()
    assert len(reference) == lines
    assert reference.lengths().sum() == pytest.approx(length, rel=1e-12)


def test_a_survey_has_its_density_noise_gaps_and_national_grid_place():
    terraces = scene("vineyard terraces")
    flat = Survey(density=4.0, noise=0.0, gaps=0)
    points, reference = sample(terraces, flat)
    assert len(points) == 300 * 240  # a point per 0.5 m square over 150 × 120 m
    assert points[:, :2].min(axis=0) == pytest.approx(np.array(NATIONAL_GRID) + 0.25 - 0.3 * 0.5, abs=0.01)
    local = points[:, :2] - NATIONAL_GRID
    np.testing.assert_allclose(points[:, 2], terraces.height(local))
    assert reference.start[:, 0].min() == NATIONAL_GRID[0] + 25.0
    noisy, _ = sample(terraces, Survey(density=4.0, noise=0.05, gaps=3, seed=2))
    assert len(noisy) < len(points)  # no ground under the vegetation
    assert np.std(noisy[:, 2] - terraces.height(noisy[:, :2] - NATIONAL_GRID)) == pytest.approx(0.05, rel=0.05)
