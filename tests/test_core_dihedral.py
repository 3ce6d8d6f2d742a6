"""core: cleaning, orientation and dihedral angles on meshes with exact answers."""

import numpy as np
import pytest

import synthetic
from tin_edge_detection.core.cleaning import clean_mesh
from tin_edge_detection.core.dihedral import CONCAVE, CONVEX, dihedral_angles
from tin_edge_detection.core.errors import Canceled, MeshError
from tin_edge_detection.core.mesh_io import read_mesh, write_ply
from tin_edge_detection.core.polylines import merge_segments

NY = 11


def riser_mesh(shift=(0.0, 0.0, 0.0)):
    """A flat tread, one 45° riser from x=10 to x=11 (1 m up), another tread."""
    x = np.arange(0.0, 21.0)
    y = np.arange(0.0, float(NY))
    xx, _ = np.meshgrid(x, y)
    vertices, faces = synthetic.grid_mesh(x, y, synthetic.step_profile(xx, [(10.0, 11.0, 1.0)]))
    return vertices + np.asarray(shift), faces


def measure(vertices, faces):
    vertices, faces, _ = clean_mesh(vertices, faces)
    return dihedral_angles(vertices, faces)


def test_flat_plane_has_no_edges():
    x = np.arange(0.0, 30.0)
    vertices, faces = synthetic.grid_mesh(x, x, np.full((30, 30), 100.0))
    table = measure(vertices, faces)
    assert table.interior_edges == 3 * 29 * 29 - 2 * 29
    assert table.select(1.0).sum() == 0
    assert table.is_25d and table.flipped_faces == 0


def test_terrace_riser_count_angle_and_convexity():
    table = measure(*riser_mesh())
    selected = table.select(1.0)
    assert selected.sum() == 2 * (NY - 1)
    np.testing.assert_allclose(table.angle_deg[selected], 45.0, atol=1e-9)
    xs = table.vertices[table.edge_vertices[selected]][:, :, 0]
    assert set(np.unique(xs)) == {10.0, 11.0}
    toe = xs[:, 0] == 10.0
    assert (table.convexity[selected][toe] == CONCAVE).all()
    assert (table.convexity[selected][~toe] == CONVEX).all()
    assert table.select(1.0, "convex").sum() == NY - 1
    assert table.select(45.0).sum() == 0  # strictly above the threshold


@pytest.mark.parametrize("sign, expected", [(-1.0, CONVEX), (1.0, CONCAVE)])
def test_ridge_is_convex_and_valley_concave(sign, expected):
    x = np.arange(0.0, 11.0)
    xx, _ = np.meshgrid(x, x)
    vertices, faces = synthetic.grid_mesh(x, x, sign * np.abs(xx - 5.0))
    table = measure(vertices, faces)
    selected = table.select(10.0)
    assert selected.sum() == 10
    assert (table.convexity[selected] == expected).all()
    np.testing.assert_allclose(table.angle_deg[selected], 90.0, atol=1e-9)


def test_non_manifold_fan_is_counted_not_measured():
    vertices = np.array([[0, 0, 0], [1, 0, 0], [0.5, 1, 0], [0.5, -1, 0], [0.5, 0.2, 1]], float)
    faces = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]])
    table = measure(vertices, faces)
    assert table.non_manifold_edges == 1
    assert table.interior_edges == 0
    assert table.boundary_edges == 6


def test_national_grid_shift_keeps_angles():
    near = measure(*riser_mesh())
    far = measure(*riser_mesh(shift=(-5e5, -1.2e6, 300.0)))
    np.testing.assert_array_equal(near.edge_vertices, far.edge_vertices)
    assert np.abs(near.angle_deg - far.angle_deg).max() < 1e-6


def test_wrongly_wound_faces_are_turned_up_not_reported_as_180():
    vertices, faces = riser_mesh()
    flipped = faces.copy()
    flipped[::3] = flipped[::3][:, ::-1]
    table = measure(vertices, flipped)
    assert table.flipped_faces == len(faces[::3])
    assert table.select(1.0).sum() == 2 * (NY - 1)
    assert table.angle_deg.max() == pytest.approx(45.0)


def test_zero_area_face_is_dropped_and_reported():
    vertices, faces = riser_mesh()
    # a sliver on three collinear vertices of the flat tread, and an exact duplicate face
    sliver = np.array([[0, 1, 2]])
    vertices_in, faces_in = vertices, np.concatenate([faces, sliver, faces[:1]])
    cleaned_v, cleaned_f, report = clean_mesh(vertices_in, faces_in)
    assert report.degenerate_faces == 1
    assert report.duplicate_faces == 1
    assert report.faces_out == len(faces)
    assert dihedral_angles(cleaned_v, cleaned_f).select(1.0).sum() == 2 * (NY - 1)


def test_triangle_soup_is_merged_into_the_same_mesh():
    vertices, faces = riser_mesh()
    soup_vertices = vertices[faces].reshape(-1, 3)
    soup_faces = np.arange(len(soup_vertices)).reshape(-1, 3)
    _, _, report = clean_mesh(soup_vertices, soup_faces)
    assert report.merged_vertices == len(soup_vertices) - len(vertices)
    assert report.vertices_out == len(vertices)
    assert measure(soup_vertices, soup_faces).select(1.0).sum() == 2 * (NY - 1)


