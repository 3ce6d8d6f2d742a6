"""A corpus of broken inputs, built into a folder, with the message each must produce, and of outputs
that must be refused before any work (over an input, or two on one path).

Shared by tests/test_bad_input.py and tests/test_output_safety.py; every case ends in a
regular expression the user-facing error must match.
"""
import os

import numpy as np

from tests import synthetic
from tests.synthetic import write_synthetic_las
from tin_edge_detection.core.mesh_io import write_obj, write_ply

ASCII_PLY = (
    "ply\nformat ascii 1.0\nelement vertex {n}\nproperty double x\nproperty double y\nproperty double z\n"
    "element face {m}\nproperty list uchar int vertex_indices\nend_header\n"
)


def _ascii_ply(path, vertices, faces):
    with open(path, "w", encoding="ascii") as handle:
        handle.write(ASCII_PLY.format(n=len(vertices), m=len(faces)))
        for v in vertices:
            handle.write(" ".join(repr(float(c)) if np.isfinite(c) else str(c).lower() for c in v) + "\n")
        for f in faces:
            handle.write("3 " + " ".join(str(i) for i in f) + "\n")
    return path


def small_terrain():
    x = np.arange(0.0, 12.0)
    xx, _ = np.meshgrid(x, x)
    return synthetic.grid_mesh(x, x, synthetic.step_profile(xx, [(5.0, 6.0, 1.0)]))


def _put(path, content):
    with open(path, "wb") as handle:
        handle.write(content)
    return path


def _random_bytes(draw):
    """The draw-th 4096 random bytes of one seeded generator."""
    rng = np.random.default_rng(11)
    return [rng.bytes(4096) for _ in range(draw + 1)][-1]


def _truncated_ply(path):
    vertices, faces = small_terrain()
    write_ply(path, vertices, faces)
    with open(path, "rb") as handle:
        blob = handle.read()
    return _put(path, blob[: len(blob) // 2])


def _folder(path):
    os.makedirs(path, exist_ok=True)
    return path


def _with_bad_coordinate(path, vertex, axis, value):
    vertices, faces = small_terrain()
    vertices[vertex, axis] = value
    return _ascii_ply(path, vertices, faces)


def _past_the_vertex_list(path):
    vertices, faces = small_terrain()
    return _ascii_ply(path, vertices[:10], faces[:20])


def _no_faces(path):
    return _ascii_ply(path, small_terrain()[0], [])


def _all_degenerate(path):
    line = np.column_stack([np.arange(6.0), np.arange(6.0), np.zeros(6)])
    return _ascii_ply(path, line, [[0, 1, 2], [2, 3, 4]])


# case name: (file name, builder of the file at a path, message regex) of the mesh inputs every mesh
# algorithm must refuse; the files are built by build_mesh_cases, when the tests run
MESH_CASES = {
    "missing file": ("missing.ply", lambda path: path, "not found"),
    "a folder": ("a folder.ply", _folder, "is a folder"),
    "random bytes .ply": ("random.ply", lambda path: _put(path, _random_bytes(0)), "Cannot read mesh"),
    "random bytes .obj": ("random.obj", lambda path: _put(path, _random_bytes(1)), "no faces"),
    "truncated .ply": ("truncated.ply", _truncated_ply, "Cannot read mesh"),
    "faces past the vertex list": ("past.ply", _past_the_vertex_list, "corrupt: faces refer to vertices past"),
    "NaN coordinates": ("nan.ply", lambda path: _with_bad_coordinate(path, 3, 2, np.nan), "NaN or infinite"),
    "Inf coordinates": ("inf.ply", lambda path: _with_bad_coordinate(path, 5, 0, np.inf), "NaN or infinite"),
    "zero faces": ("points.ply", _no_faces, "no faces"),
    "all faces degenerate": ("sliver.ply", _all_degenerate, "degenerate"),
}


def build_mesh_cases(folder):
    """{case name: (input path, message regex)}, each case's file built in folder."""
    return {
        name: (build(os.path.join(folder, file_name)), message)
        for name, (file_name, build, message) in MESH_CASES.items()
    }


def non_manifold_fan(path):
    """A terrain with a fin: a third face on the interior edge 13-14, so that edge is non-manifold.

    Usable: the algorithms measure the rest and count the fan edge.
    """
    vertices, faces = small_terrain()
    fin_top = [[1.5, 1.0, 4.0]]
    write_ply(path, np.vstack([vertices, fin_top]), np.vstack([faces, [[13, 14, len(vertices)]]]))
    return path


SAME_AS_INPUT = "would overwrite the input"
TWO_OUTPUTS = "would both be written to"


def _gpkg(out):
    return str(out / "edges.gpkg")


def _fifo(path):
    if not os.path.exists(path):
        os.mkfifo(path)
    return str(path)


# outputs that must be refused before any work: {case: (algorithm, parameters from the files, message)}
OUTPUT_CASES = {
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
    "a FIFO as the DXF": ("tinedges:detectedges", lambda f: {
        "INPUT": f["ply"], "EDGES": _gpkg(f["out"]), "OUTPUT_DXF": _fifo(f["out"] / "pipe.dxf")},
        "not a regular file"),
    "the level folder is a file": ("tinedges:decimatemesh", lambda f: {
        "INPUT": f["ply"], "LEVELS": "0.5", "OUTPUT_FOLDER": f["obj"], "TABLE": str(f["out"] / "t.csv")},
        "is a file, not a folder"),
}


def output_case_files(folder):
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
