"""core: persistence of edges across levels, and the level colours."""

import numpy as np
import pytest

import synthetic
from tests.helpers import shared_sample
from tin_edge_detection.core.errors import MeshError
from tin_edge_detection.core.hierarchy import (
    BASELINES,
    MATCH_ANGLE_DEG,
    MAX_TOLERANCE_SPACINGS,
    chance_segments,
    default_tolerance,
    edge_persistence,
    length_near,
    level_colour,
    matched_share,
    persistence,
    persisting_share,
    sampled,
    tin_edge_segments,
)
from tin_edge_detection.core.hierarchy_run import HierarchySettings, edge_hierarchy, hierarchy_workflow, stability_runs
from tin_edge_detection.core.segments import Segments

BASELINE_NAMES = list(BASELINES)


def test_paper_colours_for_five_levels():
    assert level_colour(2, 5) == "#ffd400"  # yellow
    assert level_colour(3, 5) == "#ff8c00"  # orange
    assert level_colour(4, 5) == "#e31a1c"  # red
    assert level_colour(5, 5) == "#800026"  # burgundy
    light = level_colour(1, 5)
    assert sum(int(light[i : i + 2], 16) for i in (1, 3, 5)) > sum(int("ffd400"[i : i + 2], 16) for i in (0, 2, 4))
    assert level_colour(7, 7) == "#800026" and level_colour(1, 2) == light


def along_x(x0, x1, y, convexity=1):
    return Segments(np.array([[x0, y]], float), np.array([[x1, y]], float), np.array([convexity]))


def join(*parts):
    return Segments(*(np.concatenate([getattr(p, name) for p in parts]) for name in ("start", "end", "convexity")))


def test_match_share_counts_samples_within_the_tolerance_of_a_parallel_edge():
    fine = along_x(0.0, 10.0, 0.0)  # samples at x = 1, 3, 5, 7, 9
    # 1 m beside it over x 0..4: the samples at 1 and 3 lie exactly 1 m off, the one at 5 sqrt(2) m
    assert matched_share(fine, along_x(0.0, 4.0, 1.0), 1.0).tolist() == [0.4]
    assert matched_share(fine, along_x(0.0, 4.0, 1.01), 1.0).tolist() == [0.0]
    assert matched_share(fine, along_x(-5.0, 15.0, 0.5), 1.0).tolist() == [1.0]
    assert matched_share(fine, along_x(-5.0, 15.0, 0.5, convexity=-1), 1.0).tolist() == [0.0]


def test_match_needs_the_direction_within_the_stated_angle():
    fine = along_x(0.0, 10.0, 0.0)
    # every sample lies within 4 sin 21° = 1.43 m of a line through the middle at up to 21°
    for degrees in (19.0, -19.0, 161.0, 21.0, -21.0, 90.0):
        direction = np.array([np.cos(np.radians(degrees)), np.sin(np.radians(degrees))])
        coarse = Segments(
            (np.array([5.0, 0.0]) - 20 * direction)[None], (np.array([5.0, 0.0]) + 20 * direction)[None], np.array([1])
        )
        expected = 1.0 if abs(np.cos(np.radians(degrees))) >= np.cos(np.radians(MATCH_ANGLE_DEG)) else 0.0
        assert matched_share(fine, coarse, 2.0).tolist() == [expected]
        assert expected == (1.0 if abs(degrees) in (19.0, 161.0) else 0.0)


def test_persistence_needs_a_match_at_every_level_in_turn():
    rim = along_x(0.0, 10.0, 0.0)
    gap = along_x(0.0, 10.0, 0.0)  # matched at levels 3 and 4 but not at 2
    short = along_x(20.0, 30.0, 0.0)  # matched over 40 % of its length only
    fine = join(rim, along_x(0.0, 10.0, 50.0), short)
    level2 = join(along_x(-5.0, 15.0, 0.3), along_x(20.0, 24.0, 0.3))
    level3 = join(along_x(-5.0, 15.0, 0.6), along_x(-5.0, 15.0, 50.0), along_x(20.0, 24.0, 0.6))
    level4 = join(along_x(-5.0, 15.0, 0.9), along_x(-5.0, 15.0, 50.0))
    assert gap.start.tolist() == rim.start.tolist()
    assert persistence(fine, [level2, level3, level4], [1.0, 1.0, 1.0]).tolist() == [4, 1, 1]
    assert persistence(fine, [level2, level3, level4], [1.0, 1.0, 0.5]).tolist() == [3, 1, 1]


