"""Peeling the slivers and long triangles a Delaunay TIN spans along its hull.

A Delaunay triangulation covers the convex hull of the points. Along a straight
tile edge (nearly collinear points) and across the bays of a concave data edge
it spans slivers and long triangles, whose normals are arbitrary: with the
default 30° threshold, 19 % of the quarry sample's selected length and 41 % of
the IGN tile's lay within 5 m of the convex hull, and 55 % and 95 % of the
length near the data's edge bordered a triangle with a plan angle under 5°
(1.5 % and 13 % inside); bench/RESULTS.md has every sample.

The rule is the alpha shape's, with alpha taken from the data's own point
spacing where the triangle lies: a triangle is bad when the circle through its
corners in plan has a radius over PEEL_ALPHA times its local spacing (the lower
quartile of the plan edges at each corner, the middle corner's). A long
triangle's radius is at least half its longest edge; a sliver's (a tiny angle
opposite a long edge) is large. Local, because one global median ate the
sparse part of an uneven survey (ground under forest beside an open field):
30 % of its area at a density ratio of 25, 94 % at 40. Now at most 0.012 % of
the area inside its outline goes at ratios up to 100, none further than one of
its spacings inside, while the hull's slivers beyond its outermost points go
(tests/test_core_hull.py, bench/bench_peel.py). A face between the parts
with two corners in the dense one is bad by their spacing (63 of the 130
faces along that border at 100x), but a face with two sparse corners, not
bad, parts each fan of them from the next, so only the 8 at the hull go.
Local also means that a tile's TIN with a halo peels its core as the region's
TIN does.

A mesh made elsewhere may be a decimated level, whose boundary is kept dense
while its inside grows coarse: its boundary is lined with large needles (a
short edge on the boundary, the apex far inside), real surface.
There only flat triangles count as bad, those with a plan angle over
PEEL_FLAT_ANGLE, as a sliver along the hull has (its apex nearly on its long
side). Measured on the quarry's 520-face level: the radius alone peeled 45 %
of its area, flat triangles only 0.5 % (bench/RESULTS.md); a limit on the
smallest angle instead (thin triangles) still took 8–15 %.

Only bad triangles reached from the hull through bad triangles are removed,
as if peeled one boundary layer after another: a gap inside the data stays
spanned, and no hole is punched. Bad triangles are connected components
of the face graph, so the peel takes one pass, with no loop over layers.
"""

from dataclasses import dataclass
from typing import Optional

import numpy as np

from .dihedral import edge_adjacency
from .geometry import BLOCK, blocks, plan_measures

# circumradius limit in local point spacings: a regular grid's triangles have 0.7, a jittered one's
# rarely 2. Measured at 30°: 2 and 3 left 1.4 % and 1.8 % of the IGN tile's selected length within 5 m
# of its hull (41 % unpeeled), with the same interior edges; 2 peeled half as many faces again
# (1,431 against 950 on the IGN tile), reaching further into the data
PEEL_ALPHA = 3.0
# degrees, for meshes made elsewhere: on Delaunay TINs of the quarry and the IGN tile 150° peels 436 and
# 772 faces (the radius alone: 449 and 950), leaving 3.6 % and 2.1 % of the length near the hull (3.6 %,
# 1.8 %); 120° peeled 5 % of the quarry's 520-face level, 170° left 5.1 % near the quarry's hull
PEEL_FLAT_ANGLE = 150.0
PEEL_ROUNDS = 8  # a bound on the rounds of peel_hull; the real samples need two or three


@dataclass(frozen=True)
class Peel:
    keep: np.ndarray  # (m,) bool: the faces that stay
    spacing: float  # the median of the faces' local point spacings (map units), for the log
    alpha: float

    @property
    def removed(self):
        return int((~self.keep).sum())

    @property
    def radius(self):
        """The circumradius above which a triangle of median local spacing reached from the hull is removed."""
        return self.alpha * self.spacing


