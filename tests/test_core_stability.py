"""core: the stability check of coarse levels (core/stability.py, hierarchy_run.stability_runs)."""

import numpy as np
import pytest

import synthetic
from tin_edge_detection.core.errors import Canceled
from tin_edge_detection.core.hierarchy_run import (
    DECIMATION_SHARE,
    HierarchySettings,
    StabilityRuns,
    edge_hierarchy,
    hierarchy_workflow,
    stability_runs,
)
from tin_edge_detection.core.outline import outline
from tin_edge_detection.core.segments import Segments
from tin_edge_detection.core.stability import SHAKEN_FACES, StabilityCheck, run_share, shaken_level, stable


def lines_along_x(*rows):
    """Segments from x 0 to 10 at each (y, convexity) of rows."""
    ys = np.array([y for y, _ in rows], dtype=float)
    return Segments(
        np.column_stack([np.zeros(len(ys)), ys]),
        np.column_stack([np.full(len(ys), 10.0), ys]),
        np.array([c for _, c in rows], dtype=np.int8),
    )


def test_shaking_moves_z_alone_within_the_noise_the_same_for_the_same_run():
    vertices = np.random.default_rng(5).uniform(0, 100, (1000, 3))
    check = StabilityCheck(runs=2, noise=0.01, seed=3)
    first, again, second = check.shaken(vertices, 0), check.shaken(vertices, 0), check.shaken(vertices, 1)
    assert np.array_equal(first, again) and not np.array_equal(first, second)
    assert np.array_equal(first[:, :2], vertices[:, :2])
    moved = first[:, 2] - vertices[:, 2]
    assert np.abs(moved).max() <= 0.01 and np.abs(moved).max() > 0.009 and (moved < 0).any() and (moved > 0).any()
    assert np.array_equal(vertices, np.random.default_rng(5).uniform(0, 100, (1000, 3)))  # the input untouched
    assert not StabilityCheck(runs=0).on and not StabilityCheck(noise=0.0).on and StabilityCheck().on


def test_an_edge_is_kept_where_at_least_half_of_the_runs_draw_it():
    """Edges at y 0, 20 and 40: the runs draw the first in three of four (once 0.5 m aside, within the 1 m
    tolerance), the second once and the third once but bending the other way, which is not a match."""
    edges = lines_along_x((0.0, 1), (20.0, 1), (40.0, 1))
    runs = [
        lines_along_x((0.0, 1), (20.0, 1)),
        lines_along_x((0.5, 1)),
        lines_along_x((0.0, 1), (40.0, -1)),
        lines_along_x((60.0, 1)),
    ]
    assert run_share(edges, runs, 1.0).tolist() == [0.75, 0.25, 0.0]
    assert stable(edges, runs, 1.0).tolist() == [0]
    assert stable(edges, runs[:2], 1.0).tolist() == [0, 1]  # one of two is half
    assert stable(edges, runs, 0.4).tolist() == [0]  # 0.5 m aside no longer matches: two of four
    assert stable(edges, [], 1.0).tolist() == [0, 1, 2]
    assert stable(edges.subset(np.zeros(0, dtype=np.int64)), runs, 1.0).tolist() == []


def terrace_grid():
    """(vertices, faces) of three risers of 2.5 m over 2 m on a 1 m grid of 120 x 80 m: 480 edges above 15°."""
    x, y = np.arange(0.0, 121.0), np.arange(0.0, 81.0)
    xx, _ = np.meshgrid(x, y)
    return synthetic.grid_mesh(x, y, synthetic.step_profile(xx, synthetic.TERRACE_RISERS))


def flat_grid():
    x, y = np.arange(0.0, 121.0), np.arange(0.0, 81.0)
    return synthetic.grid_mesh(x, y, np.zeros((len(y), len(x))))


def test_levels_2_on_keep_only_the_edges_that_half_of_the_runs_draw():
    """Levels 1-3 are the terrace. Runs A (terrace, terrace) and B (flat, terrace) for levels 2-3: with A and
    B level 2's edges are drawn by one run of two and kept; with A, B, B by one of three and left out, so no
    level-1 edge persists to level 2. Level 1 is never checked, level 3 keeps all."""
    terrace, flat = terrace_grid(), flat_grid()
    a, b = [terrace, terrace], [flat, terrace]
    settings = HierarchySettings(threshold=15.0)
    half = edge_hierarchy([terrace] * 3, 3, settings, runs=StabilityRuns(2, [a, b]))
    assert [len(level.angle) for level in half.levels] == [480, 480, 480] and half.persistent() == 480
    assert [level.unstable for level in half.levels] == [0, 0, 0]
    third = edge_hierarchy([terrace] * 3, 3, settings, runs=StabilityRuns(2, [a, b, b]))
    assert [len(level.angle) for level in third.levels] == [480, 0, 480]
    assert [level.unstable for level in third.levels] == [0, 480, 0]
    assert third.persistence.levels.tolist() == [1] * 480 and third.persistent() == 0
    assert len(third.levels[1].face_a) == len(third.levels[1].start) == 0
    lines = [str(line) for line in third.lines()]
    assert (
        "level 2: 480 of 480 selected edges left out as unstable: fewer than half of the stability check's runs "
        "(z shaken a little) draw them" in lines
    )
    assert not any("left out" in line for line in (str(line) for line in half.lines()))


