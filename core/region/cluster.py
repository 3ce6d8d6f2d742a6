"""Running the tiles on a Dask cluster (dask.distributed, an optional dependency).

The scheduler gets one task per tile. What a worker runs is shipped by value
(cloudpickle), so a worker needs no copy of the plugin under a package name:
only distributed, the plugin's core libraries (numpy, scipy, laspy with lazrs,
startinpy, and pymeshlab for levels) and the plugin folder, the tiles and the
output folder at the same paths as here (a shared file system).
"""

import os
import sys
import time

from .. import PLUGIN_DIR
from ..errors import MeshError
from ..i18n import Message

CONNECT_SECONDS = 10
LOOK_SECONDS = 0.02


def run_on_worker(plugin_dir: str, job: dict) -> dict:
    """On a Dask worker: import the plugin's core from its folder and run the tile job."""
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
    return module.run_tile(job)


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
        self._futures = []

    def submit(self, job, progress):
        # a lambda, which pickle cannot send by name: the task goes by value (cloudpickle), so that neither
        # the scheduler nor a worker needs the plugin importable to read it (the scheduler reads task graphs)
        future = self.client.submit(
            lambda plugin_dir, tile_job: run_on_worker(plugin_dir, tile_job),
            PLUGIN_DIR,
            job,
            key=f"tile-{job['name']}-{os.path.basename(job['output'])}",
            pure=False,
        )
        self._futures.append(future)
        return future

    def wait(self, futures, timeout):
        """The futures done within timeout seconds (looked at every LOOK_SECONDS: no default client needed)."""
        deadline = time.monotonic() + timeout
        while True:
            done = {future for future in futures if future.done()}
            if done or time.monotonic() >= deadline:
                return done
            time.sleep(LOOK_SECONDS)

    def close(self, cancel=False):
        """Cancel every task of the run, however it ends (a worker still running one after a failure would
        write its tile later), and disconnect."""
        self.client.cancel(self._futures, force=True)
        self.client.close()
