"""tinedges:anglehistogram through processing.run, a model and qgis_process."""

import html.parser
import json
import subprocess

import numpy as np
import pytest

import synthetic
from tests.helpers import qgis_process_env, run_qgis_process, shared_sample
from tin_edge_detection.core.cleaning import read_clean_mesh
from tin_edge_detection.core.dihedral import dihedral_angles
from tin_edge_detection.core.histogram import DEFAULT_METHOD, analyse_angles
from tin_edge_detection.core.mesh_io import write_obj, write_ply

LEVEL_NAMES = ("terrain.ply", "coarse.obj", "coarser.stl")


@pytest.fixture(scope="module")
def levels(tmp_path_factory):
    """Three levels of the demo terrain in three formats, each coarser than the one before."""
    import trimesh

    folder = tmp_path_factory.mktemp("levels")
    paths = []
    for name, spacing in zip(LEVEL_NAMES, (2.0, 4.0, 8.0)):
        vertices, faces = synthetic.terrace_quarry_terrain(size=160.0, spacing=spacing)
        path = str(folder / name)
        if name.endswith(".ply"):
            write_ply(path, vertices, faces, "EPSG:32632")
        elif name.endswith(".obj"):
            write_obj(path, vertices, faces)
        else:
            trimesh.Trimesh(vertices, faces, process=False).export(path)
        paths.append(path)
    return paths


def core_angles(path):
    vertices, faces, _ = read_clean_mesh(path)
    return dihedral_angles(vertices, faces).angle_deg, len(faces)


def run(params, feedback=None):
    import processing

    return processing.run("tinedges:anglehistogram", params, feedback=feedback)


def detect(path, threshold):
    """detectedges on the mesh on defaults: the same cleaning pipeline as the histogram's (the peel on); a mesh
    without a CRS in UTM."""
    import processing

    return processing.run(
        "tinedges:detectedges",
        {
            "INPUT": path,
            "THRESHOLD": threshold,
            "LOW_THRESHOLD": 0.0,  # one threshold, as the histogram counts
            "MESH_CRS": "EPSG:32632",
            "EDGES": "TEMPORARY_OUTPUT",
        },
    )


def features(layer):
    names = layer.fields().names()
    return [dict(zip(names, f.attributes())) for f in layer.getFeatures()]


class Figures(html.parser.HTMLParser):
    def __init__(self, text):
        super().__init__()
        self.figures, self.ids = [], set()
        self.feed(text)

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "figure":
            self.figures.append(attrs.get("class"))
        if "id" in attrs:
            self.ids.add(attrs["id"])


def test_levels_tables_and_counts_agree_with_detect_edges(provider, levels, tmp_path):
    from qgis.core import QgsVectorLayer

    result = run(
        {
            "INPUT": levels,
            "THRESHOLD": 30.0,
            "OUTPUT_HTML": str(tmp_path / "report.html"),
            "BINS": str(tmp_path / "bins.gpkg"),
            "SUMMARY": str(tmp_path / "summary.gpkg"),
        }
    )
    assert result["LEVELS"] == 3
    bins = features(QgsVectorLayer(result["BINS"]))
    summary = features(QgsVectorLayer(result["SUMMARY"]))
    assert [row["mesh"] for row in summary] == list(LEVEL_NAMES)
    assert len(bins) == 3 * 180
    for number, (path, row) in enumerate(zip(levels, summary), start=1):
        edges = detect(path, 30.0)
        mine = [b for b in bins if b["level"] == number]
        assert sum(b["count"] for b in mine) == edges["INTERIOR_EDGES"] == row["interior_edges"]
        assert row["edges_above"] == edges["SELECTED_EDGES"]
        assert row["percent_above"] == edges["SELECTED_PERCENT"]
        # the bins are the core's, exactly
        angles, faces = core_angles(path)
        expected = analyse_angles(LEVEL_NAMES[number - 1], faces, angles, 1.0, 30.0)
        assert [b["count"] for b in mine] == expected.histogram.counts.tolist()
        assert mine[-1]["cumulative"] == pytest.approx(1.0)
        # above the threshold = 1 - CDF at the threshold's bin end
        at_30 = next(b for b in mine if b["bin_end"] == 30.0)
        assert 100.0 * (1.0 - at_30["cumulative"]) == pytest.approx(row["percent_above"])
        assert row["faces"] == faces
        assert row["suggest_rosin"] == expected.suggestions["rosin"]
        assert row["suggest_top_p"] == pytest.approx(expected.suggestions["top_percent"])
        assert row["median"] == pytest.approx(np.median(angles))
    assert result["PERCENT_ABOVE"] == summary[0]["percent_above"]
    assert result["SUGGESTED_THRESHOLD"] == result["SUGGESTED_TOP_PERCENT"] == summary[0]["suggest_top_p"]
    page = Figures(open(result["OUTPUT_HTML"], encoding="utf-8").read())
    assert page.figures == ["level", "level", "level", "overlay"]
    assert {"level-1-threshold", "level-2-threshold", "level-3-threshold", "overlay-threshold"} <= page.ids


