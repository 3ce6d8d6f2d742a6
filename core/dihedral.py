"""Dihedral angles between adjacent faces of a TIN, vectorised over all edges."""

from dataclasses import dataclass
from typing import Optional, Tuple

import numpy as np

from .errors import CancelCheck, MeshError, Progress, check_canceled
from .geometry import BLOCK, blocks, corners, cross_rows, dot_rows, face_cross, index_dtype, local_frame, squared_norms
from .i18n import Message

CONVEX, FLAT, CONCAVE = 1, 0, -1
CONVEXITY_NAMES = ("concave", "flat", "convex")  # indexed by convexity + 1
CONVEXITIES = ("all", "convex", "concave")


@dataclass
class EdgeTable:
    """Every interior (two-face) edge of an oriented mesh and its dihedral angle."""

    vertices: np.ndarray  # (n, 3) float64, world coordinates
    faces: np.ndarray  # (m, 3) oriented faces
    edge_vertices: np.ndarray  # (k, 2) vertex ids of each interior edge, in face_a's winding
    face_a: np.ndarray  # (k,)
    face_b: np.ndarray  # (k,)
    angle_deg: np.ndarray  # (k,) 0 = coplanar
    convexity: np.ndarray  # (k,) int8: CONVEX, FLAT or CONCAVE
    boundary_edges: int
    non_manifold_edges: int
    flipped_faces: int
    is_25d: bool
    inconsistent_edges: int  # edges whose faces could not be oriented alike (non-orientable)
    folded_faces: int = 0  # faces facing down once oriented with their neighbours (folds, overhangs)

    @property
    def interior_edges(self) -> int:
        """The count of edges with two faces."""
        return len(self.angle_deg)

    def select(self, threshold_deg: float, convexity: str = "all") -> np.ndarray:
        """Mask (k,) bool of the edges whose angle exceeds the threshold, of the given convexity."""
        if not 0 <= threshold_deg <= 180:
            raise MeshError(Message("The threshold angle must lie between 0 and 180 degrees, not {}", threshold_deg))
        mask = self.angle_deg > threshold_deg
        if convexity == "convex":
            mask &= self.convexity == CONVEX
        elif convexity == "concave":
            mask &= self.convexity == CONCAVE
        elif convexity != "all":
            raise MeshError(Message("Unknown edge type '{}': use one of {}", convexity, ", ".join(CONVEXITIES)))
        return mask

    def edge_lengths(self, mask: Optional[np.ndarray] = None) -> np.ndarray:
        """The 3D length (k,) of each edge, or of the masked ones."""
        ev = self.edge_vertices if mask is None else self.edge_vertices[mask]
        return np.linalg.norm(self.vertices[ev[:, 1]] - self.vertices[ev[:, 0]], axis=1)

    def face_max_angle(self, mask: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        """Faces (f,) that touch a selected edge, and the largest selected angle (f,) at each."""
        best = np.full(len(self.faces), -1.0)
        np.maximum.at(best, self.face_a[mask], self.angle_deg[mask])
        np.maximum.at(best, self.face_b[mask], self.angle_deg[mask])
        faces = np.flatnonzero(best >= 0)
        return faces, best[faces]


def convexity_names(codes: np.ndarray) -> np.ndarray:
    """'convex', 'flat' or 'concave' for each convexity code."""
    return np.array(CONVEXITY_NAMES)[np.asarray(codes) + 1]


@dataclass
class _Adjacency:
    first: np.ndarray  # (k,) directed-edge slot (3 * face + corner) of the first face, int32 where it fits
    second: np.ndarray
    boundary_edges: int
    non_manifold_edges: int


def edge_keys(faces: np.ndarray, n_vertices: int) -> np.ndarray:
    """(3m,) int64 min·n + max of each directed-edge slot's two vertices (slot 3f+j: corners j, j+1)."""
    keys = np.empty((len(faces), 3), dtype=np.int64)
    for block in blocks(len(faces)):
        corner = faces[block]
        for j, k in ((0, 1), (1, 2), (2, 0)):
            key = np.minimum(corner[:, j], corner[:, k]).astype(np.int64)
            key *= n_vertices
            key += np.maximum(corner[:, j], corner[:, k])
            keys[block, j] = key
    return keys.reshape(-1)


def edge_adjacency(faces: np.ndarray, n_vertices: int) -> _Adjacency:
    """Pair the directed edges of the faces by their undirected vertex pair."""
    keys = edge_keys(faces, n_vertices)
    order = np.argsort(keys, kind="stable")  # timsort: fast on the sorted runs of real meshes
    # where a new key starts (with one past the end), compared a block at a time, not through a sorted copy
    new_key = np.ones(len(order) + 1, dtype=bool)
    for block in blocks(len(order) - 1, BLOCK):
        sorted_keys = np.take(keys, order[block.start : block.stop + 1])
        new_key[block.start + 1 : block.stop + 1] = sorted_keys[1:] != sorted_keys[:-1]
    del keys
    # a key of exactly two slots starts where one starts, the next does not and the one after does
    two = new_key[:-2] & ~new_key[1:-1] & new_key[2:]
    pairs = np.flatnonzero(two)
    slot = index_dtype(len(order))
    first, second = order[pairs].astype(slot), order[pairs + 1].astype(slot)
    del order, pairs
    swap = first > second  # the lower face first, whatever the sort did with ties
    first[swap], second[swap] = second[swap], first[swap]
    keys_started = int(new_key[:-1].sum())
    single = int((new_key[:-1] & new_key[1:]).sum())
    return _Adjacency(
        first=first,
        second=second,
        boundary_edges=single,
        non_manifold_edges=keys_started - single - len(first),
    )


def _up_area(local, faces):
    """Twice each face's signed area in plan (XY): positive when counter-clockwise, facing up."""
    area = np.empty(len(faces))
    for block in blocks(len(faces)):
        a, b, c = corners(local, faces[block]).transpose(1, 0, 2)
        area[block] = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    return area


def folded_faces(vertices, faces):
    """Faces that face down in plan against the rest of a consistently wound mesh (vertices (n, 3),
    faces (m, 3)): where decimation has folded a terrain over itself. 0 for a 2.5D terrain."""
    area = _up_area(local_frame(vertices)[1], faces)
    return int((area < 0).sum() if area.sum() >= 0 else (area > 0).sum())


# from slot 3f+j to the slots of corner j+1 and of corner j+2 (the edge's end, the vertex off it)
_TO_END = np.array([1, 1, -2], dtype=np.int8)
_TO_OPPOSITE = np.array([2, -1, -1], dtype=np.int8)


def _slot_end(flat, slot):
    """The vertex (k,) at the end of each directed-edge slot (slot 3f+j: corner j+1) of the faces raveled."""
    return flat[slot + _TO_END[slot % 3]]


def _consistent(faces, adj):
    """True where the two faces traverse their shared edge in opposite directions."""
    flat = faces.reshape(-1)
    return flat[adj.first] == _slot_end(flat, adj.second)


def _propagate_orientation(faces, adj, local, cross):
    """Flip faces so neighbours agree, each connected part facing mostly up.

    Solves flip[a] xor flip[b] = parity over a breadth-first spanning forest,
    with pointer jumping instead of a per-face walk. A closed part, whose XY
    area sums to zero, faces outward (positive volume) instead.
    """
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import breadth_first_order, connected_components

    m = len(faces)
    fa, fb = adj.first // 3, adj.second // 3
    parity = (~_consistent(faces, adj)).astype(np.int8)
    graph = coo_matrix((np.ones(len(fa)), (fa, fb)), shape=(m, m)).tocsr()
    n_parts, part = connected_components(graph, directed=False)
    # a virtual root (node m) joined to the first face of every part gives one spanning forest
    roots = np.unique(part, return_index=True)[1]
    rows = np.r_[fa, np.full(len(roots), m)]
    cols = np.r_[fb, roots]
    par = np.r_[parity, np.zeros(len(roots), np.int8)]
    forest = coo_matrix((par.astype(float) + 1, (rows, cols)), shape=(m + 1, m + 1)).tocsr()
    forest = forest + forest.T
    _, pred = breadth_first_order(forest, m, directed=False, return_predecessors=True)
    pred[m] = m
    flip = np.zeros(m + 1, dtype=np.int8)
    tree = np.arange(m)
    flip[tree] = np.asarray(forest[tree, pred[tree]]).ravel().astype(np.int8) - 1
    step = pred.copy()
    while (step != m).any():
        flip ^= flip[step]
        step = step[step]
    flip = flip[:m].astype(bool)
    sign = np.where(flip, -1.0, 1.0)
    up = np.bincount(part, weights=sign * cross[:, 2], minlength=n_parts)
    area = np.bincount(part, weights=np.linalg.norm(cross, axis=1), minlength=n_parts)
    volume = np.bincount(part, weights=sign * (local[faces[:, 0]] * cross).sum(axis=1), minlength=n_parts)
    closed = np.abs(up) <= 1e-9 * area
    facing = np.where(closed, volume, up)
    flip ^= facing[part] < 0
    return flip


def _orient_alike(faces, adj, local):
    """Flip faces so neighbours agree (in place, with adj's edge slots); returns the flipped mask."""
    flip = _propagate_orientation(faces, adj, local, face_cross(local, faces))
    faces[flip] = faces[flip][:, [0, 2, 1]]
    # swapping corners 1 and 2 moves the edge of slot j to slot 2 - j
    for slots in (adj.first, adj.second):
        f, j = np.divmod(slots, 3)
        slots[:] = np.where(flip[f], 3 * f + 2 - j, slots)
    return flip


def _edge_angles(local, faces, face_a, face_b, start, opposite_b, is_canceled):
    """(angle in degrees, convexity) at each edge between face_a and face_b, and the faces facing down.

    start is a vertex of the edge, opposite_b face_b's vertex off it.
    """
    # the normals only now, after the edge sort, so the two never hold memory at once
    normals = face_cross(local, faces)
    folded = int((normals[:, 2] < 0).sum())
    for block in blocks(len(normals)):
        normals[block] /= np.sqrt(squared_norms(normals[block]))[:, None]
    angle = np.empty(len(face_a))
    convexity = np.empty(len(face_a), dtype=np.int8)
    for block in blocks(len(face_a)):  # cache-sized: the gathered rows stay in the CPU cache
        na, nb = np.take(normals, face_a[block], axis=0), np.take(normals, face_b[block], axis=0)
        angle[block] = np.degrees(np.arctan2(np.sqrt(squared_norms(cross_rows(na, nb))), dot_rows(na, nb)))
        # B's far vertex below A's plane means the surface turns down: a crest (convex)
        side = dot_rows(np.take(local, opposite_b[block], axis=0) - np.take(local, start[block], axis=0), na)
        convexity[block] = np.where(angle[block] > 0, np.where(side < 0, CONVEX, CONCAVE), FLAT)
        check_canceled(is_canceled)
    return angle, convexity, folded


def dihedral_angles(
    vertices: np.ndarray,
    faces: np.ndarray,
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
) -> EdgeTable:
    """Orient the faces (m, 3) int and measure the angle at every interior edge; vertices (n, 3) float64.

    A 2.5D terrain gets every face counter-clockwise in XY (normal up); any
    other mesh keeps one orientation propagated across neighbours.
    """
    report = progress or (lambda fraction: None)
    _, local = local_frame(vertices)
    up_area = _up_area(local, faces)
    down = up_area < 0
    all_in_plan = bool((np.abs(up_area) > 0).all())  # once turned up, every face faces up (no NaN, none vertical)
    del up_area
    faces = faces.copy()
    faces[down] = faces[down][:, [0, 2, 1]]
    flipped = down
    report(0.2)
    check_canceled(is_canceled)

    adj = edge_adjacency(faces, len(vertices))
    report(0.6)
    check_canceled(is_canceled)
    consistent = _consistent(faces, adj)
    is_25d = bool(consistent.all()) and all_in_plan
    if not is_25d:
        flipped = flipped ^ _orient_alike(faces, adj, local)
        consistent = _consistent(faces, adj)
    check_canceled(is_canceled)

    flat = faces.reshape(-1)
    edge_vertices = np.column_stack([flat[adj.first], _slot_end(flat, adj.first)])
    start = edge_vertices[:, 0]
    opposite_b = flat[adj.second + _TO_OPPOSITE[adj.second % 3]]
    face_index = index_dtype(len(faces))
    face_a, face_b = ((slots // 3).astype(face_index, copy=False) for slots in (adj.first, adj.second))
    counts = adj.boundary_edges, adj.non_manifold_edges, int((~consistent).sum())
    del adj, consistent  # the slots are the largest arrays left; the table needs only these
    angle, convexity, folded = _edge_angles(local, faces, face_a, face_b, start, opposite_b, is_canceled)
    report(1.0)
    return EdgeTable(
        vertices=vertices,
        faces=faces,
        edge_vertices=edge_vertices,
        face_a=face_a,
        face_b=face_b,
        angle_deg=angle,
        convexity=convexity,
        boundary_edges=counts[0],
        non_manifold_edges=counts[1],
        flipped_faces=int(flipped.sum()),
        is_25d=is_25d,
        inconsistent_edges=counts[2],
        folded_faces=folded,
    )