def test_closed_mesh_keeps_a_propagated_orientation():
    import trimesh

    sphere = trimesh.creation.icosphere(subdivisions=2)
    faces = np.array(sphere.faces)
    rng = np.random.default_rng(3)
    wrong = rng.random(len(faces)) < 0.4
    faces[wrong] = faces[wrong][:, ::-1]
    table = measure(np.array(sphere.vertices), faces)
    assert not table.is_25d
    assert table.inconsistent_edges == 0
    assert table.flipped_faces == wrong.sum()
    assert (table.convexity == CONVEX).all()
    expected = np.sort(np.degrees(sphere.face_adjacency_angles))
    np.testing.assert_allclose(np.sort(table.angle_deg), expected, atol=1e-9)


@pytest.mark.parametrize("extension", [".ply", ".obj", ".stl", ".off"])
def test_every_format_reads_to_the_same_edges(tmp_path, extension):
    import trimesh

    vertices, faces = riser_mesh(shift=(-5e5, -1.2e6, 0.0))
    path = tmp_path / f"riser{extension}"
    if extension == ".ply":
        write_ply(str(path), vertices, faces)
    else:
        trimesh.Trimesh(vertices, faces, process=False).export(str(path))
    table = measure(*read_mesh(str(path)))
    assert table.select(1.0).sum() == 2 * (NY - 1)
    if extension in (".ply", ".off"):  # OBJ and STL store fewer digits
        np.testing.assert_allclose(table.angle_deg[table.select(1.0)], 45.0, atol=1e-6)


def test_merged_breaklines_follow_the_riser():
    table = measure(*riser_mesh())
    selected = np.flatnonzero(table.select(1.0, "convex"))
    lines = merge_segments(table.edge_vertices[selected], len(table.vertices))
    assert lines.count == 1
    ids = lines.vertex_ids[0]
    assert len(ids) == NY
    points = table.vertices[ids]
    assert (points[:, 0] == 11.0).all()
    assert np.all(np.diff(points[:, 1]) == np.diff(points[:, 1])[0])  # in order, one way or the other
    assert abs(np.diff(points[:, 1])[0]) == 1.0


def test_breaklines_split_at_junctions_and_close_loops():
    segments = np.array([[0, 1], [1, 2], [2, 3], [3, 0], [3, 4], [4, 5], [6, 7]])
    lines = merge_segments(segments, 8)
    assert lines.count == 3
    as_sets = sorted(tuple(ids) for ids in lines.vertex_ids)
    assert (6, 7) in as_sets
    assert any(ids[0] == ids[-1] and len(ids) == 5 for ids in lines.vertex_ids)  # the loop, closed
    assert sorted(np.bincount(lines.segments)) == [1, 2, 4]


def test_cancel_stops_the_measurement():
    vertices, faces = riser_mesh()
    with pytest.raises(Canceled):
        dihedral_angles(vertices, faces, is_canceled=lambda: True)


@pytest.mark.parametrize(
    "content, message",
    [
        (b"\x00\x13garbage" * 50, "Cannot read mesh"),
        (
            b"ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
            b"end_header\n0 0 0\n1 1 1\n",
            "no faces",
        ),
        (
            b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
            b"element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n",
            "line 13: a face refers to vertex 7, but the file holds 3 vertices",
        ),
        (
            b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
            b"element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n",
            "NaN or infinite",
        ),
    ],
)
def test_bad_files_give_clear_errors(tmp_path, content, message):
    path = tmp_path / "bad.ply"
    path.write_bytes(content)
    with pytest.raises(MeshError, match=message):
        read_mesh(str(path))


def test_missing_file_and_all_degenerate_faces():
    with pytest.raises(MeshError, match="not found"):
        read_mesh("/nonexistent/mesh.ply")
    vertices = np.array([[0, 0, 0], [1, 1, 1], [2, 2, 2]], float)
    with pytest.raises(MeshError, match="degenerate"):
        clean_mesh(vertices, np.array([[0, 1, 2]]))


def test_threshold_outside_range_is_refused():
    table = measure(*riser_mesh())
    with pytest.raises(MeshError, match="between 0 and 180"):
        table.select(181.0)


def test_a_mesh_too_large_for_the_memory_is_refused_up_front(tmp_path, monkeypatch):
    from tin_edge_detection.core import cleaning, mesh_io, resources

    vertices, faces = riser_mesh()
    path = str(tmp_path / "riser.ply")
    write_ply(path, vertices, faces)
    assert mesh_io.declared_faces(path) == len(faces)
    monkeypatch.setattr(resources, "available_memory", lambda: 1000)
    read = []
    monkeypatch.setattr(cleaning, "read_mesh_records", lambda p: read.append(p))
    with pytest.raises(MeshError, match=r"needs about .* GiB of memory, but only"):
        cleaning.read_clean_mesh(path)
    assert not read  # refused before reading
