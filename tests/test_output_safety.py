"""Nothing the user owns is lost: outputs never replace an input or each other, a canceled or failed run
removes only what it created, and a killed qgis_process leaves the old file or the new one, never half.

Every case runs through processing.run and through qgis_process.
"""
import hashlib
import os
import re
import signal
import subprocess
import time

import pytest

from tests.conftest import qgis_process_env, run_qgis_process
from tests.corpus import small_terrain
from tests.synthetic import terrace_quarry_terrain, write_synthetic_las
from tin_edge_detection.core.files import TEMPORARY_PREFIX
from tin_edge_detection.core.mesh_io import write_obj, write_ply

SAME_AS_INPUT = "would overwrite the input"
TWO_OUTPUTS = "would both be written to"


@pytest.fixture
def files(tmp_path):
    return _make_files(tmp_path / "case")


def _gpkg(out, name="edges.gpkg"):
    return str(out / name)


# (algorithm, parameters from the files, message)
CASES = {
    "LAS over its own input": ("tinedges:triangulateground",
                               lambda f: {"INPUT": f["las"], "OUTPUT": f["las"]}, SAME_AS_INPUT),
    "OBJ over the input OBJ": ("tinedges:detectedges", lambda f: {
        "INPUT": f["obj"], "EDGES": _gpkg(f["out"]), "OUTPUT_OBJ": f["obj"]}, SAME_AS_INPUT),
    "DXF over the input PLY": ("tinedges:detectedges", lambda f: {
        "INPUT": f["ply"], "EDGES": _gpkg(f["out"]), "OUTPUT_DXF": f["ply"]}, SAME_AS_INPUT),
    "HTML over the input mesh": ("tinedges:anglehistogram", lambda f: {
        "INPUT": f["ply"], "OUTPUT_HTML": f["ply"]}, SAME_AS_INPUT),
    "REPORT over the input mesh": ("tinedges:edgehierarchy", lambda f: {
        "INPUT": f["ply"], "LEVELS": "0.5", "LEVELS_FOLDER": str(f["out"] / "levels"), "EDGES": _gpkg(f["out"]),
        "SUMMARY": str(f["out"] / "summary.csv"), "REPORT": f["ply"]}, SAME_AS_INPUT),
    "EDGES = FACES": ("tinedges:detectedges", lambda f: {
        "INPUT": f["ply"], "EDGES": _gpkg(f["out"]), "FACES": _gpkg(f["out"])}, TWO_OUTPUTS),
    "DXF = the EDGES GeoPackage": ("tinedges:detectedges", lambda f: {
        "INPUT": f["ply"], "EDGES": _gpkg(f["out"]), "OUTPUT_DXF": _gpkg(f["out"])}, TWO_OUTPUTS),
    "OBJ = the EDGES GeoPackage": ("tinedges:detectedges", lambda f: {
        "INPUT": f["ply"], "EDGES": _gpkg(f["out"]), "OUTPUT_OBJ": _gpkg(f["out"])}, TWO_OUTPUTS),
    "HTML = SUMMARY": ("tinedges:anglehistogram", lambda f: {
        "INPUT": f["ply"], "OUTPUT_HTML": str(f["out"] / "x.csv"), "SUMMARY": str(f["out"] / "x.csv")}, TWO_OUTPUTS),
    "EDGES = SUMMARY of the hierarchy": ("tinedges:edgehierarchy", lambda f: {
        "INPUT": f["ply"], "LEVELS": "0.5", "LEVELS_FOLDER": str(f["out"] / "levels"), "EDGES": _gpkg(f["out"]),
        "SUMMARY": _gpkg(f["out"])}, TWO_OUTPUTS),
    "a layer of the GeoPackage twice": ("tinedges:detectedges", lambda f: {
        "INPUT": f["ply"], "EDGES": f"ogr:dbname='{_gpkg(f['out'])}' table=\"a\" (geom)",
        "FACES": f"ogr:dbname='{_gpkg(f['out'])}' table=\"a\" (geom)"}, TWO_OUTPUTS),
    "the level folder is a file": ("tinedges:decimatemesh", lambda f: {
        "INPUT": f["ply"], "LEVELS": "0.5", "OUTPUT_FOLDER": f["obj"], "TABLE": str(f["out"] / "t.csv")},
        "is a file, not a folder"),
}


