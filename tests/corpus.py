"""A corpus of broken inputs, built into a folder, with the message each must produce, and of outputs
that must be refused before any work (over an input, or two on one path).

Shared by tests/test_bad_input.py and tests/test_output_safety.py; every case ends in a
regular expression the user-facing error must match.
"""

import os

import numpy as np

import synthetic
from synthetic import write_synthetic_las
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
    "truncated .ply": (
        "truncated.ply",
        _truncated_ply,
        r"header announces 144 vertices and 242 faces, which take at least 3,698 bytes, but the "
        r"file holds 3,\d{3} bytes",
    ),
    "faces past the vertex list": (
        "past.ply",
        _past_the_vertex_list,
        r"corrupt: line 2\d: a face refers to vertex 1\d, but the file holds 10 ",
    ),
    "NaN coordinates": ("nan.ply", lambda path: _with_bad_coordinate(path, 3, 2, np.nan), "NaN or infinite"),
    "Inf coordinates": ("inf.ply", lambda path: _with_bad_coordinate(path, 5, 0, np.inf), "NaN or infinite"),
    "zero faces": ("points.ply", _no_faces, "no faces"),
    "all faces degenerate": ("sliver.ply", _all_degenerate, "degenerate"),
}


def _edited(path, old, new, ascii_ply=False):
    """small_terrain as a binary (or ASCII) PLY at path, with the first `old` of its bytes replaced by `new`."""
    vertices, faces = small_terrain()
    (_ascii_ply if ascii_ply else write_ply)(path, vertices, faces)
    with open(path, "rb") as handle:
        blob = handle.read()
    return _put(path, blob.replace(old.encode(), new.encode(), 1))


def _binary_face_past_the_vertices(path):
    vertices, faces = small_terrain()
    faces[7, 1] = 150
    write_ply(path, vertices, faces)
    return path


_LIE = "header announces {} vertices and {} faces, which take at least .* but the file holds"
_FOUR_VERTICES = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 1\n"
_TERA = "1000000000000"

# headers that announce more than their file can hold: a reader would allocate for them (MDAL grew to 24 GB)
MESH_CASES.update(
    {
        "PLY claiming 10^12 faces": (
            "tera-faces.ply",
            lambda p: _edited(p, "face 242", "face " + _TERA),
            _LIE.format(144, "1,000,000,000,000"),
        ),
        "PLY claiming 2^31 faces": (
            "giga-faces.ply",
            lambda p: _edited(p, "face 242", f"face {2**31}"),
            _LIE.format(144, "2,147,483,648"),
        ),
        "PLY claiming 10^12 vertices": (
            "tera-vertices.ply",
            lambda p: _edited(p, "vertex 144", "vertex " + _TERA),
            _LIE.format("1,000,000,000,000", 242),
        ),
        "ASCII PLY claiming 10^12 faces": (
            "tera-ascii.ply",
            lambda p: _edited(p, "face 242", "face " + _TERA, True),
            _LIE.format(144, "1,000,000,000,000"),
        ),
        "OFF claiming 10^12 faces": (
            "tera.off",
            lambda p: _put(p, f"OFF\n4 {_TERA} 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n".encode()),
            _LIE.format(4, "1,000,000,000,000"),
        ),
        "binary STL claiming 2^32-1 triangles": (
            "giga.stl",
            lambda p: _put(p, bytes(80) + b"\xff" * 4 + bytes(500)),
            _LIE.format(0, "4,294,967,295"),
        ),
        "PLY with a negative count": (
            "negative-count.ply",
            lambda p: _edited(p, "face 242", "face -242"),
            "gives -242 as the number of face records, which is not a count",
        ),
        "PLY without end_header": ("no-end.ply", lambda p: _edited(p, "end_header", "end_of_it"), "no end_header line"),
        "PLY without a format line": (
            "no-format.ply",
            lambda p: _edited(p, "format binary_little_endian 1.0\n", ""),
            "no format line",
        ),
        "PLY with an unknown property type": (
            "quad-type.ply",
            lambda p: _edited(p, "double x", "quad x"),
            "'property quad x' is not a property PLY knows",
        ),
        "PLY vertices without x": (
            "no-x.ply",
            lambda p: _edited(p, "double x", "double w"),
            r"its vertices have no x, y and z \(their properties: w, y, z\)",
        ),
    }
)

