"""core.cleaning's duplicate search: sort keys that may repeat for different rows, then an exact comparison of
the rows whose keys repeat; it must find what a plain np.unique finds, wherever the keys collide."""

import numpy as np
import pytest

from tin_edge_detection.core.cleaning import (
    clean_mesh,
    drop_flaps,
    duplicate_faces,
    duplicate_vertices,
    face_keys,
    vertex_keys,
    winding,
)


def unique_first(rows):
    """(members, first) by np.unique: the rows equal to an earlier one (NaN equals nothing) and that row."""
    rows = np.asarray(rows, dtype=float) + 0.0  # -0.0 equals 0.0
    comparable = np.flatnonzero(~np.isnan(rows).any(axis=1))
    _, group = np.unique(rows[comparable], axis=0, return_inverse=True)
    first_of_group = np.full(group.max() + 1, len(rows))
    np.minimum.at(first_of_group, group.ravel(), comparable)
    first = first_of_group[group.ravel()]
    merged = first != comparable
    return comparable[merged], first[merged]


def check_against_unique(found, rows):
    members, first = unique_first(rows)
    assert np.array_equal(found[0], members) and np.array_equal(found[1], first)
    return len(members)


def test_duplicate_vertices_are_those_np_unique_finds_with_signed_zeros_nan_and_inf():
    rng = np.random.default_rng(7)
    vertices = rng.integers(0, 10, size=(30_000, 3)).astype(float)  # a coarse lattice: many repeats
    vertices[(vertices == 0.0) & (rng.random(vertices.shape) < 0.5)] = -0.0
    special = [[np.nan, 1.0, 2.0], [np.nan, 1.0, 2.0], [1.0, 2.0, np.nan], [1.0, 2.0, np.nan]]
    special += [[np.inf, -np.inf, 0.0], [np.inf, -np.inf, 0.0], [-np.inf, 3.0, 1.0], [-np.inf, 3.0, 1.0]]
    vertices = np.vstack([vertices, special])
    assert check_against_unique(duplicate_vertices(vertices), vertices) > 28_000
    members, _ = duplicate_vertices(vertices)
    last = len(vertices) - len(special)
    assert set(members[members >= last] - last) == {5, 7}  # the infinite pairs merge, the NaN rows never


def test_vertices_whose_keys_collide_are_told_apart_by_their_coordinates():
    x = np.array([10.0, 10.0, 10.0, 3.0])
    y = np.array([20.0, 20.0, 20.0, 0.0])
    y[3] = (10.0 + 20.0 * 0.7548776662466927 - 3.0) / 0.7548776662466927  # x + w·y as the first row's
    vertices = np.column_stack([x, y, [1.0, 2.0, 1.0, 1.0]])
    keys = vertex_keys(vertices)
    assert (keys[1:] == keys[0]).sum() >= 2  # the keys really collide
    members, first = duplicate_vertices(vertices)
    assert members.tolist() == [2] and first.tolist() == [0]


def faces_with_duplicates(n_vertices, count=20_000, seed=3):
    """Random faces, a tenth of them repeated with their corners turned or mirrored."""
    rng = np.random.default_rng(seed)
    faces = np.sort(rng.choice(n_vertices, size=(count, 3)), axis=1)
    faces = faces[(faces[:, 0] != faces[:, 1]) & (faces[:, 1] != faces[:, 2])]
    again = faces[rng.choice(len(faces), len(faces) // 10)][:, [2, 0, 1]]
    again[::2] = again[::2, ::-1]
    return np.concatenate([faces, again]).astype(np.int32)


@pytest.mark.parametrize("n_vertices", [1000, 2**21, 2**22, 2**30])
def test_duplicate_faces_are_those_np_unique_finds_below_and_above_the_exact_key_limit(n_vertices):
    faces = faces_with_duplicates(n_vertices)
    assert check_against_unique(duplicate_faces(faces, n_vertices), np.sort(faces, axis=1)) >= 1_900


def test_faces_whose_inexact_keys_collide_are_not_duplicates():
    n_vertices = 2**22  # keys keep the 19 low bits of the highest corner
    faces = np.array([[5, 9, 100], [9, 5, 100 + 2**19], [100, 9, 5], [7, 8, 10]], dtype=np.int32)
    keys = face_keys(faces, n_vertices)
    assert keys[0] == keys[1] == keys[2] != keys[3]
    members, first = duplicate_faces(faces, n_vertices)
    assert members.tolist() == [2] and first.tolist() == [0]


def test_flaps_above_the_exact_key_limit_go_both_sides_and_a_colliding_face_stays():
    big = 2**22
    faces = np.array(
        [[0, 1, 2], [2, 1, big], [big, 1, 2], [1, 2, big + 2**19], [3, 4, 5], [3, 4, 5], [big, 3, 4]],
        dtype=np.int32,
    )
    assert winding(faces[[1]]) != winding(faces[[2]])
    # faces 1 and 2 are a flap; 3 only shares their key; 4 and 5 are a duplicate wound alike, clean_mesh's
    assert drop_flaps(faces).tolist() == faces[[0, 3, 4, 5, 6]].tolist()


def test_clean_mesh_counts_what_is_planted_and_returns_a_clean_mesh_unchanged():
    x = np.arange(5.0)
    xx, yy = np.meshgrid(x, x)
    vertices = np.column_stack([xx.ravel(), yy.ravel(), np.zeros(25)])
    cells = [(i + 5 * j, i + 1 + 5 * j, i + 6 + 5 * j, i + 5 + 5 * j) for i in range(4) for j in range(4)]
    faces = np.array([f for a, b, c, d in cells for f in ((a, b, c), (a, c, d))], dtype=np.int32)
    same_vertices, same_faces, report = clean_mesh(vertices, faces)
    assert same_vertices is vertices and same_faces is faces and report.faces_out == 32
    planted_vertices = np.vstack([vertices, vertices[[0, 6]] * [1.0, 1.0, -1.0], [[9.0, 9.0, 9.0]]])
    planted_faces = np.vstack([faces, [[25, 1, 26], [6, 1, 0], [3, 3, 4], [0, 1, 25]]]).astype(np.int32)
    cleaned_vertices, cleaned_faces, report = clean_mesh(planted_vertices, planted_faces)
    # 25 and 26 copy 0 and 6 (-0.0 for 0.0); face 32 then repeats face 0, and so does 33 mirrored
    assert (report.merged_vertices, report.degenerate_faces, report.duplicate_faces) == (2, 2, 2)
    assert (report.unreferenced_vertices, report.vertices_out, report.faces_out) == (1, 25, 32)
    assert np.array_equal(cleaned_vertices, vertices) and np.array_equal(cleaned_faces, faces)
    assert cleaned_faces.dtype == np.int32
