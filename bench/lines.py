"""Measures of detected lines on real samples, shared by bench_boundary and bench_peer.

Lines are (s, 2, 2) plan segments; lengths are plan lengths. Every measure is whole-array numpy
(scipy's cKDTree for nearest points).
"""

import numpy as np

SAMPLE_STEP = 0.25  # m between the points a segment is sampled at, for distances between lines
NEAR_BOUNDARY = 5.0  # m: "within 5 m of the data boundary", as issue 14 counts
PLANE_NEIGHBOURS = 10  # ground points per local plane fit
SLIVER_DEG = 5.0  # a triangle with a smaller plan angle is a sliver, as issue 14 counts


def sample_segments(segments, step=SAMPLE_STEP):
    """(p, 2) points every step along each (s, 2, 2) segment, and the (s,) index of each point's segment."""
    a, b = segments[:, 0], segments[:, 1]
    count = np.maximum(1, np.ceil(np.linalg.norm(b - a, axis=1) / step).astype(int))
    owner = np.repeat(np.arange(len(segments)), count)
    t = (np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count) + 0.5) / np.repeat(count, count)
    return a[owner] + t[:, None] * (b - a)[owner], owner


def distance_to_segments(points, segments):
    """(p,) plan distance of each point to the nearest of the segments, to within SAMPLE_STEP / 2."""
    from scipy.spatial import cKDTree

    if len(segments) == 0:
        return np.full(len(points), np.inf)
    return cKDTree(sample_segments(segments)[0]).query(points)[0]


def plan_lengths(segments):
    return np.linalg.norm(segments[:, 1] - segments[:, 0], axis=1)


def boundary_segments(vertices, faces):
    """(b, 2, 2) plan segments of the edges that lie on one face only: the mesh's boundary."""
    from tin_edge_detection.core.dihedral import edge_adjacency

    adjacency = edge_adjacency(faces, len(vertices))
    paired = np.zeros(3 * len(faces), dtype=bool)
    paired[adjacency.first] = paired[adjacency.second] = True
    face, corner = np.divmod(np.flatnonzero(~paired), 3)
    ends = np.stack([faces[face, corner], faces[face, (corner + 1) % 3]], axis=1)
    return vertices[ends][:, :, :2]


def smallest_plan_angle(vertices, faces):
    """(m,) smallest angle of each face in plan, in degrees."""
    xy = vertices[:, :2]
    corners = xy[faces]
    sides = np.sort(np.linalg.norm(corners - np.roll(corners, -1, axis=1), axis=2), axis=1)
    e1, e2 = corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]
    twice_area = np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    with np.errstate(divide="ignore", invalid="ignore"):
        sine = np.nan_to_num(twice_area / (sides[:, 1] * sides[:, 2]))
    return np.degrees(np.arcsin(np.clip(sine, 0.0, 1.0)))


def fitted_normals(ground, tree, centres):
    """(c, 3) unit normals of least-squares planes z = a x + b y + c through the nearest ground points."""
    _, nearest = tree.query(centres, k=PLANE_NEIGHBOURS)
    pts = ground[nearest] - np.column_stack([centres, np.zeros(len(centres))])[:, None, :]
    design = np.concatenate([pts[:, :, :2], np.ones(pts.shape[:2] + (1,))], axis=2)
    gram = np.einsum("pki,pkj->pij", design, design) + 1e-9 * np.eye(3)
    rhs = np.einsum("pki,pk->pi", design, pts[:, :, 2])
    a, b = np.linalg.solve(gram, rhs[:, :, None])[:, :2, 0].T
    normals = np.column_stack([-a, -b, np.ones(len(a))])
    return normals / np.linalg.norm(normals, axis=1, keepdims=True)


def slope_change(ground, tree, segments, offset):
    """(s,) angle in degrees between planes fitted to the ground on either side of each segment's middle.

    The planes are centred offset to the left and right of the middle, across
    the segment; a real break bends them, a uniform slope does not.
    """
    middle = segments.mean(axis=1)
    direction = segments[:, 1] - segments[:, 0]
    across = np.column_stack([-direction[:, 1], direction[:, 0]])
    across /= np.maximum(np.linalg.norm(across, axis=1, keepdims=True), 1e-12)
    left = fitted_normals(ground, tree, middle + offset * across)
    right = fitted_normals(ground, tree, middle - offset * across)
    return np.degrees(np.arccos(np.clip((left * right).sum(axis=1), -1.0, 1.0)))


def share_within(segments, other, distance):
    """Share of the segments' length that lies within distance of the other segments."""
    if len(segments) == 0:
        return float("nan")
    points, owner = sample_segments(segments)
    weight = plan_lengths(segments)[owner] / np.bincount(owner, minlength=len(segments))[owner]
    near = distance_to_segments(points, other) <= distance
    return float(weight[near].sum() / weight.sum())