# records that trimesh reads wrongly, or fails on in numpy's words: each named by its line
MESH_CASES.update(
    {
        "binary PLY face past its vertices": (
            "past-binary.ply",
            _binary_face_past_the_vertices,
            r"faces refer to vertex 150 \(counting from 0\), past the 144 it holds",
        ),
        "binary PLY data that does not match": (
            "mismatch.ply",
            lambda p: _edited(p, "uchar int", "uchar short"),
            "its binary data does not match the records its header announces",
        ),
        "PLY ending before its last faces": (
            "fewer.ply",
            lambda p: _edited(p, "face 242", "face 250", True),
            "it ends after 242 of the 250 faces its header announces",
        ),
        "negative face index": (
            "negative.ply",
            lambda p: _edited(p, "\n3 15 ", "\n3 -3 ", True),
            r"line \d+: a face refers to vertex -3; vertex numbers cannot be negative",
        ),
        "a word in a face": (
            "word.ply",
            lambda p: _edited(p, "\n3 0 ", "\n3 zero ", True),
            r"line \d+: 'zero' is not a vertex number",
        ),
        "a vertex line cut short": (
            "short-vertex.ply",
            lambda p: _edited(p, "\n1.0 0.0 ", "\n1.0 ", True),
            r"line 11: the record ends after 2 values",
        ),
        "coordinates near 1e301": (
            "huge.ply",
            lambda p: _edited(p, "\n11.0 11.0 ", "\n1.1e301 11.0 ", True),
            r"coordinates up to 1.1e\+301: beyond ±1e\+75 the face areas overflow",
        ),
        "OBJ counting from 0": (
            "zero-based.obj",
            lambda p: _put(p, (_FOUR_VERTICES + "f 0 1 2\nf 1 3 2\n").encode()),
            "line 5 has a face with vertex number 0, but OBJ numbers vertices from 1",
        ),
        "OBJ face past the vertices": (
            "past.obj",
            lambda p: _put(p, (_FOUR_VERTICES + "f 1 2 3\nf 2 5 3\n").encode()),
            r"line 6: a face refers to vertex 5, but the file holds 4 vertices "
            r"\(numbered from 1\)",
        ),
        "OBJ vertex of two coordinates": (
            "flat.obj",
            lambda p: _put(p, ("v 0 0\n" + _FOUR_VERTICES[8:] + "f 1 2 3\n").encode()),
            r"line 1: a vertex needs three coordinates \(x y z\), this one has 2",
        ),
        "OBJ face with a word": (
            "word.obj",
            lambda p: _put(p, (_FOUR_VERTICES + "f 1 2 c\n").encode()),
            "line 5: 'c' is not a vertex number",
        ),
        "OFF face list cut short": (
            "short.off",
            lambda p: _put(p, b"OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 1\n3 0 1 2\n3 1 3\n"),
            "line 8: a list of 3 values holds 2",
        ),
        "OFF ending before its faces": (
            "fewer.off",
            lambda p: _put(p, b"OFF\n4 5 0\n0 0 0\n1 0 0\n0 1 0\n1 1 1\n3 0 1 2\n3 1 3 2\n"),
            "it ends after 2 of the 5 face records",
        ),
    }
)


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


NOT_A_GEOPACKAGE = "is not a GeoPackage, so no layer can be added to it"


def _evaluation(detected, reference, table):
    return {"DETECTED": detected, "REFERENCE": reference, "BUFFER": 1.0, "TABLE": table}


