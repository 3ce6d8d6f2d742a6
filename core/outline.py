"""A mesh's outline in plan, and how far a decimation level's outline strays from the original's.

With the outline free to simplify (QecdOptions), a coarse level's outer edge cuts corners; the level
table reports that deviation so that it can be checked against the level's match tolerance.
"""

from typing import List, Optional, Sequence, Tuple

import numpy as np

from .dihedral import edge_keys
from .errors import CancelCheck, Progress, check_canceled
from .geometry import blocks
from .segments import Segments, piece_centres, pieces_of, point_segment_distance

SAMPLES_PER_SPACING = 16  # outline sample points per median boundary edge of the original's outline
SUSPECTS_AT_ONCE = 4096  # points measured against their near segments at a time


def outline(vertices: np.ndarray, faces: np.ndarray) -> Segments:
    """The boundary edges (on one face only) of vertices (n, 3) and faces (m, 3) as plan Segments
    (convexity 0: an outline has none)."""
    keys = edge_keys(np.asarray(faces), len(vertices))
    keys.sort()  # in place: one array of 3m keys is all it holds, also at tens of millions of faces
    single = np.ones(len(keys), dtype=bool)
    single[1:] &= keys[1:] != keys[:-1]
    single[:-1] &= keys[:-1] != keys[1:]
    first, second = np.divmod(keys[single], len(vertices))
    xy = np.asarray(vertices)[:, :2]
    return Segments(xy[first], xy[second], np.zeros(len(first), dtype=np.int8))


def _samples(segments: Segments, step: float) -> Tuple[np.ndarray, np.ndarray]:
    """(points (p, 2), owner (p,)): the segments' end points and the centres of pieces at most `step` long,
    each with its segment; no point of a segment lies farther than step / 2 from one of its own samples."""
    centres, owner = piece_centres(segments, pieces_of(segments, step))
    every = np.arange(len(segments))
    return np.concatenate([segments.start, segments.end, centres]), np.concatenate([every, every, owner])


def _farthest(points: np.ndarray, segments: Segments, sampled: Tuple[np.ndarray, np.ndarray], step: float) -> float:
    """The largest distance from the points (p, 2) to the nearest segment, exact, with the segments'
    _samples (`sampled`) at `step`. The distance to the samples is at most step / 2 too long, so it picks
    the points that may be the farthest; for each of them only the segments with a sample within that
    distance plus step / 2 can be the nearest.
    Measuring every suspect against every segment was quadratic where two outlines coincide, as along a
    straight edge: 100 s a level on the paper's 32M-face TIN, all of them suspects."""
    from scipy.spatial import cKDTree

    samples, owner = sampled
    tree = cKDTree(samples)
    rough = tree.query(points)[0]
    suspects = np.flatnonzero(rough >= rough.max() - step / 2)
    farthest = 0.0
    for block in blocks(len(suspects), SUSPECTS_AT_ONCE):
        at = suspects[block]
        near = tree.query_ball_point(points[at], rough[at] + step / 2)
        counts = np.fromiter(map(len, near), dtype=np.int64, count=len(near))
        pairs = np.unique(np.repeat(np.arange(len(at)), counts) * len(segments) + owner[np.concatenate(near)])
        point, segment = np.divmod(pairs, len(segments))
        gap = point_segment_distance(points[at][point], segments.start[segment], segments.end[segment])
        best = np.full(len(at), np.inf)
        np.minimum.at(best, point, gap)
        farthest = max(farthest, float(best.max()))
    return farthest


def outline_deviation(original: Segments, level: Segments) -> float:
    """The plan Hausdorff distance between two outlines (Segments): each outline sampled at a sixteenth
    of the original's median boundary edge, its farthest sample's distance to the other outline exact;
    so it is short of the true distance by at most a 32nd of that edge. 0 when either has no outline
    (a closed mesh)."""
    if len(original) == 0 or len(level) == 0:
        return 0.0
    step = float(np.median(original.lengths())) / SAMPLES_PER_SPACING
    ours, theirs = _samples(original, step), _samples(level, step)
    return max(_farthest(ours[0], level, theirs, step), _farthest(theirs[0], original, ours, step))


def outline_figures(
    meshes: Sequence[Tuple[np.ndarray, np.ndarray]],
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
) -> List[Tuple[int, float]]:
    """(boundary edges, outline_deviation from the first mesh's) of each (vertices, faces) in `meshes`,
    the original first: the outline columns of the level table."""
    report = progress or (lambda fraction: None)
    original = outline(*meshes[0])
    figures = [(len(original), 0.0)]
    for done, mesh in enumerate(meshes[1:], 1):
        check_canceled(is_canceled)
        level = outline(*mesh)
        figures.append((len(level), round(outline_deviation(original, level), 4)))
        report(done / max(len(meshes) - 1, 1))
    return figures