def _fingerprint(files):
    """The name, size and digest of every file of the case, to show nothing changed."""
    paths = [files["ply"], files["obj"], files["las"]] + [str(p) for p in files["out"].rglob("*")]
    return {p: hashlib.sha256(open(p, "rb").read()).hexdigest() for p in paths if os.path.isfile(p)}


@pytest.mark.parametrize("case", sorted(CASES))
def test_processing_run_refuses_before_any_work(provider, files, case):
    from qgis.core import QgsProcessingException

    import processing

    algorithm, params, message = CASES[case]
    before = _fingerprint(files)
    with pytest.raises(QgsProcessingException, match=message):
        processing.run(algorithm, params(files))
    assert _fingerprint(files) == before


def test_qgis_process_refuses_every_case(provider, tmp_path):
    for case, (algorithm, params, message) in sorted(CASES.items()):
        case_files = _make_files(tmp_path / case.replace(" ", "_"))
        before = _fingerprint(case_files)
        code, _, stderr = run_qgis_process(algorithm, params(case_files))
        assert code != 0 and re.search(message, stderr), f"{case}: {stderr[-400:]}"
        assert _fingerprint(case_files) == before, case


def _make_files(folder):
    """A small terrain as PLY and OBJ, a LAS survey, and a folder for the outputs."""
    folder.mkdir(parents=True)
    vertices, faces = small_terrain()
    ply, obj, las = folder / "terrain.ply", folder / "terrain.obj", folder / "survey.las"
    write_ply(str(ply), vertices, faces, "EPSG:32632")
    write_obj(str(obj), vertices, faces)
    write_synthetic_las(str(las), size=30.0, spacing=2.0, origin=(450000.0, 5400000.0), epsg=32632)
    out = folder / "out"
    out.mkdir()
    return {"ply": str(ply), "obj": str(obj), "las": str(las), "out": out}


def test_two_layers_of_one_geopackage_are_two_outputs(provider, files):
    import processing
    from qgis.core import QgsVectorLayer

    gpkg = _gpkg(files["out"])
    result = processing.run("tinedges:detectedges", {
        "INPUT": files["ply"], "THRESHOLD": 10.0, "EDGES": f"ogr:dbname='{gpkg}' table=\"edges\" (geom)",
        "FACES": f"ogr:dbname='{gpkg}' table=\"faces\" (geom)"})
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
    from qgis.core import QgsProcessingException, QgsProcessingFeedback

    import processing

    mesh = str(tmp_path / "terrain.ply")
    write_ply(mesh, *terrace_quarry_terrain(size=224.0, spacing=1.0), "EPSG:32632")
    gpkg = _user_geopackage(str(tmp_path / "data.gpkg"))
    before = open(gpkg, "rb").read()
    feedback = QgsProcessingFeedback()
    feedback.progressChanged.connect(lambda value: feedback.cancel() if value > 50 else None)
    with pytest.raises(QgsProcessingException, match="^Canceled"):
        processing.run("tinedges:detectedges", {"INPUT": mesh, "THRESHOLD": 0.0,
                                                "EDGES": f"ogr:dbname='{gpkg}' table=\"edges\" (geom)"},
                       feedback=feedback)
    assert open(gpkg, "rb").read() == before
    assert sorted(os.listdir(tmp_path)) == ["data.gpkg", "terrain.ply"]
    # the same run, not canceled, adds its layer beside the user's
    processing.run("tinedges:detectedges", {"INPUT": mesh, "THRESHOLD": 30.0,
                                            "EDGES": f"ogr:dbname='{gpkg}' table=\"edges\" (geom)"})
    assert _layers(gpkg) == ["edges", "rivers", "roads"]