# outputs that must be refused before any work: {case: (algorithm, parameters from the files, message)}
OUTPUT_CASES = {
    "the evaluation table over the DETECTED file": (
        "tinedges:evaluateedges",
        lambda f: _evaluation(f["lines"], f["lines"] + "|layername=ref", f["lines"]),
        SAME_AS_INPUT,
    ),
    "the evaluation table over the reference layer": (
        "tinedges:evaluateedges",
        lambda f: _evaluation(
            f["lines"] + "|layername=det", f["lines"] + "|layername=ref", f["lines"] + "|layername=ref"
        ),
        SAME_AS_INPUT,
    ),
    "the evaluation table over the detected layer, named in another case": (
        "tinedges:evaluateedges",
        lambda f: _evaluation(
            f["lines"] + "|layername=det", f["lines"] + "|layername=ref", f["lines"] + "|layername=DET"
        ),
        SAME_AS_INPUT,
    ),
    "the evaluation table as a database URI of the reference": (
        "tinedges:evaluateedges",
        lambda f: _evaluation(
            f["lines"] + "|layername=det", f["lines"] + "|layername=ref", f"ogr:dbname='{f['lines']}' table=\"ref\""
        ),
        SAME_AS_INPUT,
    ),
    "the model's TIN over its point cloud": (
        "tinedges:tinedgeworkflow",
        lambda f: {"pointcloud": f["las"], "threshold": 30.0, "ground_tin": f["las"]},
        SAME_AS_INPUT,
    ),
    "the model's report over its point cloud": (
        "tinedges:tinedgeworkflow",
        lambda f: {"pointcloud": f["las"], "threshold": 30.0, "histogram_report": f["las"]},
        SAME_AS_INPUT,
    ),
    "a layer for a text file named .gpkg": (
        "tinedges:detectedges",
        lambda f: {
            "INPUT": f["ply"],
            "EDGES": _gpkg(f["out"]),
            "FACES": f"{f['text']}|layername=f",
        },
        NOT_A_GEOPACKAGE,
    ),
    "LAS over its own input": (
        "tinedges:triangulateground",
        lambda f: {"INPUT": f["las"], "OUTPUT": f["las"]},
        SAME_AS_INPUT,
    ),
    "OBJ over the input OBJ": (
        "tinedges:detectedges",
        lambda f: {"INPUT": f["obj"], "EDGES": _gpkg(f["out"]), "OUTPUT_OBJ": f["obj"]},
        SAME_AS_INPUT,
    ),
    "DXF over the input PLY": (
        "tinedges:detectedges",
        lambda f: {"INPUT": f["ply"], "EDGES": _gpkg(f["out"]), "OUTPUT_DXF": f["ply"]},
        SAME_AS_INPUT,
    ),
    "HTML over the input mesh": (
        "tinedges:anglehistogram",
        lambda f: {"INPUT": f["ply"], "OUTPUT_HTML": f["ply"]},
        SAME_AS_INPUT,
    ),
    "REPORT over the input mesh": (
        "tinedges:edgehierarchy",
        lambda f: {
            "INPUT": f["ply"],
            "LEVELS": "0.5",
            "LEVELS_FOLDER": str(f["out"] / "levels"),
            "EDGES": _gpkg(f["out"]),
            "SUMMARY": str(f["out"] / "summary.csv"),
            "REPORT": f["ply"],
        },
        SAME_AS_INPUT,
    ),
    "EDGES = FACES": (
        "tinedges:detectedges",
        lambda f: {"INPUT": f["ply"], "EDGES": _gpkg(f["out"]), "FACES": _gpkg(f["out"])},
        TWO_OUTPUTS,
    ),
    "DXF = the EDGES GeoPackage": (
        "tinedges:detectedges",
        lambda f: {"INPUT": f["ply"], "EDGES": _gpkg(f["out"]), "OUTPUT_DXF": _gpkg(f["out"])},
        TWO_OUTPUTS,
    ),
    "OBJ = the EDGES GeoPackage": (
        "tinedges:detectedges",
        lambda f: {"INPUT": f["ply"], "EDGES": _gpkg(f["out"]), "OUTPUT_OBJ": _gpkg(f["out"])},
        TWO_OUTPUTS,
    ),
    "HTML = SUMMARY": (
        "tinedges:anglehistogram",
        lambda f: {"INPUT": f["ply"], "OUTPUT_HTML": str(f["out"] / "x.csv"), "SUMMARY": str(f["out"] / "x.csv")},
        TWO_OUTPUTS,
    ),
    "EDGES = SUMMARY of the hierarchy": (
        "tinedges:edgehierarchy",
        lambda f: {
            "INPUT": f["ply"],
            "LEVELS": "0.5",
            "LEVELS_FOLDER": str(f["out"] / "levels"),
            "EDGES": _gpkg(f["out"]),
            "SUMMARY": _gpkg(f["out"]),
        },
        TWO_OUTPUTS,
    ),
    "a layer of the GeoPackage twice": (
        "tinedges:detectedges",
        lambda f: {
            "INPUT": f["ply"],
            "EDGES": f"ogr:dbname='{_gpkg(f['out'])}' table=\"a\" (geom)",
            "FACES": f"ogr:dbname='{_gpkg(f['out'])}' table=\"a\" (geom)",
        },
        TWO_OUTPUTS,
    ),
    "a FIFO as the DXF": (
        "tinedges:detectedges",
        lambda f: {"INPUT": f["ply"], "EDGES": _gpkg(f["out"]), "OUTPUT_DXF": _fifo(f["out"] / "pipe.dxf")},
        "not a regular file",
    ),
    "the level folder is a file": (
        "tinedges:decimatemesh",
        lambda f: {"INPUT": f["ply"], "LEVELS": "0.5", "OUTPUT_FOLDER": f["obj"], "TABLE": str(f["out"] / "t.csv")},
        "is a file, not a folder",
    ),
}


def _hierarchy_of_cloud(cloud, out):
    return {
        "POINT_CLOUD": cloud,
        "LEVELS": "0.5",
        "LEVELS_FOLDER": str(out / "levels"),
        "EDGES": _gpkg(out),
        "SUMMARY": str(out / "summary.csv"),
    }


