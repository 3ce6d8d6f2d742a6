"""The edge hierarchy's workflow once the levels are made: every level measured, then the persistence of
level 1's edges against its baselines, as one result.

tinedges:edgehierarchy and bench/bench_levels.py call it the same way. What comes before it: the TIN
is cleaned (core/cleaning.read_clean_mesh; on the point-cloud route the triangulation's hull peel,
core/hull.py) and decimated into levels 1…n (core/decimate.py, core/patch_decimate.py). Levels are
numbered as in the paper's Tab. 3: the TIN is level 0, each decimation step makes the next level.
"""

from dataclasses import dataclass
from typing import Callable, Dict, Iterable, List, Optional, Tuple

import numpy as np

from .dihedral import EdgeTable, dihedral_angles
from .errors import CancelCheck, Progress, check_canceled
from .hierarchy import (
    CHANCE_SEED,
    Persistence,
    chance_segments,
    default_tolerance,
    edge_persistence,
    sampled,
    tin_edge_segments,
)
from .histogram import DEFAULT_METHOD, LevelAnalysis, analyse_angles
from .hysteresis import low_threshold, select_hysteresis
from .i18n import Message, Text
from .segments import Segments


@dataclass(frozen=True)
class HierarchySettings:
    """How each level's edges are selected and matched."""

    threshold: Optional[float] = 35.0  # degrees at every level; None: each level's suggestion by `method`
    method: str = DEFAULT_METHOD
    convexity: str = "all"  # dihedral.CONVEXITIES
    low: float = 0.0  # hysteresis: the low threshold (with suggestions, any value > 0: half the suggestion); 0 off
    tolerance: float = 0.0  # plan match distance at every level; 0: hierarchy.default_tolerance per level
    seed: int = CHANCE_SEED  # of the baselines' random draws


@dataclass
class LevelEdges:
    """One level's selected edges and figures (start, end (s, 3) world coordinates; angle, convexity (s,))."""

    number: int
    analysis: LevelAnalysis
    vertices: int
    folded: int
    start: np.ndarray
    end: np.ndarray
    angle: np.ndarray
    convexity: np.ndarray
    median_length: float
    tolerance: float = 0.0

    @property
    def faces(self) -> int:
        return self.analysis.faces

    def segments(self) -> Segments:
        return Segments(self.start[:, :2], self.end[:, :2], self.convexity)


@dataclass
class Hierarchy:
    """Levels 1…n measured, and level 1's edges' persistence through them (Persistence.levels per level-1 edge)."""

    levels: List[LevelEdges]
    persistence: Persistence

    def persistent(self) -> int:
        """How many level-1 edges persist to the coarsest level."""
        return int((self.persistence.levels == len(self.levels)).sum())

    def lines(self) -> List[Message]:
        """The log: each level's tolerance and persistence against the baselines, then the count that persists."""
        tolerances = [
            Message("level {}: match tolerance {:.2f} (map units)", level.number, level.tolerance)
            for level in self.levels[1:]
        ]
        persistent = Message(
            "{:,} of {:,} level-1 edges persist to level {}",
            self.persistent(),
            len(self.levels[0].angle),
            len(self.levels),
        )
        return tolerances + self.persistence.lines() + [persistent]


def level_label(number: int) -> Text:
    """A level's name in the histogram report."""
    return Message("Level {}", number)


def measure_level(
    number: int,
    vertices: np.ndarray,
    faces: np.ndarray,
    settings: HierarchySettings,
    is_canceled: Optional[CancelCheck] = None,
    label: Callable[[int], Text] = level_label,
) -> Tuple[LevelEdges, EdgeTable, np.ndarray]:
    """(the level's selected edges, its EdgeTable, the selection mask (k,)) of one level's mesh."""
    table = dihedral_angles(vertices, faces, is_canceled=is_canceled)
    analysis = analyse_angles(
        label(number), len(faces), table.angle_deg, 1.0, settings.threshold, method=settings.method
    )
    if settings.low > 0:
        low = settings.low if settings.threshold is not None else low_threshold(analysis.threshold)
        selected = select_hysteresis(table, analysis.threshold, low, settings.convexity)
    else:
        selected = table.select(analysis.threshold, settings.convexity)
    ev = table.edge_vertices[selected]
    level = LevelEdges(
        number=number,
        analysis=analysis,
        vertices=len(vertices),
        folded=table.folded_faces,
        start=vertices[ev[:, 0]],
        end=vertices[ev[:, 1]],
        angle=table.angle_deg[selected],
        convexity=table.convexity[selected],
        median_length=float(np.median(table.edge_lengths())),
    )
    return level, table, selected


def level_one_baselines(
    level: LevelEdges,
    table: EdgeTable,
    selected: np.ndarray,
    vertices: np.ndarray,
    faces: np.ndarray,
    settings: HierarchySettings,
) -> Dict[str, Segments]:
    """The baselines' segments (hierarchy.BASELINES), all drawn on level 1: uniform chance inside its
    footprint, random edges of its TIN, and its edges of the chosen type bent between half the threshold
    and the threshold (not selected)."""
    finest = level.segments()
    ev = table.edge_vertices
    xy = table.vertices[:, :2]
    bent = table.select(0.5 * level.analysis.threshold, settings.convexity) & ~selected
    return {
        "chance": chance_segments(finest, vertices, faces, seed=settings.seed),
        "tin_edges": tin_edge_segments(
            finest, Segments(xy[ev[:, 0]], xy[ev[:, 1]], table.convexity), seed=settings.seed
        ),
        "bent": sampled(Segments(xy[ev[bent, 0]], xy[ev[bent, 1]], table.convexity[bent]), seed=settings.seed),
    }


def edge_hierarchy(
    meshes: Iterable[Tuple[np.ndarray, np.ndarray]],
    count: int,
    settings: HierarchySettings = HierarchySettings(),
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
    on_level: Optional[Callable[[LevelEdges], None]] = None,
    label: Callable[[int], Text] = level_label,
) -> Hierarchy:
    """Levels 1…count from `meshes` (an iterable of (vertices (n, 3), faces (m, 3)), level 1 first, taken one
    at a time so that only one level's mesh is held), each level's tolerance, and level 1's persistence with
    its baselines. on_level(level) comes as each level is measured. Progress: 0.8 over the levels, the rest
    for the persistence."""
    report = progress or (lambda fraction: None)
    levels, baselines = [], {}
    for number, (vertices, faces) in enumerate(meshes, 1):
        check_canceled(is_canceled)
        level, table, selected = measure_level(number, vertices, faces, settings, is_canceled, label)
        if number == 1:
            baselines = level_one_baselines(level, table, selected, vertices, faces, settings)
        del table, selected
        levels.append(level)
        if on_level is not None:
            on_level(level)
        report(0.8 * number / count)
    finest = levels[0]
    for level in levels:
        level.tolerance = settings.tolerance or default_tolerance(finest.median_length, finest.faces, level.faces)
    found = edge_persistence(
        [level.segments() for level in levels],
        [level.tolerance for level in levels],
        baselines,
        lambda fraction: report(0.8 + 0.2 * fraction),
        is_canceled,
    )
    return Hierarchy(levels, found)
