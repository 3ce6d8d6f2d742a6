"""Synthetic terrains with known breaklines, sampled as airborne LiDAR, for measuring edge detection.

A scene is a gently sloping plane with features whose height is a piecewise-
linear profile of the distance to a centre line or circle: every knot where the
profile's slope changes is a breakline (a crest or a toe), at that offset.
Vineyard terraces, quarry benches, a road embankment, a road cut and a stream
cut; their ground points come at a chosen density on a jittered scan pattern,
with height noise, gaps (no ground under vegetation) and at national-grid
coordinates.
"""

from dataclasses import dataclass

import numpy as np

from tin_edge_detection.core.segments import Segments

NATIONAL_GRID = (652_000.0, 6_862_000.0)  # where the scenes are placed (Lambert-93 easting, northing)
CIRCLE_VERTICES = 720


@dataclass(frozen=True)
class Feature:
    """A height profile (knots: ((offset, dz), ...), offset increasing) of the signed distance to a line
    through `centre` along `direction`, or, with radius_from_centre, of the distance to `centre`."""

    centre: tuple
    knots: tuple
    direction: tuple = (0.0, 1.0)
    radius_from_centre: bool = False

    def offset(self, xy):
        d = np.asarray(xy, float) - self.centre
        if self.radius_from_centre:
            return np.hypot(d[:, 0], d[:, 1])
        u = np.asarray(self.direction, float) / np.hypot(*self.direction)
        return d[:, 0] * u[1] - d[:, 1] * u[0]  # positive to the right of the direction

    def height(self, xy):
        offsets, heights = np.array(self.knots, float).T
        return np.interp(self.offset(xy), offsets, heights)

    def lines(self, size):
        """(k, 2) polylines of the breaklines (the knots where the slope changes; the profile is flat
        beyond its ends), clipped to [0, size]."""
        offsets, heights = np.array(self.knots, float).T
        slopes = np.r_[0.0, np.diff(heights) / np.diff(offsets), 0.0]
        kinks = offsets[np.abs(np.diff(slopes)) > 1e-9]
        if self.radius_from_centre:
            angle = np.linspace(0.0, 2 * np.pi, CIRCLE_VERTICES + 1)
            return [
                np.column_stack([self.centre[0] + r * np.cos(angle), self.centre[1] + r * np.sin(angle)]) for r in kinks
            ]
        u = np.asarray(self.direction, float) / np.hypot(*self.direction)
        normal = np.array([u[1], -u[0]])
        return [_clip(np.asarray(self.centre) + k * normal, u, size) for k in kinks]


def _clip(point, direction, size):
    """The part of the line point + t·direction inside [0, size] (2 points), or an empty array."""
    low, high = -np.inf, np.inf
    for axis in range(2):
        if direction[axis] == 0:
            if not 0 <= point[axis] <= size[axis]:
                return np.zeros((0, 2))
            continue
        ends = sorted(((0 - point[axis]) / direction[axis], (size[axis] - point[axis]) / direction[axis]))
        low, high = max(low, ends[0]), min(high, ends[1])
    return point + np.array([[low], [high]]) * direction if low < high else np.zeros((0, 2))


@dataclass(frozen=True)
class Scene:
    name: str
    size: tuple  # (width, height) m
    slope: tuple  # (dz/dx, dz/dy) of the plane
    features: tuple

    def height(self, xy):
        z = 100.0 + xy[:, 0] * self.slope[0] + xy[:, 1] * self.slope[1]
        return z + sum(feature.height(xy) for feature in self.features)

    def breaklines(self):
        """Segments (convexity 0) of every breakline, in the scene's local frame."""
        lines = [line for feature in self.features for line in feature.lines(self.size) if len(line) > 1]
        start = np.concatenate([line[:-1] for line in lines])
        end = np.concatenate([line[1:] for line in lines])
        return Segments(start, end, np.zeros(len(start), dtype=np.int64))


def _terraces():
    knots, x, z = [(-1.0, 0.0)], 25.0, 0.0
    for _ in range(5):  # risers of 1.5 m over 1.5 m, 25 m apart
        knots += [(x, z), (x + 1.5, z + 1.5)]
        x, z = x + 25.0, z + 1.5
    return Feature(centre=(0.0, 0.0), knots=tuple(knots + [(1000.0, z)]))


def _benches():
    knots = [(0.0, -18.0)]
    for radius, depth in ((30.0, -12.0), (45.0, -6.0), (60.0, 0.0)):  # 6 m walls over 3 m
        knots += [(radius - 3.0, depth - 6.0), (radius, depth)]
    return Feature(centre=(75.0, 75.0), knots=tuple(knots[1:] + [(1000.0, 0.0)]), radius_from_centre=True)


SCENES = (
    Scene("vineyard terraces", (150.0, 120.0), (0.0, 0.01), (_terraces(),)),
    Scene("quarry benches", (150.0, 150.0), (0.005, 0.0), (_benches(),)),
    Scene(
        "road embankment",
        (150.0, 120.0),
        (0.0, 0.03),
        (Feature((0.0, 60.0), ((-9.0, 0.0), (-5.0, 2.5), (5.0, 2.5), (9.0, 0.0)), direction=(1.0, 0.1)),),
    ),
    Scene(
        "road cut",
        (150.0, 120.0),
        (0.0, 0.15),
        (Feature((0.0, 60.0), ((-8.0, 0.0), (-5.0, -3.0), (5.0, -3.0), (8.0, 0.0)), direction=(1.0, 0.0)),),
    ),
    Scene(
        "stream cut",
        (150.0, 150.0),
        (0.02, 0.01),
        (Feature((75.0, 75.0), ((-4.5, 0.0), (-2.0, -2.0), (2.0, -2.0), (4.5, 0.0)), direction=(1.0, 0.6)),),
    ),
)


@dataclass(frozen=True)
class Survey:
    density: float  # ground points per m²
    noise: float  # height noise σ, m
    gaps: int  # discs without ground points (vegetation), 4–8 m across
    seed: int = 0

    @property
    def spacing(self):
        """The mean point spacing, 1 / sqrt(density)."""
        return 1.0 / np.sqrt(self.density)


JITTER = 0.3  # of the spacing: how far a point strays from its place on a regular scan pattern


def sample(scene, survey):
    """(points (n, 3), reference Segments) at national-grid coordinates: ground points on a regular
    pattern at the survey's density, each moved by up to JITTER spacings (as scan lines and
    footprints scatter; uniform random points would make slivers no scanner makes)."""
    rng = np.random.default_rng(survey.seed)
    width, height = scene.size
    step = survey.spacing
    xx, yy = np.meshgrid(np.arange(step / 2, width, step), np.arange(step / 2, height, step))
    xy = np.column_stack([xx.ravel(), yy.ravel()]) + rng.uniform(-JITTER, JITTER, (xx.size, 2)) * step
    centres = rng.random((survey.gaps, 2)) * (width, height)
    radius = rng.uniform(2.0, 4.0, survey.gaps)
    for centre, r in zip(centres, radius):
        xy = xy[np.hypot(*(xy - centre).T) > r]
    z = scene.height(xy) + rng.normal(0.0, survey.noise, len(xy))
    reference = scene.breaklines()
    shift = np.array(NATIONAL_GRID)
    points = np.column_stack([xy + shift, z])
    return points, Segments(reference.start + shift, reference.end + shift, reference.convexity)
