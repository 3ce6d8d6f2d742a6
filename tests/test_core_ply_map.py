"""core.ply_map: the plugin's own binary PLY as memory maps and read into arrays, and tiles cut from the maps."""

import numpy as np

from tests.synthetic import terrace_quarry_terrain
from tin_edge_detection.core import ply_map
from tin_edge_detection.core.interpreter import find_interpreter
from tin_edge_detection.core.mesh_io import read_mesh, write_ply
from tin_edge_detection.core.ply_map import map_ply, read_ply
from tin_edge_detection.core.tiled_decimate import decimate_tiles


def test_the_maps_are_the_files_arrays(tmp_path):
    vertices, faces = terrace_quarry_terrain(size=20.0, spacing=1.0)
    path = str(tmp_path / "mesh.ply")
    write_ply(path, vertices + [-6.0e5, -1.2e6, 0.0], faces, crs_wkt="EPSG:5514")
    mapped_vertices, mapped_faces = map_ply(path)
    read_vertices, read_faces = read_mesh(path)
    assert isinstance(mapped_vertices, np.memmap) and mapped_faces.shape == (800, 3)
    assert np.array_equal(mapped_vertices, read_vertices) and np.array_equal(mapped_faces, read_faces)


def test_read_ply_gives_the_written_arrays_across_blocks_of_records(tmp_path, monkeypatch):
    vertices, faces = terrace_quarry_terrain(size=20.0, spacing=1.0)
    vertices += [-6.0e5, -1.2e6, 0.0]
    path = str(tmp_path / "mesh.ply")
    write_ply(path, vertices, faces)
    monkeypatch.setattr(ply_map, "RECORDS_READ", 77)  # 800 faces: ten full blocks and a short one
    read_vertices, read_faces = read_ply(path)
    assert read_faces.dtype == np.int32 and np.array_equal(read_faces, faces)
    assert read_vertices.dtype == np.float64 and np.array_equal(read_vertices, vertices)


def test_read_ply_leaves_a_face_of_four_corners_to_trimesh(tmp_path):
    vertices, faces = terrace_quarry_terrain(size=4.0, spacing=1.0)
    path = tmp_path / "mesh.ply"
    write_ply(str(path), vertices, faces)
    data = bytearray(path.read_bytes())
    last_record = len(data) - ply_map.FACE_RECORD.itemsize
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
    assert map_ply(str(path)) is None and read_ply(str(path)) is None
    path.write_bytes(data.replace(b"property double z", b"property float z"))
    assert map_ply(str(path)) is None and read_ply(str(path)) is None
    ascii_ply = tmp_path / "ascii.ply"
    ascii_ply.write_text(
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
        "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
    )
    assert map_ply(str(ascii_ply)) is None and read_ply(str(ascii_ply)) is None


def test_tiles_cut_from_the_maps_are_those_cut_from_memory(tmp_path):
    vertices, faces = terrace_quarry_terrain(size=60.0, spacing=1.0)
    vertices += [-6.0e5, -1.2e6, 0.0]
    path = str(tmp_path / "mesh.ply")
    write_ply(path, vertices, faces)
    interpreter = find_interpreter()
    from_maps = decimate_tiles(interpreter, *map_ply(path), 1_000, tiles=4)
    from_memory = decimate_tiles(interpreter, vertices, faces, 1_000, tiles=4)
    assert all(np.array_equal(a, b) for a, b in zip(from_maps, from_memory))
