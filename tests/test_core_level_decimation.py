"""core.level_decimation: the decimation decimatemesh and edgehierarchy run from QGIS's process."""

import numpy as np
import pytest

import synthetic
from tin_edge_detection.core.level_decimation import LevelDecimation, target_missed
from tin_edge_detection.core.levels import parse_levels
from tin_edge_detection.core.patch_decimate import PATCHES, SINGLE
from tin_edge_detection.core.resources import BYTES_PER_FACE_DECIMATE, BYTES_PER_FACE_DECIMATE_PATCHES
from tin_edge_detection.core.workers.interpreter import find_interpreter


def test_a_level_that_misses_its_target_is_said_and_one_that_reaches_it_is_not():
    assert str(target_missed(1, 1_000_000, 19_200, 19_200)) == (
        "Level 1 asks for 1,000,000 faces, but the mesh it starts from has 19,200: it is left as it is."
    )
    assert str(target_missed(5, 104, 522, 480)).startswith("Level 5 stopped at 480 faces, above its target of 104")
    assert target_missed(4, 524, 2_620, 529) is None  # within 1 %: MeshLab stops at its target or just below
    assert target_missed(4, 524, 2_620, 530) is not None


def test_the_memory_read_for_follows_the_method_asked_for():
    levels = parse_levels("0.5")
    assert LevelDecimation(levels, requested=SINGLE).bytes_per_face() == BYTES_PER_FACE_DECIMATE
    assert LevelDecimation(levels).bytes_per_face() == LevelDecimation(levels, requested=PATCHES).bytes_per_face()
    assert LevelDecimation(levels).bytes_per_face() == BYTES_PER_FACE_DECIMATE_PATCHES


@pytest.mark.slow
def test_each_level_is_logged_cleaned_and_reaches_its_target():
    x, y = np.arange(0.0, 121.0), np.arange(0.0, 81.0)
    xx, yy = np.meshgrid(x, y)
    vertices, faces = synthetic.grid_mesh(
        x, y, synthetic.step_profile(xx, synthetic.TERRACE_RISERS) + 0.01 * np.sin(yy)
    )
    logged, warned = [], []
    decimated = LevelDecimation(parse_levels("0.5, 0.5, 1000000")).run(
        find_interpreter(), vertices, faces, logged.append, warned.append
    )
    counts = [len(f) for _, f in decimated.meshes]
    assert decimated.method == SINGLE and len(decimated.cleaning) == 3
    assert 0.99 * 9600 <= counts[0] <= 9600 and 0.99 * counts[0] / 2 <= counts[1] <= counts[0] / 2
    assert counts[2] == counts[1]
    shown = [str(line) for line in logged]
    assert shown[0] == "Target face counts: 9,600, 4,800, 4,800"  # a target above its start leaves it
    assert shown[1] == "Decimating in a single pass: the whole mesh fits in memory"
    assert shown[2].startswith("Decimating with pymeshlab in ")
    assert [line.split(" (")[0] for line in shown[3:]] == ["Level 1", "Level 2", "Level 3"]
    assert [str(line) for line in warned] == [
        f"Level 3 asks for 1,000,000 faces, but the mesh it starts from has {counts[1]:,}: it is left as it is."
    ]
