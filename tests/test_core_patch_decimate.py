"""core.patch_decimate: QECD in patches with their cuts kept, joined exactly along the cuts, then MeshLab along the cuts
to the target.

pymeshlab runs only in the plugin's worker processes, as in test_core_decimate.
"""

import os

import numpy as np
import pytest

from synthetic import grid_mesh, terrace_quarry_terrain
from tests.helpers import CRASHING_JOB, fake_python, worker_children
from tin_edge_detection.core.decimate import QecdOptions, allowed_deviations, decimate_in_worker
from tin_edge_detection.core.errors import Canceled, MeshError
from tin_edge_detection.core.levels import DecimationStep
from tin_edge_detection.core.outline import outline, outline_deviation
from tin_edge_detection.core.patch_decimate import (
    AUTOMATIC_PATCHES_FACES,
    PATCHES,
    PATCHES_FAST,
    SINGLE,
    assign_patches,
    choose_method,
    cut_band,
    cut_vertices,
    decimate_in_patches,
    decimate_patches,
    matching_rows,
    patch_grid,
)
from tin_edge_detection.core.workers.interpreter import find_interpreter
from tin_edge_detection.core.workers.launch import WorkerError

SHIFT = np.array([-6.0e5, -1.2e6, 0.0])  # national-grid coordinates
TARGET = 1_000  # 25x: room for the fast first reduction (FAST_MIN_FACTOR)

LOCKED = QecdOptions(preserve_boundary=True)  # the outer outline locked too, for the tests that compare it whole


@pytest.fixture(scope="module")
def mesh():
    """A 25,088-face terrace-and-quarry TIN at national-grid coordinates."""
    vertices, faces = terrace_quarry_terrain(size=112.0, spacing=1.0)
    return vertices + SHIFT, faces


@pytest.fixture(scope="module", params=[False, True], ids=["meshlab", "fast_first"])
def joined(mesh, request):
    """The mesh in a 2 x 2 grid of patches (a corner where four patches meet), decimated (MeshLab alone, or first
    by the fast engine) and joined."""
    return decimate_patches(find_interpreter(), *mesh, TARGET, LOCKED, patches=4, fast=request.param)


def edge_counts(faces):
    """Each undirected edge (e, 2) sorted, with the number of faces that have it."""
    edges = np.sort(faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
    return np.unique(edges, axis=0, return_counts=True)


def boundary_segments(vertices, faces):
    """The boundary edges as a set of coordinate pairs, independent of vertex numbering."""
    edges, counts = edge_counts(faces)
    ends = vertices[edges[counts == 1]]
    return {tuple(sorted((tuple(a), tuple(b)))) for a, b in ends.tolist()}


def euler(vertices, faces):
    return len(vertices) - len(edge_counts(faces)[0]) + len(faces)


def test_patch_grid_is_as_square_as_the_count_allows():
    assert [patch_grid(n) for n in (1, 2, 4, 6, 7, 8, 16)] == [(1, 1), (2, 1), (2, 2), (3, 2), (7, 1), (4, 2), (4, 4)]


def test_the_cut_of_two_patches_is_the_middle_column_of_a_grid():
    vertices, faces = grid_mesh(np.arange(5.0), np.arange(4.0), np.zeros((4, 5)))
    patch = assign_patches(vertices, faces, (2, 1))
    assert np.bincount(patch).tolist() == [12, 12]
    cut = cut_vertices(faces, patch, len(vertices))
    assert np.flatnonzero(cut).tolist() == np.flatnonzero(vertices[:, 0] == 2.0).tolist()


def test_matching_rows_finds_bit_identical_rows_only():
    rows = np.array([[0.0, 1.0, 2.0], [3.0, 4.0, 5.0], [6.0, 7.0, 8.0]])
    wanted = np.array([[6.0, 7.0, 8.0], [0.0, 1.0, 2.0 + 1e-12], [3.0, 4.0, 5.0]])
    assert matching_rows(rows, wanted).tolist() == [2, -1, 1]


@pytest.mark.slow
def test_the_join_has_no_duplicate_vertices_and_every_vertex_is_used(joined):
    vertices, faces = joined
    assert len(np.unique(vertices, axis=0)) == len(vertices)
    assert np.array_equal(np.unique(faces), np.arange(len(vertices)))
    assert (
        (faces[:, 0] != faces[:, 1]).all() and (faces[:, 1] != faces[:, 2]).all() and (faces[:, 0] != faces[:, 2]).all()
    )


def test_the_join_has_no_cracks_or_holes_and_keeps_the_outer_boundary(mesh, joined):
    vertices, faces = joined
    _, counts = edge_counts(faces)
    assert set(counts.tolist()) == {1, 2}  # every interior edge in exactly two faces
    input_boundary = boundary_segments(*mesh)
    assert int((counts == 1).sum()) == len(input_boundary) == 448
    assert boundary_segments(vertices, faces) == input_boundary  # vertex for vertex, bit for bit
    assert euler(vertices, faces) == euler(*mesh) == 1  # one disc: no hole opened along a cut
    # consistently oriented: every interior edge is met once in each direction
    directed = faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2)
    assert len(np.unique(directed, axis=0)) == len(directed)


