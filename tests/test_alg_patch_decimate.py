"""tinedges:decimatemesh and tinedges:edgehierarchy in patches: the choice, its reason in the log, the levels."""

import numpy as np
import pytest

from synthetic import terrace_quarry_terrain
from tests.helpers import table_rows
from tin_edge_detection.core.mesh_io import read_mesh, write_ply

PATCHES, PATCHES_FAST = 2, 3  # the DECIMATION choices "In patches" and "In patches, fast first reduction"


@pytest.fixture(scope="module")
def terrain_ply(tmp_path_factory):
    """A 25,088-face terrain at national-grid coordinates (S-JTSK, stored in the PLY: outputs need a CRS)."""
    vertices, faces = terrace_quarry_terrain(size=112.0, spacing=1.0)
    path = str(tmp_path_factory.mktemp("mesh") / "terrain.ply")
    write_ply(path, vertices + [-6.0e5, -1.2e6, 0.0], faces, "EPSG:5514")
    return path


def logged_run(algorithm, params):
    import processing
    from qgis.core import QgsProcessingFeedback

    class Log(QgsProcessingFeedback):
        def __init__(self):
            super().__init__()
            self.lines = []

        def pushInfo(self, info):
            self.lines.append(info)

    feedback = Log()
    return processing.run(algorithm, params, feedback=feedback), feedback.lines


def decimate(mesh, folder, levels, choice, **options):
    """tinedges:decimatemesh of mesh into folder/levels with the DECIMATION choice: (results, log lines)."""
    return logged_run(
        "tinedges:decimatemesh",
        {
            **options,
            "INPUT": mesh,
            "LEVELS": levels,
            "DECIMATION": choice,
            "OUTPUT_FOLDER": str(folder / "levels"),
            "TABLE": "TEMPORARY_OUTPUT",
        },
    )


def boundary_points(vertices, faces):
    edges, counts = np.unique(np.sort(faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1), axis=0, return_counts=True)
    return {tuple(p) for p in vertices[np.unique(edges[counts == 1])].tolist()}


def test_decimatemesh_in_patches_says_so_and_reaches_the_targets(provider, terrain_ply, tmp_path):
    result, log = decimate(
        terrain_ply, tmp_path, "2500, 0.5", PATCHES, PRESERVE_BOUNDARY=True
    )  # the outline kept whole
    assert "Decimating in patches: patches were asked for" in log
    assert any(line.endswith("at once") and "patches (" in line for line in log)
    levels = [read_mesh(path) for path in result["LEVEL_FILES"]]
    assert [len(faces) for _, faces in levels] == [2500, 1250]
    assert boundary_points(*levels[0]) == boundary_points(*read_mesh(terrain_ply))


def test_decimatemesh_in_patches_with_the_fast_first_reduction_names_it(provider, terrain_ply, tmp_path):
    result, log = decimate(
        terrain_ply, tmp_path, "2500, 0.5", PATCHES_FAST, PRESERVE_BOUNDARY=True
    )  # the outline kept whole
    assert any(line.startswith("Each patch first reduced by fast-simplification 0.2.0") for line in log)
    levels = [read_mesh(path) for path in result["LEVEL_FILES"]]
    assert [len(faces) for _, faces in levels] == [2500, 1250]
    assert boundary_points(*levels[0]) == boundary_points(*read_mesh(terrain_ply))
    engines = [row[2] for row in table_rows(result["TABLE"])]
    assert engines[1:] == ["fast-simplification 0.2.0 in patches, then MeshLab QECD", "MeshLab QECD"]


def test_an_explicit_choice_of_patches_is_obeyed_when_the_first_level_keeps_most_faces(provider, terrain_ply, tmp_path):
    result, log = decimate(terrain_ply, tmp_path, "0.8", PATCHES)
    assert "Decimating in patches: patches were asked for" in log
    assert [len(read_mesh(path)[1]) for path in result["LEVEL_FILES"]] == [20070]  # 0.8 of 25,088, rounded down


def test_the_fast_first_reduction_without_room_stops_the_run_with_the_reason(provider, terrain_ply, tmp_path):
    from qgis.core import QgsProcessingException

    with pytest.raises(QgsProcessingException, match="but that level keeps 80% of the faces: choose In patches"):
        decimate(terrain_ply, tmp_path, "0.8", PATCHES_FAST)
    assert not (tmp_path / "levels").exists()


def test_edgehierarchy_hands_the_choice_to_the_decimation(provider, terrain_ply, tmp_path):
    result, log = logged_run(
        "tinedges:edgehierarchy",
        {
            "INPUT": terrain_ply,
            "LEVELS": "2500, 0.5",
            "DECIMATION": PATCHES,
            "LEVELS_FOLDER": str(tmp_path / "levels"),
            "EDGES": "TEMPORARY_OUTPUT",
            "SUMMARY": "TEMPORARY_OUTPUT",
        },
    )
    assert "Decimating in patches: patches were asked for" in log
    assert result["LEVEL_COUNT"] == 2