def test_rims_persist_and_bumps_do_not_on_drawn_levels():
    y = np.arange(0.0, 100.0, 2.0)
    rim = Segments(
        np.column_stack([np.full_like(y, 50.0), y]),
        np.column_stack([np.full_like(y, 50.0), y + 2.0]),
        np.ones(len(y), int),
    )
    bump = Segments(np.array([[20.0, 20.0], [80.0, 70.0]]), np.array([[21.0, 21.0], [81.0, 69.0]]), np.ones(2, int))
    levels = []
    for shift, step in ((0.5, 10.0), (1.0, 25.0), (1.5, 50.0)):
        ys = np.arange(0.0, 100.0 + step / 2, step)
        levels.append(
            Segments(
                np.column_stack([np.full(len(ys) - 1, 50.0 + shift), ys[:-1]]),
                np.column_stack([np.full(len(ys) - 1, 50.0 + shift), ys[1:]]),
                np.ones(len(ys) - 1, int),
            )
        )
    result = persistence(join(rim, bump), levels, [2.0, 2.0, 2.0])
    assert result.tolist() == [4] * len(y) + [1, 1]


def test_chance_segments_keep_the_edges_and_fall_inside_the_footprint():
    # an L-shaped footprint: the squares [0, 10]² and [10, 20] × [0, 10], not [10, 20] × [10, 20]
    vertices = np.array([[0, 0, 0], [10, 0, 0], [10, 10, 0], [0, 10, 0], [20, 0, 0], [20, 10, 0]], float)
    faces = np.array([[0, 1, 2], [0, 2, 3], [1, 4, 5], [1, 5, 2]])
    fine = join(along_x(0.0, 2.0, 0.0, 1), along_x(0.0, 0.0, 0.0, -1))
    fine = Segments(fine.start, np.array([[2.0, 0.0], [0.0, 3.0]]), fine.convexity)
    drawn = chance_segments(fine, vertices, faces, count=5000, seed=4)
    again = chance_segments(fine, vertices, faces, count=5000, seed=4)
    assert np.array_equal(drawn.start, again.start) and np.array_equal(drawn.convexity, again.convexity)
    vectors = {tuple(np.round(v, 9)) + (c,) for v, c in zip(drawn.end - drawn.start, drawn.convexity)}
    assert vectors == {(2.0, 0.0, 1), (0.0, 3.0, -1)}
    centre = 0.5 * (drawn.start + drawn.end)
    assert ((centre >= 0) & (centre <= [20, 10])).all()
    assert abs((centre[:, 0] > 10).mean() - 0.5) < 0.03  # both squares alike, by area


def test_chance_baseline_of_one_long_line_is_its_buffer_share():
    """Short segments along x, placed at random in a 100 m square: within 1 m of the line y = 50
    over more than half their length in 2 % of cases (a band 2 m wide)."""
    vertices = np.array([[0, 0, 0], [100, 0, 0], [100, 100, 0], [0, 100, 0]], float)
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    drawn = chance_segments(along_x(0.0, 0.01, 0.0), vertices, faces, count=20000, seed=1)
    share = persisting_share(persistence(drawn, [along_x(-10.0, 110.0, 50.0)], [1.0]), 2)
    assert share[0] == 1.0 and abs(share[1] - 0.02) < 0.004


def test_default_tolerance_follows_the_expected_edge_length_up_to_its_bound():
    assert default_tolerance(2.0, 1_000_000, 1_000_000) == 1.0
    assert default_tolerance(2.0, 1_000_000, 40_000) == 5.0  # 25 times fewer faces, 5 times longer edges
    # 10,000 times fewer faces would give 100 m: bounded at MAX_TOLERANCE_SPACINGS median edges
    assert default_tolerance(2.0, 1_000_000, 100) == 2.0 * MAX_TOLERANCE_SPACINGS == 10.0


