"""core.levels and core.decimate: level sequences, the worker process and MeshLab's QECD.

pytest-qgis loads QGIS into this process and pymeshlab cannot share a process
with it, so every pymeshlab call here happens in a child: the plugin's worker,
or an independent pymeshlab script run with /usr/bin/python3.
"""

import json
import os
import re
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from scipy.spatial import Delaunay, cKDTree

from probes import alive, worker_descendants
from synthetic import grid_mesh, terrace_quarry_terrain
from tests import PLUGIN_PATH
from tests.helpers import (
    CRASHING_JOB,
    DEFAULT_QECD,
    NO_PYMESHLAB,
    direct_pymeshlab,
    fake_python,
    hundred_k_mesh,
    worker_children,
)
from tin_edge_detection.core import decimate
from tin_edge_detection.core import outline as outline_module
from tin_edge_detection.core.decimate import (
    EXT_LIBS,
    QecdOptions,
    check_pymeshlab,
    decimate_in_worker,
)
from tin_edge_detection.core.errors import Canceled, MeshError
from tin_edge_detection.core.levels import DecimationStep, expected_faces, parse_levels
from tin_edge_detection.core.outline import outline, outline_deviation, outline_figures
from tin_edge_detection.core.segments import Segments, point_segment_distance
from tin_edge_detection.core.workers.interpreter import (
    INTERPRETER_SETTING_LABEL,
    find_interpreter,
    python_version,
    running_version,
)
from tin_edge_detection.core.workers.launch import WORKER, WorkerError, clean_environment, run_worker

NATIONAL_GRID_SHIFT = np.array([-5.0e5, -1.2e6, 0.0])  # S-JTSK-like easting and northing


def disc_mesh(radius=50.0, spacing=1.0):
    """A hill on a disc: rings of points triangulated by Delaunay; the outer ring is the boundary."""
    points = [np.zeros((1, 2))]
    for r in np.arange(spacing, radius + spacing / 2, spacing):
        n = round(2 * np.pi * r / spacing)
        angle = (np.arange(n) + 0.5 * (round(r / spacing) % 2)) * 2 * np.pi / n
        points.append(np.column_stack([r * np.cos(angle), r * np.sin(angle)]))
    xy = np.vstack(points)
    faces = Delaunay(xy).simplices.astype(np.int64)
    e1, e2 = xy[faces[:, 1]] - xy[faces[:, 0]], xy[faces[:, 2]] - xy[faces[:, 0]]
    clockwise = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0] < 0
    faces[clockwise] = faces[clockwise][:, [0, 2, 1]]
    z = 5 * np.sin(xy[:, 0] / 7) + 3 * np.cos(xy[:, 1] / 5)
    return np.column_stack([xy, z]), faces


def boundary_vertices(faces):
    edges = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    unique, counts = np.unique(edges, axis=0, return_counts=True)
    return np.unique(unique[counts == 1])


# ---------------------------------------------------------------- level sequences


def test_paper_sequence_parses_into_a_count_then_shares():
    levels = parse_levels("1000000, 0.2, 0.2, 0.2, 0.2")
    assert levels == (DecimationStep(faces=1000000),) + (DecimationStep(share=0.2),) * 4
    assert [level.text for level in levels] == ["1000000", "0.2", "0.2", "0.2", "0.2"]


@pytest.mark.parametrize(
    "text, expected",
    [
        ("0.1; 0.1 0.1", (DecimationStep(share=0.1),) * 3),
        ("20 %, 5%", (DecimationStep(share=0.2), DecimationStep(share=0.05))),
        ("1e6", (DecimationStep(faces=1000000),)),
        ("1", (DecimationStep(faces=1),)),
        ("  500,  ", (DecimationStep(faces=500),)),
    ],
)
def test_level_forms(text, expected):
    assert parse_levels(text) == expected


@pytest.mark.parametrize(
    "text, message",
    [
        ("", "empty"),
        (" , ", "empty"),
        ("0.2, abc", "Level 2 ('abc') is not a number"),
        ("0", "Level 1 ('0') must be"),
        ("-5", "Level 1 ('-5') must be"),
        ("nan", "Level 1 ('nan') must be"),
        ("1.5", "neither a face count"),
        ("100%", "between 0 and 100"),
    ],
)
def test_bad_levels_say_what_is_wrong(text, message):
    with pytest.raises(MeshError, match=message.replace("(", r"\(").replace(")", r"\)")):
        parse_levels(text)


