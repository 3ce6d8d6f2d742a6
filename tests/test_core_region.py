"""Tiled region runs (core/tile_*.py): layout, exact seams, resume, failures, cancel, and the Dask path."""

import json
import os
import threading
import time

import numpy as np
import pytest

from synthetic import split_las, write_las
from tests.helpers import IGN, QUARRY, SEAM_PARAMS, edge_keys, shared_sample, single_run_edges
from tin_edge_detection.core.errors import Canceled, MeshError
from tin_edge_detection.core.pointcloud import read_class_points
from tin_edge_detection.core.region.job import TileParams, circumcircles, read_result, unverified_faces
from tin_edge_detection.core.region.layout import in_core, read_layout, region_crs
from tin_edge_detection.core.region.manifest import MANIFEST
from tin_edge_detection.core.region.run import LocalPool, TilesFailed, local_workers, run_region
from tin_edge_detection.core.workers.interpreter import find_interpreter


def region_edges(outcomes):
    keys, angles = [], []
    for outcome in outcomes:
        _, arrays = read_result(outcome.result)
        keys += edge_keys(arrays["start"], arrays["end"])
        angles += arrays["angle_deg"].tolist()
    return keys, angles


@pytest.fixture(scope="module")
def ign_tiles(tmp_path_factory):
    folder = tmp_path_factory.mktemp("ign_tiles")
    return shared_sample(IGN), split_las(shared_sample(IGN), str(folder)), str(folder)


# ---------------------------------------------------------------- layout


def square_tiles(folder, size=100.0, n=2, spacing=5.0, classes=2):
    """n x n LAS tiles of a plane grid of points, cut at multiples of `size`; their paths."""
    paths = []
    inner = np.arange(spacing / 2, size, spacing)
    gx, gy = np.meshgrid(inner, inner)
    for i in range(n):
        for j in range(n):
            xyz = np.column_stack([gx.ravel() + 500000 + i * size, gy.ravel() + 5000000 + j * size, gx.ravel() * 0.1])
            paths.append(os.path.join(folder, f"sq_{i}{j}.las"))
            write_las(paths[-1], xyz, np.full(len(xyz), classes))
    return paths


def test_cores_share_their_cuts_midway_between_the_headers_and_open_outwards(tmp_path):
    square_tiles(str(tmp_path))
    tiles = read_layout(str(tmp_path))
    assert [t.name for t in tiles] == ["sq_00", "sq_01", "sq_10", "sq_11"]
    # header bounds 500002.5 .. 500097.5 and 500102.5 ..: the cut lies at 500100
    assert tiles[0].core == (-np.inf, -np.inf, 500100.0, 5000100.0)
    assert tiles[3].core == (500100.0, 5000100.0, np.inf, np.inf)
    seam = np.array([[500100.0, 5000050.0], [500099.999, 5000100.0], [-1e9, 1e9]])
    owners = np.array([in_core(seam, t.core) for t in tiles])
    assert owners.sum(axis=0).tolist() == [1, 1, 1]  # every point of the plane in exactly one core
    assert owners[:, 0].tolist() == [False, False, True, False]


def test_a_vpc_lists_tiles_by_relative_href_and_proj_bbox(tmp_path):
    paths = square_tiles(str(tmp_path))
    features = [
        {
            "type": "Feature",
            "id": os.path.basename(p),
            "bbox": [0, 0, 1, 1],
            "properties": {"proj:bbox": [*b, 0.0, *c, 10.0], "pc:count": 400},
            "assets": {"data": {"href": "./" + os.path.basename(p), "roles": ["data"]}},
        }
        for p, b, c in zip(
            paths,
            [(500002.5, 5000002.5), (500002.5, 5000102.5), (500102.5, 5000002.5), (500102.5, 5000102.5)],
            [(500097.5, 5000097.5), (500097.5, 5000197.5), (500197.5, 5000097.5), (500197.5, 5000197.5)],
        )
    ]
    vpc = tmp_path / "region.vpc"
    vpc.write_text(json.dumps({"type": "FeatureCollection", "features": features}))
    from_vpc, from_folder = read_layout(str(vpc)), read_layout(str(tmp_path))
    assert [(t.path, t.core) for t in from_vpc] == [(t.path, t.core) for t in from_folder]
    # the tiles and their .vpc together (a folder picked in the dialog gives both) are the tiles once
    both = read_layout([str(vpc), *reversed(paths), str(tmp_path)])
    assert [(t.path, t.bounds) for t in both] == [(t.path, t.bounds) for t in from_vpc]