SQUARE = (np.array([[0, 0, 0], [100, 0, 0], [100, 100, 0], [0, 100, 0]], float), np.array([[0, 1, 2], [0, 2, 3]]))


def baselines_of(segments):
    return {"chance": segments, "tin_edges": segments, "bent": segments}


def test_edge_persistence_reports_each_level_against_its_baselines():
    fine = join(along_x(0.0, 10.0, 50.0), along_x(20.0, 30.0, 50.0), along_x(0.0, 10.0, 10.0))
    level2 = join(along_x(-10.0, 110.0, 50.0), along_x(0.0, 10.0, 10.0))
    level3 = along_x(-10.0, 110.0, 50.0)
    off = join(along_x(0.0, 10.0, 80.0), along_x(0.0, 10.0, 50.0), *[along_x(0.0, 10.0, 90.0)] * 2)  # 1 in 4 on
    baselines = {"chance": chance_segments(fine, *SQUARE), "tin_edges": off, "bent": along_x(0.0, 10.0, 70.0)}
    result = edge_persistence([fine, level2, level3], [0.5, 1.0, 1.0], baselines)
    assert result.levels.tolist() == [3, 3, 2]
    assert result.detected.tolist() == [1.0, 1.0, 2 / 3]
    assert result.chance[0] == 1.0 and result.chance[1] > result.chance[2] > 0.015
    assert result.baselines["tin_edges"].tolist() == [1.0, 0.25, 0.25]
    assert result.ratio("tin_edges").tolist() == [1.0, 4.0, 8 / 3]
    # the bent baseline never persists: it counts as its one segment persisting, a lower bound
    assert result.baselines["bent"].tolist() == [1.0, 0.0, 0.0] and result.ratio("bent").tolist() == [1.0, 1.0, 2 / 3]
    chance = f"{100 * result.chance[2]:.2f}"
    ratio = f"{result.ratio('chance')[2]:.1f}"
    assert str(result.lines()[1]) == (
        f"level 3: 66.7 % of detected edges persist, {chance} % expected by chance; detected ÷ uniform chance "
        f"{ratio}, ÷ random level-1 TIN edges 2.7, ÷ level-1 edges bent between half the threshold and the "
        "threshold 0.7"
    )


def test_a_baseline_without_segments_gives_a_ratio_of_zero():
    fine = along_x(0.0, 10.0, 50.0)
    none = fine.subset(np.zeros(0, dtype=np.int64))
    result = edge_persistence([fine, fine], [1.0, 1.0], {"chance": fine, "tin_edges": none, "bent": none})
    assert result.ratio("bent").tolist() == [0.0, 0.0] and result.ratio("chance").tolist() == [1.0, 1.0]


def test_chance_baseline_of_a_mesh_of_only_vertical_faces_has_no_nan():
    """Issue #24 item 12: a TIN without plan area made rng.choice fail on NaN probabilities."""
    walls = np.array([[0, 0, 0], [10, 0, 0], [10, 0, 5], [0, 0, 5], [0, 10, 0], [0, 10, 5]], float)
    faces = np.array([[0, 1, 2], [0, 2, 3], [0, 4, 5], [0, 5, 3]])
    drawn = chance_segments(along_x(0.0, 1.0, 0.0), walls, faces, count=1000, seed=2)
    centre = 0.5 * (drawn.start + drawn.end)
    assert np.isfinite(centre).all()
    on_walls = np.isclose(centre[:, 1], 0.0) & (centre[:, 0] >= 0) & (centre[:, 0] <= 10)
    on_walls |= np.isclose(centre[:, 0], 0.0) & (centre[:, 1] >= 0) & (centre[:, 1] <= 10)
    assert on_walls.all() and 0.3 < np.isclose(centre[:, 1], 0.0).mean() < 0.7  # the walls' plan lines, alike


