"""Nothing the user owns is lost: outputs never replace an input or each other, a canceled or failed run
removes only what it created, and a killed qgis_process leaves the old file or the new one, never half.

Every case runs through processing.run and through qgis_process.
"""

import hashlib
import os
import re
import signal
import stat
import subprocess
import time

import pytest

from synthetic import terrace_quarry_terrain
from tests.corpus import OUTPUT_CASES, SAME_AS_INPUT, output_case_files
from tests.helpers import enable_plugin, run_in_one_qgis, run_qgis_process
from tin_edge_detection.core.files import TEMPORARY_PREFIX
from tin_edge_detection.core.mesh_io import write_ply


@pytest.fixture
def files(tmp_path):
    return output_case_files(tmp_path / "case")


def _gpkg(out):
    return str(out / "edges.gpkg")


def _fingerprint(files):
    """The name, size and digest of every file of the case, inputs and outputs, to show nothing changed."""
    paths = [str(p) for p in files["out"].parent.rglob("*")]
    return {p: hashlib.sha256(open(p, "rb").read()).hexdigest() for p in paths if os.path.isfile(p)}


@pytest.mark.parametrize("case", sorted(OUTPUT_CASES))
def test_processing_run_refuses_before_any_work(provider, files, case):
    import processing
    from qgis.core import QgsProcessingException

    algorithm, params, message = OUTPUT_CASES[case]
    before = _fingerprint(files)
    with pytest.raises(QgsProcessingException, match=message):
        processing.run(algorithm, params(files))
    assert _fingerprint(files) == before


def test_qgis_process_refuses_an_output_over_its_input(provider, files):
    """qgis_process itself: a non-zero exit, the message on stderr, every file as it was."""
    algorithm, params, message = OUTPUT_CASES["LAS over its own input"]
    before = _fingerprint(files)
    code, _, stderr = run_qgis_process(algorithm, params(files))
    assert code != 0 and re.search(message, stderr), stderr[-400:]
    assert _fingerprint(files) == before


def test_every_case_is_refused_as_qgis_process_runs_it(provider, tmp_path):
    """Every case with string values from a plugin loaded from its folder as qgis_process does, in one QGIS
    process: the refusal is what is tested here, not the start-up."""
    cases = {case: output_case_files(tmp_path / case.replace(" ", "_")) for case in sorted(OUTPUT_CASES)}
    before = {case: _fingerprint(case_files) for case, case_files in cases.items()}
    outcomes = run_in_one_qgis([(OUTPUT_CASES[case][0], OUTPUT_CASES[case][1](f)) for case, f in cases.items()])
    assert len(outcomes) == len(OUTPUT_CASES)
    for (case, case_files), (succeeded, _, log) in zip(cases.items(), outcomes):
        assert not succeeded and re.search(OUTPUT_CASES[case][2], log), f"{case}: {log[-400:]}"
        assert _fingerprint(case_files) == before[case], case


def test_every_output_of_every_algorithm_refuses_every_input_it_is_given(provider, files):
    """Every pair of a file input and an output of every algorithm of the provider, the model and any
    algorithm added later included: the output named as the input (a path, a layer of a GeoPackage, a
    project layer's id) is refused before any work."""
    from qgis.core import QgsProcessingContext, QgsProject, QgsVectorLayer

    from tin_edge_detection.algorithms.run_outputs import _INPUT_TYPES, outputs_refusal

    project_layer = QgsVectorLayer(files["lines"] + "|layername=ref", "reference", "ogr")
    QgsProject.instance().addMapLayer(project_layer)
    context = QgsProcessingContext()
    context.setProject(QgsProject.instance())
    walked = set()
    try:
        for algorithm in provider.algorithms():
            inputs = [d.name() for d in algorithm.parameterDefinitions() if d.type() in _INPUT_TYPES]
            for output in algorithm.destinationParameterDefinitions():
                if output.type() in ("sink", "vectorDestination"):  # a path without a vector format gets .gpkg
                    det, ref = files["lines"] + "|layername=det", files["lines"] + "|layername=ref"
                    cases = [(files["lines"], files["lines"]), (det, det), (project_layer.id(), ref)]
                else:
                    cases = [(files["ply"], files["ply"]), (files["obj"], files["obj"])]
                for name in inputs:
                    for given, written in cases:
                        message = outputs_refusal(algorithm, {name: given, output.name(): written}, context)
                        assert message and SAME_AS_INPUT in message, (algorithm.id(), name, output.name(), given)
                        walked.add(algorithm.id())
    finally:
        QgsProject.instance().removeMapLayer(project_layer.id())
    with_both = {
        a.id()
        for a in provider.algorithms()
        if a.destinationParameterDefinitions() and any(d.type() in _INPUT_TYPES for d in a.parameterDefinitions())
    }
    assert walked == with_both and "tinedges:tinedgeworkflow" in walked and "tinedges:evaluateedges" in walked


