"""Every mesh algorithm over the corpus of broken inputs, with processing.run and qgis_process.

Each case must give its clear message, leave no output behind and keep what was there.
"""

import os
import re
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from tests.corpus import (
    INPUT_CASES,
    MESH_CASES,
    build_mesh_cases,
    las_claiming,
    non_manifold_fan,
    output_case_files,
    rotated_geotiff,
    short_faces,
    small_terrain,
)
from tests.helpers import project_context, run_in_one_qgis, run_qgis_process
from tin_edge_detection.core.mesh_io import write_ply


@pytest.fixture(scope="module")
def cases(tmp_path_factory):
    """The corpus of broken meshes, built once for this module's tests."""
    return build_mesh_cases(str(tmp_path_factory.mktemp("corpus")))


def mesh_run(algorithm, source, out):
    """The parameters of one mesh algorithm, with every output in the folder `out`."""
    out = str(out)
    params = {
        "tinedges:detectedges": {"EDGES": "edges.gpkg", "OUTPUT_DXF": "edges.dxf"},
        "tinedges:anglehistogram": {"OUTPUT_HTML": "report.html", "SUMMARY": "summary.csv"},
        "tinedges:decimatemesh": {"LEVELS": "0.5", "OUTPUT_FOLDER": "levels", "TABLE": "levels.csv"},
        "tinedges:edgehierarchy": {
            "LEVELS": "0.5",
            "LEVELS_FOLDER": "hierarchy",
            "EDGES": "all.gpkg",
            "SUMMARY": "all.csv",
        },
    }[algorithm]
    joined = {k: (v if k == "LEVELS" else os.path.join(out, v)) for k, v in params.items()}
    return {"INPUT": source, **joined}


ALGORITHMS = ["tinedges:detectedges", "tinedges:anglehistogram", "tinedges:decimatemesh", "tinedges:edgehierarchy"]


@pytest.mark.parametrize("algorithm", ALGORITHMS)
@pytest.mark.parametrize("case", sorted(MESH_CASES))
def test_processing_run_refuses_the_case_cleanly(provider, tmp_path, cases, algorithm, case):
    import processing
    from qgis.core import QgsProcessingException

    source, message = cases[case]
    with pytest.raises(QgsProcessingException, match=message):
        processing.run(algorithm, mesh_run(algorithm, source, tmp_path))
    assert os.listdir(tmp_path) == []


QGIS_PROCESS_CASE = "PLY claiming 10^12 vertices"  # a header that lies: the case where QGIS itself could go wrong


def test_qgis_process_refuses_a_lying_header_cleanly(provider, tmp_path, cases):
    """qgis_process itself, one case per algorithm: a non-zero exit, the message on stderr, nothing left."""
    source, message = cases[QGIS_PROCESS_CASE]

    def refuse(algorithm):
        out = tmp_path / algorithm.split(":")[1]
        out.mkdir()
        # a header that lies must not make QGIS take the machine's memory (MDAL once grew to 24 GB)
        code, _, stderr = run_qgis_process(algorithm, mesh_run(algorithm, source, out), memory_limit=4 * 2**30)
        return code, stderr, os.listdir(out)

    with ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:  # one QGIS start-up a run: use every core
        runs = dict(zip(ALGORITHMS, pool.map(refuse, ALGORITHMS)))
    for algorithm, (code, stderr, left) in runs.items():
        assert code != 0 and re.search(message, stderr), f"{algorithm}: {stderr[-500:]}"
        assert left == [], algorithm


def test_every_case_is_refused_cleanly_as_qgis_process_runs_it(provider, tmp_path, cases):
    """The whole corpus for every algorithm, with string values from a plugin loaded from its folder as qgis_process
    does, in one QGIS process: the refusal is what is tested here, not the start-up."""
    runs = {}
    for algorithm in ALGORITHMS:
        for case, (source, _) in cases.items():
            out = tmp_path / algorithm.split(":")[1] / case.replace(" ", "_")
            out.mkdir(parents=True)
            runs[(algorithm, case)] = (out, mesh_run(algorithm, source, out))
    outcomes = run_in_one_qgis([(a, params) for (a, _), (_, params) in runs.items()], memory_limit=4 * 2**30)
    assert len(outcomes) == len(ALGORITHMS) * len(cases) > 40
    for ((algorithm, case), (out, _)), (succeeded, _, log) in zip(runs.items(), outcomes):
        assert not succeeded and re.search(cases[case][1], log), f"{algorithm}, {case}: {log[-500:]}"
        assert os.listdir(out) == [], (algorithm, case)