def test_without_a_threshold_the_first_levels_suggestion_is_counted(provider, levels, tmp_path):
    otsu = run(
        {"INPUT": levels[:2], "METHOD": 1, "OUTPUT_HTML": str(tmp_path / "otsu.html"), "SUMMARY": "TEMPORARY_OUTPUT"}
    )
    angles, _ = core_angles(levels[0])
    assert otsu["SUGGESTED_THRESHOLD"] == otsu["SUGGESTED_OTSU"] == otsu["THRESHOLD_USED"]
    assert otsu["SUGGESTED_LOW_THRESHOLD"] == 0.5 * otsu["SUGGESTED_OTSU"]  # proposed with the high one
    assert otsu["PERCENT_ABOVE"] == 100.0 * (angles > otsu["THRESHOLD_USED"]).sum() / len(angles)
    # one threshold for every level, as in the paper
    assert {row["threshold"] for row in features(otsu["SUMMARY"])} == {otsu["THRESHOLD_USED"]}
    top = run({"INPUT": levels[:1], "METHOD": 3, "TOP_PERCENT": 2.5, "OUTPUT_HTML": str(tmp_path / "top.html")})
    assert top["PERCENT_ABOVE"] == pytest.approx(2.5, abs=0.01)
    mad = run({"INPUT": levels[:1], "METHOD": 2, "MAD_K": 5.0, "OUTPUT_HTML": str(tmp_path / "mad.html")})
    median = np.median(angles)
    assert mad["SUGGESTED_THRESHOLD"] == pytest.approx(median + 5.0 * 1.4826 * np.median(np.abs(angles - median)))


def test_mesh_layers_and_files_mix_and_the_figure_is_written(provider, levels, tmp_path):
    from qgis.core import QgsMeshLayer, QgsProject

    layer = QgsMeshLayer(levels[0], "fine level", "mdal")
    assert layer.isValid()
    QgsProject.instance().addMapLayer(layer)
    try:
        result = run(
            {
                "INPUT": [layer.id(), levels[2]],
                "THRESHOLD": 35.0,
                "OUTPUT_HTML": str(tmp_path / "r.html"),
                "OUTPUT_IMAGE": str(tmp_path / "figure.svg"),
                "SUMMARY": "TEMPORARY_OUTPUT",
            }
        )
    finally:
        QgsProject.instance().removeMapLayer(layer.id())
    assert [row["mesh"] for row in features(result["SUMMARY"])] == ["terrain.ply", "coarser.stl"]
    assert open(result["OUTPUT_IMAGE"], encoding="utf-8").read().lstrip().startswith("<?xml")


