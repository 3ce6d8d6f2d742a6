"""core.split_delaunay: the TIN on two cores equals the one-process TIN and scipy's; failed checks fall back."""

import subprocess
import time

import numpy as np
import pytest

from tests.helpers import (
    REAL_SAMPLES,
    SJTSK,
    face_set,
    jittered_grid,
    scipy_faces,
    shared_sample,
    worker_children,
    xy_cross,
)
from tin_edge_detection.core import split_delaunay
from tin_edge_detection.core import triangulate as triangulate_module
from tin_edge_detection.core.errors import Canceled
from tin_edge_detection.core.pointcloud import read_class_points
from tin_edge_detection.core.triangulate import TWO_CORES, triangulate
from tin_edge_detection.core.workers.interpreter import find_interpreter
from tin_edge_detection.core.workers.launch import WORKER, clean_environment


@pytest.fixture
def split_always(monkeypatch):
    """Split even the small meshes of the tests; returns the interpreter for the second process."""
    monkeypatch.setattr(triangulate_module, "SPLIT_MIN_POINTS", 0)
    return find_interpreter()


def with_gap(points, centre, radius):
    """The points without a round gap (a building, a pond) at centre."""
    return points[np.hypot(*(points[:, :2] - centre).T) > radius]


def xy_face_set(tin):
    """The faces by their corners' XY, which do not depend on the vertex order."""
    corners = tin.vertices[tin.faces][:, :, :2]
    return {tuple(sorted(map(tuple, face))) for face in corners.tolist()}


def _grid():
    return jittered_grid(90, 70, spacing=0.5, seed=3, origin=SJTSK)


def _gap_across_seam():
    grid = _grid()
    seam = np.quantile(grid[:, 0], split_delaunay.WEST_SHARE)
    return with_gap(grid, (seam, SJTSK[1] + 17.0), 6.0)


def _circle_and_inside():
    t = np.linspace(0, 2 * np.pi, 300, endpoint=False)
    return np.vstack(
        [
            np.column_stack([np.cos(t) * 50.0, np.sin(t) * 50.0, np.zeros(300)]),
            jittered_grid(40, 40, spacing=2.0, seed=5, origin=(-40.0, -40.0)),
        ]
    )


TERRAINS = {  # each built when a test runs, not when the tests are collected
    "jittered grid (S-JTSK)": _grid,
    "gap across the seam": _gap_across_seam,
    "tall and narrow": lambda: jittered_grid(12, 400, seed=4),
    "points on a circle and inside": _circle_and_inside,
}


@pytest.mark.slow
@pytest.mark.parametrize("name", list(TERRAINS))
def test_two_processes_give_the_one_process_tin(split_always, name):
    points = TERRAINS[name]()
    one = triangulate(points, peel_hull_faces=False)
    two = triangulate(points, interpreter=split_always, peel_hull_faces=False)
    assert two.note == TWO_CORES
    assert len(two.faces) == len(one.faces) == len(scipy_faces(two.vertices))
    assert xy_face_set(two) == xy_face_set(one)
    assert face_set(two.faces) == face_set(scipy_faces(two.vertices))  # an independent Delaunay
    assert (xy_cross(two.vertices, two.faces) > 0).all()  # counter-clockwise, normals up
    assert np.array_equal(np.unique(two.vertices, axis=0), np.unique(one.vertices, axis=0))


@pytest.mark.parametrize("split", [False, True])
def test_overwritten_points_hold_the_same_tin(split_always, split):
    # with duplicates, so that the vertices are fewer than the points and the rows move
    points = np.concatenate([jittered_grid(60, 50, seed=4, origin=SJTSK)] * 2)
    interpreter = split_always if split else None
    given = points.copy()
    one = triangulate(points, interpreter=interpreter, peel_hull_faces=False)
    assert np.array_equal(points, given)  # by default the caller's points stay as they were
    two = triangulate(points, interpreter=interpreter, peel_hull_faces=False, overwrite_points=True)
    assert two.note == one.note == (TWO_CORES if split else "")
    assert np.shares_memory(two.vertices, points)  # no second copy of the points
    assert np.array_equal(two.vertices, one.vertices) and np.array_equal(two.faces, one.faces)