@pytest.mark.parametrize("case", sorted(INPUT_CASES))
def test_a_missing_point_cloud_or_a_layer_of_other_geometries_is_named_before_any_work(provider, tmp_path, case):
    import processing
    from qgis.core import QgsProcessingException

    algorithm, params, message = INPUT_CASES[case]
    files = output_case_files(tmp_path / "case")
    with pytest.raises(QgsProcessingException, match=message):
        processing.run(algorithm, params(files))
    assert os.listdir(files["out"]) == []


def test_the_input_cases_are_refused_as_qgis_process_runs_them(provider, tmp_path):
    cases = {case: output_case_files(tmp_path / case.replace(" ", "_")) for case in sorted(INPUT_CASES)}
    outcomes = run_in_one_qgis([(INPUT_CASES[case][0], INPUT_CASES[case][1](f)) for case, f in cases.items()])
    for (case, files), (succeeded, _, log) in zip(cases.items(), outcomes):
        assert not succeeded and re.search(INPUT_CASES[case][2], log), f"{case}: {log[-400:]}"
        assert os.listdir(files["out"]) == [], case


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_a_failed_run_keeps_the_existing_output(provider, tmp_path, cases, algorithm):
    import processing
    from qgis.core import QgsProcessingException

    params = mesh_run(algorithm, cases["truncated .ply"][0], tmp_path)
    existing = [v for k, v in params.items() if k not in ("INPUT", "LEVELS") and os.path.splitext(v)[1]]
    for path in existing:
        with open(path, "w", encoding="utf-8") as handle:
            handle.write("the user's data")
    with pytest.raises(QgsProcessingException):
        processing.run(algorithm, params)
    for path in existing:
        assert open(path, encoding="utf-8").read() == "the user's data"


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_paths_with_spaces_and_slovak_letters_work(provider, tmp_path, algorithm):
    import processing

    folder = tmp_path / "Rohožník lom" / "Rača vinice"
    folder.mkdir(parents=True)
    source = str(folder / "terén úroveň 1.ply")
    write_ply(source, *small_terrain(), "EPSG:5514")
    result = processing.run(algorithm, mesh_run(algorithm, source, folder))
    assert result
    assert len(os.listdir(folder)) > 1


def test_an_output_that_cannot_be_created_is_a_clear_error(provider, tmp_path):
    import processing
    from qgis.core import QgsProcessingException

    source = str(tmp_path / "terrain.ply")
    write_ply(source, *small_terrain())
    blocker = tmp_path / "not a folder"
    blocker.write_text("a file where a folder is expected")
    with pytest.raises(QgsProcessingException, match="(?i)could not create|cannot|unable"):
        processing.run("tinedges:detectedges", {"INPUT": source, "EDGES": str(blocker / "edges.gpkg")})
    assert blocker.read_text() == "a file where a folder is expected"


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_faces_of_fewer_than_three_corners_are_dropped_and_counted(provider, tmp_path, algorithm):
    import processing
    from qgis.core import QgsProcessingFeedback

    messages = []

    class Recorder(QgsProcessingFeedback):
        def pushInfo(self, text):
            messages.append(text)

    source = short_faces(str(tmp_path / "short.ply"))  # an ASCII PLY without a CRS: the project's is used
    out = tmp_path / "out"
    out.mkdir()
    run = mesh_run(algorithm, source, out)
    assert processing.run(algorithm, run, context=project_context("EPSG:32632"), feedback=Recorder())
    assert "The file's 2 faces with fewer than three corners were dropped" in messages