def test_a_model_feeds_the_suggestion_into_detect_edges(provider, levels, tmp_path):
    import processing
    from qgis.core import (
        QgsProcessingModelAlgorithm,
        QgsProcessingModelChildAlgorithm,
        QgsProcessingModelChildParameterSource,
        QgsProcessingModelOutput,
        QgsVectorLayer,
    )

    static = QgsProcessingModelChildParameterSource.fromStaticValue
    model = QgsProcessingModelAlgorithm("histogram then edges", "tests")
    histogram = QgsProcessingModelChildAlgorithm("tinedges:anglehistogram")
    histogram.setChildId("histogram")
    histogram.addParameterSources("INPUT", [static(levels)])
    histogram.addParameterSources("OUTPUT_HTML", [static(str(tmp_path / "model.html"))])
    model.addChildAlgorithm(histogram)
    edges = QgsProcessingModelChildAlgorithm("tinedges:detectedges")
    edges.setChildId("edges")
    edges.addParameterSources("INPUT", [static(levels[0])])
    edges.addParameterSources(
        "THRESHOLD", [QgsProcessingModelChildParameterSource.fromChildOutput("histogram", "SUGGESTED_THRESHOLD")]
    )
    edges.addParameterSources("LOW_THRESHOLD", [static(0.0)])  # one threshold, as counted below
    output = QgsProcessingModelOutput("edges", "Edges")
    output.setChildId("edges")
    output.setChildOutputName("EDGES")
    edges.setModelOutputs({"edges": output})
    model.addChildAlgorithm(edges)
    model.updateDestinationParameters()
    assert [p.name() for p in model.destinationParameterDefinitions()] == ["edges"]

    result = processing.run(model, {"edges": str(tmp_path / "edges.gpkg")})
    angles, faces = core_angles(levels[0])
    suggestion = analyse_angles("terrain.ply", faces, angles, 1.0).suggestions[DEFAULT_METHOD]
    assert QgsVectorLayer(result["edges"]).featureCount() == int((angles > suggestion).sum()) > 0


def _write(path, content):
    path.write_bytes(content)
    return str(path)


def _single_triangle(path):
    write_ply(str(path), np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]), np.array([[0, 1, 2]]))
    return str(path)


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda d, p: {"INPUT": []}, "No input meshes"),
        (lambda d, p: {"INPUT": None}, "No input meshes"),
        (lambda d, p: {"INPUT": [p[0], str(d / "missing.ply")]}, "not found"),
        (lambda d, p: {"INPUT": [_write(d / "notes.txt", b"hello")]}, "Unsupported mesh format"),
        (
            lambda d, p: {
                "INPUT": [
                    _write(
                        d / "points.ply",
                        b"ply\nformat ascii 1.0\nelement vertex 1\n"
                        b"property float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n",
                    )
                ]
            },
            "no faces",
        ),
        (lambda d, p: {"INPUT": [_single_triangle(d / "one.ply")]}, "no interior edges"),
        (lambda d, p: {"BIN_WIDTH": 0.0}, "bin width must be a positive"),
        (lambda d, p: {"BIN_WIDTH": -2.0}, "bin width must be a positive"),
        (lambda d, p: {"THRESHOLD": -5.0}, "between 0 and 180"),
        (lambda d, p: {"THRESHOLD": 200.0}, "between 0 and 180"),
        (lambda d, p: {"OUTPUT_IMAGE": str(d / "figure.jpg")}, "PNG or SVG"),
    ],
)
def test_bad_input_is_a_clear_error_and_leaves_no_report(provider, levels, tmp_path, change, message):
    from qgis.core import QgsProcessingException

    report = tmp_path / "report.html"
    params = {"INPUT": levels[:1], "THRESHOLD": 30.0, "OUTPUT_HTML": str(report), **change(tmp_path, levels)}
    with pytest.raises(QgsProcessingException, match=message):
        run(params)
    assert not report.exists()
    assert not [n for n in tmp_path.iterdir() if n.name.startswith(".")]


def test_cancel_writes_nothing(provider, levels, tmp_path):
    from qgis.core import QgsProcessingException, QgsProcessingFeedback

    feedback = QgsProcessingFeedback()
    feedback.progressChanged.connect(lambda value: feedback.cancel() if value > 40 else None)
    report = tmp_path / "report.html"
    with pytest.raises(QgsProcessingException, match="^Canceled"):
        run({"INPUT": levels, "OUTPUT_HTML": str(report)}, feedback)
    assert feedback.isCanceled()
    assert not report.exists()


