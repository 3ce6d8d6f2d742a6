"""core.hull: the hull's slivers and long triangles peeled from the outside in, never a hole punched."""

import numpy as np
import pytest

from synthetic import sliver_fan, uneven_survey
from tin_edge_detection.core.geometry import plan_circumradius, plan_edge_lengths
from tin_edge_detection.core.hull import largest_plan_angle, peel_hull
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


def plan_areas_and_centres(vertices, faces):
    corners = vertices[faces][:, :, :2]
    e1, e2 = corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]
    return 0.5 * np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]), corners.mean(axis=1)


def rim_completeness(vertices, faces, lines, buffer):
    """Share of the terrace's rim and toe (every metre along them) within buffer of an edge above 30°."""
    from tin_edge_detection.core.dihedral import dihedral_angles

    table = dihedral_angles(vertices, faces)
    middle = vertices[table.edge_vertices[table.select(30.0)]][:, :, :2].mean(axis=1)
    along = np.arange(0.5, 140.0, 1.0)
    found = 0
    for x in lines:
        near = middle[np.abs(middle[:, 0] - x) < buffer]
        found += int((np.abs(along[:, None] - near[None, :, 1]).min(axis=1, initial=np.inf) <= buffer).sum())
    return found / (len(lines) * len(along))


@pytest.mark.parametrize("ratio", [2, 10, 25, 40, 100])
def test_the_peel_follows_the_local_spacing_of_an_uneven_survey(ratio):
    """A field `ratio` times denser than the forest beside it: the forest stays, and so does its terrace.

    With one global median edge the forest went from 25x on (32 % of it at 25x, 94 % at 40x, its rim then
    lost). Each face now against the spacing of its own corners: nothing goes more than one sparse spacing
    inside the outline, at most 2 % of the sparse part goes up to 25x (the bays of its jittered hull: a
    uniform survey at the sparse spacing loses 2.2 % at 40x, 2.9 % at 100x, where the sparse part is only
    10 spacings wide; this one 2.2 % and 5.4 %), and the terrace is found as without the peel.
    """
    points, sparse, lines = uneven_survey(ratio)
    raw = triangulate(points, peel_hull_faces=False)
    keep = peel_hull(raw.vertices, raw.faces).keep
    area, centre = plan_areas_and_centres(raw.vertices, raw.faces)
    east = centre[:, 0] > 100.0
    inner = east & (centre[:, 0] > 100 + sparse) & (centre[:, 0] < 200 - sparse)
    inner &= (centre[:, 1] > sparse) & (centre[:, 1] < 140 - sparse)
    assert area[inner & ~keep].sum() == 0.0
    if ratio <= 25:
        assert area[east & keep].sum() >= 0.98 * area[east].sum()
    with_peel = rim_completeness(raw.vertices, raw.faces[keep], lines, sparse)
    assert with_peel >= 0.95 * rim_completeness(raw.vertices, raw.faces, lines, sparse)


def test_a_peeled_tin_peels_no_further():
    """The rounds run to a fixed point: detection's peel of triangulateground's output takes nothing."""
    tin = triangulate(uneven_survey(40)[0])
    assert tin.hull_faces_removed > 0
    assert peel_hull(tin.vertices, tin.faces).removed == 0
    assert peel_hull(tin.vertices, tin.faces, flat_angle=150.0).removed == 0
