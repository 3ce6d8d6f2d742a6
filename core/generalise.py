"""Generalised breaklines: merged lines simplified within a tolerance, then smoothed along the chain.

A merged breakline across a steep wall follows every triangle edge in turn, a
zigzag of about the point spacing. Douglas–Peucker in plan drops the vertices
within the tolerance of the chord between the ones kept; one pass of a
[1, 2, 1] / 4 average then rounds the corners that remain, the ends fixed.
Every kept vertex is a TIN vertex, so its Z is on the surface; the averaged
ones take the same average of Z, the mean of surface points along the chain.
A vertex moves at most half the tolerance, so the result stays within 1.5
tolerances of the raw line.
All lines are simplified together, one whole-array round per level of the
Douglas–Peucker recursion.
"""

from typing import List

import numpy as np

# tolerance in median edge lengths: a zigzag across a wall stays within about one spacing of its axis
GENERALISE_TOLERANCE = 1.0


def _chord_distance(xy, index, start, end):
    """(q,) plan distance of the points xy[index] to the chords from xy[start] to xy[end]."""
    a, b, q = xy[start], xy[end], xy[index]
    chord = b - a
    length = np.linalg.norm(chord, axis=1)
    offset = q - a
    across = np.abs(chord[:, 0] * offset[:, 1] - chord[:, 1] * offset[:, 0])
    return np.where(length > 0, across / np.where(length > 0, length, 1.0), np.linalg.norm(offset, axis=1))


def douglas_peucker(xy: np.ndarray, line_starts: np.ndarray, tolerance: float) -> np.ndarray:
    """(p,) bool: the vertices Douglas–Peucker keeps, for lines stored one after another in xy (p, 2).

    line_starts: (l,) index of each line's first vertex, increasing. Each round
    splits every open interval at its farthest vertex if that is over the
    tolerance; intervals of two vertices are done.
    """
    p = len(xy)
    keep = np.zeros(p, dtype=bool)
    line_ends = np.r_[line_starts[1:], p] - 1
    keep[line_starts] = keep[line_ends] = True
    starts, ends = line_starts, line_ends
    while len(starts):
        open_ = ends - starts > 1
        starts, ends = starts[open_], ends[open_]
        if not len(starts):
            break
        inner = ends - starts - 1
        interval = np.repeat(np.arange(len(starts)), inner)
        index = starts[interval] + 1 + np.arange(inner.sum()) - np.repeat(np.cumsum(inner) - inner, inner)
        distance = _chord_distance(xy, index, starts[interval], ends[interval])
        order = np.lexsort((-distance, interval))
        first = order[np.r_[0, np.flatnonzero(np.diff(interval[order])) + 1]]
        split = distance[first] > tolerance
        middle = index[first[split]]
        keep[middle] = True
        starts, ends = np.r_[starts[split], middle], np.r_[middle, ends[split]]
    return keep


def smooth(points: np.ndarray, line_starts: np.ndarray, largest_move: float) -> np.ndarray:
    """One [1, 2, 1] / 4 pass over the inner vertices of lines stored one after another in points (p, 3).

    A vertex moves at most largest_move in plan (a real corner is rounded, not cut off).
    """
    inner = np.ones(len(points), dtype=bool)
    inner[line_starts] = False
    inner[np.r_[line_starts[1:], len(points)] - 1] = False
    i = np.flatnonzero(inner)
    move = (points[i - 1] - 2.0 * points[i] + points[i + 1]) / 4.0
    plan = np.linalg.norm(move[:, :2], axis=1)
    move *= np.minimum(1.0, largest_move / np.maximum(plan, 1e-300))[:, None]
    out = points.copy()
    out[i] += move
    return out


def generalise(lines: List[np.ndarray], tolerance: float) -> List[np.ndarray]:
    """Each (k, 3) line simplified in plan within tolerance, then smoothed; a list of (k', 3) arrays.

    A closed line (its last vertex repeats its first) stays closed: both ends are fixed.
    """
    if not lines:
        return []
    points = np.concatenate(lines)
    starts = np.cumsum([0] + [len(line) for line in lines[:-1]])
    keep = douglas_peucker(points[:, :2], starts, tolerance)
    kept_starts = np.cumsum(keep)[starts] - 1
    smoothed = smooth(points[keep], kept_starts, tolerance / 2.0)
    return np.split(smoothed, kept_starts[1:])
