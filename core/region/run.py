"""Running the tiles of a region: in local worker children or on a Dask cluster, with resume and cancel.

QGIS's process only schedules: each tile runs elsewhere (a plain Python, where
pymeshlab may be imported and heavy memory is the child's), reads its tiles by
path and writes its result into the output folder. The manifest is updated
here, after each finished tile, so a rerun skips them. A failed tile is
reported and the others go on; the run then raises TilesFailed naming every
failed tile, before anything is merged.
"""

import concurrent.futures
import os
import threading
from dataclasses import dataclass
from typing import Callable, List, Optional, Sequence

from ..errors import CancelCheck, MeshError, Progress, check_canceled
from ..i18n import Message
from .job import TASK, TileParams, read_figures
from .layout import Tile, halo_box, region_bounds, sources
from .manifest import Manifest, input_signature

POLL_SECONDS = 0.2  # how often the schedule looks at cancel and progress: a cancel stops it within a second
# a tile's peak in its worker, per point of the tile and its halo: 993 MiB measured for 1M points and a 50 m halo
# (1.21M points, no levels; bench/RESULTS.md); levels add MeshLab's share for the TIN's two faces a point
BYTES_PER_TILE_POINT = 900


class TilesFailed(MeshError):
    """Some tiles failed; the message lists each with its error. The others are done and in the manifest."""


EMPTY_TILE = "has no point of class"  # core.pointcloud's words for a file without a point of the classes kept


@dataclass(frozen=True)
class TileOutcome:
    name: str
    result: str  # path of its .npz
    figures: dict
    skipped: bool = False  # done by an earlier run with the same parameters
    error: str = ""  # why the tile failed; empty when it is done


def local_workers(
    tiles: Sequence[Tile],
    levels: bool = False,
    halo_share: float = 0.25,
    available: Optional[int] = None,
) -> int:
    """Worker children to run at once: one per core, fewer when memory would not hold that many tiles."""
    from ..resources import BYTES_PER_FACE_DECIMATE, available_memory

    available = available_memory() if available is None else available
    cores = os.cpu_count() or 1
    per_point = BYTES_PER_TILE_POINT + (2 * BYTES_PER_FACE_DECIMATE if levels else 0)
    largest = max(t.points for t in tiles) * (1 + halo_share) * per_point
    if available is None or largest <= 0:
        return cores
    return max(1, min(cores, int(available // largest)))


class LocalPool:
    """Each tile as a worker-child job (core/workers/worker.py), up to `workers` at once; cancel kills the children."""

    def __init__(self, interpreter: str, workers: int):
        self.interpreter = interpreter
        self.workers = workers
        self._executor = concurrent.futures.ThreadPoolExecutor(max_workers=workers)
        self._stop = threading.Event()

    def submit(self, job, progress):
        from ..workers.launch import run_worker

        return self._executor.submit(run_worker, self.interpreter, job, progress, self._stop.is_set)

    def wait(self, futures, timeout):
        return concurrent.futures.wait(futures, timeout, concurrent.futures.FIRST_COMPLETED)[0]

    def close(self, cancel=False):
        if cancel:
            self._stop.set()
        self._executor.shutdown(wait=True, cancel_futures=cancel)


def tile_job(
    tiles: Sequence[Tile],
    tile: Tile,
    params: TileParams,
    folder: str,
    result_path: str,
    meshes_folder: Optional[str] = None,
    crs: str = "",
) -> dict:
    """The JSON job of one tile: what it reads, where its core and the region lie, where it writes."""
    return {
        "task": TASK,
        "name": tile.name,
        "folder": folder,
        "output": result_path,
        "sources": sources(tiles, tile, params.halo),
        "read_box": list(halo_box(tile, params.halo)),
        "region": list(region_bounds(tiles)),
        "core": list(tile.core),
        "params": params.as_job(),
        "meshes": meshes_folder,
        "crs": crs,
    }


def _schedule(tiles, params, folder, manifest, meshes_folder, crs):
    """(outcomes of tiles done before, {name: (job, signature)} of those to run)."""
    done, todo = [], {}
    for tile in tiles:
        job = tile_job(tiles, tile, params, folder, manifest.result_path(tile.name), meshes_folder, crs)
        signature = input_signature(job["sources"])
        if manifest.done(tile.name, signature):
            done.append(TileOutcome(tile.name, job["output"], manifest.figures(tile.name), True))
        else:
            todo[tile.name] = (job, signature)
    return done, todo


def _finish(future, name, todo, manifest, failures):
    """The outcome of a finished tile: recorded in the manifest when done, its error kept when it failed."""
    job, signature = todo[name]
    try:
        future.result()
        figures = read_figures(job["output"])
    except Exception as exc:  # a tile's failure, of whatever kind, is reported and the others go on
        error = str(exc).strip() or type(exc).__name__
        if EMPTY_TILE not in error:  # a tile without the classes kept (water) adds nothing: the rest merges
            failures[name] = error
        return TileOutcome(name, job["output"], {}, error=error)
    manifest.record(name, signature, figures)
    return TileOutcome(name, job["output"], figures)


def run_region(
    tiles: Sequence[Tile],
    params: TileParams,
    folder: str,
    pool,
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
    log: Optional[Callable[["TileOutcome"], None]] = None,
    meshes_folder: Optional[str] = None,
    crs: str = "",
) -> List["TileOutcome"]:
    """Run every tile not done yet on the pool; the outcomes of all tiles in layout order.

    log(outcome) is called once per tile as it finishes (skipped ones first).
    Raises Canceled after a cancel (running tiles are stopped, scheduled ones
    never start) and TilesFailed when some tiles failed.
    """
    report, tell = progress or (lambda fraction: None), log or (lambda outcome: None)
    os.makedirs(folder, exist_ok=True)
    if meshes_folder:
        os.makedirs(meshes_folder, exist_ok=True)
    manifest = Manifest(folder, params.as_job())
    outcomes, todo = _schedule(tiles, params, folder, manifest, meshes_folder, crs)
    for outcome in outcomes:
        tell(outcome)
    fractions, failures, pending = dict.fromkeys(todo, 0.0), {}, {}
    try:
        for name, (job, _) in todo.items():
            pending[pool.submit(job, lambda f, name=name: fractions.__setitem__(name, f))] = name
        while pending:
            check_canceled(is_canceled)
            for future in pool.wait(list(pending), POLL_SECONDS):
                name = pending.pop(future)
                fractions[name] = 1.0
                outcome = _finish(future, name, todo, manifest, failures)
                outcomes += [] if outcome.error else [outcome]
                tell(outcome)
            report((len(tiles) - len(todo) + sum(fractions.values())) / len(tiles))
    except BaseException:
        pool.close(cancel=True)
        raise
    pool.close()
    if failures:
        each = "; ".join(f"{name}: {error}" for name, error in sorted(failures.items()))
        raise TilesFailed(Message("{} of {} tiles failed; nothing was merged. {}", len(failures), len(tiles), each))
    order = {tile.name: number for number, tile in enumerate(tiles)}
    return sorted(outcomes, key=lambda outcome: order[outcome.name])
