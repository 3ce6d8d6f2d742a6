"""core.ply_arrays: the plugin's own binary PLY read straight into arrays; other layouts left to trimesh."""

import numpy as np

from synthetic import terrace_quarry_terrain
from tin_edge_detection.core import ply_arrays
from tin_edge_detection.core.mesh_io import write_ply
from tin_edge_detection.core.ply_arrays import read_ply


def test_read_ply_gives_the_written_arrays_across_blocks_of_records(tmp_path, monkeypatch):
    vertices, faces = terrace_quarry_terrain(size=20.0, spacing=1.0)
    vertices += [-6.0e5, -1.2e6, 0.0]
    path = str(tmp_path / "mesh.ply")
    write_ply(path, vertices, faces)
    monkeypatch.setattr(ply_arrays, "RECORDS_READ", 77)  # 800 faces: ten full blocks and a short one
    read_vertices, read_faces = read_ply(path)
    assert read_faces.dtype == np.int32 and np.array_equal(read_faces, faces)
    assert read_vertices.dtype == np.float64 and np.array_equal(read_vertices, vertices)


def test_read_ply_leaves_a_face_of_four_corners_to_trimesh(tmp_path):
    vertices, faces = terrace_quarry_terrain(size=4.0, spacing=1.0)
    path = tmp_path / "mesh.ply"
    write_ply(str(path), vertices, faces)
    data = bytearray(path.read_bytes())
    last_record = len(data) - ply_arrays.FACE_RECORD.itemsize
    assert data[last_record] == 3
    data[last_record] = 4  # a size that still fits the header, but one face is not a triangle
    path.write_bytes(bytes(data))
    assert read_ply(str(path)) is None


def test_other_layouts_and_truncated_files_are_left_to_trimesh(tmp_path):
    vertices, faces = terrace_quarry_terrain(size=4.0, spacing=1.0)
    path = tmp_path / "mesh.ply"
    write_ply(str(path), vertices, faces)
    data = path.read_bytes()
    path.write_bytes(data[:-1])
    assert read_ply(str(path)) is None
    path.write_bytes(data.replace(b"property double z", b"property float z"))
    assert read_ply(str(path)) is None
    ascii_ply = tmp_path / "ascii.ply"
    ascii_ply.write_text(
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
        "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
    )
    assert read_ply(str(ascii_ply)) is None
