"""QECD in spatial patches, for meshes larger than one MeshLab process can hold, on every core.

The faces are split by their centroids into a grid of patches, each decimated
by MeshLab's QECD in a worker process of its own, several at once. A patch
travels with a ring of ghost faces (its neighbours' faces on its cut vertices)
and MeshLab decimates only its own faces (QECD on the selected faces): a vertex
with a ghost face, which is every cut vertex, neither moves nor goes, bit for
bit, its quadric sees the faces on both sides of the cut, and the outer
outline follows the user's options as in the single pass. Each patch goes all
the way to its share of the first level's target plus the faces on its cut
vertices, which it cannot remove. The patches are joined by the original ids
of the cut vertices, and a last MeshLab pass over a band of rings around the
cuts only removes that surplus there, so the rest of the level is the
patches' work from the input's own quadrics. (A pass over the whole joined
mesh from three times the target re-derived every quadric from a coarser mesh
and left 1.4x the single pass's edges above 10 degrees: bench/RESULTS.md.)
The other levels are made from that level as in the single pass.

With the fast first reduction (PATCHES_FAST), fast-simplification
(core/fast_simplify.py) first takes each patch to a quarter of its faces, never
below FAST_MIN_FACTOR times its MeshLab target, its cuts kept the same way; every level the user
analyses is still MeshLab's.
"""

import os
import tempfile
import threading
import time
from dataclasses import asdict
from typing import Callable, List, Optional, Sequence, Tuple

import numpy as np

from .decimate import (
    OUTLINE_RAISES,
    QecdOptions,
    allowed_deviations,
    decimate_in_worker,
    describe_decimation_failure,
    save_arrays,
)
from .errors import CancelCheck, Canceled, MeshError, Progress, check_canceled, scaled_progress
from .fast_simplify import ENGINE, engine_version, fast_reduce
from .geometry import BLOCK, column_min
from .i18n import Message
from .levels import DecimationStep, expected_faces
from .outline import outline, outline_deviation
from .resources import BYTES_PER_FACE_FAST, BYTES_PER_FACE_MESHLAB, available_memory
from .workers.launch import OnLevel, WorkerError, run_worker

TASK = "patch_decimate"  # this module, as the worker (core/workers/worker.py) finds it
MAX_PATCH_FACES = 4_000_000  # small enough for progress across patches, large enough for few cuts
PATCH_PROGRESS, BAND_PROGRESS = 0.85, 0.9  # of the whole: the patches, then the band along the cuts; then the levels
# the band along the cuts: at least this many rings of faces around the cut vertices, and at least this multiple
# of the surplus it removes (at 320k -> 11k faces, 2 rings could not take it, 4 left the single pass's edges)
BAND_RINGS, BAND_SURPLUS = 4, 2.0
# the fast first reduction takes a patch to FAST_SHARE of its faces, but stops at FAST_MIN_FACTOR times its MeshLab
# target: the nearer to the target MeshLab starts, from a coarser mesh, the rougher its result (edges above 10
# degrees against the single pass, 320k -> 11k faces: from 15x the target 1.01, 8x 1.09, 4x 1.32, 2x 1.26; 2.88M ->
# 100k, bench_patch_edges: from half the faces 1.06 in 0.40x the single pass's time, from 8x the target 1.11 in 0.32x)
FAST_SHARE, FAST_MIN_FACTOR = 0.25, 8.0
FAST_PROGRESS = 0.4  # of a patch's progress, once the fast reduction is done
# from two full patches on, patches take a fraction of a single pass's time and memory
AUTOMATIC_PATCHES_FACES = 2 * MAX_PATCH_FACES


def patch_grid(count: int) -> Tuple[int, int]:
    """(columns, rows) with columns * rows == count, as square as the count allows."""
    rows = max(r for r in range(1, int(count**0.5) + 1) if count % r == 0)
    return count // rows, rows


