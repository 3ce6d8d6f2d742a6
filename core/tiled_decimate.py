"""QECD in spatial tiles, for meshes larger than one MeshLab process can hold.

The faces are split by their centroids into a grid of tiles. Each tile is
decimated by MeshLab's QECD in a worker process of its own, several at once,
with the boundary preserved: the vertices on a cut between tiles lie on the
tile's boundary, so MeshLab neither moves nor removes them (nor the outer
boundary's). The tiles stop at OVERSHOOT times their share of the first
level's target and are joined by the original ids of the cut vertices, so the
vertices shared along a cut are the input's own, once. A last MeshLab pass over
the joined mesh, where the cuts are interior again, reaches the exact target
and makes the rest of the levels. With the fast first reduction (TILED_FAST), each
tile is first brought down to FAST_FACTOR times its MeshLab target by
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

from .child import OnLevel, WorkerError, run_worker
from .decimate import QecdOptions, decimate_in_worker, describe_decimation_failure
from .errors import CancelCheck, Canceled, MeshError, Progress, check_canceled
from .fast_simplify import ENGINE, engine_version, fast_reduce
from .geometry import BLOCK, column_min
from .i18n import Message
from .levels import Level, expected_faces
from .resources import BYTES_PER_FACE_FAST, BYTES_PER_FACE_MESHLAB, available_memory

TASK = "tiled_decimate"  # this module, as the worker (core/worker.py) finds it
# tiles stop at this multiple of their share of the target; the final pass does the rest. At 1M -> 200k
# faces (bench_tiled_decimate), 2 left 1.5x the single pass's edges above 10 degrees, 3 left 1.1x
OVERSHOOT = 3.0
MAX_TILE_FACES = 4_000_000  # small enough for progress across tiles, large enough for few cuts
TILED_SHARE = 0.5  # tiling pays only when the tiles take away at least half of the faces
TILE_SHARE = 0.9  # of the tiles' progress; the joined mesh's final pass has the rest
# the fast first reduction stops a tile at this multiple of its MeshLab target (OVERSHOOT times its share)
FAST_FACTOR = 2.0
FAST_PROGRESS = 0.6  # of a tile's progress, once the fast reduction is done
# from two full tiles on, tiles with the fast first reduction take a fraction of a single pass's time and memory
AUTOMATIC_TILES_FACES = 2 * MAX_TILE_FACES


def tile_grid(count: int) -> Tuple[int, int]:
    """(columns, rows) with columns * rows == count, as square as the count allows."""
    rows = max(r for r in range(1, int(count**0.5) + 1) if count % r == 0)
    return count // rows, rows


def tile_bytes_per_face(fast: bool) -> int:
    """A tile worker's peak bytes a face of its tile: the fast engine's first, else MeshLab's."""
    return BYTES_PER_FACE_FAST if fast else BYTES_PER_FACE_MESHLAB