@pytest.mark.slow
def test_cocircular_grid_is_triangulated_either_way(split_always):
    # exact cell centres: every quad is cocircular, so either diagonal is Delaunay and the
    # halves may choose differently; the merge's checks pass or the fallback runs
    xx, yy = np.meshgrid(np.arange(120.0), np.arange(80.0))
    points = np.column_stack([xx.ravel(), yy.ravel(), np.sin(xx.ravel() / 9.0)])
    two = triangulate(points, interpreter=split_always)
    assert two.note == TWO_CORES or str(two.note).startswith("Triangulated in one process")
    assert len(two.faces) == 2 * (120 - 1) * (80 - 1)
    assert np.allclose(xy_cross(two.vertices, two.faces), 1.0)  # every face half a cell, counter-clockwise


@pytest.mark.slow
def test_a_wrong_half_fails_the_checks_and_falls_back(split_always, monkeypatch):
    # a negative margin keeps triangles whose circles cross the seam: the merge must notice
    monkeypatch.setattr(split_delaunay, "SEAM_MARGIN", -0.05)
    points = TERRAINS["jittered grid (S-JTSK)"]()
    two = triangulate(points, interpreter=split_always)
    assert str(two.note).startswith("Triangulated in one process: the split over two cores failed")
    assert xy_face_set(two) == xy_face_set(triangulate(points))


def test_merge_raises_when_the_halves_overlap():
    vertices = jittered_grid(40, 30, seed=8)
    seam = split_delaunay.seam_x(vertices)
    half = split_delaunay.triangulate_half(vertices, seam, True, margin=-1e3)  # the whole TIN, all "kept"
    with pytest.raises(split_delaunay.SplitFailed, match="faces where a TIN of these points has"):
        split_delaunay.merge(vertices, [(0, *half[:3]), (0, *half[:3])])


def test_a_second_process_that_fails_falls_back(split_always, tmp_path):
    failing = tmp_path / "python"
    failing.write_text("#!/bin/sh\necho 'no startinpy here' >&2\nexit 1\n")
    failing.chmod(0o755)
    points = TERRAINS["tall and narrow"]()
    two = triangulate(points, interpreter=str(failing))
    assert "the second process failed" in str(two.note) and "no startinpy here" in str(two.note)
    assert xy_face_set(two) == xy_face_set(triangulate(points))


def test_an_unwritable_temporary_folder_is_a_failed_split(split_always, tmp_path):
    not_a_folder = tmp_path / "file"
    not_a_folder.write_text("")
    with pytest.raises(split_delaunay.SplitFailed, match="the files for the second process"):
        split_delaunay.triangulate_split(jittered_grid(30, 30), split_always, temp_dir=str(not_a_folder))


@pytest.mark.slow
def test_cancel_kills_the_second_process(split_always, monkeypatch):
    monkeypatch.setattr(split_delaunay, "WEST_SHARE", 0.9)  # the child outlasts this process's half
    points = jittered_grid(400, 400, seed=9)
    calls = []

    def cancel_once_the_child_runs():
        calls.append(time.perf_counter())
        return len(calls) > 1 and bool(worker_children())

    with pytest.raises(Canceled):
        triangulate(points, is_canceled=cancel_once_the_child_runs, interpreter=split_always)
    assert worker_children() == []
    assert triangulate(points[:1000], interpreter=split_always).note == TWO_CORES  # the next run works


def test_worker_refuses_an_unknown_task():
    done = subprocess.run(
        [find_interpreter(), WORKER, '{"task": "os"}'], capture_output=True, text=True, env=clean_environment()
    )
    assert done.returncode == 1 and "Unknown task 'os'" in done.stderr


@pytest.mark.slow
@pytest.mark.realdata
@pytest.mark.parametrize("name", REAL_SAMPLES)
def test_real_samples_split_as_in_one_process(split_always, name):
    xyz = read_class_points(shared_sample(name)).xyz
    two = triangulate(xyz, interpreter=split_always)
    assert two.note == TWO_CORES
    assert xy_face_set(two) == xy_face_set(triangulate(xyz))