def vertex_spacing(lengths: np.ndarray, faces: np.ndarray, n_vertices: int) -> np.ndarray:
    """(n,) float32: the lower quartile of the plan lengths of the edges at each vertex (0 on no face).

    The lower quartile, not the median: a vertex on the rim of a gap or a bay has its short edges to
    its neighbours and long ones across the gap, and only the short ones say how dense the points are;
    the shortest alone would follow a close pair (overlapping flight strips).

    lengths (m, 3) are the faces' plan edge lengths, column j joining corners j and j + 1: each edge is
    counted at the corner it leaves, so in a consistently wound mesh an interior edge is counted once at
    each end. One sort of int64 keys, the vertex id above a positive float32 length's bits (which sort
    as the lengths do), instead of a sort per vertex.
    """
    corners, plan = faces.ravel(), lengths.ravel()
    keys = np.empty(len(corners), dtype=np.int64)  # one (3m,) array: at 32M faces each more is 768 MB
    for part in blocks(len(keys), BLOCK):
        np.left_shift(corners[part], 32, out=keys[part], dtype=np.int64)
        keys[part] |= plan[part].astype(np.float32).view(np.uint32)
    keys.sort(kind="stable")  # timsort: faster than quicksort on the runs a TIN's face order leaves
    counts = np.bincount(corners, minlength=n_vertices)
    quartile = np.cumsum(counts) - counts + counts // 4
    spacing = (keys[np.minimum(quartile, len(keys) - 1)] & np.int64(0xFFFFFFFF)).astype(np.uint32).view(np.float32)
    return np.where(counts > 0, spacing, np.float32(0.0))