def patch_bytes_per_face(fast: bool) -> int:
    """A patch worker's peak bytes a face of its patch: the fast engine's first, else MeshLab's."""
    return BYTES_PER_FACE_FAST if fast else BYTES_PER_FACE_MESHLAB


def worker_count(faces: int, patches: int, available: Optional[int], fast: bool = False) -> int:
    """As many workers as cores, fewer when the memory cannot hold that many patches at once."""
    cores = os.cpu_count() or 1
    patch_bytes = patch_bytes_per_face(fast) * -(-faces // patches)
    fit = cores if available is None else max(1, available // max(patch_bytes, 1))
    return int(max(1, min(cores, patches, fit)))


def patch_count(faces: int, available: Optional[int], fast: bool = False) -> int:
    """Patches of at most MAX_PATCH_FACES, each small enough for its worker, a multiple of the cores."""
    cores = os.cpu_count() or 1
    largest = MAX_PATCH_FACES
    if available is not None:
        largest = max(1, min(largest, available // (cores * patch_bytes_per_face(fast))))
    return cores * max(1, -(-faces // (cores * largest)))


def grid_cuts(vertices: np.ndarray, grid: Tuple[int, int]) -> Tuple[np.ndarray, np.ndarray]:
    """The x (columns - 1,) and y (rows - 1,) of the cuts of a grid (columns, rows): quantiles of the vertices'
    coordinates (from a sample of a million), so the patches hold about the same number of faces."""
    columns, rows = grid
    sample = vertices[:: max(1, len(vertices) // 1_000_000)]
    return (
        np.quantile(sample[:, 0], np.arange(1, columns) / columns),
        np.quantile(sample[:, 1], np.arange(1, rows) / rows),
    )


def assign_patches(vertices: np.ndarray, faces: np.ndarray, grid: Tuple[int, int]) -> np.ndarray:
    """The patch (m,) int32 of each face (m, 3): the cell of the grid (columns, rows) its centroid lies in."""
    x_cuts, y_cuts = grid_cuts(vertices, grid)
    patch = np.empty(len(faces), dtype=np.int32)
    for lo in range(0, len(faces), BLOCK):
        block = np.asarray(faces[lo : lo + BLOCK])
        centre = sum(np.asarray(vertices[block[:, k], :2]) for k in range(3)) / 3.0
        patch[lo : lo + BLOCK] = np.searchsorted(x_cuts, centre[:, 0]) * grid[1] + np.searchsorted(y_cuts, centre[:, 1])
    return patch


def cut_vertices(faces: np.ndarray, patch: np.ndarray, count: int) -> np.ndarray:
    """Whether (count,) bool each vertex has faces in more than one patch.

    One corner's patch is written per vertex (any one of them wins); a vertex is on
    a cut exactly when some corner of it lies in another patch.
    """
    some_patch = np.full(count, -1, dtype=np.int32)
    cut = np.zeros(count, dtype=bool)
    for k in range(3):
        some_patch[faces[:, k]] = patch
    for k in range(3):
        cut[faces[:, k][some_patch[faces[:, k]] != patch]] = True
    return cut


def patch_targets(face_counts: np.ndarray, fan_counts: np.ndarray, target: int) -> np.ndarray:
    """Each patch's target (t,): its share of the first level's target, plus its faces on the cut vertices (which it
    cannot remove; the band pass does), never above its faces."""
    total = max(int(face_counts.sum()), 1)
    return np.minimum(face_counts, np.ceil(face_counts * (target / total)) + fan_counts).astype(np.int64)


def ghost_faces(faces: np.ndarray, patch: np.ndarray, cut: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """(face numbers (g,), their patches (g,)) of the faces on a cut vertex: the candidates for other patches' ghost
    rings. Read a block at a time."""
    numbers = [
        lo + np.flatnonzero(cut[np.asarray(faces[lo : lo + BLOCK])].any(axis=1)) for lo in range(0, len(faces), BLOCK)
    ]
    numbers = np.concatenate(numbers) if numbers else np.zeros(0, dtype=np.int64)
    return numbers, patch[numbers]


def write_patch(
    path: str, vertices: np.ndarray, own: np.ndarray, ghosts: np.ndarray, cut: np.ndarray, origin: np.ndarray
) -> None:
    """A patch's transfer file: its vertices relative to the mesh's origin (those of its own faces (o, 3) first,
    then those only its ghost faces (g, 3) have), the faces into them (own first), the count of its own faces and
    vertices, the global id of each vertex and whether each of its own vertices lies on a cut."""
    ids = np.unique(own)
    extra = np.setdiff1d(np.unique(ghosts), ids)
    local = np.concatenate([ids, extra])
    order = np.argsort(local, kind="stable")
    with open(path, "wb") as handle:
        np.savez(
            handle,
            vertices=np.asarray(vertices[local], dtype="<f8") - origin,
            faces=order[np.searchsorted(local[order], np.concatenate([own, ghosts]))].astype("<i4"),
            own=np.array([len(own), len(ids)]),
            ids=local.astype(np.int64),
            cut=cut[ids],
        )


def matching_rows(rows: np.ndarray, wanted: np.ndarray) -> np.ndarray:
    """For each row of wanted (w, 3), the index of the bit-identical row of rows (r, 3), or -1."""
    both = np.concatenate([wanted, rows])
    order = np.lexsort(both.T[::-1])
    same = (both[order[1:]] == both[order[:-1]]).all(axis=1)
    found = np.full(len(wanted), -1, dtype=np.int64)
    pair = same & (order[:-1] < len(wanted)) & (order[1:] >= len(wanted))
    found[order[:-1][pair]] = order[1:][pair] - len(wanted)
    return found


def decimate_selected(
    vertices: np.ndarray, faces: np.ndarray, selected: np.ndarray, target: int, options: QecdOptions
) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """MeshLab's QECD of the selected faces only (faces (m,) bool), towards `target` selected faces: a vertex with
    an unselected face keeps its place. (vertices (k, 3), faces (t, 3) int64, whether each is selected (t,))."""
    import pymeshlab

    mesh_set = pymeshlab.MeshSet()
    mesh_set.add_mesh(
        pymeshlab.Mesh(vertex_matrix=vertices, face_matrix=faces.astype(np.int32), f_scalar_array=selected * 1.0)
    )
    mesh_set.compute_selection_by_condition_per_face(condselect="fq > 0.5")
    try:  # with `selected`, MeshLab's target counts the selected faces
        mesh_set.meshing_decimation_quadric_edge_collapse(
            targetfacenum=max(int(target), 1), targetperc=0.0, selected=True, **options.filter_arguments()
        )
    except pymeshlab.PyMeshLabException as exc:
        raise MeshError(f"MeshLab's decimation failed: {exc}") from exc
    mesh = mesh_set.current_mesh()
    return mesh.vertex_matrix(), mesh.face_matrix().astype(np.int64), mesh.face_scalar_array() > 0.5


def _fast_first(vertices, faces, own, own_vertices, locked, target):
    """The patch's own faces first reduced by the fast engine to `target`, the ghost faces moved onto its result."""
    reduced_vertices, reduced_faces = fast_reduce(vertices[:own_vertices], faces[:own], target)
    found = matching_rows(reduced_vertices, vertices[:own_vertices][locked])
    if (found < 0).any():
        raise MeshError(f"{int((found < 0).sum()):,} vertices on the patch's cuts were moved by {ENGINE}")
    moved = np.full(len(vertices), -1, dtype=np.int64)
    moved[np.flatnonzero(locked)] = found
    moved[own_vertices:] = len(reduced_vertices) + np.arange(len(vertices) - own_vertices)
    ghosts = moved[faces[own:]]
    return np.concatenate([reduced_vertices, vertices[own_vertices:]]), np.concatenate([reduced_faces, ghosts])


def run_job(job: dict, progress: Progress, on_level: OnLevel) -> None:
    """The worker's task: a patch decimated with its cut vertices kept (first by the fast engine when the job has
    a fast_target), its ghost faces dropped and each cut vertex's global id given; or (job "band") the joined
    mesh decimated on its selected faces."""
    with np.load(job["input"]) as data:
        arrays = {name: data[name] for name in data.files}
    if job.get("band"):
        vertices, faces, _ = decimate_selected(
            arrays["vertices"], arrays["faces"], arrays["selected"], job["target"], QecdOptions(**job["options"])
        )
        save_arrays(job["output"], vertices, faces)
        on_level(1, len(vertices), len(faces))
        return
    vertices, faces, locked = arrays["vertices"], arrays["faces"].astype(np.int64), arrays["cut"]
    own, own_vertices = (int(n) for n in arrays["own"])
    locked_points = vertices[:own_vertices][locked]
    if job.get("fast_target", 0):
        vertices, faces = _fast_first(vertices, faces, own, own_vertices, locked, job["fast_target"])
        own = len(faces) - (len(arrays["faces"]) - int(arrays["own"][0]))
    progress(FAST_PROGRESS if job.get("fast_target", 0) else 0.05)
    selected = np.arange(len(faces)) < own
    result, result_faces, kept = decimate_selected(
        vertices, faces, selected, job["target"], QecdOptions(**job["options"])
    )
    used, result_faces = np.unique(result_faces[kept], return_inverse=True)
    result = result[used]
    found = matching_rows(result, locked_points)
    if (found < 0).any():
        raise MeshError(f"{int((found < 0).sum()):,} vertices on the patch's cuts were moved or removed by MeshLab")
    global_ids = np.full(len(result), -1, dtype=np.int64)
    global_ids[found] = arrays["ids"][:own_vertices][locked]
    with open(job["output"], "wb") as handle:
        np.savez(handle, vertices=result, faces=result_faces.reshape(-1, 3).astype("<i4"), ids=global_ids)
    on_level(1, len(result), len(result_faces) // 3)


# ---------------------------------------------------------------- the parent's side

SINGLE, PATCHES, PATCHES_FAST, AUTOMATIC = "single", "patches", "patches_fast", "automatic"
DECIMATION_METHODS = (AUTOMATIC, SINGLE, PATCHES, PATCHES_FAST)  # the order of the algorithms' choice


def fast_pays(faces: int, target: int) -> bool:
    """Whether the fast first reduction has room: FAST_MIN_FACTOR times the target is below the faces."""
    return FAST_MIN_FACTOR * target < faces


def choose_method(
    faces: int,
    levels: Sequence[DecimationStep],
    options: QecdOptions,
    requested: str = AUTOMATIC,
    available: Optional[int] = None,
) -> Tuple[str, Message]:
    """(SINGLE, PATCHES or PATCHES_FAST, why, in the user's words). An explicit choice is obeyed, or MeshError
    says why it cannot be; Automatic takes patches when one MeshLab would not fit or from AUTOMATIC_PATCHES_FACES
    on, with the fast first reduction where it has room."""
    target = expected_faces(levels, faces)[0]
    if requested == SINGLE:
        return SINGLE, Message("the single pass was asked for")
    if requested == PATCHES_FAST and not fast_pays(faces, target):
        raise MeshError(
            Message(
                "The fast first reduction stops at {:g} times the first level's target, but that level keeps {:.0%} "
                "of the faces: choose In patches, Single pass or Automatic, or a smaller first level.",
                FAST_MIN_FACTOR,
                target / faces,
            )
        )
    if requested in (PATCHES, PATCHES_FAST):
        return requested, Message("patches were asked for")
    method = PATCHES_FAST if fast_pays(faces, target) else PATCHES
    needed = faces * BYTES_PER_FACE_MESHLAB
    if available is not None and needed > available:
        return method, Message(
            "the whole mesh would need about {:.1f} GiB in MeshLab, but only {:.1f} GiB is available",
            needed / 2**30,
            available / 2**30,
        )
    if faces >= AUTOMATIC_PATCHES_FACES:
        return method, Message(
            "from {:,} faces on, patches take a fraction of a single pass's time and memory (a single pass would "
            "need about {:.1f} GiB)",
            AUTOMATIC_PATCHES_FACES,
            needed / 2**30,
        )
    return SINGLE, Message("the whole mesh fits in memory")


def _fast_target(faces: int, target: int) -> int:
    """A patch's target for the fast engine: FAST_SHARE of its faces, not below FAST_MIN_FACTOR times its MeshLab
    target; 0 (none) when that is not below its faces."""
    fast_target = int(max(FAST_SHARE * faces, FAST_MIN_FACTOR * target))
    return fast_target if fast_target < faces else 0


def write_patches(
    folder: str,
    vertices: np.ndarray,
    faces: np.ndarray,
    patch: np.ndarray,
    cut: np.ndarray,
    target: int,
    options: QecdOptions,
    is_canceled: Optional[CancelCheck] = None,
    fast: bool = False,
) -> List[dict]:
    """One worker job per non-empty patch, its transfer file (its faces and its ghost ring) written in folder;
    with `fast`, each job's fast_target (0: no fast reduction)."""
    origin = column_min(vertices)
    order = np.argsort(patch, kind="stable")
    counts = np.bincount(patch, minlength=int(patch.max()) + 1)
    bounds = np.concatenate([[0], np.cumsum(counts)])
    on_cut, on_cut_patch = ghost_faces(faces, patch, cut)
    on_cut_faces = np.asarray(faces[on_cut])
    targets = patch_targets(counts, np.bincount(on_cut_patch, minlength=len(counts)), target)
    jobs = []
    for number in np.flatnonzero(counts):
        check_canceled(is_canceled)
        name = os.path.join(folder, f"patch-{number}")
        own = np.asarray(faces[order[bounds[number] : bounds[number + 1]]])
        mine = np.zeros(len(vertices), dtype=bool)  # a cut vertex of this patch
        mine[own[cut[own].any(axis=1)]] = True
        mine &= cut
        ghosts = on_cut_faces[(on_cut_patch != number) & mine[on_cut_faces].any(axis=1)]
        write_patch(name + ".npz", vertices, own, ghosts, cut, origin)
        jobs.append(
            dict(
                task=TASK,
                folder=folder,
                input=name + ".npz",
                output=name + "-result.npz",
                target=int(targets[number]),
                fast_target=_fast_target(counts[number], targets[number]) if fast else 0,
                options=asdict(options),
                origin=origin.tolist(),
            )
        )
    return jobs


def run_patches(
    interpreter: str,
    jobs: Sequence[dict],
    workers: int,
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
) -> None:
    """Run the patch jobs, `workers` processes at once; every worker is killed within a poll of a cancel
    or of another patch's failure. Raises Canceled, or WorkerError naming the patch that failed."""
    weights = np.array([os.path.getsize(job["input"]) for job in jobs], dtype=np.float64)
    weights /= weights.sum()
    fractions = np.zeros(len(jobs))
    pending, failures, stop, lock = list(range(len(jobs))), [], threading.Event(), threading.Lock()

    def work():
        while not stop.is_set():
            with lock:
                if not pending:
                    return
                number = pending.pop(0)
            try:
                run_worker(
                    interpreter,
                    jobs[number],
                    lambda f, k=number: fractions.__setitem__(k, f),
                    stop.is_set,
                    describe=describe_decimation_failure,
                )
            except Canceled:
                return
            except Exception as exc:  # any failure of a patch fails the run, with its words
                failures.append((number, exc))
                stop.set()
                return
            fractions[number] = 1.0

    threads = [threading.Thread(target=work, daemon=True) for _ in range(max(1, min(workers, len(jobs))))]
    for thread in threads:
        thread.start()
    try:
        while any(thread.is_alive() for thread in threads):
            if progress is not None:
                progress(float(weights @ fractions))
            if is_canceled is not None and is_canceled():
                stop.set()
            time.sleep(0.1)
    finally:
        stop.set()
        for thread in threads:
            thread.join()
    if failures:
        number, exc = min(failures, key=lambda failure: failure[0])
        raise WorkerError(f"Decimating patch {number + 1} of {len(jobs)} failed: {exc}")
    check_canceled(is_canceled)


def join_patches(vertices: np.ndarray, cut: np.ndarray, jobs: Sequence[dict]) -> Tuple[np.ndarray, np.ndarray]:
    """The decimated patches as one mesh (vertices (n, 3) float64, faces (m, 3) int64): the cut vertices are the
    input's own, once each, and every patch's faces refer to them by their original ids."""
    cut_ids = np.flatnonzero(cut)
    position = np.full(len(vertices), -1, dtype=np.int64)
    position[cut_ids] = np.arange(len(cut_ids))
    parts_vertices, parts_faces, offset = [np.asarray(vertices[cut_ids], dtype=np.float64)], [], len(cut_ids)
    for job in jobs:
        with np.load(job["output"]) as data:
            patch_vertices, patch_faces, ids = data["vertices"], data["faces"], data["ids"]
        free = ids < 0
        index = np.empty(len(ids), dtype=np.int64)
        index[~free] = position[ids[~free]]
        index[free] = offset + np.arange(int(free.sum()))
        offset += int(free.sum())
        parts_vertices.append(patch_vertices[free] + np.asarray(job["origin"]))
        parts_faces.append(index[patch_faces])
    return np.concatenate(parts_vertices), np.concatenate(parts_faces)


def cut_band(faces: np.ndarray, marked: np.ndarray, surplus: int) -> np.ndarray:
    """Whether (m,) each face (m, 3) lies within the band around the marked vertices (n,) bool: BAND_RINGS rings
    of faces, and more until the band holds BAND_SURPLUS times the surplus it is to lose (or the whole mesh)."""
    marked = marked.copy()
    band = marked[faces].any(axis=1)
    rings = 1
    while rings < BAND_RINGS or (band.sum() < BAND_SURPLUS * surplus and not band.all()):
        marked[faces[band]] = True
        band = marked[faces].any(axis=1)
        rings += 1
    return band


def decimate_band(
    interpreter: str,
    vertices: np.ndarray,
    faces: np.ndarray,
    cut: np.ndarray,
    target: int,
    options: QecdOptions,
    folder: str,
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
) -> Tuple[np.ndarray, np.ndarray]:
    """The joined mesh (vertices (n, 3), faces (m, 3), its cut vertices (n,) bool) brought to `target` faces by
    MeshLab in the band around the cuts only, in a worker."""
    surplus = len(faces) - int(target)
    if surplus <= 0:
        return vertices, faces
    selected = cut_band(faces, cut, surplus)
    job = dict(
        task=TASK,
        band=True,
        folder=folder,
        input=os.path.join(folder, "band.npz"),
        output=os.path.join(folder, "band-result.npz"),
        target=int(selected.sum()) - surplus,
        options=asdict(options),
    )
    origin = column_min(vertices)
    with open(job["input"], "wb") as handle:
        np.savez(handle, vertices=vertices - origin, faces=faces.astype("<i4"), selected=selected)
    run_worker(interpreter, job, progress, is_canceled, describe=describe_decimation_failure)
    with np.load(job["output"]) as data:
        return data["vertices"] + origin, data["faces"].astype(np.int64)


def decimate_patches(
    interpreter: str,
    vertices: np.ndarray,
    faces: np.ndarray,
    target: int,
    options: QecdOptions = QecdOptions(),  # noqa: B008 (a frozen dataclass)
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
    temp_dir: Optional[str] = None,
    patches: Optional[int] = None,
    log: Optional[Callable[[Message], None]] = None,
    fast: bool = False,
    band: bool = True,
) -> Tuple[np.ndarray, np.ndarray]:
    """The patches (count: `patches`, or from the memory) decimated (with `fast`, first by the fast engine),
    joined and brought to `target` faces along the cuts (not with `band` False: the patches as joined, their cut
    vertices the input's own, first): (vertices (n, 3) float64, faces (m, 3) int64).

    The patches are read from vertices (n, 3) and faces (m, 3) a block at a time, without a second whole copy.
    """
    available = available_memory()
    patch = assign_patches(vertices, faces, patch_grid(patches or patch_count(len(faces), available, fast)))
    cut = cut_vertices(faces, patch, len(vertices))
    with tempfile.TemporaryDirectory(prefix="tinedges-patches-", dir=temp_dir) as folder:
        jobs = write_patches(folder, vertices, faces, patch, cut, target, options, is_canceled, fast)
        del patch
        workers = worker_count(len(faces), len(jobs), available, fast)
        if log is not None:
            log(Message("{} patches ({:,} vertices on the cuts), {} at once", len(jobs), int(cut.sum()), workers))
            if any(job["fast_target"] for job in jobs):
                log(
                    Message(
                        "Each patch first reduced by {} {} to {:.0%} of its faces (at least {:g} times its target), "
                        "then by MeshLab's QECD to its share of {:,} faces",
                        ENGINE,
                        engine_version(),
                        FAST_SHARE,
                        FAST_MIN_FACTOR,
                        target,
                    )
                )
        started = time.perf_counter()
        run_patches(
            interpreter, jobs, workers, scaled_progress(progress, 0.0, PATCH_PROGRESS / BAND_PROGRESS), is_canceled
        )
        joined_vertices, joined_faces = join_patches(vertices, cut, jobs)
        joined_cut = np.arange(len(joined_vertices)) < int(cut.sum())  # join_patches puts the cut vertices first
        patched = len(joined_faces)
        if not band:
            return joined_vertices, joined_faces
        result = decimate_band(
            interpreter,
            joined_vertices,
            joined_faces,
            joined_cut,
            target,
            options,
            folder,
            scaled_progress(progress, PATCH_PROGRESS / BAND_PROGRESS, 1.0),
            is_canceled,
        )
    if log is not None:
        seconds = time.perf_counter() - started
        log(
            Message(
                "Patches decimated and joined into {:,} faces, then {:,} along the cuts, in {:.0f} s",
                patched,
                len(result[1]),
                seconds,
            )
        )
    return result


def decimate_in_patches(
    interpreter: str,
    vertices: np.ndarray,
    faces: np.ndarray,
    levels: Sequence[DecimationStep],
    options: QecdOptions = QecdOptions(),  # noqa: B008 (a frozen dataclass)
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
    on_level: Optional[OnLevel] = None,
    temp_dir: Optional[str] = None,
    patches: Optional[int] = None,
    log: Optional[Callable[[Message], None]] = None,
    fast: bool = False,
) -> List[Tuple[np.ndarray, np.ndarray]]:
    """decimate_in_worker's levels, the first made in patches (decimate_patches); the worker then cleans it (and
    finishes it over the whole mesh should the band along the cuts not have reached the target) and makes the
    other levels from it. The outline rule as in the single pass: the patches again with a ten times heavier
    outline while level 1's outline strays past its tolerance, and every later level held to the input's outline."""
    target = expected_faces(levels, len(faces))[0]
    reference = outline(vertices, faces) if options.ruled else None
    allowed = allowed_deviations(vertices, faces, levels)[0] if options.ruled else 0.0
    for raises in range(OUTLINE_RAISES + 1):
        first = decimate_patches(
            interpreter,
            vertices,
            faces,
            target,
            options.raised(raises),
            scaled_progress(progress, 0.0, BAND_PROGRESS),
            is_canceled,
            temp_dir,
            patches,
            log,
            fast,
        )
        if reference is None or raises == OUTLINE_RAISES or outline_deviation(reference, outline(*first)) <= allowed:
            break
    return decimate_in_worker(
        interpreter,
        *first,
        (DecimationStep(faces=target),) + tuple(levels[1:]),
        options,
        scaled_progress(progress, BAND_PROGRESS, 1.0),
        is_canceled,
        on_level,
        temp_dir,
        reference,
    )
