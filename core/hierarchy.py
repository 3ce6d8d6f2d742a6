"""Edge hierarchy: how far up the decimation levels each detected edge survives."""

from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence

import numpy as np

from .errors import CancelCheck, Progress, check_canceled
from .i18n import Message
from .segments import Segments, near_pairs, piece_centres, pieces_of

# The paper's colours (level 2 yellow, 3 orange, 4 red, 5 burgundy), with finer levels light:
# stops of a ramp over t = (level - 1) / (levels - 1), so any number of levels reads the same way.
LEVEL_RAMP = ((0.0, "#fff2a8"), (0.25, "#ffd400"), (0.5, "#ff8c00"), (0.75, "#e31a1c"), (1.0, "#800026"))


def level_colour(level, levels):
    """Hex colour of a level (1 = finest) among `levels`, from LEVEL_RAMP."""
    t = 0.0 if levels <= 1 else (level - 1) / (levels - 1)
    stops = np.array([s for s, _ in LEVEL_RAMP])
    rgb = np.array([[int(c[i : i + 2], 16) for i in (1, 3, 5)] for _, c in LEVEL_RAMP], float)
    channel = [np.interp(t, stops, rgb[:, k]) for k in range(3)]
    return "#" + "".join(f"{round(v):02x}" for v in channel)


MAX_TOLERANCE_SPACINGS = 5.0  # the automatic tolerance's bound, in finest median edges


def default_tolerance(finest_median_edge, finest_faces, level_faces):
    """The match tolerance of a level: half the edge length expected there, at most
    MAX_TOLERANCE_SPACINGS finest median edges.

    A coarse edge stands for a strip of fine triangles about one coarse edge wide, so it lies up
    to half that from the fine edge. The expected length is the finest level's median edge length
    times the square root of the face ratio (a mesh of 1/k the faces has edges about sqrt(k) times
    longer); the level's own median would be misled by long triangles along the outline. The bound:
    a coarse edge on real structure runs within a few fine spacings of the fine edge (on the
    quarry and IGN samples 80-90 % of the coarse length at 35° lies within 3 m, about one spacing,
    of a level-1 edge; bench/bench_levels.py), while half the expected length reaches 36 m at level 5
    of the quarry's 65,000 faces, where random segments find a match over a fifth of the footprint.
    """
    expected = 0.5 * float(finest_median_edge) * float(np.sqrt(finest_faces / max(level_faces, 1)))
    return min(expected, MAX_TOLERANCE_SPACINGS * float(finest_median_edge))


# The persistence rule (README, "Edge hierarchy"): a finest-level edge persists to level k
# when at every level 2..k an edge of the same convexity, running within MATCH_ANGLE_DEG of
# its direction, lies within the level's tolerance of at least MATCH_SHARE of its length,
# measured at SAMPLES_PER_EDGE points along it.
MATCH_ANGLE_DEG = 20.0
MATCH_SHARE = 0.5
SAMPLES_PER_EDGE = 5
CHANCE_SEGMENTS = 20_000  # random segments of each baseline
CHANCE_SEED = 0


def matched_share(
    fine: Segments,
    coarse: Segments,
    tolerance: float,
    max_angle_deg: float = MATCH_ANGLE_DEG,
    samples: int = SAMPLES_PER_EDGE,
) -> np.ndarray:
    """(s,) share of each fine segment's sample points that lie within `tolerance` (XY) of a coarse
    segment of the same convexity whose direction differs by at most max_angle_deg."""
    if len(fine) == 0 or len(coarse) == 0:
        return np.zeros(len(fine))
    points, owner = piece_centres(fine, np.full(len(fine), samples))
    point, segment, _ = near_pairs(points, coarse, tolerance)
    mine = owner[point]
    ok = fine.convexity[mine] == coarse.convexity[segment]
    cos_limit = np.cos(np.radians(max_angle_deg))
    ok &= np.abs((fine.directions()[mine] * coarse.directions()[segment]).sum(axis=1)) >= cos_limit
    matched = np.zeros(len(points), dtype=bool)
    matched[point[ok]] = True
    return np.bincount(owner, weights=matched, minlength=len(fine)) / samples


def persistence(
    finest: Segments,
    coarser: Sequence[Segments],
    tolerances: Sequence[float],
    max_angle_deg: float = MATCH_ANGLE_DEG,
    min_share: float = MATCH_SHARE,
    first: int = 1,
) -> np.ndarray:
    """The last level up to which each finest-level edge has a match at every level in turn.

    finest: Segments of the finest level's selected edges, the level numbered `first` (edgehierarchy
    measures from level 1, the first decimation level; tiledworkflow from the TIN, level 0);
    coarser: Segments per coarser level; tolerances: per coarser level, the XY match distance.
    Returns (s,) ints: `first` for edges without a match at the next level, up to first + len(coarser)
    (see matched_share for what a match is).
    """
    level = np.full(len(finest), first, dtype=np.int64)
    alive = np.arange(len(finest))
    for number, (coarse, tolerance) in enumerate(zip(coarser, tolerances), start=first + 1):
        share = matched_share(finest.subset(alive), coarse, tolerance, max_angle_deg)
        alive = alive[share >= min_share]
        level[alive] = number
    return level


def length_near(segments: Segments, reference: Segments, distance: float) -> float:
    """The share of the segments' plan length that lies within `distance` of a reference segment (any
    direction and convexity), measured at the centres of pieces at most distance / 4 long; 1 without length.
    It tells whether a coarse level's edges lie on a fine level's structure, and how stable a level is."""
    lengths = segments.lengths()
    if lengths.sum() == 0:
        return 1.0
    pieces = pieces_of(segments, distance / 4.0)
    points, owner = piece_centres(segments, pieces)
    near = np.zeros(len(points), dtype=bool)
    near[near_pairs(points, reference, distance)[0]] = True
    return float((lengths[owner] / pieces[owner])[near].sum() / lengths.sum())


