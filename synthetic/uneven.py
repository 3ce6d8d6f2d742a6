"""An uneven survey (a dense open field beside sparse ground under forest) and what a hull peel leaves of it.

Its known answer is the data's own edge: the sparse part's outline through its outermost points. A peel
should keep the faces inside it, and the terrace in it, and take the slivers a Delaunay TIN spans beyond
the outermost points to the convex hull (tests/test_core_hull.py, bench/bench_peel.py).
"""

from dataclasses import dataclass
from typing import NamedTuple, Tuple

import numpy as np

WIDTH, HEIGHT = 100.0, 140.0  # each part's size (map units): the field west of x = WIDTH, the forest east


class UnevenSurvey(NamedTuple):
    points: np.ndarray  # (n, 3) ground points
    sparse: float  # the forest's point spacing
    lines: Tuple[float, float]  # the terrace's rim and toe (x)
    outline: np.ndarray  # (k, 2) the forest's outline, a closed polygon


def uneven_survey(ratio, spacing=1.0, seed=5):
    """Ground points of a survey 2 WIDTH wide and HEIGHT tall: jittered grids, `ratio` times denser west of
    x = WIDTH (an open field) than east of it (ground under forest), and in the forest a terrace: a wall one
    sparse spacing wide rising two at x = 1.5 WIDTH, its rim and toe running the full height.

    The forest's outline runs through its outermost points in grid order, and along x = WIDTH where it meets
    the field (the segments from the field's outermost corners, cut there).
    """
    rng = np.random.default_rng(seed)
    sparse = spacing * np.sqrt(ratio)

    def jittered(x0, x1, step):
        """(rows, columns, 2): a grid of cells `step` wide, a point jittered about each cell's centre."""
        xs, ys = np.arange(x0 + step / 2, x1, step), np.arange(step / 2, HEIGHT, step)
        grid = np.stack(np.meshgrid(xs, ys), axis=-1)
        return grid + rng.uniform(-0.3 * step, 0.3 * step, grid.shape)

    field, forest = jittered(0.0, WIDTH, spacing), jittered(WIDTH, 2 * WIDTH, sparse)
    xy = np.concatenate([field.reshape(-1, 2), forest.reshape(-1, 2)])
    toe = 1.5 * WIDTH
    z = 2.0 * sparse * np.clip((xy[:, 0] - toe) / sparse, 0.0, 1.0)

    def at_width(west, east):
        return [WIDTH, west[1] + (WIDTH - west[0]) / (east[0] - west[0]) * (east[1] - west[1])]

    outline = np.vstack(
        [
            at_width(field[0, -1], forest[0, 0]),
            forest[0],
            forest[1:, -1],
            forest[-1, -2::-1],
            at_width(field[-1, -1], forest[-1, 0]),
        ]
    )
    return UnevenSurvey(np.column_stack([xy, z]), sparse, (toe + sparse, toe), outline)


def inside_polygon(polygon, xy):
    """(p,) bool: which of the points xy (p, 2) lie inside the closed polygon (k, 2), by the even-odd rule
    (a ray to the west crosses its edges an odd number of times)."""
    start, end = polygon, np.roll(polygon, -1, axis=0)
    x, y = xy[:, :1], xy[:, 1:]
    straddles = (start[:, 1] > y) != (end[:, 1] > y)  # (p, k): the edge spans the point's y
    with np.errstate(divide="ignore", invalid="ignore"):
        crossing_x = start[:, 0] + (y - start[:, 1]) * (end[:, 0] - start[:, 0]) / (end[:, 1] - start[:, 1])
    return (straddles & (crossing_x < x)).sum(axis=1) % 2 == 1


@dataclass(frozen=True)
class PeelFigures:
    kept: float  # share of the forest's area (faces with their centroid inside its outline) that stays
    hull_kept: float  # share of the TIN's area east of the field that stays, the slivers beyond the outline too
    beyond_peeled: float  # share of the TIN's area beyond the forest's outline (the hull's slivers) peeled
    inner_peeled: float  # area peeled further than one sparse spacing inside the forest's bounds
    terrace: float  # share of the rim and toe within one sparse spacing of an edge above 30°, peeled
    terrace_unpeeled: float  # the same without the peel


def peel_figures(survey, vertices, faces, keep):
    """What the peel keep (m,) bool leaves of the survey's forest, from its TIN before the peel (faces (m, 3))."""
    corners = vertices[faces][:, :, :2]
    u, v = corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]
    area = 0.5 * np.abs(u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0])
    centre = corners.mean(axis=1)
    east = centre[:, 0] > WIDTH
    within = np.zeros(len(faces), dtype=bool)
    within[east] = inside_polygon(survey.outline, centre[east])
    beyond = east & ~within
    margin = survey.sparse
    inner = (np.abs(centre[:, 0] - 1.5 * WIDTH) < WIDTH / 2 - margin) & (
        np.abs(centre[:, 1] - HEIGHT / 2) < HEIGHT / 2 - margin
    )
    return PeelFigures(
        kept=area[within & keep].sum() / area[within].sum(),
        hull_kept=area[east & keep].sum() / area[east].sum(),
        beyond_peeled=area[beyond & ~keep].sum() / area[beyond].sum(),
        inner_peeled=float(area[inner & ~keep].sum()),
        terrace=terrace_completeness(vertices, faces[keep], survey),
        terrace_unpeeled=terrace_completeness(vertices, faces, survey),
    )


def terrace_completeness(vertices, faces, survey):
    """Share of the terrace's rim and toe (every unit of length along them) within one sparse spacing of the
    midpoint of an edge above 30°."""
    from tin_edge_detection.core.dihedral import dihedral_angles

    table = dihedral_angles(vertices, faces)
    middle = vertices[table.edge_vertices[table.select(30.0)]][:, :, :2].mean(axis=1)
    along = np.arange(0.5, HEIGHT, 1.0)
    found = 0
    for x in survey.lines:
        near = middle[np.abs(middle[:, 0] - x) < survey.sparse]
        found += int((np.abs(along[:, None] - near[None, :, 1]).min(axis=1, initial=np.inf) <= survey.sparse).sum())
    return found / (len(survey.lines) * len(along))
