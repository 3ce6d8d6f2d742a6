"""Parameters that looked valid to QGIS but were wrong: refused up front, through processing.run and qgis_process.

NaN and infinite numbers, face counts MeshLab cannot count, CRSs QGIS does not know, point clouds given
to mesh algorithms; and names that used to break a run: ';' in paths, '$' in file names, very fine bins.
"""

import os
import re

import numpy as np
import pytest

from tests.corpus import small_terrain
from tests.helpers import mesh_and_cloud, run_qgis_process
from tin_edge_detection.core.mesh_io import write_obj, write_ply

MESH_ALGORITHMS = ("tinedges:detectedges", "tinedges:anglehistogram", "tinedges:decimatemesh", "tinedges:edgehierarchy")


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    """A small terrain mesh (PLY, EPSG:32632) and a point cloud (LAZ)."""
    return mesh_and_cloud(tmp_path_factory.mktemp("inputs"), small_terrain(), cloud_size=40.0, cloud_spacing=2.0)


OUTPUTS = {
    "tinedges:detectedges": {"EDGES": "edges.gpkg"},
    "tinedges:anglehistogram": {"OUTPUT_HTML": "report.html"},
    "tinedges:decimatemesh": {"OUTPUT_FOLDER": "levels", "TABLE": "levels.csv"},
    "tinedges:edgehierarchy": {"LEVELS_FOLDER": "hierarchy", "EDGES": "all.gpkg", "SUMMARY": "all.csv"},
    "tinedges:triangulateground": {"OUTPUT": "tin.ply"},
    "tinedges:tiledworkflow": {"OUTPUT_FOLDER": "results", "EDGES": "edges.gpkg", "SUMMARY": "summary.csv"},
}
CLOUD_ALGORITHMS = ("tinedges:triangulateground", "tinedges:tiledworkflow")


def params(algorithm, inputs, folder, **changes):
    """A run that would succeed, with every output in `folder`, changed by `changes`."""
    source = inputs["cloud"] if algorithm in CLOUD_ALGORITHMS else inputs["mesh"]
    if algorithm == "tinedges:anglehistogram":
        source = [source]
    levels = {"LEVELS": "0.5"} if algorithm in ("tinedges:decimatemesh", "tinedges:edgehierarchy") else {}
    return {
        "INPUT": source,
        **levels,
        **{k: os.path.join(str(folder), v) for k, v in OUTPUTS[algorithm].items()},
        **changes,
    }


def number_parameters(algorithm):
    from qgis.core import QgsApplication

    definitions = QgsApplication.processingRegistry().algorithmById(algorithm).parameterDefinitions()
    return [d.name() for d in definitions if d.type() == "number"]


NUMBER_CASES = [
    (algorithm, name, value)
    for algorithm in MESH_ALGORITHMS + CLOUD_ALGORITHMS
    for name in {
        "tinedges:detectedges": ("THRESHOLD", "LOW_THRESHOLD", "MIN_LINE_LENGTH"),
        "tinedges:anglehistogram": ("BIN_WIDTH", "THRESHOLD", "MAD_K", "TOP_PERCENT"),
        "tinedges:decimatemesh": ("QUALITY_THRESHOLD", "BOUNDARY_WEIGHT", "PLANAR_WEIGHT"),
        "tinedges:edgehierarchy": ("THRESHOLD", "LOW_THRESHOLD", "TOLERANCE", "STABILITY_RUNS", "STABILITY_NOISE"),
        "tinedges:triangulateground": ("MAX_EDGE_LENGTH",),
        "tinedges:tiledworkflow": (
            "HALO",
            "MAX_EDGE_LENGTH",
            "THRESHOLD",
            "LOW_THRESHOLD",
            "TOLERANCE",
            "STABILITY_RUNS",
            "STABILITY_NOISE",
            "WORKERS",
        ),
    }[algorithm]
    for value in (float("nan"), float("inf"))
]


