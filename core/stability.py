"""The stability check of coarse levels: the levels after level 1 decimated again from it with its z
shaken by a centimetre, and each level's edges kept where most of those runs draw them too.

QECD collapses edges in the greedy order of their quadric costs. On near-flat ground those costs are of the
order of the data's noise, so a centimetre in z reorders them. After the tens of thousands of collapses from
level 1 to a level of a hundred faces, half of that level's vertices lie elsewhere, and a quarter of its
edges' length with them (bench/RESULTS.md, bench_levels). An edge that only one order of collapses draws
is not structure of that level. As in stability selection (Meinshausen and Bühlmann, 2010), a coarse
level keeps the edges that at least half of the shaken runs draw too, by the persistence rule's match
(hierarchy.matched_share: the same convexity, a direction within 20°, half the length within the
level's tolerance). Level 1 is not checked: its edges are detection's on its mesh. On a large TIN the runs
start from the first level of at most SHAKEN_FACES faces (shaken_level), and check the levels after it.
"""

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from .hierarchy import MATCH_SHARE, matched_share
from .segments import Segments

DEFAULT_RUNS = 8  # with 4, level 5 of the IGN tile and the PDAL mountain fell to 78 and 77 % (bench_levels)
DEFAULT_NOISE = 0.01  # ± map units in z: the jitter the check is held to (issue #21), well inside ALS noise
KEEP_SHARE = 0.5  # of the runs that must draw an edge
SHAKEN_FACES = 100_000  # the runs start from the finest level of at most this many faces (shaken_level)


@dataclass(frozen=True)
class StabilityCheck:
    """How the coarse levels' edges are checked: `runs` decimations of the levels after the shaken one
    (shaken_level) from it with z shaken uniformly by ±`noise` (0 runs: no check), each run's shaking drawn
    from `seed` + its number."""

    runs: int = DEFAULT_RUNS
    noise: float = DEFAULT_NOISE
    seed: int = 0

    @property
    def on(self) -> bool:
        return self.runs > 0 and self.noise > 0

    def shaken(self, vertices: np.ndarray, run: int) -> np.ndarray:
        """(n, 3) the vertices with z moved uniformly within ±noise, the same for the same run."""
        shake = np.random.default_rng(self.seed + run).uniform(-self.noise, self.noise, len(vertices))
        moved = np.array(vertices, dtype=np.float64)
        moved[:, 2] += shake
        return moved


def shaken_level(face_counts: Sequence[int]) -> int:
    """The number (from 1) of the level the runs start from, among levels 1…n of face_counts (n,): the
    finest of at most SHAKEN_FACES faces; n where none or only the last is that small, and no level follows
    it to check. A greedy order goes astray where a level keeps a few hundred faces: levels of 1,600 faces
    keep 91-97 % of their edges' length under jitter unchecked (the dense IGN field, bench/RESULTS.md),
    levels of a hundred 42-86 %. So a small TIN is checked from level 1, and a large one from the level
    where its levels get that small: on the paper's sequence from level 3 (40,000 faces), where eight runs
    cost seconds beside the minutes of its decimation (from level 1, at 1M faces, they would add a minute)."""
    small = [number for number, faces in enumerate(face_counts, 1) if faces <= SHAKEN_FACES]
    return small[0] if small else len(face_counts)


def run_share(edges: Segments, runs: Sequence[Segments], tolerance: float) -> np.ndarray:
    """(s,) the share of the runs whose edges (Segments each) match each of `edges` at `tolerance`."""
    if not runs:
        return np.ones(len(edges))
    matched = [matched_share(edges, run, tolerance) >= MATCH_SHARE for run in runs]
    return np.mean(matched, axis=0) if len(edges) else np.zeros(0)


def stable(edges: Segments, runs: Sequence[Segments], tolerance: float) -> np.ndarray:
    """(k,) the indices of the edges that at least KEEP_SHARE of the runs draw too."""
    return np.flatnonzero(run_share(edges, runs, tolerance) >= KEEP_SHARE)
