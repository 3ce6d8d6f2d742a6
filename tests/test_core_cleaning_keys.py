"""core.cleaning's duplicate-face keys: the lexsort keys used from 2**21 vertices find what the row hash finds."""

import numpy as np

from tin_edge_detection.core.cleaning import _packed_key, _sorted_corners, first_occurrence


def faces_with_duplicates(n_vertices, count=20_000, seed=3):
    """Random faces, a tenth of them repeated with their corners turned or mirrored."""
    rng = np.random.default_rng(seed)
    faces = np.sort(rng.choice(n_vertices, size=(count, 3)), axis=1)
    faces = faces[(faces[:, 0] != faces[:, 1]) & (faces[:, 1] != faces[:, 2])]
    again = faces[rng.choice(len(faces), len(faces) // 10)][:, [2, 0, 1]]
    again[::2] = again[::2, ::-1]
    return np.concatenate([faces, again]).astype(np.int32)


def test_the_lexsort_keys_above_2_21_vertices_find_every_duplicate_as_the_hash_does():
    n_vertices = 2**22
    corners = _sorted_corners(faces_with_duplicates(n_vertices))
    keys = _packed_key(corners, n_vertices)
    assert isinstance(keys, tuple)
    by_keys = first_occurrence(corners, exact_key=keys)
    assert np.array_equal(by_keys, first_occurrence(corners))
    assert (by_keys != np.arange(len(corners))).sum() >= 1_900  # the repeats, each found


def test_one_packed_key_below_2_21_vertices_agrees_too():
    corners = _sorted_corners(faces_with_duplicates(1000))
    key = _packed_key(corners, 1000)
    assert not isinstance(key, tuple)
    assert np.array_equal(first_occurrence(corners, exact_key=key), first_occurrence(corners))
