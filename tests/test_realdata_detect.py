"""Real samples: edge selection agrees with trimesh's face_adjacency_angles."""
import numpy as np
import pytest

from tests.conftest import shared_sample
from tin_edge_detection.core.dihedral import dihedral_angles
from tin_edge_detection.core.cleaning import clean_mesh

SAMPLES = [
    "isprs_samp53_quarry_utm32.laz",
    "isprs_samp61_embankment_utm32.laz",
    "pdal_hexbin_crop_mountain.las",
]


def scipy_tin(path):
    """Ground points triangulated by scipy (Qhull), each face turned counter-clockwise."""
    import laspy
    from scipy.spatial import Delaunay

    cloud = laspy.read(path)
    ground = np.asarray(cloud.classification) == 2
    xyz = np.column_stack([cloud.x, cloud.y, cloud.z])[ground]
    xyz = xyz[np.unique(xyz[:, :2], axis=0, return_index=True)[1]]
    faces = Delaunay(xyz[:, :2] - xyz[:, :2].min(axis=0)).simplices.astype(np.int64)
    d = xyz[:, :2] - xyz[:, :2].min(axis=0)
    a, b, c = d[faces[:, 0]], d[faces[:, 1]], d[faces[:, 2]]
    clockwise = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]) < 0
    faces[clockwise] = faces[clockwise][:, ::-1]
    return xyz, faces


@pytest.mark.realdata
@pytest.mark.parametrize("name", SAMPLES)
def test_selection_matches_trimesh(name):
    import trimesh

    vertices, faces = scipy_tin(shared_sample(name))
    vertices, faces, _ = clean_mesh(vertices, faces)
    table = dihedral_angles(vertices, faces)
    ours = {tuple(e) for e in np.sort(table.edge_vertices[table.select(30.0)], axis=1)}

    reference = trimesh.Trimesh(vertices - vertices.min(axis=0), faces, process=False)
    above = np.degrees(reference.face_adjacency_angles) > 30.0
    theirs = {tuple(e) for e in np.sort(reference.face_adjacency_edges[above], axis=1)}
    assert len(ours) > 50
    assert ours == theirs