def test_local_workers_are_as_many_as_cores_unless_memory_holds_fewer(tmp_path):
    from tin_edge_detection.core.region.run import BYTES_PER_TILE_POINT

    tiles = read_layout(square_tiles(str(tmp_path)))
    per_tile = tiles[0].points * 1.25 * BYTES_PER_TILE_POINT
    assert local_workers(tiles, available=10**15) == os.cpu_count()
    assert local_workers(tiles, available=int(1.5 * per_tile)) == 1
    assert local_workers(tiles, available=0) == 1
    assert local_workers(tiles, available=int(2.5 * per_tile)) == min(os.cpu_count(), 2)
    assert local_workers(tiles, levels=True, available=int(2.5 * per_tile)) == 1  # MeshLab's share on top


def test_tiles_in_two_crss_are_refused_and_one_crs_is_the_regions(tmp_path):
    paths = square_tiles(str(tmp_path))
    assert region_crs(read_layout(paths)) == ""
    other = tmp_path / "other.las"
    write_las(str(other), [[500400.0, 5000000.0, 0], [500410, 5000000, 0], [500400, 5000010, 0]], [2, 2, 2], epsg=5514)
    mine = tmp_path / "mine.las"
    write_las(str(mine), [[500600.0, 5000000.0, 0], [500610, 5000000, 0], [500600, 5000010, 0]], [2, 2, 2], epsg=2154)
    assert region_crs(read_layout([str(mine)])) == "EPSG:2154"
    with pytest.raises(MeshError, match="not all in one CRS"):
        region_crs(read_layout([str(mine), str(other)]))


def test_tiles_that_cover_each_other_are_refused(tmp_path):
    first = square_tiles(str(tmp_path))[0]
    copy = tmp_path / "copy.las"
    copy.write_bytes(open(first, "rb").read())
    with pytest.raises(MeshError, match="cover the same ground"):
        read_layout([first, str(copy)])


# ---------------------------------------------------------------- the proof of exactness


def test_circumcircles_of_a_right_triangle_centre_on_its_hypotenuse():
    centre, radius = circumcircles(np.array([[0.0, 0.0]]), np.array([[4.0, 0.0]]), np.array([[0.0, 3.0]]))
    assert centre.tolist() == [[2.0, 1.5]] and radius.tolist() == [2.5]


def test_a_face_whose_circle_reaches_past_the_read_box_is_counted():
    vertices = np.array([[0.0, 0, 0], [4, 0, 0], [0, 3, 0], [10, 10, 0]])
    faces = np.array([[0, 1, 2]])
    region = (-100.0, -100.0, 100.0, 100.0)
    core = (0.0, 0.0, 1.0, 1.0)
    assert (
        unverified_faces(vertices, faces, core, (-1.0, -1.1, 4.6, 4.1), region) == 0
    )  # circle: x -0.5 .. 4.5, y -1 .. 4
    assert unverified_faces(vertices, faces, core, (-1.0, -1.1, 4.4, 4.1), region) == 1
    # beyond the region's bounds there are no points: a circle reaching there is fine
    assert unverified_faces(vertices, faces, core, (-1.0, -1.1, 4.4, 4.1), (-100.0, -100.0, 4.4, 100.0)) == 0


# ---------------------------------------------------------------- region runs