def test_the_workflow_decimates_levels_2_on_again_from_level_1_shaken_holding_the_tins_outline():
    """hierarchy_workflow hands the check's redecimate level 1 with z shaken (each run its own, x and y as
    they were), level 1's faces and the TIN's outline; its levels are the runs. Off, it is never called."""
    tin, terrace = terrace_grid(), terrace_grid()
    level_one = (terrace[0] + [0.0, 0.0, 1.0], terrace[1])
    given, fractions = [], []

    def redecimate(number, vertices, faces, reference, progress, is_canceled):
        given.append((number, vertices, faces, reference))
        progress(1.0)
        return [terrace]

    check = StabilityCheck(runs=3, noise=0.01)
    found = hierarchy_workflow(
        *tin,
        lambda v, f, progress, is_canceled: [level_one, terrace],
        HierarchySettings(threshold=15.0, stability=check),
        progress=fractions.append,
        redecimate=redecimate,
    )
    assert len(given) == 3 and [level.unstable for level in found.levels] == [0, 0]
    held = outline(*tin)
    for run, (number, vertices, faces, reference) in enumerate(given):
        assert number == 1 and np.array_equal(vertices, check.shaken(level_one[0], run)) and faces is level_one[1]
        assert np.array_equal(reference.start, held.start) and np.array_equal(reference.end, held.end)
    assert not np.array_equal(given[0][1], given[1][1])
    assert fractions == sorted(fractions) and DECIMATION_SHARE in fractions and fractions[-1] <= 1.0  # runs' end
    given.clear()
    off = HierarchySettings(threshold=15.0, stability=StabilityCheck(runs=0))
    hierarchy_workflow(*tin, lambda v, f, progress, is_canceled: [level_one, terrace], off, redecimate=redecimate)
    hierarchy_workflow(*tin, lambda v, f, progress, is_canceled: [level_one], redecimate=redecimate)  # no level 2
    assert given == []


def test_a_cancel_between_the_checks_runs_stops_the_workflow():
    terrace = terrace_grid()
    calls = []

    def redecimate(number, vertices, faces, reference, progress, is_canceled):
        calls.append(1)
        return [terrace]

    with pytest.raises(Canceled):
        hierarchy_workflow(
            *terrace,
            lambda v, f, progress, is_canceled: [terrace, terrace],
            HierarchySettings(threshold=15.0),
            is_canceled=lambda: len(calls) >= 2,
            redecimate=redecimate,
        )
    assert len(calls) == 2


def test_the_runs_start_from_the_finest_level_small_enough_and_check_the_levels_after_it():
    """On the quarry's sequence from level 1 (65,485 faces); on the paper's 1M-face level 1 from level 3, so a
    run decimates 40,000 faces, not 1M; none where no level follows the one they would start from."""
    assert shaken_level([65_485, 13_096, 2_618, 522, 104]) == 1
    assert shaken_level([1_000_000, 200_000, 40_000, 8_000, 1_600]) == 3
    assert shaken_level([SHAKEN_FACES + 1, SHAKEN_FACES]) == 2 and shaken_level([SHAKEN_FACES + 1]) == 1
    large = terrace_grid()
    small = (large[0][:4], np.array([[0, 1, 2], [1, 3, 2]]))
    levels = [(large[0], np.zeros((SHAKEN_FACES + 1, 3), dtype=np.int64)), small, small, small]
    given = []

    def redecimate(number, vertices, faces, reference, progress, is_canceled):
        given.append((number, len(faces)))
        return [small] * (len(levels) - number)

    runs = stability_runs(*large, levels, StabilityCheck(runs=2), redecimate)
    assert given == [(2, 2), (2, 2)] and runs.first == 3 and [len(run) for run in runs.levels] == [2, 2]
    assert runs.of(2) == [] and runs.of(3) == [small, small]
    given.clear()
    assert stability_runs(*large, levels[:2], StabilityCheck(runs=2), redecimate).levels == [] and given == []
