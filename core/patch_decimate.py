"""QECD in spatial patches, for meshes larger than one MeshLab process can hold.

The faces are split by their centroids into a grid of patches. Each patch is
decimated by MeshLab's QECD in a worker process of its own, several at once,
with the boundary preserved: the vertices on a cut between patches lie on the
patch's boundary, so MeshLab neither moves nor removes them (nor the outer
boundary's). The patches stop at OVERSHOOT times their share of the first
level's target and are joined by the original ids of the cut vertices, so the
vertices shared along a cut are the input's own, once. A last MeshLab pass over
the joined mesh, where the cuts are interior again, reaches the exact target
and makes the rest of the levels. With the fast first reduction (PATCHES_FAST), each
patch is first brought down to FAST_FACTOR times its MeshLab target by
fast-simplification (core/fast_simplify.py), its boundary kept the same way; the
levels the user analyses are still MeshLab's.
"""

import os
import tempfile
import threading
import time
from dataclasses import asdict
from typing import Callable, List, Optional, Sequence, Tuple

import numpy as np

from .decimate import QecdOptions, decimate_in_worker, describe_decimation_failure
from .errors import CancelCheck, Canceled, MeshError, Progress, check_canceled
from .fast_simplify import ENGINE, engine_version, fast_reduce
from .geometry import BLOCK, column_min
from .i18n import Message
from .levels import DecimationStep, expected_faces
from .resources import BYTES_PER_FACE_FAST, BYTES_PER_FACE_MESHLAB, available_memory
from .workers.launch import OnLevel, WorkerError, run_worker

TASK = "patch_decimate"  # this module, as the worker (core/workers/worker.py) finds it
# patches stop at this multiple of their share of the target; the final pass does the rest. At 1M -> 200k
# faces (bench_patch_decimate), 2 left 1.5x the single pass's edges above 10 degrees, 3 left 1.1x
OVERSHOOT = 3.0
MAX_PATCH_FACES = 4_000_000  # small enough for progress across patches, large enough for few cuts
PATCHES_PAY_SHARE = 0.5  # cutting into patches pays only when the patches take away at least half of the faces
PATCH_PROGRESS = 0.9  # of the patches' progress; the joined mesh's final pass has the rest
# the fast first reduction stops a patch at this multiple of its MeshLab target (OVERSHOOT times its share)
FAST_FACTOR = 2.0
FAST_PROGRESS = 0.6  # of a patch's progress, once the fast reduction is done
# from two full patches on, patches with the fast first reduction take a fraction of a single pass's time and memory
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


def patch_targets(face_counts: np.ndarray, target: int) -> np.ndarray:
    """Each patch's target (t,): OVERSHOOT times its share of the first level's target, never above its faces."""
    total = max(int(face_counts.sum()), 1)
    return np.minimum(face_counts, np.ceil(face_counts * (OVERSHOOT * target / total))).astype(np.int64)