@pytest.mark.slow
def test_ign_sample_in_2x2_tiles_gives_exactly_the_single_runs_edges(ign_tiles, tmp_path):
    source, paths, _ = ign_tiles
    tiles = read_layout(paths)
    outcomes = run_region(tiles, SEAM_PARAMS, str(tmp_path / "out"), LocalPool(find_interpreter(), 2))
    keys, angles = region_edges(outcomes)
    single = single_run_edges(source, SEAM_PARAMS)
    assert len(keys) == len(set(keys))  # no seam edge twice
    assert set(keys) == set(single)  # none missing along the cuts, none extra
    assert np.allclose(angles, [single[k] for k in keys], atol=1e-9)
    cut_x, cut_y = tiles[0].core[2:]
    crossing = [
        k for k in keys if (k[0][0] - cut_x) * (k[1][0] - cut_x) < 0 or (k[0][1] - cut_y) * (k[1][1] - cut_y) < 0
    ]
    assert len(crossing) == 37  # edges across the cuts, each kept once (the single run has these 37 too)
    assert all(o.figures["unverified_faces"] <= 2 for o in outcomes)


@pytest.mark.slow
def test_a_tiles_figures_are_its_tins_whatever_levels_follow(ign_tiles, tmp_path):
    """A tile's vertices and unverified faces are its TIN's (level 0) with levels as without, and so are the
    TIN's edges; the level adds its own edges, and the TIN's edges their persistence across it."""
    _, paths, _ = ign_tiles
    tiles = read_layout(paths)[:1]
    (plain,) = run_region(tiles, TileParams(), str(tmp_path / "plain"), LocalPool(find_interpreter(), 1))
    (level,) = run_region(tiles, TileParams(levels="0.2"), str(tmp_path / "level"), LocalPool(find_interpreter(), 1))
    for name in ("vertices", "unverified_faces"):
        assert level.figures[name] == plain.figures[name]
    assert level.figures["faces"][0] == plain.figures["faces"][0] > 4.9 * level.figures["faces"][1]
    assert level.figures["edges"][0] == plain.figures["edges"][0] and level.figures["edges"][1] > 0
    (_, alone), (_, with_level) = read_result(plain.result), read_result(level.result)
    tin = with_level["level"] == 0
    assert np.array_equal(alone["start"], with_level["start"][tin]) and (alone["persistence"] == -1).all()
    assert set(np.unique(with_level["persistence"][tin])) == {0, 1}  # 1: a match at level 1
    assert (with_level["persistence"][~tin] == -1).all() and (with_level["level"][~tin] == 1).all()


def test_a_tiles_levels_from_2_on_keep_the_edges_the_stability_check_keeps(ign_tiles, tmp_path):
    """A tile's hierarchy runs the stability check as edgehierarchy does: the TIN (level 0) and level 1 keep
    their edges; level 2 keeps some of its edges and no other ones (compared with the check off)."""
    _, paths, _ = ign_tiles
    tiles = read_layout(paths)[:1]
    runs = {}
    for name, params in (
        ("checked", TileParams(levels="0.2, 0.2")),
        ("plain", TileParams(levels="0.2, 0.2", stability_runs=0)),
    ):
        (runs[name],) = run_region(tiles, params, str(tmp_path / name), LocalPool(find_interpreter(), 1))
    checked, plain = runs["checked"], runs["plain"]
    assert checked.figures["edges"][:2] == plain.figures["edges"][:2]
    assert 0 < checked.figures["edges"][2] < plain.figures["edges"][2]
    (_, kept), (_, every) = read_result(checked.result), read_result(plain.result)
    ends = {tuple(row) for row in np.hstack([every["start"], every["end"]])[every["level"] == 2]}
    assert {tuple(row) for row in np.hstack([kept["start"], kept["end"]])[kept["level"] == 2]} < ends