def test_expected_faces_follow_the_paper():
    # quarry sequence 2: 49,493,434 faces, then 1,000,000 and 10 % three times
    assert expected_faces(parse_levels("1000000, 0.1, 0.1, 0.1"), 49_493_434) == [1000000, 100000, 10000, 1000]
    # a target above the faces there are leaves the mesh as it is
    assert expected_faces(parse_levels("500, 0.5"), 100) == [100, 50]


# ---------------------------------------------------------------- the child process


def test_clean_environment_drops_qgis_qt_and_python_paths():
    environ = {
        "PATH": "/usr/bin",
        "HOME": "/home/u",
        "LANG": "sk_SK.UTF-8",
        "TMPDIR": "/tmp/x",
        "LC_NUMERIC": "C",
        "QGIS_PREFIX_PATH": "/usr",
        "QGIS_PLUGINPATH": "/p",
        "QT_QPA_PLATFORM": "offscreen",
        "QT_PLUGIN_PATH": "/q",
        "PYTHONPATH": "/x",
        "PYTHONHOME": "/y",
        "LD_LIBRARY_PATH": "/z",
        "GDAL_DATA": "/g",
        "PROJ_LIB": "/proj",
        "PROJ_DATA": "/proj",
        "PYTHONDONTWRITEBYTECODE": "1",
    }
    env = clean_environment(environ)
    # without PYTHONDONTWRITEBYTECODE the child would write .pyc files into the plugin folder
    assert set(env) == {"PATH", "HOME", "LANG", "TMPDIR", "LC_NUMERIC", "PYTHONIOENCODING", "PYTHONDONTWRITEBYTECODE"}
    assert env["PATH"] == "/usr/bin" and env["LANG"] == "sk_SK.UTF-8"


def test_interpreter_is_found_beside_this_python_and_matches_its_version():
    interpreter = find_interpreter()
    assert python_version(interpreter) == running_version()
    import sys

    assert interpreter.startswith((sys.prefix, sys.base_prefix))


def test_an_override_that_does_not_run_is_refused(tmp_path):
    with pytest.raises(WorkerError, match=re.escape(INTERPRETER_SETTING_LABEL) + " does not run"):
        find_interpreter(str(tmp_path / "no-python"))


@pytest.mark.skipif(not os.path.isdir("/proc"), reason="finds the processes in Linux's /proc")
def test_the_pymeshlab_check_ends_with_the_process_that_started_it(tmp_path):
    """A killed QGIS leaves no check behind, though the check has no job pipe to watch (the kernel ends it)."""
    (tmp_path / "pymeshlab").mkdir()
    (tmp_path / "pymeshlab" / "__init__.py").write_text("import time\ntime.sleep(60)\n")  # an import that lasts
    slow = fake_python(
        str(tmp_path),
        "slow-import",
        f'import runpy, sys; sys.path.insert(0, "{tmp_path}"); sys.argv = sys.argv[1:]; '
        'runpy.run_path(sys.argv[0], run_name="__main__")',
        check_too=True,
    )
    parent = subprocess.Popen(
        [
            sys.executable,
            "-c",
            f"from tin_edge_detection.core.decimate import check_pymeshlab; check_pymeshlab({slow!r})",
        ],
        env={**os.environ, "PYTHONPATH": PLUGIN_PATH},
    )
    deadline = time.monotonic() + 60
    while not (checks := worker_descendants(parent.pid)) and time.monotonic() < deadline:
        time.sleep(0.02)
    time.sleep(0.5)  # the check is importing pymeshlab
    parent.kill()
    parent.wait()
    killed = time.monotonic()
    while any(map(alive, checks)) and time.monotonic() - killed < 1.0:
        time.sleep(0.02)
    outlived = [pid for pid in checks if alive(pid)]
    for pid in outlived:  # no sleeper left behind by a failure
        os.kill(pid, signal.SIGKILL)
    assert checks and not outlived