# inputs other than meshes that must be refused before any work: {case: (algorithm, parameters from the files
# of output_case_files, the whole sentence, on a line of its own, as a regex)}
INPUT_CASES = {
    "a point cloud file that does not exist": (
        "tinedges:edgehierarchy",
        lambda f: _hierarchy_of_cloud(str(f["out"] / "survey-missing.laz"), f["out"]),
        r"(?m)^\s*Point cloud file not found: /\S+/out/survey-missing\.laz$",
    ),
    "a point cloud file that does not exist, to triangulate": (
        "tinedges:triangulateground",
        lambda f: {"INPUT": str(f["out"] / "survey-missing.las"), "OUTPUT": str(f["out"] / "tin.ply")},
        r"(?m)^\s*Point cloud file not found: /\S+/out/survey-missing\.las$",
    ),
    "a folder as the point cloud": (
        "tinedges:edgehierarchy",
        lambda f: _hierarchy_of_cloud(str(f["out"]), f["out"]),
        r"(?m)^\s*/\S+/out is a folder, not a point cloud file\.$",
    ),
    "a line layer as the vector points": (
        "tinedges:triangulateground",
        lambda f: {"POINTS": f["lines"] + "|layername=det", "OUTPUT": str(f["out"] / "tin.ply")},
        r"(?m)^\s*'Input, one of three: vector points' takes a point layer, but /\S+/lines\.gpkg\|layername=det is "
        r"a line layer\.$",
    ),
}


def line_geopackage(path, layers):
    """A GeoPackage (EPSG:32632) of line layers: {name: [WKT]}."""
    from osgeo import ogr, osr

    data = ogr.GetDriverByName("GPKG").CreateDataSource(str(path))
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(32632)
    for name, lines in layers.items():
        layer = data.CreateLayer(name, srs, ogr.wkbLineString)
        for wkt in lines:
            feature = ogr.Feature(layer.GetLayerDefn())
            feature.SetGeometry(ogr.CreateGeometryFromWkt(wkt))
            layer.CreateFeature(feature)
    data = None
    return str(path)


def output_case_files(folder):
    """A small terrain as PLY and OBJ, a LAS survey, a GeoPackage of detected and reference lines, a text
    file named .gpkg, and a folder for the outputs."""
    folder.mkdir(parents=True)
    vertices, faces = small_terrain()
    ply, obj, las = folder / "terrain.ply", folder / "terrain.obj", folder / "survey.las"
    write_ply(str(ply), vertices, faces, "EPSG:32632")
    write_obj(str(obj), vertices, faces)
    write_synthetic_las(str(las), size=30.0, spacing=2.0, origin=(450000.0, 5400000.0), epsg=32632)
    lines = line_geopackage(
        folder / "lines.gpkg", {"det": ["LINESTRING (0 0, 10 0)"], "ref": ["LINESTRING (0 1, 10 1)"]}
    )
    text = folder / "notes.gpkg"
    text.write_text("not a GeoPackage, the user's notes")
    out = folder / "out"
    out.mkdir()
    return {"ply": str(ply), "obj": str(obj), "las": str(las), "lines": lines, "text": str(text), "out": out}


def short_faces(path):
    """A usable ASCII PLY whose faces include one of two corners and one of none: both counted, both dropped."""
    _vertices, faces = small_terrain()
    _edited(path, f"element face {len(faces)}", f"element face {len(faces) + 2}", ascii_ply=True)
    with open(path, "a", encoding="ascii") as handle:
        handle.write("2 0 1\n0\n")
    return path


def las_claiming(path, count):
    """A synthetic LAS 1.4 (2,101 points; LAZ by the extension) whose header announces `count` points instead."""
    synthetic.write_synthetic_las(path, size=40.0, spacing=1.0, origin=(450000.0, 5400000.0), epsg=32632)
    with open(path, "rb") as handle:
        data = bytearray(handle.read())
    data[247:255] = count.to_bytes(8, "little")  # LAS 1.4's point count (the legacy one is 0 for format 6)
    return _put(path, bytes(data))


def rotated_geotiff(path, rows=20, cols=30, cell=2.0, turn_degrees=30.0, origin=(1000.0, 2000.0)):
    """A DEM whose grid is turned, without a no-data value: (path, GDAL geotransform, heights)."""
    from osgeo import gdal, osr

    turn = np.radians(turn_degrees)
    transform = (
        origin[0],
        cell * np.cos(turn),
        cell * np.sin(turn),
        origin[1],
        cell * np.sin(turn),
        -cell * np.cos(turn),
    )
    heights = (250.0 + 0.01 * np.arange(rows * cols).reshape(rows, cols)).astype(np.float32)
    dataset = gdal.GetDriverByName("GTiff").Create(str(path), cols, rows, 1, gdal.GDT_Float32)
    dataset.SetGeoTransform(transform)
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(5514)
    dataset.SetProjection(srs.ExportToWkt())
    dataset.GetRasterBand(1).WriteArray(heights)
    dataset = None
    return str(path), transform, heights