def test_tin_edge_baseline_draws_the_tins_edges_with_detected_convexities():
    candidates = join(along_x(0.0, 1.0, 0.0, 0), along_x(5.0, 7.0, 3.0, 0))
    fine = join(along_x(0.0, 1.0, 9.0, 1), along_x(0.0, 1.0, 9.0, -1))
    drawn = tin_edge_segments(fine, candidates, count=400, seed=5)
    assert len(drawn) == 400
    pairs = {tuple(np.concatenate([a, b])) for a, b in zip(drawn.start, drawn.end)}
    assert pairs == {(0.0, 0.0, 1.0, 0.0), (5.0, 3.0, 7.0, 3.0)}
    assert set(drawn.convexity.tolist()) == {1, -1}
    assert len(tin_edge_segments(fine, candidates.subset(np.zeros(0, dtype=np.int64)))) == 0


def test_sampled_keeps_all_of_few_and_a_subset_of_many():
    many = join(*[along_x(float(x), x + 1.0, 0.0) for x in range(10)])
    assert sampled(many, count=20) is many
    few = sampled(many, count=4, seed=1)
    assert len(few) == 4 and set(few.start[:, 0].tolist()) <= set(range(10))
    assert len(set(few.start[:, 0].tolist())) == 4  # without replacement


def test_length_near_measures_the_share_of_length_within_the_distance():
    segment = along_x(0.0, 10.0, 0.0)
    # pieces of 0.25 m: the 16 over x 0..4 lie exactly 1 m from the reference, the rest farther
    assert length_near(segment, along_x(0.0, 4.0, 1.0), 1.0) == 0.4
    assert length_near(segment, along_x(0.0, 4.0, 1.01), 1.0) == 0.0
    # any direction and convexity counts, and the lengths weigh
    across = Segments(np.array([[5.0, -3.0]]), np.array([[5.0, 3.0]]), np.array([-1]))
    assert length_near(join(segment, along_x(0.0, 30.0, 50.0)), across, 1.0) == 0.05  # 2 m of 10 + 30 m
    assert length_near(segment.subset(np.zeros(0, dtype=np.int64)), segment, 1.0) == 1.0


def terrace_grid():
    """(vertices, faces) of three risers of 2.5 m over 2 m on a 1 m grid of 120 x 80 m: 19,200 faces."""
    x, y = np.arange(0.0, 121.0), np.arange(0.0, 81.0)
    xx, _ = np.meshgrid(x, y)
    return synthetic.grid_mesh(x, y, synthetic.step_profile(xx, synthetic.TERRACE_RISERS))


def test_edge_hierarchy_measures_levels_and_baselines_on_a_known_terrace():
    """Three risers of 2.5 m over 2 m on a 1 m grid: their rims and toes are the only edges above 15°
    (51.3°: 6 lines of 80 edges), none lies between 7.5° and 15°, so the bent baseline is empty."""
    mesh = terrace_grid()
    seen = []
    found = edge_hierarchy([mesh, mesh], 2, HierarchySettings(threshold=15.0), on_level=seen.append)
    assert [level.number for level in seen] == [1, 2] and [len(level.angle) for level in found.levels] == [480, 480]
    assert found.persistence.levels.tolist() == [2] * 480 and found.persistent() == 480
    assert found.persistence.detected.tolist() == [1.0, 1.0]
    assert found.persistence.drawn == {"chance": 20_000, "tin_edges": 20_000, "bent": 0}
    assert found.persistence.ratio("bent").tolist() == [0.0, 0.0]
    level = found.levels[0]
    assert level.tolerance == found.levels[1].tolerance == 0.5 * level.median_length
    assert np.allclose(np.degrees(np.arctan(1.25)), level.angle)
    # random edges of the grid lie on a rim far more often than random segments anywhere
    assert found.persistence.baselines["tin_edges"][1] > 0 and found.persistence.chance[1] > 0
    assert str(found.lines()[-1]) == "480 of 480 level-1 edges persist to level 2"