def test_two_layers_of_one_geopackage_are_two_outputs(provider, files):
    import processing
    from qgis.core import QgsVectorLayer

    gpkg = _gpkg(files["out"])
    result = processing.run(
        "tinedges:detectedges",
        {
            "INPUT": files["ply"],
            "THRESHOLD": 10.0,
            "EDGES": f"ogr:dbname='{gpkg}' table=\"edges\" (geom)",
            "FACES": f"ogr:dbname='{gpkg}' table=\"faces\" (geom)",
        },
    )
    assert QgsVectorLayer(result["EDGES"]).featureCount() == result["SELECTED_EDGES"] > 0
    assert QgsVectorLayer(result["FACES"]).featureCount() > 0
    assert _layers(gpkg) == ["edges", "faces"]


def _layers(gpkg):
    from osgeo import ogr

    data = ogr.Open(gpkg)
    return sorted(data.GetLayer(i).GetName() for i in range(data.GetLayerCount()))


def _user_geopackage(path):
    """A GeoPackage the user made, with two layers of their own."""
    from osgeo import ogr, osr

    data = ogr.GetDriverByName("GPKG").CreateDataSource(path)
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(32632)
    for name in ("roads", "rivers"):
        layer = data.CreateLayer(name, srs, ogr.wkbPoint)
        feature = ogr.Feature(layer.GetLayerDefn())
        feature.SetGeometry(ogr.CreateGeometryFromWkt("POINT (1 2)"))
        layer.CreateFeature(feature)
    data = None
    return path


def test_a_cancel_keeps_the_other_layers_of_the_geopackage(provider, tmp_path):
    import processing
    from qgis.core import QgsProcessingException, QgsProcessingFeedback

    mesh = str(tmp_path / "terrain.ply")
    write_ply(mesh, *terrace_quarry_terrain(size=224.0, spacing=1.0), "EPSG:32632")
    gpkg = _user_geopackage(str(tmp_path / "data.gpkg"))
    before = open(gpkg, "rb").read()
    feedback = QgsProcessingFeedback()
    feedback.progressChanged.connect(lambda value: feedback.cancel() if value > 50 else None)
    with pytest.raises(QgsProcessingException, match="^Canceled"):
        processing.run(
            "tinedges:detectedges",
            {"INPUT": mesh, "THRESHOLD": 0.0, "EDGES": f"ogr:dbname='{gpkg}' table=\"edges\" (geom)"},
            feedback=feedback,
        )
    assert open(gpkg, "rb").read() == before
    assert sorted(os.listdir(tmp_path)) == ["data.gpkg", "terrain.ply"]
    # the same run, not canceled, adds its layer beside the user's
    processing.run(
        "tinedges:detectedges",
        {"INPUT": mesh, "THRESHOLD": 30.0, "EDGES": f"ogr:dbname='{gpkg}' table=\"edges\" (geom)"},
    )
    assert _layers(gpkg) == ["edges", "rivers", "roads"]


def _levels_state(files):
    folder = files["out"] / "levels"
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in folder.iterdir()}


def test_a_hierarchy_that_fails_late_keeps_the_level_files_of_the_run_before(provider, files, monkeypatch):
    import processing
    from qgis.core import QgsProcessingException

    from tin_edge_detection.algorithms import edge_hierarchy
    from tin_edge_detection.core.errors import MeshError

    params = {
        "INPUT": files["ply"],
        "LEVELS": "0.5",
        "THRESHOLD": 10.0,
        "LEVELS_FOLDER": str(files["out"] / "levels"),
        "EDGES": _gpkg(files["out"]),
        "SUMMARY": str(files["out"] / "summary.csv"),
        "REPORT": str(files["out"] / "report.html"),
    }
    processing.run("tinedges:edgehierarchy", params)
    before = _fingerprint(files)
    assert len(_levels_state(files)) == 1

    def full_disk(*args, **kwargs):
        raise MeshError("No space left on device")

    monkeypatch.setattr(edge_hierarchy, "write_html", full_disk)  # the very last output fails
    with pytest.raises(QgsProcessingException, match="No space left"):
        processing.run("tinedges:edgehierarchy", {**params, "LEVELS": "0.5, 0.5"})
    assert _fingerprint(files) == before  # the first run's levels, edges, summary and report, as they were
    assert not [p for p in files["out"].rglob(TEMPORARY_PREFIX + "*")]