def write_patch(path: str, vertices: np.ndarray, faces: np.ndarray, cut: np.ndarray, origin: np.ndarray) -> None:
    """A patch's transfer file: its vertices relative to the mesh's origin, faces into them, the global id of
    each vertex and whether it lies on a cut."""
    ids, local_faces = np.unique(faces, return_inverse=True)
    with open(path, "wb") as handle:
        np.savez(
            handle,
            vertices=np.asarray(vertices[ids], dtype="<f8") - origin,
            faces=local_faces.reshape(-1, 3).astype("<i4"),
            ids=ids.astype(np.int64),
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


def run_job(job: dict, progress: Progress, on_level: OnLevel) -> None:
    """The worker's task: decimate one patch with its cut vertices kept (first by the fast engine when the job
    has a fast_target), and say which result vertex each is."""
    import pymeshlab

    with np.load(job["input"]) as data:
        vertices, faces, ids, cut = data["vertices"], data["faces"], data["ids"], data["cut"]
    start, loaded = (vertices, faces), 0.05
    if job.get("fast_target", 0):
        start, loaded = fast_reduce(vertices, faces, job["fast_target"]), FAST_PROGRESS
    mesh_set = pymeshlab.MeshSet()
    mesh_set.add_mesh(pymeshlab.Mesh(vertex_matrix=start[0], face_matrix=start[1]))
    del start
    progress(loaded)
    try:
        mesh_set.meshing_decimation_quadric_edge_collapse(
            targetfacenum=int(job["target"]), targetperc=0.0, **QecdOptions(**job["options"]).filter_arguments()
        )
    except pymeshlab.PyMeshLabException as exc:
        raise MeshError(f"MeshLab's decimation failed: {exc}") from exc
    mesh = mesh_set.current_mesh()
    result = mesh.vertex_matrix()
    global_ids = np.full(len(result), -1, dtype=np.int64)
    found = matching_rows(result, vertices[cut])
    if (found < 0).any():
        raise MeshError(f"{int((found < 0).sum()):,} vertices on the patch's cuts were moved or removed by MeshLab")
    global_ids[found] = ids[cut]
    with open(job["output"], "wb") as handle:
        np.savez(handle, vertices=result, faces=mesh.face_matrix().astype("<i4"), ids=global_ids)
    on_level(1, len(result), mesh.face_number())


# ---------------------------------------------------------------- the parent's side

SINGLE, PATCHES, PATCHES_FAST, AUTOMATIC = "single", "patches", "patches_fast", "automatic"
DECIMATION_METHODS = (AUTOMATIC, SINGLE, PATCHES, PATCHES_FAST)  # the order of the algorithms' choice


def choose_method(
    faces: int,
    levels: Sequence[DecimationStep],
    options: QecdOptions,
    requested: str = AUTOMATIC,
    available: Optional[int] = None,
) -> Tuple[str, Message]:
    """(SINGLE, PATCHES or PATCHES_FAST, why, in the user's words): patches on request, when one MeshLab would not
    fit, or from AUTOMATIC_PATCHES_FACES on (with the fast first reduction, as the patches pay most there)."""
    target = expected_faces(levels, faces)[0]
    if requested == SINGLE:
        return SINGLE, Message("the single pass was asked for")
    if not options.preserve_boundary:
        return SINGLE, Message("patches keep their cuts as preserved boundary, and the boundary is not preserved")
    if OVERSHOOT * target > PATCHES_PAY_SHARE * faces:
        return SINGLE, Message("the first level keeps {:.0%} of the faces, too many for patches to pay", target / faces)
    if requested in (PATCHES, PATCHES_FAST):
        return requested, Message("patches were asked for")
    needed = faces * BYTES_PER_FACE_MESHLAB
    if available is not None and needed > available:
        return PATCHES_FAST, Message(
            "the whole mesh would need about {:.1f} GiB in MeshLab, but only {:.1f} GiB is available",
            needed / 2**30,
            available / 2**30,
        )
    if faces >= AUTOMATIC_PATCHES_FACES:
        return PATCHES_FAST, Message(
            "from {:,} faces on, patches with a fast first reduction take a fraction of a single pass's time and "
            "memory (a single pass would need about {:.1f} GiB)",
            AUTOMATIC_PATCHES_FACES,
            needed / 2**30,
        )
    return SINGLE, Message("the whole mesh fits in memory")


def _fast_target(faces: int, target: int) -> int:
    """A patch's target for the fast engine: FAST_FACTOR times its MeshLab target; 0 (none) when that is not
    below its faces. (Where patches pay, OVERSHOOT * target <= PATCHES_PAY_SHARE * faces, it always is.)"""
    fast_target = int(FAST_FACTOR * target)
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
    """One worker job per non-empty patch, its transfer file written in folder; with `fast`, each job's
    fast_target is FAST_FACTOR times its MeshLab target (0: no fast reduction)."""
    origin = column_min(vertices)
    order = np.argsort(patch, kind="stable")
    counts = np.bincount(patch, minlength=int(patch.max()) + 1)
    bounds = np.concatenate([[0], np.cumsum(counts)])
    targets = patch_targets(counts, target)
    jobs = []
    for number in np.flatnonzero(counts):
        check_canceled(is_canceled)
        name = os.path.join(folder, f"patch-{number}")
        write_patch(name + ".npz", vertices, faces[order[bounds[number] : bounds[number + 1]]], cut, origin)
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
            except Exception as exc:  # noqa: BLE001 (any failure of a patch fails the run, with its words)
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


def _scaled(progress: Optional[Progress], lo: float, hi: float) -> Optional[Progress]:
    return None if progress is None else (lambda fraction: progress(lo + (hi - lo) * fraction))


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
) -> Tuple[np.ndarray, np.ndarray]:
    """The patches (count: `patches`, or from the memory) decimated towards OVERSHOOT * target (with `fast`, first
    by the fast engine) and joined: (vertices (n, 3) float64, faces (m, 3) int64).

    The patches are read from vertices (n, 3) and faces (m, 3) a block at a time, without a second whole copy.
    """
    if not options.preserve_boundary:
        raise MeshError(
            "Decimation in patches keeps the cuts between patches as preserved boundary: "
            "it needs the boundary preserved"
        )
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
                        "Each patch first reduced by {} {} to {:g} times its target, then by MeshLab's QECD to {:g} "
                        "times its share of {:,} faces",
                        ENGINE,
                        engine_version(),
                        FAST_FACTOR,
                        OVERSHOOT,
                        target,
                    )
                )
        started = time.perf_counter()
        run_patches(interpreter, jobs, workers, progress, is_canceled)
        joined = join_patches(vertices, cut, jobs)
    if log is not None:
        seconds = time.perf_counter() - started
        log(Message("Patches decimated and joined into {:,} faces in {:.0f} s", len(joined[1]), seconds))
    return joined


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
    """decimate_in_worker's levels, the first reduction made in patches, then one MeshLab pass over the joined
    mesh, its cuts free, to the first level's exact target and on through the other levels."""
    target = expected_faces(levels, len(faces))[0]
    joined = decimate_patches(
        interpreter,
        vertices,
        faces,
        target,
        options,
        _scaled(progress, 0.0, PATCH_PROGRESS),
        is_canceled,
        temp_dir,
        patches,
        log,
        fast,
    )
    return decimate_in_worker(
        interpreter,
        *joined,
        (DecimationStep(faces=target),) + tuple(levels[1:]),
        options,
        _scaled(progress, PATCH_PROGRESS, 1.0),
        is_canceled,
        on_level,
        temp_dir,
    )