@pytest.mark.slow
@pytest.mark.parametrize(
    "cuts, low, count",
    [
        (((0.23, 0.61), (0.37, 0.72)), 0.0, 4919),
        (((0.41, 0.8), (0.18, 0.55)), 0.0, 4919),
        (((0.23, 0.61), (0.37, 0.72)), 17.5, 10931),
    ],
)
def test_the_quarry_in_uneven_3x3_tiles_gives_exactly_the_single_default_runs_edges(tmp_path, cuts, low, count):
    """Peeled as the single run is, from the region's outline only (not from the cuts): 4,919 edges above 35°
    either way (without the peel in the tiles, 295 more along the outline; peeling from the cuts too took a
    gap the cut runs through); with hysteresis down to 17.5°, 10,931, its chains inside the halo."""
    source = shared_sample(QUARRY)
    params = TileParams(threshold=35.0, low_threshold=low)
    paths = split_las(source, str(tmp_path), cuts=cuts)
    outcomes = run_region(read_layout(paths), params, str(tmp_path / "out"), LocalPool(find_interpreter(), 2))
    keys, angles = region_edges(outcomes)
    single = single_run_edges(source, params)
    assert len(single) == count
    assert len(keys) == len(set(keys)) and set(keys) == set(single)
    assert np.allclose(angles, [single[k] for k in keys], atol=1e-9)


@pytest.mark.slow
def test_a_rerun_with_the_same_parameters_skips_every_tile(ign_tiles, tmp_path):
    _, paths, _ = ign_tiles
    tiles = read_layout(paths)
    params = TileParams(threshold=40.0)
    first = run_region(tiles, params, str(tmp_path), LocalPool(find_interpreter(), 2))
    again = run_region(tiles, params, str(tmp_path), LocalPool(find_interpreter(), 2))
    assert [o.skipped for o in first] == [False] * 4 and [o.skipped for o in again] == [True] * 4
    assert [o.figures for o in again] == [o.figures for o in first]
    other = run_region(tiles[:1], TileParams(threshold=45.0), str(tmp_path), LocalPool(find_interpreter(), 1))
    assert not other[0].skipped and other[0].result != first[0].result
    runs = json.loads((tmp_path / MANIFEST).read_text())["runs"]
    assert sorted(len(run["tiles"]) for run in runs.values()) == [1, 4]


@pytest.mark.slow
def test_a_failed_tile_is_named_the_others_are_done_and_nothing_merges(ign_tiles, tmp_path):
    _, paths, _ = ign_tiles
    broken = tmp_path / "tile_9_9.las"  # far from the others, so that no neighbour reads it for its halo
    points = read_class_points(paths[0]).xyz + [5000.0, 0.0, 0.0]
    write_las(str(broken), points, np.full(len(points), 2))
    with open(broken, "r+b") as handle:
        handle.truncate(os.path.getsize(broken) // 3)  # the header is intact, the points are cut short
    tiles = read_layout(paths[1:] + [str(broken)])
    seen = []
    with pytest.raises(TilesFailed, match=r"1 of 4 tiles failed; nothing was merged\. tile_9_9: .*truncated"):
        run_region(tiles, SEAM_PARAMS, str(tmp_path / "out"), LocalPool(find_interpreter(), 2), log=seen.append)
    assert sorted(o.name for o in seen if not o.error) == ["tile_0_1", "tile_1_0", "tile_1_1"]
    manifest = json.loads((tmp_path / "out" / MANIFEST).read_text())
    (run,) = manifest["runs"].values()
    assert sorted(run["tiles"]) == ["tile_0_1", "tile_1_0", "tile_1_1"]


@pytest.mark.slow
def test_cancel_stops_the_scheduled_tiles_within_a_second_and_the_manifest_lists_only_finished_ones(
    ign_tiles, tmp_path
):
    _, paths, _ = ign_tiles
    tiles = read_layout(paths)
    finished, stop, canceled_at = [], threading.Event(), []

    def log(outcome):
        finished.append(outcome.name)
        canceled_at.append(time.monotonic())
        stop.set()  # cancel as soon as one tile is done, while the next one runs

    with pytest.raises(Canceled):
        run_region(
            tiles,
            TileParams(levels="0.2, 0.2, 0.2"),
            str(tmp_path),
            LocalPool(find_interpreter(), 1),
            log=log,
            is_canceled=stop.is_set,
        )
    assert time.monotonic() - canceled_at[0] < 1.0
    (run,) = json.loads((tmp_path / MANIFEST).read_text())["runs"].values()
    assert list(run["tiles"]) == finished == [tiles[0].name]
    assert sorted(f for f in os.listdir(tmp_path) if f.endswith(".npz")) == [run["tiles"][finished[0]]["file"]]


@pytest.mark.slow
def test_the_dask_path_gives_the_local_paths_edges(ign_tiles, tmp_path):
    distributed = pytest.importorskip("distributed")
    from tin_edge_detection.core.region.cluster import DaskPool

    _, paths, _ = ign_tiles
    tiles = read_layout(paths)
    params = TileParams(levels="0.2")
    local = run_region(tiles, params, str(tmp_path / "local"), LocalPool(find_interpreter(), 2))
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
    ) as cluster:
        pool = DaskPool(cluster.scheduler_address)
        assert pool.workers == 2
        remote = run_region(tiles, params, str(tmp_path / "dask"), pool)
    for a, b in zip(local, remote):
        (_, ours), (_, theirs) = read_result(a.result), read_result(b.result)
        assert all(np.array_equal(ours[name], theirs[name]) for name in ours)
    assert sum(o.figures["edges"][1] for o in remote) > 0  # the level was decimated on the cluster


