"""core.hull: the hull's slivers and long triangles peeled from the outside in, never a hole punched."""

import numpy as np
import pytest

from synthetic import sliver_fan
from synthetic.uneven import peel_figures, uneven_survey
from tin_edge_detection.core.geometry import plan_circumradius, plan_edge_lengths, plan_measures
from tin_edge_detection.core.hull import (
    PEEL_ALPHA,
    largest_plan_angle,
    middle_of_corners,
    peel_hull,
    reached_from_hull,
    vertex_spacing,
)
from tin_edge_detection.core.triangulate import triangulate


def grid_points(n, spacing=1.0):
    xx, yy = np.meshgrid(np.arange(n) * spacing, np.arange(n) * spacing)
    xy = np.column_stack([xx.ravel(), yy.ravel()])
    return np.column_stack([xy, 0.1 * xy[:, 0]])


def face_set(vertices, faces):
    return {tuple(sorted(map(tuple, vertices[f, :2].tolist()))) for f in faces}


def test_circumradius_of_known_triangles():
    vertices = np.array([[0, 0, 0], [2, 0, 0], [0, 2, 0], [1, 0, 0], [4, 0, 0]], float)
    faces = np.array([[0, 1, 2], [0, 3, 4]])  # a right triangle (radius: half the hypotenuse); a flat one
    assert np.allclose(plan_circumradius(vertices, faces), [np.sqrt(2), np.inf])
    assert np.allclose(largest_plan_angle(plan_edge_lengths(vertices, faces)), [90.0, 180.0])


def test_sliver_fan_along_the_hull_is_peeled_and_the_grid_kept():
    """A point 0.3 below the middle of a 21 x 21 grid's south edge spans a fan of 20 triangles.

    Fan triangle i joins (i, 0), (i + 1, 0) and (10, -0.3); its radius is b c / 0.6
    for its two long sides b and c, over 3 (3 median edges of 1) for all but i = 9
    and 10. Only triangles 0 and 19 touch the hull; the rest are reached through
    the fan itself.
    """
    points = sliver_fan()
    tin = triangulate(points, peel_hull_faces=False)
    assert len(tin.faces) == 2 * 20 * 20 + 20
    peel = peel_hull(tin.vertices, tin.faces)
    assert peel.spacing == 1.0
    assert peel.removed == 18
    assert np.array_equal(peel_hull(tin.vertices, tin.faces, flat_angle=150.0).keep, peel.keep)  # slivers are flat
    apex = int(np.flatnonzero(tin.vertices[:, 1] < 0)[0])
    kept = tin.faces[peel.keep]
    fan = kept[(kept == apex).any(axis=1)]
    assert face_set(tin.vertices, fan) == {
        ((9.0, 0.0), (10.0, -0.3), (10.0, 0.0)),
        ((10.0, -0.3), (10.0, 0.0), (11.0, 0.0)),
    }
    grid_faces = tin.faces[~(tin.faces == apex).any(axis=1)]
    assert face_set(tin.vertices, kept) - face_set(tin.vertices, fan) == face_set(tin.vertices, grid_faces)


def test_a_gap_inside_the_data_stays_spanned():
    """An 8 x 8 hole in a grid is spanned by large triangles, which no peel from the hull reaches."""
    grid = grid_points(30)
    hole = (grid[:, 0] > 10) & (grid[:, 0] < 19) & (grid[:, 1] > 10) & (grid[:, 1] < 19)
    tin = triangulate(grid[~hole], peel_hull_faces=False)
    assert (plan_circumradius(tin.vertices, tin.faces) > 3.0).sum() > 0
    assert peel_hull(tin.vertices, tin.faces).removed == 0


def test_a_bay_in_the_data_edge_is_emptied_but_for_its_corners():
    """A notch 11 points wide and 5 deep cut into a grid's south edge, which the hull spans, is peeled.

    What stays is the grid's half cells and, as in an alpha shape, three
    triangles in each corner of the bay, whose radii (2.55 and 1.58) are under 3.
    """
    grid = grid_points(31)
    notch = (grid[:, 0] > 9.5) & (grid[:, 0] < 20.5) & (grid[:, 1] < 4.5)
    unpeeled = triangulate(grid[~notch], peel_hull_faces=False)
    tin = triangulate(grid[~notch])
    corners = tin.vertices[tin.faces][:, :, :2]
    u, v = corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]  # np.cross of 2-D rows: deprecated in numpy 2
    twice_area = np.abs(u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0])
    half_cells = np.isclose(twice_area, 1.0)
    assert tin.hull_faces_removed == len(unpeeled.faces) - len(tin.faces) == 11
    assert half_cells.sum() == 1684
    in_corner = (corners[:, :, 0] <= 12).all(axis=1) | (corners[:, :, 0] >= 18).all(axis=1)
    assert (~half_cells).sum() == 6 and in_corner[~half_cells].all()
    assert not (corners[:, :, 1] < 4).all(axis=1)[~half_cells].any()
    # the triangle across the bay's mouth is large but not flat: with an angle
    # limit, as for a mesh made elsewhere, the peel stops there
    assert peel_hull(unpeeled.vertices, unpeeled.faces, flat_angle=150.0).removed == 0


