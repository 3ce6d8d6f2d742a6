"""Running the tiles on a Dask cluster (dask.distributed, an optional dependency).

The scheduler gets one task per tile. What a worker runs is shipped by value
(cloudpickle), so a worker needs no copy of the plugin under a package name:
only distributed, the plugin's core libraries (numpy, scipy, laspy with lazrs,
startinpy, and pymeshlab for levels) and the plugin folder, the tiles and the
output folder at the same paths as here (a shared file system).

A task cannot be stopped once it runs, and after a kill of QGIS's process
nothing here runs to cancel it, so a task keeps nothing of a run that has ended:
it writes its result under a temporary name (.tinedges-tmp-<this pid>-…) that
only this process, alive, renames into place, and it removes that file itself
when the run's lease, a file in the output folder that this process touches
while it waits, is gone (the run ended) or was last touched LEASE_SECONDS
before the result was written (the process was killed). Both times come from
the one file system, so the workers' clocks do not matter. What a killed run
left under its temporary names, the next run in that folder removes
(core/files.py).
"""

import os
import sys
import time

from .. import PLUGIN_DIR
from ..errors import MeshError
from ..files import publish, remove_quietly, temporary_name
from ..i18n import Message

CONNECT_SECONDS = 10
LOOK_SECONDS = 0.02
BEAT_SECONDS = 1.0  # how often a waiting run touches its lease
LEASE_SECONDS = 10.0  # a result written this long after the lease was last touched belongs to a killed run


def lease_held(lease: str, result: str) -> bool:
    """Whether the run that leased `lease` was alive when `result` was written: the lease is there and was
    touched at most LEASE_SECONDS before the result (both times are the file system's)."""
    try:
        return os.stat(result).st_mtime - os.stat(lease).st_mtime < LEASE_SECONDS
    except FileNotFoundError:
        return False


def run_on_worker(plugin_dir: str, job: dict, lease: str) -> dict:
    """On a Dask worker: import the plugin's core from its folder and run the tile job; its result is removed
    again when the run that submitted it has ended (lease_held)."""
    import importlib
    import sys as worker_sys

    parent, package = os.path.split(plugin_dir)
    if parent not in worker_sys.path:
        worker_sys.path.append(parent)
    try:
        module = importlib.import_module(f"{package}.core.region.job")
    except ImportError as exc:
        raise RuntimeError(
            f"This Dask worker cannot import the plugin from {plugin_dir} ({exc}): give every worker machine "
            f"the plugin folder at {plugin_dir} (a shared file system) and, in the Python that runs "
            "'dask worker', the plugin's libraries: pip install distributed numpy scipy laspy lazrs startinpy "
            "pymeshlab fast-simplification"
        ) from exc
    figures = module.run_tile(job)
    if not lease_held(lease, job["output"]):
        os.remove(job["output"])
        raise RuntimeError(f"The run that submitted tile {job['name']} has ended: its result is not kept")
    return figures


class DaskPool:
    """The tiles as tasks of a Dask cluster at `address` (tcp://host:8786)."""

    def __init__(self, address: str, connect_seconds: float = CONNECT_SECONDS):
        try:
            import cloudpickle
            from distributed import Client
        except ImportError as exc:
            raise MeshError(
                Message(
                    "Running on a Dask cluster needs the Python package 'distributed' ({}); install it as the "
                    "plugin's other libraries, or leave the scheduler empty",
                    exc,
                )
            ) from exc
        cloudpickle.register_pickle_by_value(sys.modules[__name__])
        try:
            self.client = Client(address, timeout=connect_seconds, set_as_default=False)
        except ValueError as exc:  # tcp://host:abc: distributed cannot parse it
            raise MeshError(
                Message("{} is not a Dask scheduler address such as tcp://192.168.1.10:8786: {}", address, exc)
            ) from exc
        except (OSError, TimeoutError) as exc:
            raise MeshError(Message("No Dask scheduler answers at {}: {}", address, exc)) from exc
        self.workers = len(self.client.scheduler_info().get("workers", {}))
        self._staged = {}  # future: (its temporary result, the result's path)
        self._lease, self._beaten = None, 0.0

    def submit(self, job, progress):
        if self._lease is None:
            self._lease = temporary_name(os.path.join(job["folder"], "dask-lease"))
            open(self._lease, "xb").close()
            self._beaten = time.monotonic()
        staged = {**job, "output": temporary_name(job["output"])}
        # a lambda, which pickle cannot send by name: the task goes by value (cloudpickle), so that neither
        # the scheduler nor a worker needs the plugin importable to read it (the scheduler reads task graphs)
        future = self.client.submit(
            lambda plugin_dir, tile_job, lease: run_on_worker(plugin_dir, tile_job, lease),
            PLUGIN_DIR,
            staged,
            self._lease,
            key=f"tile-{job['name']}-{os.path.basename(job['output'])}",
            pure=False,
        )
        self._staged[future] = (staged["output"], job["output"])
        return future

    def wait(self, futures, timeout):
        """The futures done within timeout seconds (looked at every LOOK_SECONDS: no default client needed),
        the results of the finished ones in place."""
        deadline = time.monotonic() + timeout
        while True:
            self._beat()
            done = {future for future in futures if future.done()}
            if done or time.monotonic() >= deadline:
                for future in done:
                    staged, result = self._staged.pop(future)
                    if future.status == "finished":
                        publish(staged, result)
                return done
            time.sleep(LOOK_SECONDS)

    def _beat(self):
        if self._lease is not None and time.monotonic() - self._beaten >= BEAT_SECONDS:
            os.utime(self._lease)
            self._beaten = time.monotonic()

    def close(self, cancel=False):
        """Cancel every task of the run, however it ends, and disconnect; a task that still runs (a worker
        cannot stop it) finds the lease gone and keeps nothing."""
        self.client.cancel(list(self._staged), force=True)
        self.client.close()
        for staged, _ in self._staged.values():
            remove_quietly(staged)
        if self._lease is not None:
            remove_quietly(self._lease)
