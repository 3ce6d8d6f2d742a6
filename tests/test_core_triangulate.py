"""core.pointcloud and core.triangulate: LAS reading, duplicate merging, edge filter, agreement with scipy."""

import numpy as np
import pytest

from synthetic import write_las, write_synthetic_las
from tests.helpers import REAL_SAMPLES, SJTSK, face_set, jittered_grid, scipy_faces, shared_sample, xy_cross
from tin_edge_detection.core.errors import Canceled, MeshError
from tin_edge_detection.core.mesh_io import read_mesh, write_ply
from tin_edge_detection.core.pointcloud import las_file_crs, read_class_points
from tin_edge_detection.core.triangulate import grid_points, spatial_order_unique, triangulate


def las_tin(tmp_path, xyz, classes=None, name="points.las", **kwargs):
    path = str(tmp_path / name)
    write_las(path, xyz, np.full(len(xyz), 2) if classes is None else classes, epsg=5514)
    return triangulate(read_class_points(path).xyz, **kwargs)


@pytest.mark.parametrize("nx, ny, seed", [(30, 20, 0), (57, 41, 1), (3, 3, 2)])
def test_jittered_grid_gives_the_scipy_delaunay(tmp_path, nx, ny, seed):
    tin = las_tin(tmp_path, jittered_grid(nx, ny, seed=seed, origin=SJTSK), peel_hull_faces=False)
    reference = scipy_faces(tin.vertices)
    assert len(tin.faces) == len(reference)
    assert face_set(tin.faces) == face_set(reference)
    assert len(tin.vertices) == nx * ny
    assert (xy_cross(tin.vertices, tin.faces) > 0).all()


def test_only_ground_points_become_vertices(tmp_path):
    path = str(tmp_path / "survey.laz")
    ground, vegetation = write_synthetic_las(path, size=60.0, spacing=2.0, epsg=5514)
    cloud = read_class_points(path)
    assert cloud.points_read == len(ground) + len(vegetation)
    assert cloud.points_in_classes == len(ground) == 31 * 31
    tin = triangulate(cloud.xyz)
    assert np.array_equal(np.unique(tin.vertices, axis=0), np.unique(ground, axis=0))
    both = read_class_points(path, classes=[2, 5])
    assert len(both.xyz) == len(ground) + len(vegetation)
    assert las_file_crs(path) == "EPSG:5514"


def test_synthetic_las_holds_ground_and_vegetation_classes(tmp_path):
    import laspy

    path = str(tmp_path / "survey.las")
    ground, vegetation = write_synthetic_las(path, size=40.0, spacing=2.0, vegetation_fraction=0.5, origin=SJTSK)
    cloud = laspy.read(path)
    assert np.bincount(cloud.classification).tolist() == [0, 0, len(ground), 0, 0, len(vegetation)]
    assert len(vegetation) == round(0.5 * len(ground))
    assert cloud.x.min() < SJTSK[0] + 1 and cloud.y.max() < SJTSK[1] + 41
    # vegetation stands at least 2 m above the ground it grows on
    assert vegetation[:, 2].min() > ground[:, 2].min() + 2.0 - 0.5


@pytest.mark.parametrize("rule, expected_z", [("lowest", [1.0, 4.0]), ("highest", [3.0, 6.0]), ("first", [2.0, 5.0])])
def test_duplicates_are_merged_by_the_rule(tmp_path, rule, expected_z):
    base = jittered_grid(10, 10, origin=SJTSK)
    base = np.round(base, 2)
    spots = base[[33, 66], :2]
    # three points at each spot, in file order 2, 1, 3 and 5, 4, 6, plus the grid's own point moved away
    base[[33, 66], :2] += 0.25
    extra = np.array(
        [
            [*spots[0], 2.0],
            [*spots[1], 5.0],
            [*spots[0], 1.0],
            [*spots[1], 4.0],
            [*spots[0], 3.0],
            [*spots[1], 6.0],
        ]
    )
    tin = las_tin(tmp_path, np.vstack([base[:50], extra, base[50:]]), duplicates=rule, peel_hull_faces=False)
    assert tin.points_in == 106
    assert tin.merged_duplicates == 4
    assert len(tin.vertices) == 102
    for spot, z in zip(spots, expected_z):
        at_spot = np.flatnonzero((np.abs(tin.vertices[:, :2] - spot) < 1e-9).all(axis=1))
        assert len(at_spot) == 1
        assert tin.vertices[at_spot[0], 2] == z
    assert len(tin.faces) == len(scipy_faces(tin.vertices))


