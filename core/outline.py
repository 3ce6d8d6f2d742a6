"""A mesh's outline in plan, and how far a decimation level's outline strays from the original's.

With the outline free to simplify (QecdOptions), a coarse level's outer edge cuts corners; the level
table reports that deviation so that it can be checked against the level's match tolerance.
"""

from typing import List, Optional, Sequence, Tuple

import numpy as np

from .dihedral import edge_keys
from .errors import CancelCheck, Progress, check_canceled
from .geometry import CACHE_BLOCK, blocks
from .segments import Segments, piece_centres, pieces_of, point_segment_distance

SAMPLES_PER_SPACING = 16  # outline sample points per median boundary edge of the original's outline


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


def _samples(segments: Segments, step: float) -> np.ndarray:
    """(p, 2) the segments' end points and the centres of pieces at most `step` long: no point of a segment
    lies farther than step / 4 from one of them."""
    centres, _ = piece_centres(segments, pieces_of(segments, step))
    return np.concatenate([segments.start, segments.end, centres])


def _farthest(points: np.ndarray, segments: Segments, step: float) -> float:
    """The largest distance from the points (p, 2) to the nearest segment, exact: the distance to the
    segments' samples (at most step / 4 too long) picks the few points that may be the farthest, and
    their distance to every segment decides."""
    from scipy.spatial import cKDTree

    rough = cKDTree(_samples(segments, step)).query(points)[0]
    suspects = points[rough >= rough.max() - step / 4]
    best = np.full(len(suspects), np.inf)
    for block in blocks(len(segments), max(1, CACHE_BLOCK // max(len(suspects), 1))):
        start, end = segments.start[block], segments.end[block]
        pairs = np.repeat(suspects, len(start), axis=0)
        gap = point_segment_distance(pairs, np.tile(start, (len(suspects), 1)), np.tile(end, (len(suspects), 1)))
        best = np.minimum(best, gap.reshape(len(suspects), -1).min(axis=1))
    return float(best.max())


def outline_deviation(original: Segments, level: Segments) -> float:
    """The plan Hausdorff distance between two outlines (Segments): each outline sampled at a sixteenth
    of the original's median boundary edge, its farthest sample's distance to the other outline exact;
    so it is short of the true distance by at most a 64th of that edge. 0 when either has no outline
    (a closed mesh)."""
    if len(original) == 0 or len(level) == 0:
        return 0.0
    step = float(np.median(original.lengths())) / SAMPLES_PER_SPACING
    return max(_farthest(_samples(original, step), level, step), _farthest(_samples(level, step), original, step))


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