def test_the_workflow_decimates_then_measures_from_level_1_or_from_the_tin_alike():
    """The one function of every route: the decimation it is given, then edge_hierarchy's measure. From level
    1 (edgehierarchy) with the summary; from the TIN, level 0, without it (a region's tile): the same edges,
    persistence in the levels' own numbers, no baseline drawn and no angle analysis."""
    mesh = terrace_grid()
    given = []

    def decimate(vertices, faces, progress, is_canceled):
        given.append(len(faces))
        progress(1.0)
        return [mesh, mesh]

    settings = HierarchySettings(threshold=15.0)
    found = hierarchy_workflow(*mesh, decimate, settings)
    alone = edge_hierarchy([mesh, mesh], 2, settings)
    assert given == [19200] and len(found.meshes) == 2 and found.meshes[0] is mesh
    assert [level.number for level in found.levels] == [1, 2] and found.persistent() == 480
    assert found.persistence.levels.tolist() == alone.persistence.levels.tolist() == [2] * 480
    assert found.persistence.drawn == alone.persistence.drawn == {"chance": 20_000, "tin_edges": 20_000, "bent": 0}
    tile = hierarchy_workflow(*mesh, decimate, HierarchySettings(threshold=15.0, low=7.5), first=0, summary=False)
    assert [level.number for level in tile.levels] == [0, 1, 2] and [len(lv.angle) for lv in tile.levels] == [480] * 3
    assert tile.persistence.levels.tolist() == [2] * 480 and tile.persistent() == 480
    assert (
        tile.persistence.drawn == dict.fromkeys(BASELINES, 0) and tile.persistence.ratio("chance").tolist() == [0] * 3
    )
    assert all(level.analysis is None for level in tile.levels) and found.levels[0].analysis.edges_above == 480
    assert np.array_equal(tile.levels[0].face_a, found.levels[0].face_a)
    assert [level.tolerance for level in tile.levels] == [level.tolerance for level in found.levels[:1] * 3]


def measured_as_read(vertices, faces, level, **kwargs):
    """hierarchy_workflow at 15° of a TIN whose decimation gives the one level (vertices, faces), measured with
    clean_levels as its file is read."""
    return hierarchy_workflow(
        vertices,
        faces,
        lambda v, f, progress, is_canceled: [level],
        HierarchySettings(threshold=15.0),
        clean_levels=True,
        **kwargs,
    )


def test_the_workflow_cleans_each_level_as_its_file_is_read():
    """With clean_levels, each level's records are cleaned before it is measured, as read_clean_mesh reads a
    level file: ten duplicated faces are dropped and said in the log, the edges are the clean mesh's."""
    vertices, faces = terrace_grid()
    doubled = (vertices, np.vstack([faces, faces[:10]]))
    lines = []
    found = measured_as_read(vertices, faces, doubled, log=lines.append)
    assert found.levels[0].faces == 19200 and len(found.levels[0].angle) == 480
    assert len(found.meshes[0][1]) == 19210  # the level as decimated, which its file holds
    shown = [str(line) for line in lines]
    assert shown[0] == "Measuring level 1, cleaned as its file is read (not peeled again):"
    assert "10 duplicate faces" in shown[2] and shown[3] == "Mesh after cleaning: 9,801 vertices, 19,200 faces"
    assert len(shown) == 4


def test_a_level_without_interior_edges_is_named_with_the_fix():
    """A sequence that goes too far for its TIN (the 1,672-face OBJ sample's fifth step gives 1 or 2 faces)
    stops with the level's number and what to change, not the histogram's words about a mesh."""
    vertices, faces = terrace_grid()
    one_face = (vertices, faces[:1])
    with pytest.raises(MeshError) as refused:
        measured_as_read(vertices, faces, one_face)
    assert str(refused.value).startswith("Level 1 is too coarse: no two of its faces share an edge")
    assert "The level sequence goes too far for this TIN" in str(refused.value)


def test_the_workflow_does_not_peel_the_levels_it_decimated():
    """A level is decimated from the peeled TIN with its outline held: a flat triangle on its hull (174° in
    plan, its circumradius 20 spacings), which the peel of a mesh made elsewhere takes, is measured."""
    from tin_edge_detection.core.tin_cleaning import CleaningOptions, peel_mesh

    vertices, faces = terrace_grid()
    apex = len(vertices)  # 0.1 m outside the grid's edge y = 0, midway between x = 0 and x = 4
    level = (np.vstack([vertices, [[2.0, -0.1, 0.0]]]), np.vstack([faces, [[0, apex, 4]]]))
    assert peel_mesh(*level, CleaningOptions())[1] == 1
    found = measured_as_read(vertices, faces, level)
    assert found.levels[0].faces == 19201