def test_distinct_points_in_one_morton_cell_are_kept():
    # 1e-7 apart on a 1e4 span: one 2^16 Morton cell, but different points
    points = np.array(
        [
            [0.0, 0.0, 1.0],
            [1e4, 0.0, 1.0],
            [0.0, 1e4, 1.0],
            [5000.0, 5000.0, 2.0],
            [5000.0 + 1e-7, 5000.0, 3.0],
            [5000.0, 5000.0, 4.0],
        ]
    )
    keep = spatial_order_unique(points, "highest")
    assert sorted(keep.tolist()) == [0, 1, 2, 4, 5]
    tin = triangulate(points)
    assert tin.merged_duplicates == 1 and len(tin.vertices) == 5 and len(tin.faces) == 4


def test_points_within_the_snap_tolerance_merge_into_the_first():
    points = jittered_grid(12, 12, seed=6)
    near = points[40] + [4e-10, 0.0, 7.0]  # closer than startinpy's snap tolerance, yet not equal
    tin = triangulate(np.vstack([points, near]), peel_hull_faces=False)
    assert tin.merged_duplicates == 1 and len(tin.vertices) == len(points)
    assert np.array_equal(np.unique(tin.vertices, axis=0), np.unique(points, axis=0))
    assert face_set(tin.faces) == face_set(scipy_faces(tin.vertices))


def test_max_edge_length_removes_exactly_the_long_triangles(tmp_path):
    points = jittered_grid(40, 30, spacing=2.0, jitter=0.25, origin=SJTSK)
    local = points[:, :2] - SJTSK
    gap = (local[:, 0] > 30) & (local[:, 0] < 44) & (local[:, 1] > 20) & (local[:, 1] < 32)
    # an outlying point far east: its triangles are long and thin
    points = np.vstack([points[~gap], [[SJTSK[0] + 120.0, SJTSK[1] + 29.0, 100.0]]])
    full = las_tin(tmp_path, points, peel_hull_faces=False)
    reference = scipy_faces(full.vertices)
    corners = full.vertices[reference][:, :, :2]
    longest = np.max([np.linalg.norm(corners[:, i] - corners[:, (i + 1) % 3], axis=1) for i in range(3)], axis=0)
    limit = 5.0
    assert (longest > limit).sum() > 20

    cut = las_tin(tmp_path, points, max_edge_length=limit, peel_hull_faces=False)
    assert cut.long_faces_removed == (longest > limit).sum()
    assert len(cut.faces) == (longest <= limit).sum()
    kept = {tuple(sorted(map(tuple, np.round(full.vertices[f], 6).tolist()))) for f in reference[longest <= limit]}
    ours = {tuple(sorted(map(tuple, np.round(cut.vertices[f], 6).tolist()))) for f in cut.faces}
    assert ours == kept
    # the outlier has no short edge left, so it goes with its triangles
    assert cut.orphaned_vertices == 1 and len(cut.vertices) == len(full.vertices) - 1
    assert np.unique(cut.faces).tolist() == list(range(len(cut.vertices)))
    assert (xy_cross(cut.vertices, cut.faces) > 0).all()


def test_national_grid_coordinates_keep_every_centimetre(tmp_path):
    points = jittered_grid(25, 25, spacing=0.5, origin=SJTSK)
    path = str(tmp_path / "sjtsk.laz")
    stored = write_las(path, points, np.full(len(points), 2), epsg=5514)
    tin = triangulate(read_class_points(path).xyz)
    assert np.array_equal(np.unique(tin.vertices, axis=0), np.unique(stored, axis=0))
    cents = np.round((tin.vertices[:, :2] - np.round(tin.vertices[:, :2], 2)) * 1e6)
    assert (cents == 0).all()
    ply = str(tmp_path / "sjtsk.ply")
    write_ply(ply, tin.vertices, tin.faces, "EPSG:5514")
    vertices, faces = read_mesh(ply)
    assert np.array_equal(vertices, tin.vertices) and np.array_equal(faces, tin.faces)