def test_the_cases_cover_every_number_parameter(provider):
    for algorithm in MESH_ALGORITHMS + CLOUD_ALGORITHMS:
        covered = {name for alg, name, _ in NUMBER_CASES if alg == algorithm}
        assert covered == set(number_parameters(algorithm)), algorithm


@pytest.mark.parametrize("algorithm, name, value", NUMBER_CASES)
def test_non_finite_numbers_are_refused(provider, inputs, tmp_path, algorithm, name, value):
    import processing
    from qgis.core import QgsProcessingException

    with pytest.raises(QgsProcessingException, match=f"must be a finite number, not {value}"):
        processing.run(algorithm, params(algorithm, inputs, tmp_path, **{name: value}))
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize(
    "algorithm, name, text",
    [
        ("tinedges:detectedges", "MIN_LINE_LENGTH", "nan"),
        ("tinedges:edgehierarchy", "TOLERANCE", "nan"),
        ("tinedges:triangulateground", "MAX_EDGE_LENGTH", "nan"),
        ("tinedges:decimatemesh", "QUALITY_THRESHOLD", "inf"),
    ],
)
def test_non_finite_numbers_are_refused_by_qgis_process(provider, inputs, tmp_path, algorithm, name, text):
    run = params(algorithm, inputs, tmp_path, **{name: text})
    code, _, stderr = run_qgis_process(algorithm, run)
    assert code != 0 and "must be a finite number" in stderr, stderr[-500:]
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize("algorithm", ["tinedges:decimatemesh", "tinedges:edgehierarchy"])
def test_face_counts_past_32_bits_are_refused(provider, inputs, tmp_path, algorithm):
    import processing
    from qgis.core import QgsProcessingException

    run = params(algorithm, inputs, tmp_path, LEVELS="3000000000")
    with pytest.raises(QgsProcessingException, match="at most 2,147,483,647"):
        processing.run(algorithm, run)
    code, _, stderr = run_qgis_process(algorithm, run)
    assert code != 0 and "at most 2,147,483,647" in stderr and "Traceback" not in stderr, stderr[-500:]
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize("crs", ["EPSG:999999", "no such reference system"])
@pytest.mark.parametrize("algorithm", ["tinedges:detectedges", "tinedges:decimatemesh"])
def test_an_unknown_mesh_crs_is_refused(provider, inputs, tmp_path, algorithm, crs):
    import processing
    from qgis.core import QgsProcessingException

    run = params(algorithm, inputs, tmp_path, MESH_CRS=crs)
    with pytest.raises(QgsProcessingException, match=f"'{crs}' is not a coordinate reference system QGIS knows"):
        processing.run(algorithm, run)
    code, _, stderr = run_qgis_process(algorithm, run)
    assert code != 0 and "is not a coordinate reference system QGIS knows" in stderr, stderr[-500:]
    assert os.listdir(tmp_path) == []


def test_a_known_mesh_crs_still_overrides(provider, inputs, tmp_path):
    import processing
    from qgis.core import QgsVectorLayer

    result = processing.run(
        "tinedges:detectedges", params("tinedges:detectedges", inputs, tmp_path, MESH_CRS="EPSG:5514")
    )
    assert QgsVectorLayer(result["EDGES"]).crs().authid() == "EPSG:5514"


@pytest.mark.parametrize("algorithm", MESH_ALGORITHMS)
def test_a_point_cloud_given_as_a_mesh_says_which_algorithm_takes_it(provider, inputs, tmp_path, algorithm):
    import processing
    from qgis.core import QgsProcessingException

    cloud = inputs["cloud"]
    run = params(algorithm, inputs, tmp_path, INPUT=[cloud] if algorithm == "tinedges:anglehistogram" else cloud)
    message = r"survey.laz is a point cloud \(LAS/LAZ\), but .* takes a TIN mesh.*tinedges:triangulateground"
    with pytest.raises(QgsProcessingException, match=message):
        processing.run(algorithm, run)
    code, _, stderr = run_qgis_process(algorithm, {**run, "INPUT": cloud})
    assert code != 0 and re.search(message, stderr), stderr[-500:]
    assert "Unable to load mesh" not in stderr and "Incorrect parameter value" not in stderr
    assert os.listdir(tmp_path) == []