def test_qgis_process_counts_faces_of_fewer_than_three_corners(provider, tmp_path):
    source = short_faces(str(tmp_path / "short.ply"))
    code, results, stderr = run_qgis_process(
        "tinedges:detectedges", {"INPUT": source, "MESH_CRS": "EPSG:32632", "EDGES": tmp_path / "e.gpkg"}
    )
    assert code == 0, stderr[-500:]
    assert results["INTERIOR_EDGES"] == 341  # the 242 triangles of small_terrain, as without the short faces


def test_a_non_manifold_fan_is_measured_and_counted(provider, tmp_path):
    import processing
    from qgis.core import QgsProcessingFeedback

    messages = []

    class Recorder(QgsProcessingFeedback):
        def pushWarning(self, text):
            messages.append(text)

    source = non_manifold_fan(str(tmp_path / "fan.ply"))
    result = processing.run(
        "tinedges:detectedges",
        {"INPUT": source, "THRESHOLD": 30.0, "MESH_CRS": "EPSG:32632", "EDGES": str(tmp_path / "e.gpkg")},
        feedback=Recorder(),
    )
    assert result["SELECTED_EDGES"] > 0
    assert any("1 edges are shared by more than two faces" in m for m in messages)


def test_a_point_cloud_in_degrees_is_refused(provider, tmp_path):
    import processing
    from qgis.core import QgsProcessingException

    from synthetic import write_synthetic_las

    cloud = str(tmp_path / "wgs84.laz")
    write_synthetic_las(cloud, size=0.01, spacing=0.0005, origin=(17.15, 48.21), epsg=4326)
    with pytest.raises(QgsProcessingException, match=r"geographic CRS \(EPSG:4326\), in degrees"):
        processing.run("tinedges:triangulateground", {"INPUT": cloud, "OUTPUT": str(tmp_path / "tin.ply")})
    assert sorted(os.listdir(tmp_path)) == ["wgs84.laz"]


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_a_mesh_in_degrees_is_refused(provider, tmp_path, algorithm):
    import processing
    from qgis.core import QgsProcessingException

    source = str(tmp_path / "wgs84.ply")
    vertices, faces = small_terrain()
    write_ply(source, vertices * [1e-4, 1e-4, 1.0] + [17.15, 48.21, 150.0], faces, "EPSG:4326")
    out = tmp_path / "out"
    out.mkdir()
    with pytest.raises(QgsProcessingException, match="geographic CRS"):
        processing.run(algorithm, mesh_run(algorithm, source, out))
    assert os.listdir(out) == []


@pytest.mark.parametrize(
    "name, size, message",
    [
        ("random.laz", 4096, "not a valid LAS/LAZ"),
        ("empty.las", 0, "not a valid LAS/LAZ"),
    ],
)
def test_broken_point_clouds_are_refused_through_qgis_process(provider, tmp_path, name, size, message):
    cloud = tmp_path / name
    cloud.write_bytes(np.random.default_rng(5).bytes(size))  # random bytes, or none
    out = tmp_path / "out"
    out.mkdir()
    code, _, stderr = run_qgis_process("tinedges:triangulateground", {"INPUT": cloud, "OUTPUT": out / "tin.ply"})
    assert code != 0 and re.search(message, stderr), stderr[-500:]
    assert os.listdir(out) == []


def test_a_las_header_that_promises_more_points_than_it_holds(provider, tmp_path):
    import processing
    from qgis.core import QgsProcessingException

    from synthetic import write_synthetic_las

    cloud = tmp_path / "short.las"
    write_synthetic_las(str(cloud), size=40.0, spacing=2.0, origin=(450000.0, 5400000.0), epsg=32632)
    data = cloud.read_bytes()
    cloud.write_bytes(data[: len(data) - 4000])  # the header still counts the points cut off
    with pytest.raises(QgsProcessingException, match="truncated|holds fewer|corrupt"):
        processing.run("tinedges:triangulateground", {"INPUT": str(cloud), "OUTPUT": str(tmp_path / "tin.ply")})
    assert not (tmp_path / "tin.ply").exists()