def test_worker_check_sees_pymeshlab_without_importing_qgis():
    check_pymeshlab(find_interpreter())
    probe = (
        "import runpy, sys\n"
        f"sys.argv = [{WORKER!r}, '--check']\n"
        "try:\n"
        "    runpy.run_path(sys.argv[0], run_name='__main__')\n"
        "except SystemExit as exit:\n"
        "    assert exit.code == 0, exit.code\n"
        "print(sorted({m.split('.')[0] for m in sys.modules} & {'qgis', 'PyQt5', 'PyQt6', 'pymeshlab'}))\n"
    )
    done = subprocess.run([find_interpreter(), "-c", probe], capture_output=True, text=True, env=clean_environment())
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip().splitlines()[-1] == "['pymeshlab']"


def test_worker_reads_a_job_from_argv_and_streams_lines(tmp_path):
    vertices, faces = terrace_quarry_terrain(size=40.0, spacing=1.0)
    decimate.save_arrays(tmp_path / "input.npz", vertices, faces)
    job = {
        "input": str(tmp_path / "input.npz"),
        "folder": str(tmp_path),
        "levels": [{"faces": 1000, "share": 0.0}, {"faces": 0, "share": 0.5}],
        "options": {"preserve_boundary": True},
    }
    done = subprocess.run(
        [find_interpreter(), WORKER, json.dumps(job)], capture_output=True, text=True, env=clean_environment()
    )
    assert done.returncode == 0, done.stderr
    lines = done.stdout.split("\n")
    assert lines[0] == f"PROGRESS {decimate.LOADED:.6f}"
    levels = [line.split() for line in lines if line.startswith("LEVEL")]
    assert [(int(n), int(f), int(removed)) for _, n, _, f, removed, _ in levels] == [(1, 1000, 0), (2, 500, 0)]
    assert lines[-2:] == ["PROGRESS 1.000000", ""]
    level_vertices, level_faces = decimate.load_arrays(decimate.level_path(str(tmp_path), 2))
    assert len(level_faces) == 500 and level_faces.max() < len(level_vertices)


def without_back_to_back_pairs(vertices, faces):
    """The faces whose three corners no other face has, and the vertices they use, in order."""
    _, group, count = np.unique(np.sort(faces, axis=1), axis=0, return_inverse=True, return_counts=True)
    kept = faces[count[group.ravel()] == 1]
    used = np.unique(kept)
    return vertices[used], np.searchsorted(used, kept)


