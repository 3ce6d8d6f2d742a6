"""Quadric Edge Collapse Decimation into levels of detail, with MeshLab's own filter (pymeshlab).

pymeshlab and QGIS cannot share a process (each breaks the other's Qt and curl
symbols), so the plugin decimates in a child Python (core/workers/launch.py runs it,
core/workers/worker.py is it). This module never imports qgis and holds both sides of
the decimation:

- the child's: `decimate_levels` (usable in any plain Python) and `run_job`;
- the parent's: checking for pymeshlab and `decimate_in_worker`, which passes
  the mesh as a temporary file and reads the levels back.
"""

import os
import subprocess
from dataclasses import asdict, dataclass, replace
from typing import Dict, Iterator, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import PLUGIN_DIR
from .cleaning import clean_mesh, drop_flaps
from .dihedral import folded_faces
from .errors import CancelCheck, MeshError, Progress, check_canceled
from .geometry import local_frame
from .hierarchy import default_tolerance
from .levels import DecimationStep, expected_faces
from .outline import outline, outline_deviation
from .segments import Segments
from .workers.interpreter import INTERPRETER_SETTING_LABEL
from .workers.job_folder import job_folder
from .workers.launch import (
    EXIT_NO_PYMESHLAB,
    OnLevel,
    WorkerError,
    clean_environment,
    describe_failure,
    no_console,
    run_worker,
    worker_command,
)
from .workers.packages import read_requirements

EXT_LIBS = os.path.join(PLUGIN_DIR, "ext-libs")
BOUNDARY_WEIGHT = 10.0  # MeshLab's boundary preserving weight for the outline, the outline rule's first (QecdOptions)
OUTLINE_RAISES = 2  # the outline rule raises the weight tenfold at most this often (to 100 times BOUNDARY_WEIGHT)
MEDIAN_SAMPLE_FACES = 1_000_000  # the outline rule's median edge length comes from at most this many faces
LOADED = 0.02  # the share of the progress for handing the mesh to MeshLab (0.6 s of 16 s at 1M faces)


@dataclass(frozen=True)
class QecdOptions:
    """MeshLab's QECD parameters with MeshLab's defaults, except the outline's and Preserve normal.

    The outline is not locked (MeshLab's Preserve boundary off) but weighted, by the plugin's outline
    rule (outline_rule): each level is decimated with the boundary weight, and again from the same mesh
    with ten times the weight (at most OUTLINE_RAISES times) while its outline strays farther from the
    input's than the level's match tolerance (core.hierarchy.default_tolerance from the input's median
    edge length: allowed_deviations). Locked, a level cannot go below the outline's vertex count: a
    peeled TIN has a long outline (480 boundary edges on the quarry sample, 978 on the IGN tile), so the
    quarry's levels 4-5 stopped at 522 and 480 faces (targets 523 and 104), in fans of long triangles
    whose "edges" run across flat ground. A weight fixed at 1 lets the quarry's outline stray 88 m and
    222 m at levels 4-5; fixed at 100 it stays within 3 and 12 m there, but on the dense IGN field it keeps
    811 outline edges at level 5 (1,597 faces) and fans again: 85 % of the selected length on edges from
    the outline, 34 % within 3 m of a level-1 edge. With the rule from 10: 11 % and 97 %, the outline within
    0.4 m; on the quarry within 3.0 and 13.2 m at levels 4-5 (bench/bench_levels.py, bench/RESULTS.md).

    Preserve normal: on (over four levels of the quarry and IGN samples it leaves 9 and 8 folded
    faces instead of 27 and 52, at a vertical RMS to the original within -9..+8 %;
    bench/bench_hierarchy.py).
    """

    preserve_boundary: bool = False
    quality_threshold: float = 0.3
    boundary_weight: float = BOUNDARY_WEIGHT
    preserve_normal: bool = True
    preserve_topology: bool = False
    optimal_placement: bool = True
    planar_quadric: bool = False
    planar_weight: float = 0.001
    quality_weighting: bool = False
    post_clean: bool = True
    outline_rule: bool = True  # with the outline free: raise the weight while the outline strays (see above)

    @property
    def ruled(self) -> bool:
        """Whether the outline rule applies: the outline free and the rule on."""
        return not self.preserve_boundary and self.outline_rule

    def raised(self, raises: int) -> "QecdOptions":
        """These options with the boundary weight raised tenfold `raises` times (the outline rule's retries)."""
        return replace(self, boundary_weight=self.boundary_weight * 10.0**raises)

    def filter_arguments(self) -> Dict[str, Union[bool, float]]:
        """The arguments of pymeshlab's meshing_decimation_quadric_edge_collapse."""
        return dict(
            qualitythr=float(self.quality_threshold),
            preserveboundary=bool(self.preserve_boundary),
            boundaryweight=float(self.boundary_weight),
            preservenormal=bool(self.preserve_normal),
            preservetopology=bool(self.preserve_topology),
            optimalplacement=bool(self.optimal_placement),
            planarquadric=bool(self.planar_quadric),
            planarweight=float(self.planar_weight),
            qualityweight=bool(self.quality_weighting),
            autoclean=bool(self.post_clean),
        )