def middle_of_corners(spacing: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(m,) the local point spacing of each face: the middle of its three corners' vertex_spacing (n,).

    The middle one, so that neither a sliver fan's apex (all its edges long) nor a single close
    pair of points decides it; in a sparse part of the survey it is that part's own spacing.
    """
    a, b, c = np.take(spacing, faces).T
    return np.maximum(np.minimum(a, b), np.minimum(np.maximum(a, b), c))


def reached_from_hull(faces, bad, n_vertices, cut=None, alive=None):
    """(m,) bool: the bad faces joined to a bad face on the hull through bad faces across manifold edges;
    with cut (n,) int, a hull edge whose two ends share a bit (lie along the same cut) is no start; with
    alive (m,) bool, only those faces are there (an earlier round peeled the rest; bad lies within alive).

    Only faces with two corners on bad faces can share an edge with one, so the edges are paired among
    those alone, with the counts (hull, manifold, non-manifold) the whole mesh would give those edges.
    """
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    reached = np.zeros(len(faces), dtype=bool)
    if not bad.any():
        return reached
    on_bad = np.zeros(n_vertices, dtype=bool)
    on_bad[faces[bad].ravel()] = True
    hits = np.take(on_bad, faces)
    near = (hits[:, 0] & hits[:, 1]) | (hits[:, 1] & hits[:, 2]) | (hits[:, 2] & hits[:, 0])
    del hits
    near = np.flatnonzero(near if alive is None else near & alive)
    near_faces, near_bad = faces[near], bad[near]
    adjacency = edge_adjacency(near_faces, n_vertices)
    paired = np.zeros(3 * len(near), dtype=bool)
    paired[adjacency.first] = paired[adjacency.second] = True
    unpaired = ~paired.reshape(-1, 3)
    if cut is not None:
        on_cut = np.take(cut, near_faces)
        unpaired &= (on_cut & np.roll(on_cut, -1, axis=1)) == 0  # slot j joins corners j and j + 1
    on_hull = unpaired.any(axis=1)
    face_a, face_b = adjacency.first // 3, adjacency.second // 3
    both_bad = near_bad[face_a] & near_bad[face_b]
    m = len(near)
    graph = coo_matrix((np.ones(int(both_bad.sum())), (face_a[both_bad], face_b[both_bad])), shape=(m, m))
    n_parts, part = connected_components(graph, directed=False)
    reached_part = np.zeros(n_parts, dtype=bool)
    reached_part[part[near_bad & on_hull]] = True
    reached[near] = near_bad & reached_part[part]
    return reached


def largest_plan_angle(lengths: np.ndarray) -> np.ndarray:
    """(m,) degrees of each face's largest angle in plan, from its (m, 3) plan edge lengths."""
    shortest, middle, longest = np.sort(lengths, axis=1).T
    with np.errstate(divide="ignore", invalid="ignore"):
        cosine = (shortest**2 + middle**2 - longest**2) / (2.0 * shortest * middle)
    return np.degrees(np.arccos(np.clip(np.nan_to_num(cosine, nan=-1.0), -1.0, 1.0)))


def peel_hull(
    vertices: np.ndarray,
    faces: np.ndarray,
    alpha: float = PEEL_ALPHA,
    flat_angle: Optional[float] = None,
    cut: Optional[np.ndarray] = None,
) -> Peel:
    """Which faces stay once the hull's bad triangles are peeled: plan circumradius over alpha times the
    face's local point spacing (middle_of_corners) and, with flat_angle (for a mesh made elsewhere), largest
    plan angle over it (degrees).

    A peel takes the long edges off the hull's corners, so their spacing shrinks and a triangle behind
    may turn bad: the peel is repeated on what stays until none goes (two or three rounds on the real
    samples, at most PEEL_ROUNDS), so that peeling a peeled TIN again, as detection does to
    triangulateground's output, takes nothing. A later round judges anew only the faces around those
    just peeled, the only ones whose corners' spacing changed.

    vertices: (n, 3) float; faces: (m, 3) int. An edge on one face only is on
    the hull; an edge on more than two faces (non-manifold) counts as one too.
    cut (n,) int, if given, holds a bit for each cut a vertex lies along: a hull
    edge whose ends lie along the same cut starts no peel, since beyond it the
    region has data (a tile's TIN, core/region/job.py).
    A vertical face (no plan area: a wall of a 3D mesh) is never peeled; a mesh
    that would lose every face (a few points, all in bad triangles) keeps them all.
    """
    lengths, radius = plan_measures(vertices, faces)
    spacing = vertex_spacing(lengths, faces, len(vertices))
    local = middle_of_corners(spacing, faces)
    bad = _bad(radius, local, lengths, alpha, flat_angle)
    keep = np.ones(len(faces), dtype=bool)
    for _ in range(PEEL_ROUNDS):
        peeled = reached_from_hull(faces, bad, len(vertices), cut, alive=keep)
        count = int(peeled.sum())
        if count == 0 or count == int(keep.sum()):
            break
        keep &= ~peeled
        bad &= ~peeled
        around = _respace(spacing, lengths, faces, keep, peeled)
        local[around] = middle_of_corners(spacing, faces[around])
        bad[around] = _bad(radius[around], local[around], lengths[around], alpha, flat_angle)
    return Peel(keep=keep, spacing=float(np.median(local[keep])) if len(faces) else 0.0, alpha=alpha)


def _bad(radius, local, lengths, alpha, flat_angle):
    """(k,) bool: plan circumradius (k,) over alpha times the local spacing (k,) and, with flat_angle, the
    largest plan angle of the (k, 3) plan lengths over it (computed only where the radius is bad: few)."""
    bad = np.isfinite(radius) & (radius > alpha * local)
    if flat_angle is not None:
        suspects = np.flatnonzero(bad)
        bad[suspects] = largest_plan_angle(lengths[suspects]) > flat_angle
    return bad


def _respace(spacing, lengths, faces, keep, peeled):
    """Update vertex_spacing (n,) in place once the faces peeled (m,) bool went: anew only at their corners,
    from the faces kept (m,) bool around them, so that a round sorts a few faces, not the mesh. Returns the
    indices of those faces, the only ones whose local spacing changed."""
    touched = np.zeros(len(spacing), dtype=bool)
    touched[faces[peeled].ravel()] = True
    hits = np.take(touched, faces)
    around = np.flatnonzero(keep & (hits[:, 0] | hits[:, 1] | hits[:, 2]))
    spacing[touched] = vertex_spacing(lengths[around], faces[around], len(spacing))[touched]
    return around