@pytest.mark.slow
def test_levels_match_a_direct_pymeshlab_call(tmp_path):
    vertices, faces = hundred_k_mesh()
    progress = []
    levels = decimate_in_worker(find_interpreter(), vertices, faces, parse_levels("0.2, 0.2"), progress=progress.append)
    direct = direct_pymeshlab(
        tmp_path,
        vertices,
        faces,
        [{"targetperc": 0.2}] * 2,
        **DEFAULT_QECD,
    )
    # with the outline weighted MeshLab leaves no back-to-back pair of faces here (with it locked it left
    # one at the second level: test_a_level_loses_both_sides_of_a_flap_and_one_of_a_duplicate)
    assert [len(f) for _, f in direct] == [len(without_back_to_back_pairs(*d)[1]) for d in direct]
    assert [len(f) for _, f in levels] == [len(f) for _, f in direct]
    for (v, f), (dv, df) in zip(levels, direct):
        np.testing.assert_array_equal(f, df)
        np.testing.assert_allclose(v, dv, rtol=0, atol=1e-9)
    # "about 20k and then 4k": MeshLab stops at or just below its target
    first, second = (len(f) for _, f in levels)
    assert 0.19 * len(faces) <= first <= 0.2 * len(faces)
    assert 0.19 * first <= second <= 0.2 * first
    n = len(faces)
    assert progress == [decimate.LOADED, pytest.approx(decimate.LOADED + (1 - decimate.LOADED) * n / (n + n // 5)), 1.0]


@pytest.mark.slow
def test_preserve_boundary_keeps_every_boundary_vertex_of_a_disc():
    vertices, faces = disc_mesh()
    boundary = vertices[boundary_vertices(faces)]
    assert len(boundary) == 314
    interpreter = find_interpreter()

    def surviving(options):
        ((out_vertices, out_faces),) = decimate_in_worker(
            interpreter, vertices, faces, [DecimationStep(share=0.1)], options
        )
        distance, _ = cKDTree(out_vertices).query(boundary)
        return int((distance < 1e-9).sum()), len(boundary_vertices(out_faces)), len(out_faces)

    kept, out_boundary, out_faces = surviving(QecdOptions(preserve_boundary=True))
    assert (kept, out_boundary) == (len(boundary), len(boundary))
    assert out_faces <= 0.1 * len(faces)
    kept_without, _, _ = surviving(QecdOptions(preserve_boundary=False, boundary_weight=1.0))
    assert kept_without < 0.5 * len(boundary)


def test_a_coarse_level_reaches_its_target_with_the_outline_weighted_not_locked():
    """Locked, the disc's 314 outline vertices keep a level of 1 % at 314 faces, a fan from one vertex
    (F = 2V - B - 2); weighted (the default), it reaches its target and its outline stays a polygon close
    to the circle."""
    vertices, faces = disc_mesh()
    target = int(0.01 * len(faces))
    interpreter = find_interpreter()
    ((_, locked),) = decimate_in_worker(
        interpreter, vertices, faces, [DecimationStep(share=0.01)], QecdOptions(preserve_boundary=True)
    )
    assert (len(locked), target) == (314, 157)
    ((level_vertices, level_faces),) = decimate_in_worker(interpreter, vertices, faces, [DecimationStep(share=0.01)])
    assert target - 2 <= len(level_faces) <= target
    figures = outline_figures([(vertices, faces), (level_vertices, level_faces)])
    assert figures[0] == (314, 0.0) and figures[1][0] < 314
    # a regular polygon of k vertices in a circle of 50 m strays 50 (1 - cos(pi / k)) from it
    assert 0 < figures[1][1] < 50 * (1 - np.cos(np.pi / 12))


def test_the_outline_may_stray_as_far_as_each_levels_match_tolerance():
    """A grid of 1 m squares (median edge 1 m): level 1 of a quarter of the faces has edges of about 2 m, so
    it may stray 1 m (half of it), level 2 of another quarter 2 m, and level 3 of 1/64 is bounded at five
    of level 1's median edges (10 m, not 16 m)."""
    x = np.arange(0.0, 81.0)
    vertices, faces = grid_mesh(x, x, np.zeros((81, 81)))
    levels = [DecimationStep(faces=len(faces) // 4), DecimationStep(share=0.25), DecimationStep(share=1 / 64)]
    assert len(faces) == 12800
    assert decimate.allowed_deviations(vertices, faces, levels) == [1.0, 2.0, 10.0]


def test_the_outline_rule_raises_the_weight_until_the_outline_stays_within_its_tolerance():
    vertices, faces = disc_mesh()
    interpreter = find_interpreter()
    steps = [DecimationStep(share=0.01)]
    allowed = decimate.allowed_deviations(vertices, faces, steps)[0]
    original = outline(vertices, faces)

    def deviation(options):
        ((level_vertices, level_faces),) = decimate_in_worker(interpreter, vertices, faces, steps, options)
        return outline_deviation(original, outline(level_vertices, level_faces)), len(level_faces)

    # at a tenth of the interior's weight the outline cuts 13 m into the disc, past the level's 5.9 m; the
    # rule's tenfold weight keeps it within
    light, _ = deviation(QecdOptions(boundary_weight=0.1, outline_rule=False))
    ruled, ruled_faces = deviation(QecdOptions(boundary_weight=0.1))
    assert light > allowed >= ruled and ruled_faces >= 155  # the target, 157, within 2 faces


def test_outline_is_the_edges_on_one_face_and_its_deviation_a_plan_hausdorff_distance():
    vertices = np.array([[0, 0, 0], [10, 0, 0], [10, 10, 0], [0, 10, 0], [5, 5, 9]], float)
    fan = np.array([[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]])
    square = outline(vertices, fan)
    assert sorted(map(sorted, zip(map(tuple, square.start), map(tuple, square.end)))) == sorted(
        map(sorted, [((0, 0), (10, 0)), ((10, 0), (10, 10)), ((10, 10), (0, 10)), ((0, 10), (0, 0))])
    )
    # the corner (10, 10) cut off along the diagonal of the other three: it lies 5 sqrt(2) from that line
    cut = outline(vertices, np.array([[0, 1, 3]]))
    assert len(cut) == 3
    assert outline_deviation(square, cut) == pytest.approx(5 * np.sqrt(2), abs=1e-12)  # the corner is a sample
    assert outline_deviation(square, square) == 0.0


@pytest.mark.parametrize("shift", [0.0, 1e-9, 0.3, 7.0])
def test_outline_deviation_equals_every_sample_against_every_segment(shift):
    """The deviation measures each suspect against the segments near it only; against all of them it is the
    same, also where the outlines coincide (shift 0: every sample a suspect, as along a grid TIN's straight
    outline) or nearly so."""
    rng = np.random.default_rng(4)
    angle = np.sort(rng.uniform(0, 2 * np.pi, 200))
    ring = np.column_stack([np.cos(angle), np.sin(angle)]) * rng.uniform(90, 110, (200, 1))
    original = Segments(ring, np.roll(ring, -1, axis=0), np.zeros(200, dtype=np.int8))
    kept = ring[::7] + [shift, 0.0]
    level = Segments(kept, np.roll(kept, -1, axis=0), np.zeros(len(kept), dtype=np.int8))
    step = float(np.median(original.lengths())) / outline_module.SAMPLES_PER_SPACING

    def brute(points, segments):
        starts, ends = (np.repeat(end[None], len(points), axis=0) for end in (segments.start, segments.end))
        pairs = np.repeat(points[:, None], len(segments), axis=1)
        gaps = point_segment_distance(pairs.reshape(-1, 2), starts.reshape(-1, 2), ends.reshape(-1, 2))
        return gaps.reshape(len(points), -1).min(axis=1).max()

    expected = max(
        brute(outline_module._samples(original, step)[0], level),
        brute(outline_module._samples(level, step)[0], original),
    )
    assert outline_deviation(original, level) == pytest.approx(expected, rel=1e-12, abs=1e-12)
    assert outline_deviation(original, original) == pytest.approx(0.0, abs=1e-9)


@pytest.mark.slow
def test_shifted_national_grid_coordinates_give_the_shifted_result(tmp_path):
    vertices, faces = terrace_quarry_terrain(size=120.0, spacing=0.8)
    vertices[:, :2] += 0.123456789  # coordinates that binary floating point cannot hold exactly
    shifted = vertices + NATIONAL_GRID_SHIFT
    interpreter = find_interpreter()
    ((near_vertices, near_faces),) = decimate_in_worker(interpreter, vertices, faces, [DecimationStep(share=0.2)])
    ((far_vertices, far_faces),) = decimate_in_worker(interpreter, shifted, faces, [DecimationStep(share=0.2)])
    np.testing.assert_array_equal(far_faces, near_faces)
    assert np.abs(far_vertices - NATIONAL_GRID_SHIFT - near_vertices).max() < 1e-3

    # the control: without the local origin, MeshLab's result depends on the position
    (near_direct, _), (far_direct, _) = (
        direct_pymeshlab(
            tmp_path,
            v,
            faces,
            [{"targetperc": 0.2}],
            **DEFAULT_QECD,
        )[0]
        for v in (vertices, shifted)
    )
    distance, _ = cKDTree(near_direct).query(far_direct - NATIONAL_GRID_SHIFT)
    assert (distance > 1e-3).mean() > 0.1


def test_cancel_kills_the_worker_and_removes_the_transfer_files(tmp_path):
    vertices, faces = hundred_k_mesh()
    seen = []

    def progress(fraction):
        seen.extend(worker_children())

    with pytest.raises(Canceled):
        decimate_in_worker(
            find_interpreter(),
            vertices,
            faces,
            [DecimationStep(share=0.2)],
            progress=progress,
            is_canceled=lambda: bool(seen),
            temp_dir=str(tmp_path),
        )
    assert seen, "the worker never reported progress"
    assert not any(os.path.exists(f"/proc/{pid}") for pid in seen)
    assert worker_children() == []
    assert os.listdir(tmp_path) == []


def test_a_ctrl_c_that_reaches_the_worker_leaves_it_to_its_parent(tmp_path):
    """A SIGINT sent to the worker too (a kill of the whole session or cgroup) neither interrupts it with a
    KeyboardInterrupt nor makes it "crash": a cancel of its parent's run ends it."""
    vertices, faces = hundred_k_mesh()
    interrupted = []

    def progress(fraction):
        for pid in worker_children()[: 1 - len(interrupted)]:  # once, as the MeshLab pass begins
            os.kill(pid, signal.SIGINT)
            interrupted.append(pid)

    levels = decimate_in_worker(
        find_interpreter(), vertices, faces, [DecimationStep(share=0.2)], progress=progress, temp_dir=str(tmp_path)
    )
    assert interrupted, "the worker never reported progress"
    assert 0.19 * len(faces) <= len(levels[0][1]) <= 0.2 * len(faces)


def test_a_crashing_worker_raises_with_its_stderr(tmp_path):
    crashing = fake_python(str(tmp_path), "crashing-python", CRASHING_JOB)
    vertices, faces = terrace_quarry_terrain(size=20.0, spacing=1.0)
    work = tmp_path / "work"
    work.mkdir()
    with pytest.raises(WorkerError, match=r"(?s)SIGABRT.*simulated crash inside pymeshlab"):
        decimate_in_worker(crashing, vertices, faces, [DecimationStep(share=0.5)], temp_dir=str(work))
    assert os.listdir(work) == []


def test_a_failing_job_raises_one_sentence_that_names_the_file(tmp_path):
    job = {"input": str(tmp_path / "missing.npz"), "folder": str(tmp_path), "levels": [], "options": {}}
    with pytest.raises(WorkerError, match=r"^The worker process could not write or read .*missing\.npz: No such file"):
        run_worker(find_interpreter(), job)


def test_missing_pymeshlab_says_exactly_how_to_install_it(tmp_path):
    hiding = fake_python(str(tmp_path), "python-without-pymeshlab", NO_PYMESHLAB, check_too=True)
    with pytest.raises(WorkerError) as raised:
        check_pymeshlab(hiding)
    message = str(raised.value)
    assert f'"{hiding}" -m pip install --no-deps --target "{EXT_LIBS}" pymeshlab==' in message
    assert INTERPRETER_SETTING_LABEL in message


def test_a_level_loses_both_sides_of_a_flap_and_one_of_a_duplicate():
    from synthetic import grid_mesh
    from tin_edge_detection.core.cleaning import drop_flaps, winding
    from tin_edge_detection.core.decimate import clean_level

    assert winding(np.array([[0, 1, 2], [0, 2, 1], [1, 2, 0], [2, 1, 0]])).tolist() == [1, -1, 1, -1]
    x = np.arange(5.0)
    vertices, faces = grid_mesh(x, x, np.zeros((5, 5)))  # 32 faces, all wound alike
    flap = np.array([[0, 1, 5], [1, 0, 5]])  # on three grid corners that are no face, wound both ways
    assert drop_flaps(np.vstack([faces, flap])).tolist() == faces.tolist()
    assert drop_flaps(np.vstack([faces, faces[[3]][:, [0, 2, 1]]])).tolist() == np.delete(faces, 3, 0).tolist()
    cleaned_vertices, cleaned, removed = clean_level(vertices, np.vstack([faces, faces[[5]], flap]))
    assert (removed, len(cleaned), len(cleaned_vertices)) == (3, 32, 25)


def test_folded_faces_count_the_faces_against_the_rest():
    from synthetic import grid_mesh
    from tin_edge_detection.core.dihedral import dihedral_angles, folded_faces

    x = np.arange(5.0)
    vertices, faces = grid_mesh(x, x, np.zeros((5, 5)))
    assert folded_faces(vertices, faces) == 0 and folded_faces(vertices, faces[:, [0, 2, 1]]) == 0
    # a fold: vertex 12 (the centre, at 2, 2) pushed past its neighbours to x = 3.5 turns faces over
    vertices[12, 0] = 3.5
    assert folded_faces(vertices, faces) == 2
    table = dihedral_angles(vertices, faces)
    assert not table.is_25d and table.folded_faces == 2