def test_a_failed_hierarchy_keeps_the_level_files_of_the_run_before(provider, files):
    from qgis.core import QgsProcessingException

    import processing

    folder = files["out"] / "levels"
    params = {"INPUT": files["ply"], "LEVELS": "0.5", "THRESHOLD": 10.0, "LEVELS_FOLDER": str(folder),
              "EDGES": _gpkg(files["out"]), "SUMMARY": str(files["out"] / "summary.csv")}
    processing.run("tinedges:edgehierarchy", params)
    first = _fingerprint({"ply": files["ply"], "obj": files["obj"], "las": files["las"], "out": folder})
    blocked = files["out"] / "blocked"
    blocked.write_text("a file where the report's folder should be")
    with pytest.raises(QgsProcessingException):
        processing.run("tinedges:edgehierarchy", {**params, "LEVELS": "0.4", "REPORT": str(blocked / "r.html")})
    assert _fingerprint({"ply": files["ply"], "obj": files["obj"], "las": files["las"], "out": folder}) == first
    assert not [n for n in os.listdir(folder) if n.startswith(TEMPORARY_PREFIX)]


@pytest.mark.parametrize("name", ["edges", "edges.txt"])
def test_a_dxf_path_without_dxf_gets_the_dxf(provider, files, name):
    import processing
    from qgis.core import QgsVectorLayer

    dxf = files["out"] / name
    result = processing.run("tinedges:detectedges", {"INPUT": files["ply"], "THRESHOLD": 10.0,
                                                     "EDGES": _gpkg(files["out"]), "OUTPUT_DXF": str(dxf)})
    written = result["OUTPUT_DXF"]
    assert os.path.getsize(written) > 1000
    assert QgsVectorLayer(written + "|layername=entities", "dxf", "ogr").featureCount() == result["SELECTED_EDGES"]
    assert sorted(os.listdir(files["out"])) == sorted(["edges.gpkg", os.path.basename(written)])


def _long_write(tmp_path):
    """A mesh whose edges take seconds to write, and a GeoPackage of the user's where they go."""
    mesh = str(tmp_path / "big.ply")
    write_ply(mesh, *terrace_quarry_terrain(size=1000.0, spacing=1.0), "EPSG:32632")
    return mesh


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL])
@pytest.mark.parametrize("destination", ["file", "layer"])
def test_a_killed_qgis_process_leaves_the_old_geopackage(provider, tmp_path, sig, destination):
    mesh = _long_write(tmp_path)
    out = tmp_path / "out"
    out.mkdir()
    gpkg = _user_geopackage(str(out / "edges.gpkg"))
    before = open(gpkg, "rb").read()
    edges = gpkg if destination == "file" else f"ogr:dbname='{gpkg}' table=\"edges\" (geom)"
    run_qgis_process("tinedges:detectedges", {"INPUT": mesh, "THRESHOLD": 89.0, "EDGES": str(out / "warm.gpkg")})
    os.remove(out / "warm.gpkg")  # the plugin is enabled and warm
    process = subprocess.Popen(["qgis_process", "run", "tinedges:detectedges", "--", f"INPUT={mesh}",
                                "THRESHOLD=0", f"EDGES={edges}"], env=qgis_process_env(),
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    staged = _wait_for_writing(out, process)
    process.send_signal(sig)
    process.wait(timeout=30)
    assert open(gpkg, "rb").read() == before  # not a byte of the user's file changed
    assert _layers(gpkg) == ["rivers", "roads"]
    assert [n for n in os.listdir(out) if not n.startswith(TEMPORARY_PREFIX)] == ["edges.gpkg"]
    assert staged.startswith(f"{TEMPORARY_PREFIX}{process.pid}-")
    # the next run removes what the killed one left, and writes its own
    code, _, stderr = run_qgis_process("tinedges:detectedges", {"INPUT": mesh, "THRESHOLD": 60.0, "EDGES": edges})
    assert code == 0, stderr[-400:]
    assert not [n for n in os.listdir(out) if n.startswith(TEMPORARY_PREFIX)]


def _wait_for_writing(out, process, timeout=120.0):
    """The name of the staged GeoPackage, once features are being written into it."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        assert process.poll() is None, "qgis_process ended before it was killed"
        staged = [n for n in os.listdir(out) if n.startswith(TEMPORARY_PREFIX) and n.endswith(".gpkg")]
        if staged and os.path.getsize(out / staged[0]) > 2_000_000:
            return staged[0]
        time.sleep(0.05)
    process.kill()
    raise AssertionError("the GeoPackage write never started")
