"""A corpus of broken inputs, built into a folder, with the message each must produce.

Shared by tests/test_bad_input.py; every case is a file (or path) and a regular
expression the user-facing error must match.
"""
import os

import numpy as np

from tests import synthetic
from tin_edge_detection.core.mesh_io import write_ply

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


def mesh_cases(folder):
    """{case name: (input path, message regex)} of mesh inputs every mesh algorithm must refuse."""
    os.makedirs(folder, exist_ok=True)
    rng = np.random.default_rng(11)
    vertices, faces = small_terrain()
    good = os.path.join(folder, "good.ply")
    write_ply(good, vertices, faces)
    blob = open(good, "rb").read()

    def put(name, content):
        path = os.path.join(folder, name)
        with open(path, "wb") as handle:
            handle.write(content)
        return path

    os.makedirs(os.path.join(folder, "a folder.ply"), exist_ok=True)
    nan = vertices.copy()
    nan[3, 2] = np.nan
    inf = vertices.copy()
    inf[5, 0] = np.inf
    line = np.column_stack([np.arange(6.0), np.arange(6.0), np.zeros(6)])
    return {
        "missing file": (os.path.join(folder, "missing.ply"), "not found"),
        "a folder": (os.path.join(folder, "a folder.ply"), "is a folder"),
        "random bytes .ply": (put("random.ply", rng.bytes(4096)), "Cannot read mesh"),
        "random bytes .obj": (put("random.obj", rng.bytes(4096)), "no faces"),
        "truncated .ply": (put("truncated.ply", blob[: len(blob) // 2]), "Cannot read mesh"),
        "faces past the vertex list": (_ascii_ply(os.path.join(folder, "past.ply"), vertices[:10], faces[:20]),
                                       "corrupt: faces refer to vertices past"),
        "NaN coordinates": (_ascii_ply(os.path.join(folder, "nan.ply"), nan, faces), "NaN or infinite"),
        "Inf coordinates": (_ascii_ply(os.path.join(folder, "inf.ply"), inf, faces), "NaN or infinite"),
        "zero faces": (_ascii_ply(os.path.join(folder, "points.ply"), vertices, []), "no faces"),
        "all faces degenerate": (_ascii_ply(os.path.join(folder, "sliver.ply"), line, [[0, 1, 2], [2, 3, 4]]),
                                 "degenerate"),
    }


def non_manifold_fan(path):
    """A terrain with a fin: a third face on the interior edge 13-14, so that edge is non-manifold.

    Usable: the algorithms measure the rest and count the fan edge.
    """
    vertices, faces = small_terrain()
    fin_top = [[1.5, 1.0, 4.0]]
    write_ply(path, np.vstack([vertices, fin_top]), np.vstack([faces, [[13, 14, len(vertices)]]]))
    return path