def worker_count(faces: int, tiles: int, available: Optional[int], fast: bool = False) -> int:
    """As many workers as cores, fewer when the memory cannot hold that many tiles at once."""
    cores = os.cpu_count() or 1
    tile_bytes = tile_bytes_per_face(fast) * -(-faces // tiles)
    fit = cores if available is None else max(1, available // max(tile_bytes, 1))
    return int(max(1, min(cores, tiles, fit)))


def tile_count(faces: int, available: Optional[int], fast: bool = False) -> int:
    """Tiles of at most MAX_TILE_FACES, each small enough for its worker, a multiple of the cores."""
    cores = os.cpu_count() or 1
    largest = MAX_TILE_FACES
    if available is not None:
        largest = max(1, min(largest, available // (cores * tile_bytes_per_face(fast))))
    return cores * max(1, -(-faces // (cores * largest)))


def grid_cuts(vertices: np.ndarray, grid: Tuple[int, int]) -> Tuple[np.ndarray, np.ndarray]:
    """The x (columns - 1,) and y (rows - 1,) of the cuts of a grid (columns, rows): quantiles of the vertices'
    coordinates (from a sample of a million), so the tiles hold about the same number of faces."""
    columns, rows = grid
    sample = vertices[:: max(1, len(vertices) // 1_000_000)]
    return (
        np.quantile(sample[:, 0], np.arange(1, columns) / columns),
        np.quantile(sample[:, 1], np.arange(1, rows) / rows),
    )


def assign_tiles(vertices: np.ndarray, faces: np.ndarray, grid: Tuple[int, int]) -> np.ndarray:
    """The tile (m,) int32 of each face (m, 3): the cell of the grid (columns, rows) its centroid lies in."""
    x_cuts, y_cuts = grid_cuts(vertices, grid)
    tile = np.empty(len(faces), dtype=np.int32)
    for lo in range(0, len(faces), BLOCK):
        block = np.asarray(faces[lo : lo + BLOCK])
        centre = sum(np.asarray(vertices[block[:, k], :2]) for k in range(3)) / 3.0
        tile[lo : lo + BLOCK] = np.searchsorted(x_cuts, centre[:, 0]) * grid[1] + np.searchsorted(y_cuts, centre[:, 1])
    return tile


def cut_vertices(faces: np.ndarray, tile: np.ndarray, count: int) -> np.ndarray:
    """Whether (count,) bool each vertex has faces in more than one tile.

    One corner's tile is written per vertex (any one of them wins); a vertex is on
    a cut exactly when some corner of it lies in another tile.
    """
    some_tile = np.full(count, -1, dtype=np.int32)
    cut = np.zeros(count, dtype=bool)
    for k in range(3):
        some_tile[faces[:, k]] = tile
    for k in range(3):
        cut[faces[:, k][some_tile[faces[:, k]] != tile]] = True
    return cut


def tile_targets(face_counts: np.ndarray, target: int) -> np.ndarray:
    """Each tile's target (t,): OVERSHOOT times its share of the first level's target, never above its faces."""
    total = max(int(face_counts.sum()), 1)
    return np.minimum(face_counts, np.ceil(face_counts * (OVERSHOOT * target / total))).astype(np.int64)


def write_tile(path: str, vertices: np.ndarray, faces: np.ndarray, cut: np.ndarray, origin: np.ndarray) -> None:
    """A tile's transfer file: its vertices relative to the mesh's origin, faces into them, the global id of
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
    """The worker's task: decimate one tile with its cut vertices kept (first by the fast engine when the job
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
        raise MeshError(f"{int((found < 0).sum()):,} vertices on the tile's cuts were moved or removed by MeshLab")
    global_ids[found] = ids[cut]
    with open(job["output"], "wb") as handle:
        np.savez(handle, vertices=result, faces=mesh.face_matrix().astype("<i4"), ids=global_ids)
    on_level(1, len(result), mesh.face_number())


# ---------------------------------------------------------------- the parent's side

SINGLE, TILED, TILED_FAST, AUTOMATIC = "single", "tiled", "tiled_fast", "automatic"
METHODS = (AUTOMATIC, SINGLE, TILED, TILED_FAST)  # the order of the algorithms' choice


def choose_method(
    faces: int,
    levels: Sequence[Level],
    options: QecdOptions,
    requested: str = AUTOMATIC,
    available: Optional[int] = None,
) -> Tuple[str, Message]:
    """(SINGLE, TILED or TILED_FAST, why, in the user's words): tiles on request, when one MeshLab would not
    fit, or from AUTOMATIC_TILES_FACES on (with the fast first reduction, as the tiles pay most there)."""
    target = expected_faces(levels, faces)[0]
    if requested == SINGLE:
        return SINGLE, Message("the single pass was asked for")
    if not options.preserve_boundary:
        return SINGLE, Message("tiles keep their cuts as preserved boundary, and the boundary is not preserved")
    if OVERSHOOT * target > TILED_SHARE * faces:
        return SINGLE, Message("the first level keeps {:.0%} of the faces, too many for tiles to pay", target / faces)
    if requested in (TILED, TILED_FAST):
        return requested, Message("tiles were asked for")
    needed = faces * BYTES_PER_FACE_MESHLAB
    if available is not None and needed > available:
        return TILED_FAST, Message(
            "the whole mesh would need about {:.1f} GiB in MeshLab, but only {:.1f} GiB is available",
            needed / 2**30,
            available / 2**30,
        )
    if faces >= AUTOMATIC_TILES_FACES:
        return TILED_FAST, Message(
            "from {:,} faces on, tiles with a fast first reduction take a fraction of a single pass's time and "
            "memory (a single pass would need about {:.1f} GiB)",
            AUTOMATIC_TILES_FACES,
            needed / 2**30,
        )
    return SINGLE, Message("the whole mesh fits in memory")


def _fast_target(faces: int, target: int) -> int:
    """A tile's target for the fast engine: FAST_FACTOR times its MeshLab target; 0 (none) when that is not
    below its faces. (Where tiles pay, OVERSHOOT * target <= TILED_SHARE * faces, it always is.)"""
    fast_target = int(FAST_FACTOR * target)
    return fast_target if fast_target < faces else 0


def write_tiles(
    folder: str,
    vertices: np.ndarray,
    faces: np.ndarray,
    tile: np.ndarray,
    cut: np.ndarray,
    target: int,
    options: QecdOptions,
    is_canceled: Optional[CancelCheck] = None,
    fast: bool = False,
) -> List[dict]:
    """One worker job per non-empty tile, its transfer file written in folder; with `fast`, each job's
    fast_target is FAST_FACTOR times its MeshLab target (0: no fast reduction)."""
    origin = column_min(vertices)
    order = np.argsort(tile, kind="stable")
    counts = np.bincount(tile, minlength=int(tile.max()) + 1)
    bounds = np.concatenate([[0], np.cumsum(counts)])
    targets = tile_targets(counts, target)
    jobs = []
    for number in np.flatnonzero(counts):
        check_canceled(is_canceled)
        name = os.path.join(folder, f"tile-{number}")
        write_tile(name + ".npz", vertices, faces[order[bounds[number] : bounds[number + 1]]], cut, origin)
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


def run_tiles(
    interpreter: str,
    jobs: Sequence[dict],
    workers: int,
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
) -> None:
    """Run the tile jobs, `workers` processes at once; every worker is killed within a poll of a cancel
    or of another tile's failure. Raises Canceled, or WorkerError naming the tile that failed."""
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
            except Exception as exc:  # noqa: BLE001 (any failure of a tile fails the run, with its words)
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
        raise WorkerError(f"Decimating tile {number + 1} of {len(jobs)} failed: {exc}")
    check_canceled(is_canceled)


def join_tiles(vertices: np.ndarray, cut: np.ndarray, jobs: Sequence[dict]) -> Tuple[np.ndarray, np.ndarray]:
    """The decimated tiles as one mesh (vertices (n, 3) float64, faces (m, 3) int64): the cut vertices are the
    input's own, once each, and every tile's faces refer to them by their original ids."""
    cut_ids = np.flatnonzero(cut)
    position = np.full(len(vertices), -1, dtype=np.int64)
    position[cut_ids] = np.arange(len(cut_ids))
    parts_vertices, parts_faces, offset = [np.asarray(vertices[cut_ids], dtype=np.float64)], [], len(cut_ids)
    for job in jobs:
        with np.load(job["output"]) as data:
            tile_vertices, tile_faces, ids = data["vertices"], data["faces"], data["ids"]
        free = ids < 0
        index = np.empty(len(ids), dtype=np.int64)
        index[~free] = position[ids[~free]]
        index[free] = offset + np.arange(int(free.sum()))
        offset += int(free.sum())
        parts_vertices.append(tile_vertices[free] + np.asarray(job["origin"]))
        parts_faces.append(index[tile_faces])
    return np.concatenate(parts_vertices), np.concatenate(parts_faces)


def _scaled(progress: Optional[Progress], lo: float, hi: float) -> Optional[Progress]:
    return None if progress is None else (lambda fraction: progress(lo + (hi - lo) * fraction))


def decimate_tiles(
    interpreter: str,
    vertices: np.ndarray,
    faces: np.ndarray,
    target: int,
    options: QecdOptions = QecdOptions(),  # noqa: B008 (a frozen dataclass)
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
    temp_dir: Optional[str] = None,
    tiles: Optional[int] = None,
    log: Optional[Callable[[Message], None]] = None,
    fast: bool = False,
) -> Tuple[np.ndarray, np.ndarray]:
    """The tiles (count: `tiles`, or from the memory) decimated towards OVERSHOOT * target (with `fast`, first
    by the fast engine) and joined: (vertices (n, 3) float64, faces (m, 3) int64).

    The tiles are read from vertices (n, 3) and faces (m, 3) a block at a time, without a second whole copy.
    """
    if not options.preserve_boundary:
        raise MeshError(
            "Decimation in tiles keeps the cuts between tiles as preserved boundary: it needs the boundary preserved"
        )
    available = available_memory()
    tile = assign_tiles(vertices, faces, tile_grid(tiles or tile_count(len(faces), available, fast)))
    cut = cut_vertices(faces, tile, len(vertices))
    with tempfile.TemporaryDirectory(prefix="tinedges-tiles-", dir=temp_dir) as folder:
        jobs = write_tiles(folder, vertices, faces, tile, cut, target, options, is_canceled, fast)
        del tile
        workers = worker_count(len(faces), len(jobs), available, fast)
        if log is not None:
            log(Message("{} tiles ({:,} vertices on the cuts), {} at once", len(jobs), int(cut.sum()), workers))
            if any(job["fast_target"] for job in jobs):
                log(
                    Message(
                        "Each tile first reduced by {} {} to {:g} times its target, then by MeshLab's QECD to {:g} "
                        "times its share of {:,} faces",
                        ENGINE,
                        engine_version(),
                        FAST_FACTOR,
                        OVERSHOOT,
                        target,
                    )
                )
        started = time.perf_counter()
        run_tiles(interpreter, jobs, workers, progress, is_canceled)
        joined = join_tiles(vertices, cut, jobs)
    if log is not None:
        seconds = time.perf_counter() - started
        log(Message("Tiles decimated and joined into {:,} faces in {:.0f} s", len(joined[1]), seconds))
    return joined


def decimate_tiled(
    interpreter: str,
    vertices: np.ndarray,
    faces: np.ndarray,
    levels: Sequence[Level],
    options: QecdOptions = QecdOptions(),  # noqa: B008 (a frozen dataclass)
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
    on_level: Optional[OnLevel] = None,
    temp_dir: Optional[str] = None,
    tiles: Optional[int] = None,
    log: Optional[Callable[[Message], None]] = None,
    fast: bool = False,
) -> List[Tuple[np.ndarray, np.ndarray]]:
    """decimate_in_worker's levels, the first reduction made in tiles, then one MeshLab pass over the joined
    mesh, its cuts free, to the first level's exact target and on through the other levels."""
    target = expected_faces(levels, len(faces))[0]
    joined = decimate_tiles(
        interpreter,
        vertices,
        faces,
        target,
        options,
        _scaled(progress, 0.0, TILE_SHARE),
        is_canceled,
        temp_dir,
        tiles,
        log,
        fast,
    )
    return decimate_in_worker(
        interpreter,
        *joined,
        (Level(faces=target),) + tuple(levels[1:]),
        options,
        _scaled(progress, TILE_SHARE, 1.0),
        is_canceled,
        on_level,
        temp_dir,
    )
