"""A mesh's outline in plan, and how far a decimation level's outline strays from the original's.

With the outline free to simplify (QecdOptions), a coarse level's outer edge cuts corners; the level
table reports that deviation so that it can be checked against the level's match tolerance.
"""

from typing import List, Optional, Sequence, Tuple

import numpy as np

from .dihedral import edge_keys
from .errors import CancelCheck, Progress, check_canceled
from .segments import Segments, piece_centres, pieces_of

SAMPLES_PER_SPACING = 4  # outline sample points per median boundary edge of the finer outline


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
    """(p, 2) the segments' end points and the centres of pieces at most `step` long."""
    centres, _ = piece_centres(segments, pieces_of(segments, step))
    return np.concatenate([segments.start, segments.end, centres])


def outline_deviation(original: Segments, level: Segments) -> float:
    """The plan Hausdorff distance between two outlines (Segments), sampled at a quarter of the
    original's median boundary edge: exact to within an eighth of it. 0 when either has no outline
    (a closed mesh)."""
    from scipy.spatial import cKDTree

    if len(original) == 0 or len(level) == 0:
        return 0.0
    step = float(np.median(original.lengths())) / SAMPLES_PER_SPACING
    a, b = _samples(original, step), _samples(level, step)
    return float(max(cKDTree(b).query(a)[0].max(), cKDTree(a).query(b)[0].max()))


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
