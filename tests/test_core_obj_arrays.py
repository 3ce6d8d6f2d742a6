"""core.obj_arrays: an OBJ with a material per face read in the file's own numbering; other layouts left to
trimesh."""

import numpy as np
import pytest

from synthetic import terrace_quarry_terrain
from tests.helpers import shared_sample
from tin_edge_detection.core.cleaning import read_clean_mesh
from tin_edge_detection.core.mesh_io import read_mesh
from tin_edge_detection.core.obj_arrays import read_obj


def coloured_obj(path, vertices, faces, corner="{}//{}"):
    """An OBJ as MeshLab writes a TIN with a colour per face: normals, and a material before every face."""
    lines = ["mtllib ./mesh.obj.mtl"]
    lines += [f"vn 0 0 1\nv {x!r} {y!r} {z!r} 1.0 0.5 0.0" for x, y, z in vertices.tolist()]
    for k, face in enumerate(faces + 1):
        lines += [f"usemtl material_{k}", "f " + " ".join(corner.format(i, i, i) for i in face)]
    path.write_text("\n".join(lines) + "\n")
    return str(path)


def test_a_material_per_face_reads_as_the_file_numbers_its_vertices(tmp_path):
    """trimesh gives each material its own vertices (the cleaning then merges thousands); read_obj keeps the
    file's vertices and faces, so nothing is merged and the edges are shared as written."""
    vertices, faces = terrace_quarry_terrain(size=6.0, spacing=1.0)
    path = coloured_obj(tmp_path / "mesh.obj", vertices, faces)
    read_vertices, read_faces = read_obj(path)
    assert np.array_equal(read_vertices, vertices) and np.array_equal(read_faces, faces)
    _, _, report = read_clean_mesh(path)
    assert (report.vertices_in, report.merged_vertices, report.faces_out) == (len(vertices), 0, len(faces))


@pytest.mark.parametrize(
    "change",
    [
        lambda text: text.replace("usemtl", "#", 10**6).replace("#", "usemtl", 1),
        lambda text: text.replace("f 1//1 ", "f -1//-1 ", 1),  # a corner counted back from the last vertex
        lambda text: text + "f 1 2 3 4\n",  # a polygon
        lambda text: text.replace("\nf ", "\nf \\\n", 1),  # a line continued
        lambda text: text.replace("v 0.0 ", "v zero ", 1),
    ],
    ids=["one material", "a relative corner", "a polygon", "a continued line", "a word for a number"],
)
def test_other_layouts_are_left_to_trimesh(tmp_path, change):
    vertices, faces = terrace_quarry_terrain(size=3.0, spacing=1.0)
    path = tmp_path / "mesh.obj"
    coloured_obj(path, vertices, faces)
    text = path.read_text()
    path.write_text(change(text))
    assert path.read_text() != text and read_obj(str(path)) is None


def test_texture_and_normal_numbers_are_not_vertex_numbers(tmp_path):
    vertices, faces = terrace_quarry_terrain(size=3.0, spacing=1.0)
    for corner in ("{}", "{}/{}", "{}/{}/{}", "{}//{}"):
        path = coloured_obj(tmp_path / "mesh.obj", vertices, faces, corner)
        assert np.array_equal(read_obj(path)[1], faces)


def test_the_meshlab_obj_sample_reads_as_its_911_vertices():
    """The PDAL sample: 911 vertices and 1,672 faces, a material per face (trimesh read 631,992 vertices)."""
    vertices, faces = read_mesh(shared_sample("pdal_autzen_1.2-with-color_tin.obj"))
    assert vertices.shape == (911, 3) and faces.shape == (1672, 3)
    assert len(np.unique(faces)) == 911