def test_input_order_does_not_change_the_tin():
    points = jittered_grid(30, 30, seed=4)
    shuffled = points[np.random.default_rng(5).permutation(len(points))]
    a, b = triangulate(points), triangulate(shuffled)
    as_coordinates = [{tuple(sorted(map(tuple, t.vertices[f].tolist()))) for f in t.faces} for t in (a, b)]
    assert as_coordinates[0] == as_coordinates[1]


def test_extent_clips_the_points(tmp_path):
    path = str(tmp_path / "survey.las")
    ground, _ = write_synthetic_las(path, size=100.0, spacing=2.0, origin=SJTSK)
    box = (SJTSK[0] + 20.0, SJTSK[1] + 30.0, SJTSK[0] + 60.0, SJTSK[1] + 50.0)
    cloud = read_class_points(path, extent=box)
    inside = (ground[:, 0] >= box[0]) & (ground[:, 0] <= box[2]) & (ground[:, 1] >= box[1]) & (ground[:, 1] <= box[3])
    assert len(cloud.xyz) == inside.sum() > 100
    assert cloud.points_in_classes == len(ground)


def test_regular_grid_of_cell_centres(tmp_path):
    values = np.arange(12 * 9, dtype=float).reshape(9, 12)
    valid = np.ones_like(values, dtype=bool)
    transform = (100.0, 1.0, 0.0, 201.0, 0.0, -1.0)
    tin = triangulate(grid_points(values, valid, transform))
    assert len(tin.faces) == 2 * 11 * 8
    valid[:, -1] = False  # a no-data column
    points = grid_points(values, valid, transform)
    assert len(points) == 9 * 11 and points[:, 0].max() == 110.5
    assert points[0].tolist() == [100.5, 200.5, 0.0] and points[12].tolist() == [101.5, 199.5, 13.0]
    assert len(triangulate(points).faces) == 2 * 10 * 8
    # a block of rows 3.. and columns 2.. of the grid
    assert grid_points(values[3:, 2:], valid[3:, 2:], transform, 3, 2)[0].tolist() == [102.5, 197.5, 38.0]


def test_a_rotated_grid_puts_each_cell_at_its_centre():
    turn = np.radians(30.0)
    cos, sin = np.cos(turn), np.sin(turn)
    transform = (1000.0, 2 * cos, 2 * sin, 2000.0, 2 * sin, -2 * cos)  # 2 m cells turned 30°
    values = np.arange(6.0).reshape(2, 3)
    points = grid_points(values, np.ones((2, 3), bool), transform)
    assert len(points) == 6
    np.testing.assert_allclose(
        points[4], [1000 + 1.5 * 2 * cos + 1.5 * 2 * sin, 2000 + 1.5 * 2 * sin - 1.5 * 2 * cos, 4]
    )


@pytest.mark.parametrize(
    "make, message",
    [
        (lambda d: str(d / "missing.laz"), "not found"),
        (lambda d: _write(d / "garbage.las", b"not a las file" * 100), "not a valid LAS/LAZ"),
        (lambda d: _write(d / "points.txt", b"1 2 3\n"), "is not a LAS or LAZ"),
        (lambda d: _truncated(d), "truncated"),
        (lambda d: _corrupted(d), "corrupt"),
        (lambda d: _vegetation_only(d), r"no point of class 2 \(ground\)\. It holds class 5 \(high vegetation\): 49"),
    ],
)
def test_bad_files_are_clear_errors(tmp_path, make, message):
    with pytest.raises(MeshError, match=message):
        read_class_points(make(tmp_path))


def test_extent_that_misses_the_data(tmp_path):
    path = str(tmp_path / "survey.las")
    write_synthetic_las(path, size=40.0, spacing=2.0, origin=SJTSK)
    with pytest.raises(MeshError, match="misses the data"):
        read_class_points(path, extent=(0.0, 0.0, 10.0, 10.0))
    # inside the data's bounds, but in a gap with no ground point
    points = jittered_grid(10, 10, jitter=0.1)
    points = points[(points[:, 0] < 3) | (points[:, 0] > 6)]
    write_las(path, points, np.full(len(points), 2))
    with pytest.raises(MeshError, match="inside the extent"):
        read_class_points(path, extent=(4.0, 4.0, 5.0, 5.0))