# ---------------------------------------------------------------- the child's side


def allowed_deviations(vertices: np.ndarray, faces: np.ndarray, levels: Sequence[DecimationStep]) -> List[float]:
    """Per level, how far its outline may stray from the input's: the level's automatic match tolerance,
    with level 1's median edge length estimated from the input's (the same square-root rule)."""
    sample = faces[:: max(1, len(faces) // MEDIAN_SAMPLE_FACES)]
    corners = vertices[sample]
    median = float(np.median(np.linalg.norm(corners - np.roll(corners, 1, axis=1), axis=2)))
    counts = expected_faces(levels, len(faces))
    first = median * float(np.sqrt(len(faces) / max(counts[0], 1)))
    return [default_tolerance(first, counts[0], count) for count in counts]


def decimate_step(mesh_set, target: int, share: float, options: QecdOptions, original, allowed: float) -> None:
    """One level by MeshLab's QECD on mesh_set's current mesh, in place; with the outline free and the
    outline rule on, again from the same mesh with a ten times heavier outline while the level's outline
    lies farther than `allowed` from `original` (the input's outline, Segments)."""
    import pymeshlab

    retry = options.ruled
    if retry:
        start = mesh_set.current_mesh()
        vertices, faces = start.vertex_matrix(), start.face_matrix()
    for raises in range(OUTLINE_RAISES + 1):
        # a non-zero targetperc makes MeshLab itself take that share of the current faces
        mesh_set.meshing_decimation_quadric_edge_collapse(
            targetfacenum=target, targetperc=share, **options.raised(raises).filter_arguments()
        )
        if not retry or raises == OUTLINE_RAISES:
            return
        level = mesh_set.current_mesh()
        if outline_deviation(original, outline(level.vertex_matrix(), level.face_matrix())) <= allowed:
            return
        mesh_set.clear()
        mesh_set.add_mesh(pymeshlab.Mesh(vertex_matrix=vertices, face_matrix=faces))


def held_outline(local: np.ndarray, faces: np.ndarray, origin: np.ndarray, reference: Optional[Segments]) -> Segments:
    """The outline the levels are held to, in the local frame (vertices `local` (n, 3) = world - origin (3,)):
    the reference (world coordinates) moved into it, or without one the input's own."""
    if reference is None:
        return outline(local, faces)
    return Segments(reference.start - origin[:2], reference.end - origin[:2], reference.convexity)


def clean_level(local: np.ndarray, faces: np.ndarray) -> Tuple[np.ndarray, np.ndarray, int]:
    """A level as it is written: MeshLab's flaps dropped, then clean_mesh.
    Returns (vertices (n, 3), faces (m, 3), the number of faces removed)."""
    vertices, cleaned, report = clean_mesh(local, drop_flaps(faces))
    return vertices, cleaned, len(faces) - report.faces_out


def decimate_levels(
    vertices: np.ndarray,
    faces: np.ndarray,
    levels: Sequence[DecimationStep],
    options: QecdOptions = QecdOptions(),
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
    reference: Optional[Segments] = None,
) -> Iterator[Tuple[np.ndarray, np.ndarray, int]]:
    """Yield (vertices (n, 3) float64, faces (m, 3) int64, faces removed) of each level, each decimated
    from the one before it.

    pymeshlab gets the mesh relative to its minimum corner and the results are
    moved back: the quadric error metric is badly conditioned at national-grid
    coordinates, so the result would otherwise depend on where the data sits.
    Each level is cleaned (clean_level) and, where that removed faces, the next
    one is decimated from the cleaned level, so every level is what its file holds.
    A step that asks for no fewer faces than it starts from leaves the mesh as it is.
    Progress comes once the mesh is in MeshLab, then per level (the filter is
    one blocking call), weighted by the faces each level starts from.
    With the outline rule, each level's outline is held to `reference` (world coordinates; None: the
    input's own outline): the patch route's levels 2…n start from a level 1 and keep to the TIN's outline.
    """
    import pymeshlab

    report = progress or (lambda fraction: None)
    origin, local = local_frame(np.asarray(vertices, dtype=np.float64))
    mesh_set = pymeshlab.MeshSet()
    mesh_set.add_mesh(pymeshlab.Mesh(vertex_matrix=local, face_matrix=np.asarray(faces, dtype=np.int32)))
    rule = options.ruled
    original = held_outline(local, faces, origin, reference) if rule else None
    allowed = allowed_deviations(local, np.asarray(faces), levels) if rule else [0.0] * len(levels)
    del local
    work = np.cumsum([len(faces)] + expected_faces(levels, len(faces))[:-1], dtype=np.float64)
    report(LOADED)
    for number, (level, done, limit) in enumerate(zip(levels, LOADED + (1 - LOADED) * work / work[-1], allowed), 1):
        check_canceled(is_canceled)
        current = mesh_set.current_mesh().face_number()
        if level.target(current) < current:
            try:
                decimate_step(mesh_set, max(level.target(current), 1), level.share, options, original, limit)
            except pymeshlab.PyMeshLabException as exc:
                raise MeshError(f"MeshLab's decimation failed at level {number}: {exc}") from exc
        mesh = mesh_set.current_mesh()
        level_vertices, level_faces, removed = clean_level(mesh.vertex_matrix(), mesh.face_matrix().astype(np.int64))
        if removed or len(level_vertices) != mesh.vertex_number():
            mesh_set.clear()
            mesh_set.add_mesh(pymeshlab.Mesh(vertex_matrix=level_vertices, face_matrix=level_faces.astype(np.int32)))
        yield level_vertices + origin, level_faces.astype(np.int64), removed
        report(float(done))  # once the caller has taken the level


def save_arrays(path: str, vertices: np.ndarray, faces: np.ndarray) -> None:
    """The transfer file between the two processes: an uncompressed .npz of vertices (n, 3) and faces (m, 3),
    written in one pass."""
    with open(path, "wb") as handle:
        np.savez(handle, vertices=np.asarray(vertices, dtype="<f8"), faces=np.asarray(faces, dtype="<i4"))


def load_arrays(path: str) -> Tuple[np.ndarray, np.ndarray]:
    """(vertices (n, 3) float64, faces (m, 3) int64) of a transfer file."""
    with np.load(path) as data:
        return data["vertices"], data["faces"].astype(np.int64)


def save_outline(path: str, segments: Segments) -> None:
    """An outline (Segments) as the worker reads it (load_outline)."""
    with open(path, "wb") as handle:
        np.savez(handle, start=segments.start, end=segments.end)


def load_outline(path: Optional[str]) -> Optional[Segments]:
    """The outline save_outline wrote; None without a path."""
    if not path:
        return None
    with np.load(path) as data:
        return Segments(data["start"], data["end"], np.zeros(len(data["start"]), dtype=np.int8))


def level_path(folder: str, number: int) -> str:
    """The transfer file of level number (from 1) in the job's folder."""
    return os.path.join(folder, f"level-{number}.npz")


def run_job(job: dict, progress: Progress, on_level: OnLevel) -> None:
    """The worker's task: decimate the job's input into one transfer file per level, in the job's folder."""
    vertices, faces = load_arrays(job["input"])
    levels = [DecimationStep(**spec) for spec in job["levels"]]
    options = QecdOptions(**job["options"])
    decimated = decimate_levels(vertices, faces, levels, options, progress, reference=load_outline(job.get("outline")))
    for number, (level_vertices, level_faces, removed) in enumerate(decimated, 1):
        save_arrays(level_path(job["folder"], number), level_vertices, level_faces)
        on_level(number, len(level_vertices), len(level_faces), removed, folded_faces(level_vertices, level_faces))


# ---------------------------------------------------------------- the parent's side


def _pymeshlab_requirement():
    """pymeshlab as pinned in the plugin's requirements.txt."""
    try:
        pins = read_requirements()
    except (OSError, ValueError):
        pins = []
    return next((str(pin) for pin in pins if pin.name == "pymeshlab"), "pymeshlab")


def install_instructions(interpreter: str) -> str:
    """How to install pymeshlab for that interpreter, or to choose another, in the user's words."""
    return (
        f"pymeshlab is not installed for the Python that runs the decimation ({interpreter}). "
        "For QGIS's own Python, click Install in QGIS's message bar or run the algorithm Install Python "
        "dependencies (tinedges:installdependencies). For another Python, install it into the plugin's ext-libs "
        f'folder with:\n"{interpreter}" -m pip install --no-deps --target "{EXT_LIBS}" {_pymeshlab_requirement()}\n'
        "(--no-deps keeps the numpy this Python already has) and run the algorithm again; QGIS need not "
        f"restart. To use another Python that has pymeshlab, set its path in {INTERPRETER_SETTING_LABEL}."
    )


_WORKING = set()


def check_pymeshlab(interpreter: str) -> None:
    """Import pymeshlab in the child interpreter (never here); WorkerError says how to install it."""
    if interpreter in _WORKING:
        return
    try:
        done = subprocess.run(
            worker_command(interpreter, "--check", str(os.getpid())),
            capture_output=True,
            text=True,
            encoding="utf-8",
            errors="replace",
            timeout=120,
            env=clean_environment(),
            **no_console(),
        )
    except (OSError, subprocess.SubprocessError) as exc:
        raise WorkerError(f"Cannot run {interpreter} to check for pymeshlab: {exc}") from exc
    if done.returncode != 0:
        raise WorkerError(describe_decimation_failure(interpreter, done.returncode, done.stderr))
    _WORKING.add(interpreter)


def describe_decimation_failure(interpreter: str, returncode: int, stderr: str) -> str:
    """describe_failure, with how to install pymeshlab when the child lacks it."""
    if returncode == EXIT_NO_PYMESHLAB:
        return install_instructions(interpreter) + f"\n({stderr.strip()})"
    return describe_failure(interpreter, returncode, stderr)


def decimate_in_worker(
    interpreter: str,
    vertices: np.ndarray,
    faces: np.ndarray,
    levels: Sequence[DecimationStep],
    options: QecdOptions = QecdOptions(),
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
    on_level: Optional[OnLevel] = None,
    temp_dir: Optional[str] = None,
    reference: Optional[Segments] = None,
) -> List[Tuple[np.ndarray, np.ndarray]]:
    """decimate_levels in a child process: a list of (vertices (n, 3), faces (m, 3) int64), one per level;
    `reference` as in decimate_levels.

    on_level(number, vertices, faces, faces removed by clean_level, folded faces) comes
    as each level is done.

    The mesh travels in a temporary folder that is removed afterwards, also after
    a cancel or a crash, so nothing half-written is left behind (core/workers/job_folder.py).
    """
    with job_folder("decimate", temp_dir) as folder:
        job = {
            "input": os.path.join(folder, "input.npz"),
            "folder": folder,
            "scratch": folder,  # removed by the worker should this process die
            "levels": [asdict(level) for level in levels],
            "options": asdict(options),
        }
        save_arrays(job["input"], vertices, faces)
        if reference is not None:
            job["outline"] = os.path.join(folder, "outline.npz")
            save_outline(job["outline"], reference)
        run_worker(interpreter, job, progress, is_canceled, on_level, describe=describe_decimation_failure)
        return [load_arrays(level_path(folder, number)) for number in range(1, len(levels) + 1)]