def test_qgis_process_runs_several_levels_headless(provider, levels, tmp_path):
    # one value with the paths joined by ';', as the decimation algorithm's Level files output gives them
    joined = tmp_path / "joined.html"
    code, results, stderr = run_qgis_process(
        "tinedges:anglehistogram", {"INPUT": ";".join(levels), "THRESHOLD": 30, "OUTPUT_HTML": joined}
    )
    assert code == 0, stderr
    assert results["LEVELS"] == 3
    # INPUT repeated once per level, as qgis_process takes a list
    repeated = tmp_path / "repeated.html"
    args = [f"INPUT={path}" for path in levels] + [
        "THRESHOLD=30",
        f"OUTPUT_HTML={repeated}",
        f"OUTPUT_IMAGE={tmp_path / 'figure.png'}",
    ]
    proc = subprocess.run(
        ["qgis_process", "--json", "run", "tinedges:anglehistogram", "--", *args],
        env=qgis_process_env(),
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr
    again = json.loads(proc.stdout[proc.stdout.index("{") :])["results"]
    assert again["LEVELS"] == 3
    assert again["PERCENT_ABOVE"] == results["PERCENT_ABOVE"] == detect(levels[0], 30.0)["SELECTED_PERCENT"]
    assert Figures(repeated.read_text(encoding="utf-8")).figures == ["level", "level", "level", "overlay"]
    assert (tmp_path / "figure.png").read_bytes()[:4] == b"\x89PNG"


@pytest.mark.realdata
def test_quarry_sample_report_and_percent_match_detect_edges(provider, tmp_path):
    from tests.helpers import scipy_tin

    vertices, faces = scipy_tin(shared_sample("isprs_samp53_quarry_utm32.laz"))
    mesh = str(tmp_path / "quarry.ply")
    write_ply(mesh, vertices, faces, "EPSG:32632")
    result = run(
        {
            "INPUT": [mesh],
            "THRESHOLD": 30.0,
            "OUTPUT_HTML": str(tmp_path / "quarry.html"),
            "OUTPUT_IMAGE": str(tmp_path / "quarry.png"),
            "SUMMARY": "TEMPORARY_OUTPUT",
        }
    )
    edges = detect(mesh, 30.0)
    assert result["PERCENT_ABOVE"] == edges["SELECTED_PERCENT"]
    row = features(result["SUMMARY"])[0]
    assert row["interior_edges"] == edges["INTERIOR_EDGES"] and row["edges_above"] == edges["SELECTED_EDGES"]
    page = Figures(open(result["OUTPUT_HTML"], encoding="utf-8").read())
    assert page.figures == ["level"] and "level-1-threshold" in page.ids
    assert (tmp_path / "quarry.png").stat().st_size > 50_000
    # the suggestions disagree on real terrain, but each lies inside the angle range
    suggestions = [result[f"SUGGESTED_{name}"] for name in ("ROSIN", "OTSU", "MAD", "TOP_PERCENT")]
    assert all(0.0 < s < 90.0 for s in suggestions)
    assert len(set(np.round(suggestions, 1))) >= 3


def test_a_report_that_cannot_be_written_takes_the_tables_with_it(provider, levels, tmp_path, monkeypatch):
    from qgis.core import QgsProcessingException

    from tin_edge_detection.algorithms import angle_histogram

    def full_disk(path, *args, **kwargs):
        raise OSError(28, "No space left on device", path)

    monkeypatch.setattr(angle_histogram, "write_html", full_disk)  # fails after the tables are written
    bins = tmp_path / "bins.gpkg"
    with pytest.raises(QgsProcessingException, match="Cannot write the report: .*No space left on device"):
        run({"INPUT": levels[:1], "OUTPUT_HTML": str(tmp_path / "report.html"), "BINS": str(bins)})
    assert list(tmp_path.iterdir()) == []


def test_the_method_choices_and_outputs_follow_the_suggestion_registry(provider):
    from qgis.core import QgsApplication

    from tin_edge_detection.core.histogram import SUGGESTION_METHODS

    registry = QgsApplication.processingRegistry()
    labels = [method.label for method in SUGGESTION_METHODS.values()]
    for algorithm in ("tinedges:anglehistogram", "tinedges:edgehierarchy"):
        choice = registry.algorithmById(algorithm).parameterDefinition("METHOD")
        assert choice.options() == labels
        assert choice.defaultValue() == list(SUGGESTION_METHODS).index("top_percent")
    histogram = registry.algorithmById("tinedges:anglehistogram")
    outputs = {output.name() for output in histogram.outputDefinitions()}
    assert {method.output for method in SUGGESTION_METHODS.values()} <= outputs
    assert "Rosin's unimodal method" in histogram.shortHelpString()