@pytest.mark.parametrize(
    "points, message",
    [
        (np.array([[0.0, 0.0, 1.0], [1.0, 1.0, 2.0], [2.0, 2.0, 3.0], [3.0, 3.0, 1.0]]), "on one line"),
        (np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 2.0], [1.0, 0.0, 3.0]]), "at least 3 points"),
        (np.array([[0.0, 0.0, np.nan], [1.0, 0.0, 2.0], [0.0, 1.0, 3.0]]), "NaN"),
        (np.zeros((4, 2)), "shape"),
    ],
)
def test_degenerate_points_are_clear_errors(points, message):
    with pytest.raises(MeshError, match=message):
        triangulate(points)


def test_bad_options_are_clear_errors():
    points = jittered_grid(5, 5)
    with pytest.raises(MeshError, match="Unknown duplicate rule"):
        triangulate(points, duplicates="median")
    with pytest.raises(MeshError, match="positive"):
        triangulate(points, max_edge_length=-1.0)
    with pytest.raises(MeshError, match="Every triangle"):
        triangulate(points, max_edge_length=0.1)


def test_cancel_stops_the_triangulation():
    with pytest.raises(Canceled):
        triangulate(jittered_grid(20, 20), is_canceled=lambda: True)


def test_progress_runs_from_start_to_end(tmp_path):
    path = str(tmp_path / "survey.laz")
    write_synthetic_las(path, size=40.0, spacing=2.0)
    reading, triangulating = [], []
    cloud = read_class_points(path, chunk_points=200, progress=reading.append)
    triangulate(cloud.xyz, progress=triangulating.append)
    for seen in (reading, triangulating):
        assert len(seen) >= 3 and seen == sorted(seen) and seen[0] > 0.0 and seen[-1] == 1.0


def _write(path, content):
    path.write_bytes(content)
    return str(path)


def _survey_laz(directory):
    path = directory / "survey.laz"
    write_synthetic_las(str(path), size=200.0, spacing=2.0)
    return path


def _truncated(directory):
    path = _survey_laz(directory)
    data = path.read_bytes()
    return _write(directory / "truncated.laz", data[: len(data) // 2])


def _corrupted(directory):
    path = _survey_laz(directory)
    data = bytearray(path.read_bytes())
    middle = len(data) // 2
    data[middle : middle + 4000] = np.random.default_rng(0).integers(0, 256, 4000, dtype=np.uint8).tobytes()
    return _write(directory / "corrupt.laz", bytes(data))


def _vegetation_only(directory):
    path = str(directory / "trees.las")
    points = jittered_grid(7, 7)
    write_las(path, points, np.full(len(points), 5))
    return path


@pytest.mark.slow
@pytest.mark.realdata
@pytest.mark.parametrize("name", REAL_SAMPLES)
def test_real_sample_matches_scipy_delaunay(name):
    import laspy

    path = shared_sample(name)
    tin = triangulate(read_class_points(path).xyz, peel_hull_faces=False)
    cloud = laspy.read(path)
    ground = np.column_stack([cloud.x, cloud.y, cloud.z])[np.asarray(cloud.classification) == 2]
    unique_xy = np.unique(ground[:, :2], axis=0)
    assert len(tin.vertices) == len(unique_xy)
    assert tin.merged_duplicates == len(ground) - len(unique_xy)
    assert len(tin.faces) == len(scipy_faces(tin.vertices))
    assert (xy_cross(tin.vertices, tin.faces) > 0).all()
    assert las_file_crs(path)


def test_a_cloud_too_large_for_the_memory_is_refused_before_reading(tmp_path, monkeypatch):
    from tin_edge_detection.core import resources

    path = str(tmp_path / "survey.laz")
    write_synthetic_las(path, size=40.0, spacing=2.0, origin=SJTSK)
    monkeypatch.setattr(resources, "available_memory", lambda: 1000)
    with pytest.raises(MeshError, match=r"Triangulating survey.laz \(.* points\) needs about"):
        read_class_points(path)
