"""Line segments in plan, sampled along their length, and which segments lie near which points."""

from dataclasses import dataclass
from typing import Tuple

import numpy as np


@dataclass(frozen=True)
class Segments:
    """Edges in plan: start (s, 2), end (s, 2), convexity (s,) int (dihedral.CONVEX / CONCAVE)."""

    start: np.ndarray
    end: np.ndarray
    convexity: np.ndarray

    def __len__(self) -> int:
        return len(self.start)

    def subset(self, index: np.ndarray) -> "Segments":
        return Segments(self.start[index], self.end[index], self.convexity[index])

    def lengths(self) -> np.ndarray:
        return np.linalg.norm(self.end - self.start, axis=1)

    def directions(self) -> np.ndarray:
        """(s, 2) unit vectors in plan; NaN for a segment without length in plan."""
        d = self.end - self.start
        with np.errstate(invalid="ignore", divide="ignore"):
            return d / self.lengths()[:, None]


def point_segment_distance(points: np.ndarray, start: np.ndarray, end: np.ndarray) -> np.ndarray:
    """(k,) XY distance from points (k, 2) to segments start (k, 2) -> end (k, 2), row by row."""
    d = end - start
    length2 = (d**2).sum(axis=1)
    t = np.clip(((points - start) * d).sum(axis=1) / np.where(length2 > 0, length2, 1.0), 0.0, 1.0)
    return np.linalg.norm(points - (start + t[:, None] * d), axis=1)


def pieces_of(segments: Segments, step: float) -> np.ndarray:
    """(s,) int: how many equal pieces no longer than `step` each segment takes (at least one)."""
    return np.maximum(np.ceil(segments.lengths() / step).astype(np.int64), 1)


def piece_centres(segments: Segments, pieces: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """The centres of `pieces` (s,) int equal parts of each segment: (points (p, 2), owner (p,))."""
    pieces = np.asarray(pieces, dtype=np.int64)
    owner = np.repeat(np.arange(len(segments)), pieces)
    offset = np.arange(len(owner)) - np.repeat(np.cumsum(pieces) - pieces, pieces)
    t = (offset + 0.5) / pieces[owner]
    return segments.start[owner] + t[:, None] * (segments.end - segments.start)[owner], owner


class SegmentIndex:
    """Segments indexed for near_pairs: the centres of their pieces of at most distance / 2 in a k-d tree.

    Built once for many queries: a tree of the whole other set made again for each chunk of points
    made evaluating 1M faces' edges quadratic (hours).
    """

    def __init__(self, segments: Segments, distance: float):
        from scipy.spatial import cKDTree

        self.segments, self.distance = segments, distance
        self.centres, self.owner = piece_centres(segments, pieces_of(segments, distance / 2.0))
        self.tree = cKDTree(self.centres) if len(segments) else None

    def candidates(self, points: np.ndarray) -> np.ndarray:
        """(k,) int: how many piece centres near_pairs weighs for each of points (k, 2), to bound its memory."""
        if self.tree is None or len(points) == 0:
            return np.zeros(len(points), dtype=np.int64)
        return np.asarray(self.tree.query_ball_point(points, 1.25 * self.distance, return_length=True))

    def near_pairs(self, points: np.ndarray) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Every (point, segment) pair closer than the distance in plan: (point (q,), segment (q,), distance (q,)).

        The points against the piece centres (a point within the distance of a segment lies within
        1.25 × distance of a centre); the exact point-to-segment distance decides.
        """
        from scipy.spatial import cKDTree

        if len(points) == 0 or self.tree is None:
            empty = np.zeros(0, dtype=np.int64)
            return empty, empty, np.zeros(0)
        count = len(self.segments)
        pairs = cKDTree(points).sparse_distance_matrix(self.tree, 1.25 * self.distance, output_type="ndarray")
        key = np.unique(pairs["i"].astype(np.int64) * count + self.owner[pairs["j"]])
        point, segment = np.divmod(key, count)
        gap = point_segment_distance(points[point], self.segments.start[segment], self.segments.end[segment])
        near = gap <= self.distance
        return point[near], segment[near], gap[near]


def near_pairs(points: np.ndarray, segments: Segments, distance: float) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Every (point, segment) pair closer than `distance` in plan, for one query: SegmentIndex.near_pairs."""
    return SegmentIndex(segments, distance).near_pairs(points)