def test_an_unwritable_report_is_refused_before_any_work(provider, files):
    import processing
    from qgis.core import QgsProcessingException

    blocked = files["out"] / "blocked"
    blocked.write_text("a file where the report's folder should be")
    before = _fingerprint(files)
    with pytest.raises(QgsProcessingException, match="cannot be created, .*blocked is a file"):
        processing.run(
            "tinedges:edgehierarchy",
            {
                "INPUT": files["ply"],
                "LEVELS": "0.5",
                "LEVELS_FOLDER": str(files["out"] / "levels"),
                "EDGES": _gpkg(files["out"]),
                "SUMMARY": str(files["out"] / "summary.csv"),
                "REPORT": str(blocked / "r.html"),
            },
        )
    assert _fingerprint(files) == before


@pytest.mark.parametrize("name", ["edges", "edges.txt"])
def test_a_dxf_path_without_dxf_gets_the_dxf(provider, files, name):
    import processing
    from qgis.core import QgsVectorLayer

    dxf = files["out"] / name
    result = processing.run(
        "tinedges:detectedges",
        {"INPUT": files["ply"], "THRESHOLD": 10.0, "EDGES": _gpkg(files["out"]), "OUTPUT_DXF": str(dxf)},
    )
    written = result["OUTPUT_DXF"]
    assert os.path.getsize(written) > 1000
    assert QgsVectorLayer(written + "|layername=entities", "dxf", "ogr").featureCount() == result["SELECTED_EDGES"]
    assert sorted(os.listdir(files["out"])) == sorted(["edges.gpkg", os.path.basename(written)])


