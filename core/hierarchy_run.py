"""The edge hierarchy's workflow as one result: the TIN decimated into levels, every level measured, then the
persistence of the first measured level's edges against its baselines.

Every route runs it: tinedges:edgehierarchy (and the shipped model through it) measures levels 1…n of the
TIN cleaned and peeled as every route reads a mesh (core/tin_cleaning.py), each level's records cleaned
(not peeled again), with the decimation of core/level_decimation.py; a region's tile (core/region/job.py,
tinedges:tiledworkflow) measures its TIN too, from level 0, decimating in its own worker process.
bench/bench_levels.py measures levels it made with edge_hierarchy, the same function's second half.
Levels are numbered as in the paper's Tab. 3: the TIN is level 0, each decimation step makes the next level.
"""

from dataclasses import dataclass, field, replace
from typing import Callable, Dict, Iterable, List, Optional, Sequence, Tuple

import numpy as np

from .cleaning import clean_mesh
from .dihedral import EdgeTable, dihedral_angles
from .errors import CancelCheck, MeshError, Progress, check_canceled, scaled_progress
from .hierarchy import (
    BASELINES,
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
from .outline import outline
from .resources import BYTES_PER_FACE_DETECT, check_memory
from .segments import Segments
from .stability import StabilityCheck, shaken_level, stable

Mesh = Tuple[np.ndarray, np.ndarray]  # vertices (n, 3), faces (m, 3)
# (vertices, faces, progress, is_canceled) -> levels 1…n, each decimated from the one before
Decimate = Callable[[np.ndarray, np.ndarray, Optional[Progress], Optional[CancelCheck]], List[Mesh]]
# (the number k of a level, its vertices, its faces, the TIN's outline, progress, is_canceled) -> levels k+1…n,
# each decimated from the one before it, the outline held
Redecimate = Callable[[int, np.ndarray, np.ndarray, Segments, Optional[Progress], Optional[CancelCheck]], List[Mesh]]
DECIMATION_SHARE = 0.5  # of the workflow's progress
STABILITY_SHARE = 0.3  # of the decimation's progress, for the stability check's runs


@dataclass(frozen=True)
class HierarchySettings:
    """How each level's edges are selected and matched."""

    threshold: Optional[float] = 35.0  # degrees at every level; None: each level's suggestion by `method`
    method: str = DEFAULT_METHOD
    convexity: str = "all"  # dihedral.CONVEXITIES
    low: float = 0.0  # hysteresis: the low threshold (with suggestions, any value > 0: half the suggestion); 0 off
    tolerance: float = 0.0  # plan match distance at every level; 0: hierarchy.default_tolerance per level
    seed: int = CHANCE_SEED  # of the baselines' random draws
    stability: StabilityCheck = StabilityCheck()  # noqa: RUF009 (frozen); the coarse levels kept stable


@dataclass
class LevelEdges:
    """One level's selected edges and figures (start, end (s, 3) world coordinates; angle, convexity, and the
    faces on either side, face_a, face_b (s,)); its angle analysis where the summary is made."""

    number: int
    faces: int
    vertices: int
    interior_edges: int
    threshold: float
    folded: int
    start: np.ndarray
    end: np.ndarray
    angle: np.ndarray
    convexity: np.ndarray
    face_a: np.ndarray
    face_b: np.ndarray
    median_length: float
    analysis: Optional[LevelAnalysis] = None
    tolerance: float = 0.0
    unstable: int = 0  # selected edges left out by the stability check (core/stability.py)

    def segments(self) -> Segments:
        return Segments(self.start[:, :2], self.end[:, :2], self.convexity)

    def kept(self, index: np.ndarray) -> "LevelEdges":
        """The level with only the selected edges at `index` (k,), the others counted as unstable."""
        arrays = ("start", "end", "angle", "convexity", "face_a", "face_b")
        return replace(
            self, **{name: getattr(self, name)[index] for name in arrays}, unstable=len(self.angle) - len(index)
        )


@dataclass
class StabilityRuns:
    """The stability check's runs: per run, the levels first…n decimated again (Mesh each)."""

    first: int = 2
    levels: List[List[Mesh]] = field(default_factory=list)

    def of(self, number: int) -> List[Mesh]:
        """Every run's level `number`; none before `first`."""
        return [run[number - self.first] for run in self.levels] if number >= self.first else []


@dataclass
class Hierarchy:
    """The levels measured (the first numbered 1, or 0 where the TIN is measured too), the first level's edges'
    persistence through them (Persistence.levels per edge, in the levels' numbers) and the decimated levels
    1…n as made, which the level files hold (empty where they were made elsewhere)."""

    levels: List[LevelEdges]
    persistence: Persistence
    meshes: List[Mesh] = field(default_factory=list)

    def persistent(self) -> int:
        """How many edges of the first level persist to the coarsest level."""
        return int((self.persistence.levels == self.levels[-1].number).sum())

    def lines(self) -> List[Message]:
        """The log: each level's tolerance and persistence against the baselines, then the count that persists."""
        tolerances = [
            Message("level {}: match tolerance {:.2f} (map units)", level.number, level.tolerance)
            for level in self.levels[1:]
        ]
        tolerances += [
            Message(
                "level {}: {:,} of {:,} selected edges left out as unstable: fewer than half of the stability "
                "check's runs (z shaken a little) draw them",
                level.number,
                level.unstable,
                level.unstable + len(level.angle),
            )
            for level in self.levels
            if level.unstable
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
    summary: bool = True,
    threshold: Optional[float] = None,
) -> Tuple[LevelEdges, EdgeTable, np.ndarray]:
    """(the level's selected edges, its EdgeTable, the selection mask (k,)) of one level's mesh; its angle
    analysis (histogram, suggestions) with the summary, or where the threshold is each level's suggestion.
    threshold: the one to take instead of the settings' (a checked level's runs take the level's own)."""
    table = dihedral_angles(vertices, faces, is_canceled=is_canceled)
    if table.interior_edges == 0:
        raise MeshError(
            Message(
                "Level {} is too coarse: no two of its faces share an edge, so it has no angles to measure. "
                "The level sequence goes too far for this TIN: end it earlier, or give larger steps; a level "
                "should keep at least a few hundred faces.",
                number,
            )
        )
    analysis = None
    if summary or (settings.threshold is None and threshold is None):
        analysis = analyse_angles(
            label(number), len(faces), table.angle_deg, 1.0, settings.threshold, method=settings.method
        )
    if threshold is None:
        threshold = analysis.threshold if analysis is not None else float(settings.threshold)
    if settings.low > 0:
        low = settings.low if settings.threshold is not None else low_threshold(threshold)
        selected = select_hysteresis(table, threshold, low, settings.convexity)
    else:
        selected = table.select(threshold, settings.convexity)
    ev = table.edge_vertices[selected]
    level = LevelEdges(
        number=number,
        faces=len(faces),
        vertices=len(vertices),
        interior_edges=table.interior_edges,
        threshold=threshold,
        folded=table.folded_faces,
        start=vertices[ev[:, 0]],
        end=vertices[ev[:, 1]],
        angle=table.angle_deg[selected],
        convexity=table.convexity[selected],
        face_a=table.face_a[selected].astype(np.int64),
        face_b=table.face_b[selected].astype(np.int64),
        median_length=float(np.median(table.edge_lengths())),
        analysis=analysis,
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
    bent = table.select(0.5 * level.threshold, settings.convexity) & ~selected
    return {
        "chance": chance_segments(finest, vertices, faces, seed=settings.seed),
        "tin_edges": tin_edge_segments(
            finest, Segments(xy[ev[:, 0]], xy[ev[:, 1]], table.convexity), seed=settings.seed
        ),
        "bent": sampled(Segments(xy[ev[bent, 0]], xy[ev[bent, 1]], table.convexity[bent]), seed=settings.seed),
    }


def edge_hierarchy(
    meshes: Iterable[Mesh],
    count: int,
    settings: HierarchySettings = HierarchySettings(),
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
    on_level: Optional[Callable[[LevelEdges], None]] = None,
    label: Callable[[int], Text] = level_label,
    first: int = 1,
    summary: bool = True,
    runs: StabilityRuns = StabilityRuns(),  # noqa: B008 (read only)
) -> Hierarchy:
    """The `count` levels of `meshes` (an iterable of (vertices (n, 3), faces (m, 3)), the finest first, taken
    one at a time so that only one level's mesh is held) measured and numbered from `first`, each level's
    tolerance, and the finest level's persistence. summary: each level's angle analysis and the persistence
    of the baselines, as edgehierarchy's summary and report give them; without (a region's tiles, which keep
    their edges and persistence alone), none is drawn. on_level(level) comes as each level is measured.
    runs: the stability check's levels (stability_runs); those levels keep the edges that at least half of
    the runs draw too. Progress: 0.8 over the levels, the rest for the persistence."""
    report = progress or (lambda fraction: None)
    levels, drawn, drawn_by_runs = [], {}, {}
    for number, (vertices, faces) in enumerate(meshes, first):
        check_canceled(is_canceled)
        level, table, selected = measure_level(number, vertices, faces, settings, is_canceled, label, summary)
        if runs.of(number):
            drawn_by_runs[number] = _runs_edges(number, runs.of(number), level, settings, is_canceled)
        if number == first:
            drawn = (
                level_one_baselines(level, table, selected, vertices, faces, settings)
                if summary
                else dict.fromkeys(BASELINES, level.segments().subset(np.zeros(0, dtype=np.int64)))
            )
        del table, selected
        levels.append(level)
        if on_level is not None:
            on_level(level)
        report(0.8 * len(levels) / count)
    finest = levels[0]
    for level in levels:
        level.tolerance = settings.tolerance or default_tolerance(finest.median_length, finest.faces, level.faces)
    levels = [
        level.kept(stable(level.segments(), drawn_by_runs[level.number], level.tolerance))
        if level.number in drawn_by_runs
        else level
        for level in levels
    ]
    found = edge_persistence(
        [level.segments() for level in levels],
        [level.tolerance for level in levels],
        drawn,
        lambda fraction: report(0.8 + 0.2 * fraction),
        is_canceled,
    )
    return Hierarchy(levels, replace(found, levels=found.levels + (first - 1)))  # edge_persistence counts from 1


def _runs_edges(
    number: int, meshes: Sequence[Mesh], level: LevelEdges, settings: HierarchySettings, is_canceled
) -> List[Segments]:
    """The selected edges of each run's level `number` (meshes), at the threshold the level itself took."""
    return [
        measure_level(number, *mesh, settings, is_canceled, summary=False, threshold=level.threshold)[0].segments()
        for mesh in meshes
    ]


def stability_runs(
    vertices: np.ndarray,
    faces: np.ndarray,
    levels: Sequence[Mesh],
    check: StabilityCheck,
    redecimate: Optional[Redecimate],
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
) -> StabilityRuns:
    """The stability check's runs: each decimates the levels after the shaken one (stability.shaken_level
    among levels 1…n, `levels`) again from it with its z shaken (StabilityCheck.shaken), holding the TIN's
    (vertices (n, 3), faces (m, 3)) outline; none where the check is off, no level follows the shaken one, or
    the route gives no redecimate."""
    start = shaken_level([len(f) for _, f in levels])
    if redecimate is None or not check.on or start >= len(levels):
        return StabilityRuns()
    held, (level_vertices, level_faces) = outline(vertices, faces), levels[start - 1]
    found = StabilityRuns(start + 1)
    for run in range(check.runs):
        check_canceled(is_canceled)
        part = scaled_progress(progress, run / check.runs, (run + 1) / check.runs)
        shaken = check.shaken(level_vertices, run)
        found.levels.append(redecimate(start, shaken, level_faces, held, part, is_canceled))
    return found


def hierarchy_workflow(
    vertices: np.ndarray,
    faces: np.ndarray,
    decimate: Decimate,
    settings: HierarchySettings = HierarchySettings(),
    first: int = 1,
    clean_levels: bool = False,
    summary: bool = True,
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
    on_level: Optional[Callable[[LevelEdges], None]] = None,
    log: Optional[Callable[[Text], None]] = None,
    label: Callable[[int], Text] = level_label,
    on_decimated: Optional[Callable[[List[Mesh]], None]] = None,
    redecimate: Optional[Redecimate] = None,
) -> Hierarchy:
    """The whole workflow on a TIN (vertices (n, 3), faces (m, 3)): levels 1…n by `decimate`, then every level
    measured from `first` (0: the TIN as well), each level's records cleaned first with clean_levels (as
    reading its file cleans them), then the persistence of the first level's edges (edge_hierarchy,
    with or without its summary). on_decimated(levels) comes once the levels are made, before they are
    measured (edgehierarchy stages its level files there, so that what is measured is on disk, unpublished,
    until the run completes); log(line) gets each level's cleaning. redecimate: the levels after one again,
    for the stability check (settings.stability; stability_runs), none without it. Progress:
    DECIMATION_SHARE for the decimation (STABILITY_SHARE of it for the check's runs), the rest after it."""
    report = progress or (lambda fraction: None)
    checked = redecimate is not None and settings.stability.on
    own = DECIMATION_SHARE * (1 - STABILITY_SHARE * checked)
    levels = decimate(vertices, faces, lambda fraction: report(own * fraction), is_canceled)
    check_canceled(is_canceled)
    if on_decimated is not None:
        on_decimated(levels)
    runs = stability_runs(
        vertices,
        faces,
        levels,
        settings.stability,
        redecimate,
        scaled_progress(report, own, DECIMATION_SHARE),
        is_canceled,
    )
    meshes = [(vertices, faces)] * (first == 0) + levels
    found = edge_hierarchy(
        (_cleaned(number, mesh, log, label) for number, mesh in enumerate(meshes, first)) if clean_levels else meshes,
        len(meshes),
        settings,
        lambda fraction: report(DECIMATION_SHARE + (1 - DECIMATION_SHARE) * fraction),
        is_canceled,
        on_level,
        label,
        first,
        summary,
        runs,
    )
    found.meshes = levels
    return found


def _cleaned(
    number: int,
    mesh: Mesh,
    log: Optional[Callable[[Text], None]],
    label: Callable[[int], Text],
) -> Mesh:
    """Level `number` as core.cleaning.read_clean_mesh reads its file: the memory its measure needs checked
    first, its records cleaned. Its hull is not peeled again: it is decimated from the peeled TIN with its
    outline held, and a peel of a coarse level takes real surface (one face moved the IGN tile's level-5
    outline from 11 m to 59 m off the TIN's; bench/RESULTS.md, bench_level_peel)."""
    check_memory(len(mesh[1]), BYTES_PER_FACE_DETECT, Message("{} ({:,} faces)", label(number), len(mesh[1])))
    vertices, faces, report = clean_mesh(*mesh)
    if log is not None:
        log(Message("Measuring level {}, cleaned as its file is read (not peeled again):", number))
        for line in report.lines():
            log(line)
    return vertices, faces