def test_a_point_cloud_run_logs_no_layer_loading_noise(provider, inputs, tmp_path):
    code, _, stderr = run_qgis_process(
        "tinedges:edgehierarchy",
        {
            "POINT_CLOUD": inputs["cloud"],
            "LEVELS": "0.5",
            "LEVELS_FOLDER": tmp_path / "levels",
            "EDGES": tmp_path / "edges.gpkg",
            "SUMMARY": tmp_path / "summary.csv",
        },
    )
    assert code == 0, stderr[-500:]
    assert not re.search(r"\[OGR\]|Cannot open|Unable to load mesh", stderr), stderr[-500:]


def test_obj_levels_are_read_by_core_without_qgis_trying_them(provider, tmp_path):
    obj = str(tmp_path / "terrain.obj")
    write_obj(obj, *small_terrain())
    for algorithm, run in (
        ("tinedges:anglehistogram", {"INPUT": obj, "OUTPUT_HTML": tmp_path / "report.html"}),
        ("tinedges:detectedges", {"INPUT": obj, "MESH_CRS": "EPSG:32632", "EDGES": tmp_path / "edges.gpkg"}),
    ):
        code, _, stderr = run_qgis_process(algorithm, run)
        assert code == 0 and "Unable to load mesh" not in stderr, stderr[-500:]


@pytest.mark.parametrize(
    "algorithm, name, message",
    [
        ("tinedges:detectedges", "INPUT", r"Unsupported mesh format: notes.txt\. Use PLY, OBJ, STL or OFF"),
        ("tinedges:triangulateground", "INPUT", r"must be a LAS, LAZ or COPC file; .*notes.txt is not one"),
    ],
)
def test_a_file_of_another_kind_is_refused_by_name_without_qgis_trying_it(provider, tmp_path, algorithm, name, message):
    notes = tmp_path / "notes.txt"
    notes.write_text("not a mesh, not a point cloud")
    out = tmp_path / "out"
    out.mkdir()
    run = {name: notes, **{k: out / v for k, v in OUTPUTS[algorithm].items()}}
    code, _, stderr = run_qgis_process(algorithm, run)
    assert code != 0 and re.search(message, stderr), stderr[-500:]
    assert not re.search(r"Unable to load mesh|\[OGR\]|Incorrect parameter value", stderr), stderr[-500:]
    assert os.listdir(out) == []


def test_paths_with_semicolons_go_through_the_hierarchy(provider, tmp_path):
    import processing

    folder = tmp_path / "site; 2024"
    folder.mkdir()
    source = str(folder / "terrain;a.ply")
    write_ply(source, *small_terrain(), "EPSG:32632")
    levels = folder / "levels;1"
    result = processing.run(
        "tinedges:edgehierarchy",
        {
            "INPUT": source,
            "LEVELS": "0.5, 0.5",
            "LEVELS_FOLDER": str(levels),
            "EDGES": str(folder / "edges.gpkg"),
            "SUMMARY": str(folder / "summary.csv"),
        },
    )
    assert result["LEVEL_COUNT"] == 2
    names = sorted(os.listdir(levels))
    assert [re.sub(r"\d+faces", "#faces", name) for name in names] == [
        "terrain;a_level1_#faces.ply",
        "terrain;a_level2_#faces.ply",
    ]