def test_the_workflow_checks_the_memory_of_each_level_it_measures_as_reading_its_file_does(monkeypatch):
    from tin_edge_detection.core import resources
    from tin_edge_detection.core.errors import MeshError

    mesh = terrace_grid()
    monkeypatch.setattr(resources, "available_memory", lambda: 19_200 * resources.BYTES_PER_FACE_DETECT - 1)
    with pytest.raises(MeshError) as refused:
        hierarchy_workflow(*mesh, lambda v, f, progress, is_canceled: [mesh], clean_levels=True)
    assert str(refused.value).startswith("Level 1 (19,200 faces) needs about 0.0 GiB of memory, but only")
    monkeypatch.setattr(resources, "available_memory", lambda: 19_200 * resources.BYTES_PER_FACE_DETECT)
    assert hierarchy_workflow(*mesh, lambda v, f, progress, is_canceled: [mesh], clean_levels=True).levels


def paper_route(xyz):
    """Levels 1…5 of the default route's decimation (the paper's levels, MeshLab's single pass, the stability
    check's runs; 35°) of the ground TIN of points (n, 3)."""
    import functools

    from tin_edge_detection.core.cleaning import clean_mesh
    from tin_edge_detection.core.decimate import decimate_in_worker
    from tin_edge_detection.core.level_decimation import LevelDecimation
    from tin_edge_detection.core.levels import parse_levels
    from tin_edge_detection.core.triangulate import triangulate
    from tin_edge_detection.core.workers.interpreter import find_interpreter

    tin = triangulate(xyz)
    vertices, faces, _ = clean_mesh(tin.vertices, tin.faces)
    decimation = LevelDecimation(parse_levels("1000000, 0.2, 0.2, 0.2, 0.2"))
    meshes = decimate_in_worker(find_interpreter(), vertices, faces, decimation.levels)
    again = functools.partial(decimation.again, find_interpreter())
    settings = HierarchySettings(threshold=35.0)
    runs = stability_runs(vertices, faces, meshes, settings.stability, again)
    return len(faces), meshes, edge_hierarchy(meshes, len(meshes), settings, runs=runs)


@pytest.mark.realdata
@pytest.mark.slow
def test_quarry_levels_reach_their_targets_on_structure_stably_and_beat_every_baseline():
    """Issue #21 on the quarry sample, the default route's decimation at 35° without hysteresis: every level
    within 1 % (or 2 faces) of its target, at least 75 % of the selected length within 3 m of a level-1 edge
    at every level of 500 faces or more, at least 80 % of each level's length within its tolerance of the run
    without ±1 cm of z jitter, and at level 5 detected ÷ uniform chance, random TIN edges, bent edges ≥ 10, 5, 3.
    Each level's edges are those the stability check keeps (core/stability.py). Without it, under jitter seed
    5 here, level 5 (104 faces) keeps 78.7 % of its length (seeds 0-5: 79-91 %), since only about half of its
    vertices stay within its tolerance (bench/RESULTS.md, 2026-12-24); with it, 94.1 % (89-96 %)."""
    from tin_edge_detection.core.levels import expected_faces, parse_levels
    from tin_edge_detection.core.pointcloud import read_class_points

    xyz = read_class_points(shared_sample("isprs_samp53_quarry_utm32.laz")).xyz
    input_faces, meshes, found = paper_route(xyz)
    targets = expected_faces(parse_levels("1000000, 0.2, 0.2, 0.2, 0.2"), input_faces)
    assert all(abs(len(f) - t) <= max(0.01 * t, 2) for (_, f), t in zip(meshes, targets))
    finest = found.levels[0].segments()
    for level in found.levels:
        if level.faces >= 500:
            assert length_near(level.segments(), finest, 3.0) >= 0.75, level.number
    assert [found.persistence.ratio(name)[-1] >= goal for name, goal in zip(BASELINE_NAMES, (10, 5, 3))] == [True] * 3
    shaken = xyz + np.column_stack([np.zeros((len(xyz), 2)), np.random.default_rng(5).uniform(-0.01, 0.01, len(xyz))])
    _, _, jittered = paper_route(shaken)
    for level, moved in zip(found.levels, jittered.levels):
        kept = length_near(moved.segments(), level.segments(), level.tolerance)
        assert kept >= 0.8, level.number
