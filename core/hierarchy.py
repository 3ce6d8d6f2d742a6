"""Edge hierarchy: how far up the decimation levels each detected edge survives."""
import numpy as np

# The paper's colours (level 2 yellow, 3 orange, 4 red, 5 burgundy), with finer levels light:
# stops of a ramp over t = (level - 1) / (levels - 1), so any number of levels reads the same way.
LEVEL_RAMP = ((0.0, "#fff2a8"), (0.25, "#ffd400"), (0.5, "#ff8c00"), (0.75, "#e31a1c"), (1.0, "#800026"))


def level_colour(level, levels):
    """Hex colour of a level (1 = finest) among `levels`, from LEVEL_RAMP."""
    t = 0.0 if levels <= 1 else (level - 1) / (levels - 1)
    stops = np.array([s for s, _ in LEVEL_RAMP])
    rgb = np.array([[int(c[i : i + 2], 16) for i in (1, 3, 5)] for _, c in LEVEL_RAMP], float)
    channel = [np.interp(t, stops, rgb[:, k]) for k in range(3)]
    return "#" + "".join(f"{int(round(v)):02x}" for v in channel)


def default_tolerance(finest_median_edge, finest_faces, level_faces):
    """Half the edge length expected at a level: a coarse edge stands for a strip of fine
    triangles about one coarse edge wide, so it lies up to half that from the fine edge.

    The expected length is the finest level's median edge length times the square root
    of the face ratio (a mesh of 1/k the faces has edges about sqrt(k) times longer); the
    level's own median would be misled by the long fan triangles that a preserved
    boundary leaves on small coarse levels.
    """
    return 0.5 * float(finest_median_edge) * float(np.sqrt(finest_faces / max(level_faces, 1)))


def _point_segment_distance(points, start, end):
    """XY distance from points to segments (row by row)."""
    d = end - start
    length2 = (d**2).sum(axis=1)
    t = np.clip(((points - start) * d).sum(axis=1) / np.where(length2 > 0, length2, 1.0), 0.0, 1.0)
    return np.linalg.norm(points - (start + t[:, None] * d), axis=1)


def near_any_segment(points, start, end, tolerance):
    """True where a point lies within `tolerance` (XY) of one of the segments start->end.

    The segments are sampled every tolerance/2; a k-d tree finds each point's
    nearest samples, and the exact point-to-segment distance decides.
    """
    from scipy.spatial import cKDTree

    if len(points) == 0 or len(start) == 0:
        return np.zeros(len(points), dtype=bool)
    step = tolerance / 2.0
    lengths = np.linalg.norm(end - start, axis=1)
    pieces = np.maximum(np.ceil(lengths / step).astype(np.int64), 1)
    owner = np.repeat(np.arange(len(start)), pieces + 1)
    offset = np.arange(len(owner)) - np.repeat(np.cumsum(pieces + 1) - (pieces + 1), pieces + 1)
    t = offset / np.repeat(pieces, pieces + 1)
    samples = start[owner] + t[:, None] * (end - start)[owner]
    tree = cKDTree(samples)
    # any segment within the tolerance has a sample within tolerance + step/2
    k = min(8, len(samples))
    distance, index = tree.query(points, k=k, distance_upper_bound=tolerance + step / 2.0)
    distance, index = distance.reshape(len(points), k), index.reshape(len(points), k)
    hit = np.zeros(len(points), dtype=bool)
    for column in range(k):
        candidate = np.isfinite(distance[:, column]) & ~hit
        if not candidate.any():
            break
        seg = owner[index[candidate, column]]
        exact = _point_segment_distance(points[candidate], start[seg], end[seg])
        hit[np.flatnonzero(candidate)[exact <= tolerance]] = True
    return hit


def persistence(finest, coarser, tolerances):
    """The coarsest level at which each finest-level edge still has a match.

    finest: (midpoints (k, 2), convexity (k,)) of the finest level's selected edges.
    coarser: per coarser level, (start (s, 2), end (s, 2), convexity (s,)) of its selected edges.
    tolerances: per coarser level, the XY match distance.
    Returns (k,) ints: 1 for edges found only at the finest level, up to len(coarser) + 1.
    """
    midpoints, convexity = finest
    level = np.ones(len(midpoints), dtype=np.int64)
    for number, ((start, end, kind), tolerance) in enumerate(zip(coarser, tolerances), start=2):
        for sign in np.unique(convexity):
            mine = convexity == sign
            theirs = kind == sign
            found = near_any_segment(midpoints[mine], start[theirs], end[theirs], tolerance)
            level[np.flatnonzero(mine)[found]] = number
    return level