def test_a_las_header_that_announces_fewer_points_than_the_file_holds(provider, tmp_path):
    import processing
    from qgis.core import QgsProcessingFeedback

    warnings = []

    class Recorder(QgsProcessingFeedback):
        def pushWarning(self, text):
            warnings.append(text)

    cloud = las_claiming(str(tmp_path / "claims-100.las"), 100)
    result = processing.run(
        "tinedges:triangulateground", {"INPUT": cloud, "OUTPUT": str(tmp_path / "tin.ply")}, feedback=Recorder()
    )
    assert result["POINTS_READ"] == 2101
    assert "The file's header announces 100 points, but the file holds 2,101: all 2,101 were read" in warnings


@pytest.mark.parametrize(
    "runner, extension, message",
    [
        (
            "processing.run",
            "las",
            r"announces 1,000,000,000,000 points of 30 bytes, but the file holds 2,101 \(63,483 ",
        ),
        ("qgis_process", "las", r"announces 1,000,000,000,000 points of 30 bytes, but the file holds 2,101 \(63,483 "),
        # each chunk of 50,000 points starts with a whole point of 30 bytes
        (
            "processing.run",
            "laz",
            r"announces 1,000,000,000,000 points, but a LAZ file of ([\d,]+) bytes holds "
            r"[\d,]+ at the most",
        ),
    ],
)
def test_a_las_header_that_announces_a_trillion_points_is_refused_up_front(
    provider, tmp_path, runner, extension, message
):
    import processing
    from qgis.core import QgsProcessingException

    cloud = las_claiming(str(tmp_path / f"claims-a-trillion.{extension}"), 10**12)
    params = {"INPUT": cloud, "OUTPUT": str(tmp_path / "tin.ply")}  # not "needs 600 GiB of memory"
    if runner == "qgis_process":
        code, _, stderr = run_qgis_process("tinedges:triangulateground", params, memory_limit=4 * 2**30)
        assert code != 0 and re.search(message, stderr), stderr[-500:]
    else:
        with pytest.raises(QgsProcessingException, match=message):
            processing.run("tinedges:triangulateground", params)
    assert not (tmp_path / "tin.ply").exists()


@pytest.mark.parametrize("runner", ["processing.run", "qgis_process"])
def test_a_rotated_dem_gives_its_cells_and_no_phantom_corners(provider, tmp_path, runner):
    import processing

    from tin_edge_detection.core.mesh_io import read_mesh

    # QGIS shows it resampled on its bounding box: 36 × 32 cells, 552 of them outside the raster and 0
    dem, transform, heights = rotated_geotiff(tmp_path / "turned.tif")
    params = {"DEM": dem, "OUTPUT": str(tmp_path / "tin.ply")}
    if runner == "qgis_process":
        code, result, stderr = run_qgis_process("tinedges:triangulateground", params)
        assert code == 0, stderr[-500:]
    else:
        result = processing.run("tinedges:triangulateground", params)
    assert result["VERTICES"] == 20 * 30
    vertices, _ = read_mesh(str(tmp_path / "tin.ply"))
    rows, cols = np.mgrid[0:20, 0:30] + 0.5
    x = transform[0] + cols * transform[1] + rows * transform[2]
    y = transform[3] + cols * transform[4] + rows * transform[5]
    expected = np.column_stack([x.ravel(), y.ravel(), heights.ravel()])
    np.testing.assert_allclose(np.unique(vertices, axis=0), np.unique(expected, axis=0), rtol=0, atol=1e-4)
    assert vertices[:, 2].min() >= 250.0


def test_a_worker_that_cannot_write_says_so_in_one_sentence_without_its_traceback():
    """A tile worker on a full disk (its result file): the message names the file and the reason."""
    from tin_edge_detection.core.workers.launch import describe_failure

    stderr = (
        "Traceback (most recent call last):\n"
        '  File "/plugin/core/workers/worker.py", line 140, in main\n'
        "    run_job(job, progress, on_level)\n"
        '  File "/plugin/core/files.py", line 98, in atomic_output\n'
        "    handle.write(data)\n"
        "OSError: [Errno 28] No space left on device: '/full/out/tile_0_0-abc.npz'\n"
    )
    assert describe_failure("/usr/bin/python3", 1, stderr) == (
        "The worker process could not write or read /full/out/tile_0_0-abc.npz: No space left on device"
    )