@pytest.fixture(scope="module")
def big_mesh(tmp_path_factory):
    """A mesh whose 1.08M edges above 0° take seconds to write."""
    mesh = str(tmp_path_factory.mktemp("big") / "big.ply")
    write_ply(mesh, *terrace_quarry_terrain(size=600.0, spacing=1.0), "EPSG:32632")
    return mesh


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM, signal.SIGKILL], ids=["SIGINT", "SIGTERM", "SIGKILL"])
@pytest.mark.parametrize("destination", ["file", "layer"])
def test_a_killed_qgis_process_leaves_the_old_geopackage(provider, big_mesh, files, sig, destination):
    """Ctrl+C cancels (no success, nothing left); SIGTERM and SIGKILL end the process where it is: the
    user's GeoPackage is untouched either way, and the next run removes the dead run's temporary file."""
    mesh, out = big_mesh, files["out"]
    gpkg = _user_geopackage(str(out / "edges.gpkg"))
    before = open(gpkg, "rb").read()
    edges = gpkg if destination == "file" else f"ogr:dbname='{gpkg}' table=\"edges\" (geom)"
    process = subprocess.Popen(
        ["qgis_process", "run", "tinedges:detectedges", "--", f"INPUT={mesh}", "THRESHOLD=0", f"EDGES={edges}"],
        env=enable_plugin(),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    staged = _wait_for_writing(out, process)
    process.send_signal(sig)
    code = process.wait(timeout=60)
    assert code != 0
    assert open(gpkg, "rb").read() == before  # not a byte of the user's file changed
    assert _layers(gpkg) == ["rivers", "roads"]
    assert [n for n in os.listdir(out) if not n.startswith(TEMPORARY_PREFIX)] == ["edges.gpkg"]
    assert staged.startswith(f"{TEMPORARY_PREFIX}{process.pid}-")
    if sig == signal.SIGINT:  # a cancel: the run removed its own temporary file
        assert os.listdir(out) == ["edges.gpkg"]
    # the next run removes what the killed one left, and writes its own
    code, _, stderr = run_qgis_process(
        "tinedges:detectedges", {"INPUT": files["ply"], "THRESHOLD": 10.0, "EDGES": edges}
    )
    assert code == 0, stderr[-400:]
    assert not [n for n in os.listdir(out) if n.startswith(TEMPORARY_PREFIX)]


def _wait_for_writing(out, process, timeout=120.0):
    """The name of the staged GeoPackage, once features are being written into it."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        assert process.poll() is None, "qgis_process ended before it was killed"
        staged = [n for n in os.listdir(out) if n.startswith(TEMPORARY_PREFIX) and n.endswith(".gpkg")]
        if staged and os.path.getsize(out / staged[0]) > 1_000_000:
            return staged[0]
        time.sleep(0.05)
    process.kill()
    raise AssertionError("the GeoPackage write never started")


def test_qgis_process_adds_a_layer_and_writes_a_dxf_under_the_name_given(provider, files):
    from qgis.core import QgsVectorLayer

    gpkg = _user_geopackage(_gpkg(files["out"]))
    dxf = files["out"] / "edges for CAD"
    code, results, stderr = run_qgis_process(
        "tinedges:detectedges",
        {
            "INPUT": files["ply"],
            "THRESHOLD": 10.0,
            "EDGES": f"ogr:dbname='{gpkg}' table=\"edges\" (geom)",
            "OUTPUT_DXF": dxf,
        },
    )
    assert code == 0, stderr[-400:]
    assert _layers(gpkg) == ["edges", "rivers", "roads"]
    assert results["OUTPUT_DXF"] == str(dxf)
    assert QgsVectorLayer(f"{dxf}|layername=entities", "dxf", "ogr").featureCount() == results["SELECTED_EDGES"] > 0
    assert sorted(os.listdir(files["out"])) == ["edges for CAD", "edges.gpkg"]


@pytest.mark.parametrize("runner", ["processing.run", "qgis_process"])
def test_a_replaced_file_keeps_its_mode_and_a_link_stays_a_link(provider, files, runner):
    import processing

    tin, obj_target = files["out"] / "tin.ply", files["out"] / "cad" / "faces.obj"
    tin.write_text("an older TIN")
    tin.chmod(0o600)
    obj_target.parent.mkdir()
    obj_target.write_text("an older OBJ")
    link = files["out"] / "faces.obj"
    link.symlink_to(obj_target)
    runs = [
        ("tinedges:triangulateground", {"INPUT": files["las"], "OUTPUT": str(tin)}),
        (
            "tinedges:detectedges",
            {
                "INPUT": files["ply"],
                "THRESHOLD": 10.0,
                "EDGES": _gpkg(files["out"]),
                "FACES": str(files["out"] / "faces.gpkg"),
                "OUTPUT_OBJ": str(link),
            },
        ),
    ]
    for algorithm, params in runs:
        if runner == "qgis_process":
            code, _, stderr = run_qgis_process(algorithm, params)
            assert code == 0, stderr[-400:]
        else:
            processing.run(algorithm, params)
    assert tin.read_bytes().startswith(b"ply") and stat.S_IMODE(tin.stat().st_mode) == 0o600
    assert link.is_symlink() and obj_target.read_text().startswith("# written by TIN Edge Detection")
    assert not [p for p in files["out"].rglob(".*")]


@pytest.fixture
def small_disk(tmp_path):
    """A 2 MB file system of its own (tmpfs), made and removed here; skips without root or mount."""
    folder = tmp_path / "full"
    folder.mkdir()
    made = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=2m", "tmpfs", str(folder)], capture_output=True)
    if made.returncode != 0:
        pytest.skip(f"cannot mount a small file system: {made.stderr.decode(errors='replace').strip()}")
    try:
        yield folder
    finally:
        subprocess.run(["umount", str(folder)], check=True)


@pytest.mark.parametrize("output", ["FACES", "EDGES"])
def test_a_full_disk_fails_with_the_path_and_publishes_nothing(provider, tmp_path, small_disk, output):
    """45,000 faces or their edges do not fit in 2 MB: the run fails in words and leaves the file system as it was."""
    import processing
    from qgis.core import QgsProcessingException

    mesh = str(tmp_path / "terrain.ply")
    write_ply(mesh, *terrace_quarry_terrain(size=150.0, spacing=1.0), "EPSG:32632")
    kept = small_disk / "kept.txt"
    kept.write_text("the user's")
    target = small_disk / "big.gpkg"
    params = {"INPUT": mesh, "THRESHOLD": 0.0, "EDGES": str(tmp_path / "edges.gpkg"), output: str(target)}
    with pytest.raises(QgsProcessingException, match=rf"{re.escape(str(target))}.*No space left on device"):
        processing.run("tinedges:detectedges", params)
    assert os.listdir(small_disk) == ["kept.txt"]


def test_a_geopackage_name_of_up_to_247_bytes_is_written_and_a_longer_one_refused(provider, files):
    """SQLite adds '-journal' to a GeoPackage's name, within the 255 bytes a file name may have."""
    import processing
    from qgis.core import QgsProcessingException, QgsVectorLayer

    longest = files["out"] / ("é" * 120 + "x.gpkg")  # 247 bytes of UTF-8
    result = processing.run("tinedges:detectedges", {"INPUT": files["ply"], "THRESHOLD": 10.0, "EDGES": str(longest)})
    assert QgsVectorLayer(result["EDGES"]).featureCount() == result["SELECTED_EDGES"] > 0
    assert os.listdir(files["out"]) == [longest.name]
    with pytest.raises(QgsProcessingException, match=r"is 248 bytes long; a GeoPackage's may have 247 at the most"):
        processing.run(
            "tinedges:detectedges", {"INPUT": files["ply"], "EDGES": str(files["out"] / ("é" * 121 + "x.gpkg"))}
        )
    assert os.listdir(files["out"]) == [longest.name]
