"""Real samples: edge selection agrees with trimesh's face_adjacency_angles."""

import numpy as np
import pytest

from tests.helpers import scipy_tin, shared_sample
from tin_edge_detection.core.cleaning import clean_mesh
from tin_edge_detection.core.dihedral import dihedral_angles

SAMPLES = [
    "isprs_samp53_quarry_utm32.laz",
    "isprs_samp61_embankment_utm32.laz",
    "pdal_hexbin_crop_mountain.las",
]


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