@pytest.mark.slow
def test_cancel_on_the_dask_path_returns_within_a_second_with_a_consistent_manifest(ign_tiles, tmp_path):
    distributed = pytest.importorskip("distributed")
    from tin_edge_detection.core.region.cluster import DaskPool

    _, paths, _ = ign_tiles
    finished, stop, canceled_at = [], threading.Event(), []

    def log(outcome):
        finished.append(outcome.name)
        canceled_at.append(time.monotonic())
        stop.set()

    with distributed.LocalCluster(
        n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
    ) as cluster:
        with pytest.raises(Canceled):
            run_region(
                read_layout(paths),
                TileParams(levels="0.2, 0.2, 0.2"),
                str(tmp_path),
                DaskPool(cluster.scheduler_address),
                log=log,
                is_canceled=stop.is_set,
            )
        assert time.monotonic() - canceled_at[0] < 1.0
    (run,) = json.loads((tmp_path / MANIFEST).read_text())["runs"].values()
    assert list(run["tiles"]) == finished and len(finished) == 1


@pytest.mark.slow
def test_no_scheduler_at_the_address_is_a_clear_error():
    pytest.importorskip("distributed")
    from tin_edge_detection.core.region.cluster import DaskPool

    with pytest.raises(MeshError, match="No Dask scheduler answers at tcp://127.0.0.1:1"):
        DaskPool("tcp://127.0.0.1:1", connect_seconds=1)


def test_a_scheduler_address_with_a_port_that_is_no_number_is_a_clear_error():
    pytest.importorskip("distributed")
    from tin_edge_detection.core.region.cluster import DaskPool

    with pytest.raises(MeshError, match=r"^tcp://127\.0\.0\.1:abc is not a Dask scheduler address such as"):
        DaskPool("tcp://127.0.0.1:abc", connect_seconds=1)


def test_a_result_counts_as_its_runs_only_while_the_run_touches_its_lease(tmp_path):
    from tin_edge_detection.core.region.cluster import LEASE_SECONDS, lease_held

    lease, result = tmp_path / "lease", tmp_path / "tile.npz"
    lease.write_bytes(b"")
    result.write_bytes(b"a result")
    now = os.stat(result).st_mtime
    assert lease_held(str(lease), str(result))
    os.utime(lease, (now, now - LEASE_SECONDS - 1))  # the run was killed: nobody touched it since
    assert not lease_held(str(lease), str(result))
    lease.unlink()  # the run ended
    assert not lease_held(str(lease), str(result))