def random_points_in(vertices: np.ndarray, faces: np.ndarray, count: int, rng: np.random.Generator) -> np.ndarray:
    """(count, 2) points uniform in the plan area of the triangles (a face drawn by its XY area);
    a TIN without plan area (only vertical faces) draws its faces alike, onto their plan lines."""
    a, b, c = (vertices[faces[:, i], :2] for i in range(3))
    area = np.abs((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))
    total = area.sum()
    face = rng.choice(len(faces), size=count, p=area / total if total > 0 else None)
    u, v = rng.random(count), rng.random(count)
    flip = u + v > 1
    u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
    return a[face] + u[:, None] * (b[face] - a[face]) + v[:, None] * (c[face] - a[face])


def chance_segments(
    finest: Segments,
    vertices: np.ndarray,
    faces: np.ndarray,
    count: int = CHANCE_SEGMENTS,
    seed: int = CHANCE_SEED,
) -> Segments:
    """Random segments with the finest edges' lengths, directions and convexities (drawn with
    replacement), centred at points uniform inside the TIN's footprint (vertices (n, 3), faces (m, 3))."""
    rng = np.random.default_rng(seed)
    if len(finest) == 0:
        return finest
    pick = rng.integers(0, len(finest), count)
    half = 0.5 * (finest.end - finest.start)[pick]
    centre = random_points_in(vertices, faces, count, rng)
    return Segments(centre - half, centre + half, finest.convexity[pick])


def tin_edge_segments(
    finest: Segments, candidates: Segments, count: int = CHANCE_SEGMENTS, seed: int = CHANCE_SEED
) -> Segments:
    """Edges of the finest level's TIN drawn at random (with replacement), each with the convexity of a
    detected edge drawn at random: edges that lie where the TIN's edges lie, on structure or not.
    candidates: the finest level's interior edges."""
    rng = np.random.default_rng(seed)
    if len(finest) == 0 or len(candidates) == 0:
        return finest.subset(np.zeros(0, dtype=np.int64))
    pick = rng.integers(0, len(candidates), count)
    return Segments(candidates.start[pick], candidates.end[pick], finest.convexity[rng.integers(0, len(finest), count)])


def sampled(segments: Segments, count: int = CHANCE_SEGMENTS, seed: int = CHANCE_SEED) -> Segments:
    """At most `count` of the segments, drawn without replacement (all of them when they are fewer)."""
    if len(segments) <= count:
        return segments
    return segments.subset(np.sort(np.random.default_rng(seed).choice(len(segments), count, replace=False)))


def persisting_share(levels: np.ndarray, count: int) -> np.ndarray:
    """(count,) share of edges with a persistence of at least 1..count (levels (s,) from persistence)."""
    if len(levels) == 0:
        return np.zeros(count)
    return np.array([(levels >= k).mean() for k in range(1, count + 1)])


# The baselines persistence is measured against, weakest first: what the same rule gives to segments
# that are not detected edges. uniform chance (chance_segments), random level-1 TIN edges
# (tin_edge_segments), level-1 edges bent between half the threshold and the threshold.
BASELINES = ("chance", "tin_edges", "bent")


@dataclass(frozen=True)
class Persistence:
    """Persistence of the finest level's edges and of each baseline, level by level (1 = finest)."""

    levels: np.ndarray  # (s,) int, per finest-level edge
    detected: np.ndarray  # (n,) share of the finest edges that persist to at least level 1..n
    baselines: Dict[str, np.ndarray]  # BASELINES' name: (n,) the same share for that baseline's segments
    drawn: Dict[str, int]  # BASELINES' name: how many segments it has

    @property
    def chance(self) -> np.ndarray:
        return self.baselines["chance"]

    def ratio(self, name: str) -> np.ndarray:
        """(n,) detected ÷ the baseline's share; a baseline of which none persists counts as one
        segment persisting, so the ratio is a lower bound there (0 for a baseline without segments)."""
        drawn = self.drawn[name]
        if drawn == 0:
            return np.zeros(len(self.detected))
        return self.detected / np.maximum(self.baselines[name], 1.0 / drawn)

    def lines(self) -> List[Message]:
        ratios = [self.ratio(name) for name in BASELINES]
        return [
            Message(
                "level {}: {:.1f} % of detected edges persist, {:.2f} % expected by chance; detected ÷ uniform "
                "chance {:.1f}, ÷ random level-1 TIN edges {:.1f}, ÷ level-1 edges bent between half the "
                "threshold and the threshold {:.1f}",
                k,
                100 * self.detected[k - 1],
                100 * self.chance[k - 1],
                *(r[k - 1] for r in ratios),
            )
            for k in range(2, len(self.detected) + 1)
        ]


def edge_persistence(
    levels: Sequence[Segments],
    tolerances: Sequence[float],
    baselines: Dict[str, Segments],
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
) -> Persistence:
    """Persistence of levels[0]'s edges through levels[1:] (Segments each, tolerances (n,) per level,
    the first unused), and of each baseline's segments (BASELINES' names: Segments) by the same rule."""
    report = progress or (lambda fraction: None)
    found = persistence(levels[0], levels[1:], tolerances[1:])
    shares = {}
    for done, name in enumerate(BASELINES, 1):
        report(done / (len(BASELINES) + 1))
        check_canceled(is_canceled)
        shares[name] = persisting_share(persistence(baselines[name], levels[1:], tolerances[1:]), len(levels))
    return Persistence(
        found,
        persisting_share(found, len(levels)),
        shares,
        {name: len(baselines[name]) for name in BASELINES},
    )