def test_level_files_with_semicolons_reach_the_histogram(provider, tmp_path):
    import processing

    folder = tmp_path / "a;b"
    folder.mkdir()
    source = str(folder / "terrain;1.ply")
    write_ply(source, *small_terrain(), "EPSG:32632")
    decimated = processing.run(
        "tinedges:decimatemesh",
        {"INPUT": source, "LEVELS": "0.5, 0.5", "OUTPUT_FOLDER": str(folder / "levels;x"), "TABLE": "TEMPORARY_OUTPUT"},
    )
    files = decimated["LEVEL_FILES"]
    assert len(files) == 2 and all(os.path.isfile(path) for path in files)
    as_list = processing.run(
        "tinedges:anglehistogram", {"INPUT": [source, *files], "OUTPUT_HTML": str(tmp_path / "list.html")}
    )
    # the ';'-joined string of older models still reads as the three files
    joined = processing.run(
        "tinedges:anglehistogram", {"INPUT": ";".join([source, *files]), "OUTPUT_HTML": str(tmp_path / "joined.html")}
    )
    assert as_list["LEVELS"] == joined["LEVELS"] == 3
    code, results, stderr = run_qgis_process(
        "tinedges:anglehistogram", {"INPUT": files[0], "OUTPUT_HTML": tmp_path / "one.html"}
    )
    assert code == 0 and results["LEVELS"] == 1, stderr[-500:]


def test_a_file_name_with_dollar_signs_is_drawn_as_written(provider, tmp_path):
    import processing

    source = str(tmp_path / "dollar $\\foo$.ply")
    write_ply(source, *small_terrain(), "EPSG:32632")
    result = processing.run(
        "tinedges:anglehistogram",
        {"INPUT": [source], "OUTPUT_HTML": str(tmp_path / "report.html"), "OUTPUT_IMAGE": str(tmp_path / "f.png")},
    )
    assert result["LEVELS"] == 1 and os.path.getsize(result["OUTPUT_IMAGE"]) > 0
    assert "dollar $\\foo$.ply" in open(result["OUTPUT_HTML"], encoding="utf-8").read()


def test_the_finest_bins_are_counted_exactly_and_drawn_coarser(provider, inputs, tmp_path):
    import processing
    from qgis.core import QgsVectorLayer

    def run(width, name):
        return processing.run(
            "tinedges:anglehistogram",
            {
                "INPUT": [inputs["mesh"]],
                "BIN_WIDTH": width,
                "THRESHOLD": 30.0,
                "OUTPUT_HTML": str(tmp_path / f"{name}.html"),
                "BINS": str(tmp_path / f"{name}.csv"),
            },
        )

    fine, coarse = run(0.001, "fine"), run(1.0, "coarse")
    bins = QgsVectorLayer(fine["BINS"])
    counts = np.array([int(feature["count"]) for feature in bins.getFeatures()])
    assert len(counts) == 180_000 and counts.sum() == 341  # every interior edge, in 0.001° bins
    assert os.path.getsize(fine["OUTPUT_HTML"]) < 3 * os.path.getsize(coarse["OUTPUT_HTML"])


def test_a_wheelhouse_that_does_not_exist_is_refused_before_pip_runs(provider, tmp_path):
    import processing
    from qgis.core import QgsProcessingException

    with pytest.raises(QgsProcessingException, match=r"The wheelhouse folder .*nowhere does not exist\.$"):
        processing.run("tinedges:installdependencies", {"WHEELHOUSE": str(tmp_path / "nowhere"), "REINSTALL": True})


@pytest.mark.parametrize("algorithm", ["tinedges:detectedges", "tinedges:edgehierarchy"])
def test_a_low_threshold_above_the_threshold_is_refused(provider, inputs, tmp_path, algorithm):
    import processing
    from qgis.core import QgsProcessingException

    with pytest.raises(
        QgsProcessingException, match=r"The low threshold \(60°\) lies above the threshold angle \(30°\)"
    ):
        processing.run(algorithm, params(algorithm, inputs, tmp_path, THRESHOLD=30.0, LOW_THRESHOLD=60.0))
    assert os.listdir(tmp_path) == []


def test_the_model_refuses_a_nan_threshold_before_its_first_step(provider, inputs, tmp_path):
    import processing
    from qgis.core import QgsProcessingException

    outputs = {"ground_tin": str(tmp_path / "tin.ply"), "edges": str(tmp_path / "edges.gpkg")}
    with pytest.raises(QgsProcessingException, match="must be a finite number, not nan"):
        processing.run("tinedges:tinedgeworkflow", {"pointcloud": inputs["cloud"], "threshold": "nan", **outputs})
    assert os.listdir(tmp_path) == []