DASK_PARENT = """
import sys
sys.path.insert(0, sys.argv[1])
from tin_edge_detection.core.region import cluster
from tin_edge_detection.core.region.job import TileParams
from tin_edge_detection.core.region.layout import read_layout
from tin_edge_detection.core.region.run import run_region
cluster.LEASE_SECONDS = 0.5  # goes with the task (by value): a result half a second after the kill is dropped
run_region(read_layout(sys.argv[3]), TileParams(levels="0.2"), sys.argv[4], cluster.DaskPool(sys.argv[2]))
"""


@pytest.mark.slow
def test_a_dask_task_still_running_when_its_run_is_killed_keeps_nothing(tmp_path):
    """SIGKILL of the process that runs the schedule: nothing there cancels the task, which runs to its end on
    the worker; it publishes no result, and keeps none under a temporary name either."""
    import subprocess
    import sys

    distributed = pytest.importorskip("distributed")
    from synthetic import write_synthetic_las
    from tests import PLUGIN_PATH
    from tin_edge_detection.core.files import TEMPORARY_PREFIX, remove_stale_temporaries

    tiles, out = tmp_path / "tiles", tmp_path / "out"
    tiles.mkdir()
    write_synthetic_las(str(tiles / "big.las"), size=400.0, spacing=1.0, origin=(450000.0, 5400000.0), epsg=32632)
    with (
        distributed.LocalCluster(
            n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
        ) as cluster,
        distributed.Client(cluster) as observer,
    ):

        def executing():
            return sum(observer.run(lambda dask_worker: len(dask_worker.state.executing)).values())

        parent = subprocess.Popen(
            [sys.executable, "-c", DASK_PARENT, PLUGIN_PATH, cluster.scheduler_address, str(tiles), str(out)]
        )
        deadline = time.monotonic() + 120
        while not executing() and parent.poll() is None and time.monotonic() < deadline:
            time.sleep(0.05)
        assert parent.poll() is None, "the run ended before its task ran"
        parent.kill()
        parent.wait()
        while executing() and time.monotonic() < deadline:
            time.sleep(0.1)
        assert not executing(), "the task still runs"
    assert [name for name in os.listdir(out) if name.endswith(".npz")] == []
    remove_stale_temporaries(str(out))  # the next run there removes the killed run's lease
    assert [name for name in os.listdir(out) if name.startswith(TEMPORARY_PREFIX)] == []


# ---------------------------------------------------------------- a manifest edited or broken by hand


def _done_tile(folder):
    """A manifest listing one finished tile 'a' whose result file holds its figures: (signature, manifest)."""
    from tin_edge_detection.core.region.manifest import Manifest

    (folder / "a.las").write_bytes(b"tile")
    signature = [[str(folder / "a.las"), 4, os.stat(folder / "a.las").st_mtime_ns]]
    manifest = Manifest(str(folder), {"threshold": 30.0})
    figures = {"tile": "a", "points": 12}
    np.savez(manifest.result_path("a"), figures=np.array(json.dumps(figures)))
    manifest.record("a", signature, figures)
    return signature, manifest


def _edit_manifest(change):
    def edit(folder, manifest):
        data = json.loads((folder / MANIFEST).read_text())
        change(data, manifest.key)
        (folder / MANIFEST).write_text(json.dumps(data))

    return edit


def _put(content):
    return lambda folder, manifest: (folder / MANIFEST).write_text(content)


