"""Cancel through the feedback, mid-run, for every long algorithm: the run returns within a
second, leaves no child process and no partial output, and the next run works."""

import os
import time

import pytest

from tests.helpers import hundred_k_mesh, mesh_and_cloud, worker_children

LATENCY = 1.0  # seconds from the cancel to the return


class CancelAt:
    """Feedback that cancels once the progress passes `percent` (and, if asked, the worker runs)."""

    def __init__(self, percent, need_worker=False):
        from qgis.core import QgsProcessingFeedback

        self.feedback = QgsProcessingFeedback()
        self.canceled_at = None
        self.workers = []
        self.feedback.progressChanged.connect(lambda value: self._maybe_cancel(value, percent, need_worker))

    def _maybe_cancel(self, value, percent, need_worker):
        if self.canceled_at is None and value > percent and (not need_worker or worker_children()):
            self.workers = worker_children()
            self.canceled_at = time.monotonic()
            self.feedback.cancel()


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    return mesh_and_cloud(tmp_path_factory.mktemp("cancel"), hundred_k_mesh(), cloud_size=400.0, cloud_spacing=1.0)


RUNS = {
    "tinedges:detectedges": (
        lambda i, o: {"INPUT": i["mesh"], "THRESHOLD": 0.0, "EDGES": o / "edges.gpkg", "FACES": o / "faces.gpkg"},
        30,
        False,
    ),
    "tinedges:anglehistogram": (
        lambda i, o: {"INPUT": i["mesh"], "OUTPUT_HTML": o / "report.html", "SUMMARY": o / "summary.csv"},
        20,
        False,
    ),
    "tinedges:triangulateground": (lambda i, o: {"INPUT": i["cloud"], "OUTPUT": o / "tin.ply"}, 20, False),
    "tinedges:decimatemesh": (
        lambda i, o: {
            "INPUT": i["mesh"],
            "LEVELS": "0.2, 0.2",
            "OUTPUT_FOLDER": o / "levels",
            "TABLE": o / "levels.csv",
        },
        34,
        True,
    ),
    "tinedges:edgehierarchy": (
        lambda i, o: {
            "INPUT": i["mesh"],
            "LEVELS": "0.2, 0.2",
            "THRESHOLD": 30.0,
            "LEVELS_FOLDER": o / "levels",
            "EDGES": o / "edges.gpkg",
            "SUMMARY": o / "summary.csv",
        },
        5,
        True,
    ),
}


@pytest.mark.parametrize("algorithm", sorted(RUNS))
def test_cancel_returns_promptly_and_cleanly(provider, inputs, tmp_path, algorithm):
    import processing
    from qgis.core import QgsProcessingException

    make_params, percent, need_worker = RUNS[algorithm]
    out = tmp_path / "out"
    out.mkdir()
    params = {k: str(v) if isinstance(v, os.PathLike) else v for k, v in make_params(inputs, out).items()}
    cancel = CancelAt(percent, need_worker)
    with pytest.raises(QgsProcessingException, match="^Canceled"):  # a canceled run is no success
        processing.run(algorithm, params, feedback=cancel.feedback)
    returned = time.monotonic()
    assert cancel.canceled_at is not None, "the run ended before the cancel point"
    assert returned - cancel.canceled_at < LATENCY
    assert os.listdir(out) == []
    assert worker_children() == []
    if need_worker:
        assert cancel.workers and not any(os.path.exists(f"/proc/{pid}") for pid in cancel.workers)

    again = processing.run(algorithm, params)  # QGIS stays usable: the same run now completes
    assert again and os.listdir(out)