@pytest.mark.parametrize("fast", [False, True], ids=["meshlab", "fast_first"])
def test_the_patches_keep_their_cut_vertices_and_stop_at_their_share_plus_the_faces_on_the_cuts(mesh, fast):
    vertices, faces = mesh
    patch = assign_patches(vertices, faces, patch_grid(4))
    cut = cut_vertices(faces, patch, len(vertices))
    assert cut.sum() == 2 * 113 - 1  # a column and a row of the 113 x 113 grid
    on_cut = int(cut[faces].any(axis=1).sum())
    assert on_cut == 2 * 4 * 112 - 8  # the two faces of each cell on either side of each cut, the crossing's once
    patched = decimate_patches(find_interpreter(), *mesh, TARGET, patches=4, fast=fast, band=False)
    assert np.array_equal(patched[0][: cut.sum()], vertices[cut])  # the input's own, first, bit for bit
    assert (matching_rows(patched[0][cut.sum() :], vertices[cut]) < 0).all()  # once
    assert TARGET < len(patched[1]) <= TARGET + on_cut + 4  # each patch: its share (rounded up) and its cut faces


def test_the_band_along_the_cuts_reaches_the_target_and_the_levels_follow(mesh, joined):
    assert TARGET * 0.99 <= len(joined[1]) <= TARGET
    levels = decimate_in_patches(
        find_interpreter(), *mesh, [DecimationStep(faces=TARGET), DecimationStep(share=0.5)], LOCKED, patches=4
    )
    counts = [len(faces) for _, faces in levels]
    assert TARGET * 0.99 <= counts[0] <= TARGET
    assert (TARGET // 2) * 0.99 <= counts[1] <= TARGET // 2
    assert boundary_segments(*levels[0]) == boundary_segments(*mesh)


@pytest.mark.slow
def test_in_patches_the_outline_rule_holds_every_level_to_the_inputs_outline(mesh):
    """With a hundredth of the default outline weight, level 1 made in patches cuts 19 m into the 112 m square
    and level 2 39 m, past their tolerances of 2.5 and 5.6 m; the rule's heavier retries, of the patches for
    level 1 and in the worker for level 2 against the input's outline, keep both within and on target."""
    steps = [DecimationStep(faces=TARGET), DecimationStep(share=0.2)]
    allowed = allowed_deviations(*mesh, steps)
    original = outline(*mesh)

    def deviations(options):
        levels = decimate_in_patches(find_interpreter(), *mesh, steps, options, patches=4)
        return [outline_deviation(original, outline(*level)) for level in levels], [len(f) for _, f in levels]

    light, _ = deviations(QecdOptions(boundary_weight=0.01, outline_rule=False))
    ruled, counts = deviations(QecdOptions(boundary_weight=0.01))
    assert allowed == pytest.approx([2.517, 5.629], abs=1e-3)
    assert light[0] > 2 * allowed[0] and light[1] > 2 * allowed[1]
    assert ruled[0] <= allowed[0] and ruled[1] <= allowed[1]
    assert TARGET * 0.99 <= counts[0] <= TARGET and TARGET // 5 - 2 <= counts[1] <= TARGET // 5


def test_the_band_pass_changes_nothing_away_from_the_cuts(mesh):
    target = 2 * TARGET  # two patches, one cut: a band of under half the faces
    patched = decimate_patches(find_interpreter(), *mesh, target, patches=2, band=False)
    final = decimate_patches(find_interpreter(), *mesh, target, patches=2)
    cut = np.arange(len(patched[0])) < 113  # the cut vertices come first
    band = cut_band(patched[1], cut, len(patched[1]) - target)
    assert 0 < band.sum() < len(patched[1]) / 2

    def corners(vertices, faces):
        return {tuple(sorted(map(tuple, vertices[face].tolist()))) for face in faces}

    outside = corners(patched[0], patched[1][~band])
    assert outside <= corners(*final)  # every face outside the band, bit for bit
    assert len(final[1]) - len(outside) < band.sum()  # the band lost faces


def test_a_failed_patch_fails_the_run_and_names_it(tmp_path, mesh):
    crashing = fake_python(str(tmp_path), "crashing-python", CRASHING_JOB)
    work = tmp_path / "work"
    work.mkdir()
    with pytest.raises(WorkerError, match=r"(?s)Decimating patch \d of 4 failed: .*simulated crash inside pymeshlab"):
        decimate_patches(crashing, *mesh, TARGET, LOCKED, patches=4, temp_dir=str(work))
    assert os.listdir(work) == []
    assert worker_children() == []


def test_cancel_kills_every_worker_and_removes_the_patches(tmp_path, mesh):
    seen = set()

    def progress(fraction):
        seen.update(worker_children())

    with pytest.raises(Canceled):
        decimate_patches(
            find_interpreter(),
            *mesh,
            TARGET,
            LOCKED,
            patches=4,
            progress=progress,
            is_canceled=lambda: len(seen) >= 2,
            temp_dir=str(tmp_path),
        )
    assert len(seen) >= 2, "two workers never ran at once"
    assert not any(os.path.exists(f"/proc/{pid}") for pid in seen)
    assert worker_children() == []
    assert os.listdir(tmp_path) == []


def test_without_preserve_boundary_the_outline_is_decimated_as_in_a_single_pass_but_the_cuts_are_kept(mesh):
    options = QecdOptions(preserve_boundary=False)
    vertices, faces = decimate_patches(find_interpreter(), *mesh, TARGET, options, patches=4, fast=True, band=False)
    _, counts = edge_counts(faces)
    assert set(counts.tolist()) == {1, 2} and euler(vertices, faces) == 1  # no crack along a cut
    (single,) = decimate_in_worker(find_interpreter(), *mesh, [DecimationStep(faces=TARGET)], options)
    single_outline = int((edge_counts(single[1])[1] == 1).sum())
    assert single_outline < 448 / 2  # the single pass decimates the outline: 448 edges in the input
    assert 0.5 * single_outline <= int((counts == 1).sum()) <= 2 * single_outline
    cut = cut_vertices(mesh[1], assign_patches(*mesh, patch_grid(4)), len(mesh[0]))
    assert (matching_rows(vertices, mesh[0][cut]) >= 0).all()  # the cut vertices (the outline's ends too), bit for bit


SMALL = AUTOMATIC_PATCHES_FACES - 1  # 7,999,999 faces, 3.9 GiB in MeshLab (524 bytes a face)


@pytest.mark.parametrize(
    "faces, requested, options, available, method, reason",
    [
        (SMALL, "single", QecdOptions(), 1, SINGLE, "asked for"),
        (SMALL, "patches", QecdOptions(preserve_boundary=False), None, PATCHES, "asked for"),
        (SMALL, "patches", QecdOptions(), None, PATCHES, "asked for"),
        (SMALL, "patches_fast", QecdOptions(), None, PATCHES_FAST, "asked for"),
        (SMALL, "automatic", QecdOptions(), 10 * 2**30, SINGLE, "fits"),
        (
            SMALL,
            "automatic",
            LOCKED,
            2**30,
            PATCHES_FAST,
            "would need about 3.9 GiB in MeshLab, but only 1.0 GiB",
        ),
        (AUTOMATIC_PATCHES_FACES, "automatic", QecdOptions(), 64 * 2**30, PATCHES_FAST, "from 8,000,000 faces on"),
        (AUTOMATIC_PATCHES_FACES, "automatic", QecdOptions(preserve_boundary=False), None, PATCHES_FAST, "8,000,000"),
        (
            AUTOMATIC_PATCHES_FACES // 4,
            "automatic",
            QecdOptions(),
            2**29,
            PATCHES,
            "only 0.5 GiB",
        ),  # 1/4: no room to be fast
    ],
)
def test_the_method_and_why(faces, requested, options, available, method, reason):
    chosen, why = choose_method(faces, [DecimationStep(faces=500_000)], options, requested, available)
    assert chosen == method and reason in str(why)


@pytest.mark.parametrize("requested", ["patches", "single"])
def test_an_explicit_choice_is_obeyed_when_the_first_level_keeps_most_faces(requested):
    assert choose_method(10_000_000, [DecimationStep(share=0.5)], QecdOptions(), requested, 2**30)[0] == requested


def test_the_fast_first_reduction_is_refused_with_the_reason_when_it_has_no_room():
    with pytest.raises(MeshError, match=r"stops at 8 times the first level's target, but that level keeps 20% of"):
        choose_method(10_000_000, [DecimationStep(share=0.2)], QecdOptions(), PATCHES_FAST)
    assert choose_method(10_000_000, [DecimationStep(share=0.12)], QecdOptions(), PATCHES_FAST)[0] == PATCHES_FAST