def _cut_result(size):
    def cut(folder, manifest):
        with open(manifest.result_path("a"), "r+b") as handle:
            handle.truncate(size if size >= 0 else os.path.getsize(manifest.result_path("a")) // 2)

    return cut


BROKEN_MANIFESTS = {
    "no tiles, as a list": _edit_manifest(lambda data, key: data["runs"][key].update(tiles=[])),
    "a run that is a number": _edit_manifest(lambda data, key: data["runs"].update({key: 5})),
    "empty figures": _edit_manifest(lambda data, key: data["runs"][key]["tiles"]["a"].update(figures={})),
    "figures unlike the result's": _edit_manifest(
        lambda data, key: data["runs"][key]["tiles"]["a"]["figures"].update(points=13)
    ),
    "a tile entry that is a string": _edit_manifest(lambda data, key: data["runs"][key]["tiles"].update(a="done")),
    "the file a JSON list": _put("[1, 2]"),
    "the file not JSON": _put("{runs"),
    "the result truncated": _cut_result(-1),
    "the result emptied": _cut_result(0),
}


@pytest.mark.parametrize("case", sorted(BROKEN_MANIFESTS))
def test_a_broken_manifest_or_result_means_the_tile_is_done_again(tmp_path, case):
    from tin_edge_detection.core.region.manifest import Manifest

    signature, manifest = _done_tile(tmp_path)
    assert Manifest(str(tmp_path), {"threshold": 30.0}).done("a", signature)
    BROKEN_MANIFESTS[case](tmp_path, manifest)
    again = Manifest(str(tmp_path), {"threshold": 30.0})
    assert not again.done("a", signature)
    again.record("a", signature, {"tile": "a", "points": 12})  # and it can be written again
    assert json.loads((tmp_path / MANIFEST).read_text())["runs"][again.key]["tiles"]["a"]["inputs"] == signature


def _vpc_feature(**changes):
    feature = {
        "type": "Feature",
        "id": "sq_00",
        "properties": {"proj:bbox": [500002.5, 5000002.5, 500097.5, 5000097.5]},
        "assets": {"data": {"href": "./sq_00.las", "roles": ["data"]}},
    }
    for key, value in changes.items():
        where = feature["properties"] if key == "proj:bbox" else feature["assets"]["data"] if key == "href" else feature
        where[key] = value
    return feature


BROKEN_VPCS = {
    "a bbox of two numbers": {"features": [_vpc_feature(**{"proj:bbox": [1, 2]})]},
    "a bbox that is a word": {"features": [_vpc_feature(**{"proj:bbox": "abc"})]},
    "a bbox of NaN": {"features": [_vpc_feature(**{"proj:bbox": [float("nan")] * 4})]},
    "a bbox turned inside out": {"features": [_vpc_feature(**{"proj:bbox": [3, 3, 1, 1]})]},
    "an href that is a number": {"features": [_vpc_feature(href=5)]},
    "features that are an object": {"features": {"a": _vpc_feature()}},
    "a feature that is a number": {"features": [7]},
    "assets that are a list": {"features": [_vpc_feature(assets=[1])]},
    "no features": {"type": "FeatureCollection"},
    "a JSON list": [1, 2],
}


@pytest.mark.parametrize("case", sorted(BROKEN_VPCS))
def test_a_malformed_vpc_is_not_a_virtual_point_cloud(tmp_path, case):
    square_tiles(str(tmp_path), n=1)
    vpc = tmp_path / "region.vpc"
    vpc.write_text(json.dumps(BROKEN_VPCS[case]))
    with pytest.raises(MeshError, match=r"^region\.vpc is not a virtual point cloud \(a STAC JSON with features\): "):
        read_layout(str(vpc))


# ---------------------------------------------------------------- Dask as the README starts it


def _free_port():
    import socket

    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


@pytest.fixture
def dask_commands(tmp_path):
    """`dask scheduler` and `dask worker` as the README gives them, on 127.0.0.1, started in / with no
    PYTHONPATH: neither has the plugin on its path. Their address; both are stopped afterwards."""
    import subprocess
    import sys

    pytest.importorskip("distributed")
    dask = os.path.join(os.path.dirname(sys.executable), "dask")
    address = f"tcp://127.0.0.1:{_free_port()}"
    env = {key: value for key, value in os.environ.items() if key != "PYTHONPATH"}
    log = open(tmp_path / "dask.log", "wb")
    scheduler = subprocess.Popen(
        [dask, "scheduler", "--host", "127.0.0.1", "--port", address.rsplit(":", 1)[1], "--no-dashboard"],
        cwd="/",
        env=env,
        stdout=log,
        stderr=log,
    )
    worker = subprocess.Popen(
        [dask, "worker", address, "--nworkers", "1", "--nthreads", "1", "--no-dashboard", "--host", "127.0.0.1"],
        cwd="/",
        env=env,
        stdout=log,
        stderr=log,
    )
    try:
        yield address
    finally:
        for process in (worker, scheduler):
            process.terminate()
            process.wait(timeout=30)
        log.close()


def _wait_for_a_worker(pool):
    deadline = time.monotonic() + 60
    while not pool.client.scheduler_info().get("workers") and time.monotonic() < deadline:
        time.sleep(0.2)


def test_tiles_run_on_dask_started_as_the_readme_says(tmp_path, dask_commands):
    from tin_edge_detection.core.region.cluster import DaskPool

    square_tiles(str(tmp_path), n=2)
    pool = DaskPool(dask_commands, connect_seconds=30)
    _wait_for_a_worker(pool)
    outcomes = run_region(read_layout(str(tmp_path)), TileParams(), str(tmp_path / "out"), pool)
    assert [o.name for o in outcomes] == ["sq_00", "sq_01", "sq_10", "sq_11"]
    assert all(not o.error and o.figures["points"] == 400 for o in outcomes)


def test_a_dask_worker_without_the_plugin_ends_the_run_in_seconds_saying_what_to_install(
    tmp_path, dask_commands, monkeypatch
):
    from tin_edge_detection.core.region import cluster

    square_tiles(str(tmp_path), n=1)
    monkeypatch.setattr(cluster, "PLUGIN_DIR", str(tmp_path / "elsewhere" / "tin_edge_detection"))
    pool = cluster.DaskPool(dask_commands, connect_seconds=30)
    _wait_for_a_worker(pool)
    started = time.monotonic()
    with pytest.raises(TilesFailed, match=r"give every worker machine the plugin folder at .*elsewhere"):
        run_region(read_layout(str(tmp_path)), TileParams(), str(tmp_path / "out"), pool)
    assert time.monotonic() - started < 30


def test_a_tile_without_ground_points_adds_nothing_and_the_rest_goes_on(tmp_path):
    """Water: the tile holds points, none of the ground class; it is named, and the others are done."""
    inner = np.arange(2.5, 100.0, 5.0)
    gx, gy = np.meshgrid(inner, inner)
    for number, code in enumerate((2, 9)):
        xyz = np.column_stack([gx.ravel() + 500000 + 100 * number, gy.ravel() + 5000000, gx.ravel() * 0.1])
        write_las(str(tmp_path / f"tile_{number}.las"), xyz, np.full(len(xyz), code))
    seen = []
    outcomes = run_region(
        read_layout(str(tmp_path)),
        TileParams(),
        str(tmp_path / "out"),
        LocalPool(find_interpreter(), 2),
        log=seen.append,
    )
    assert [o.name for o in outcomes] == ["tile_0"] and outcomes[0].figures["points"] == 400
    (water,) = [o for o in seen if o.error]
    assert water.name == "tile_1" and "has no point of class" in water.error


def test_a_tile_whose_header_bounds_are_nan_is_named_as_damaged(tmp_path):
    (path,) = square_tiles(str(tmp_path), n=1)
    with open(path, "r+b") as handle:
        handle.seek(187)  # LAS 1.4: the header's minimum x
        handle.write(np.float64(np.nan).tobytes())
    with pytest.raises(MeshError, match=r"^The header of sq_00\.las gives the bounds nan, .*which are not a box"):
        read_layout(str(tmp_path))