def test_triangulate_reports_the_peel():
    tin = triangulate(sliver_fan())
    assert tin.hull_faces_removed == 18
    assert tin.peel_radius == 3.0
    assert len(tin.faces) == 2 * 20 * 20 + 2
    assert any("Peeled 18 slivers" in str(line) for line in tin.lines())
    assert triangulate(sliver_fan(), peel_hull_faces=False).hull_faces_removed == 0


def test_few_points_in_bad_triangles_keep_them():
    points = np.array([[0, 0, 0], [10, 0, 0], [5, 0.1, 0], [5, -20, 1]], float)
    tin = triangulate(points)
    assert len(tin.faces) == 2


@pytest.mark.parametrize(
    "ratio, seed", [(2, 5), (5, 5), (10, 5), (20, 5), (25, 5), (40, 5), (60, 5), (100, 5), (100, 1), (100, 2), (100, 7)]
)
def test_the_peel_follows_the_local_spacing_of_an_uneven_survey(ratio, seed):
    """A field `ratio` times denser than the forest beside it: the forest stays, so does its terrace, and the
    slivers its TIN spans beyond the forest's outermost points go.

    With one global median edge the forest went from 20x on (30 % of it at 25x, 94 % at 40x, its terrace
    then lost: bench/RESULTS.md). Each face against the spacing of its own corners: of the area inside the
    forest's outline 0.012 % goes at 100x and none below, nothing more than one sparse spacing inside it,
    while 55-80 % of the area beyond it goes (the rest: the outline's shallow bays, within the radius limit).
    Measured over the convex hull instead, the share that stays falls to 94.5 % at 100x: the hull's slivers
    beyond the outline counted as the forest. Other jitters at 100x: 99.985 %, 99.996 % and 99.68 % of the
    forest stays, 78 %, 54 % and 69 % of what lies beyond goes (seeds 1, 2, 7).
    """
    survey = uneven_survey(ratio, seed=seed)
    raw = triangulate(survey.points, peel_hull_faces=False)
    figures = peel_figures(survey, raw.vertices, raw.faces, peel_hull(raw.vertices, raw.faces).keep)
    assert figures.kept >= 0.98
    assert figures.inner_peeled == 0.0
    assert figures.beyond_peeled >= 0.5
    assert figures.terrace >= 0.95 * figures.terrace_unpeeled


def test_a_peeled_tin_peels_no_further():
    """The rounds run to a fixed point: detection's peel of triangulateground's output takes nothing."""
    tin = triangulate(uneven_survey(40)[0])
    assert tin.hull_faces_removed > 0
    assert peel_hull(tin.vertices, tin.faces).removed == 0
    assert peel_hull(tin.vertices, tin.faces, flat_angle=150.0).removed == 0


def peel_from_scratch(vertices, faces, flat_angle):
    """The peel as its rule reads, every round judged anew on every face that stays, until none goes."""
    keep = np.ones(len(faces), dtype=bool)
    while True:
        kept = np.flatnonzero(keep)
        lengths, radius = plan_measures(vertices, faces[kept])
        local = middle_of_corners(vertex_spacing(lengths, faces[kept], len(vertices)), faces[kept])
        bad = np.isfinite(radius) & (radius > PEEL_ALPHA * local)
        if flat_angle is not None:
            bad &= largest_plan_angle(lengths) > flat_angle
        peeled = reached_from_hull(faces[kept], bad, len(vertices))
        if not peeled.any():
            return keep
        keep[kept[peeled]] = False


@pytest.mark.parametrize("flat_angle", [None, 150.0])
@pytest.mark.parametrize("ratio", [1, 40, 100])
def test_judging_only_the_faces_around_a_round_peels_as_judging_them_all(ratio, flat_angle):
    """A later round judges anew only the faces around those just peeled; the faces that go are those of
    judging every face each round (here 262 to 501 faces, 6 to 11 of them in a second round; without the
    second round's judging, 0)."""
    raw = triangulate(uneven_survey(ratio).points, peel_hull_faces=False)
    keep = peel_hull(raw.vertices, raw.faces, flat_angle=flat_angle).keep
    assert (~keep).sum() > 200
    assert np.array_equal(keep, peel_from_scratch(raw.vertices, raw.faces, flat_angle))
