"""Coarse levels on the default route (issue #21): every level at its target, its outline near the TIN's,
its edges on real structure, stable under ±1 cm of jitter, and persistence against three baselines.

The default route in core calls: a LAS/LAZ's ground points triangulated with the defaults of
tinedges:triangulateground (hull peeled), the plugin's QecdOptions, the paper's levels
'1000000, 0.2, 0.2, 0.2, 0.2' in MeshLab's single pass, the levels measured as decimated (tinedges:
edgehierarchy peels its TIN once, before the decimation, not its levels), edges above 35° with detection's
default hysteresis at every level and the coarse levels kept stable by the stability check's runs
(core.hierarchy_run.edge_hierarchy, as tinedges:edgehierarchy). The OBJ
sample is a mesh, read, cleaned and peeled as the algorithms read meshes; the DEM raster is not on this route
and is left out.
Targets (issue #21): every level within 1 % of its target (2 faces on levels of under 200); the outline
deviation within the level's tolerance; at every level of 500 faces or more at least 75 % of the selected
length within 3 m of a level-1 edge; with ±1 cm of z jitter (each of JITTER_SEEDS) at least 80 % of each
level's length within the level's tolerance of the unjittered run; at level 5 of the quarry and the IGN
tile detected ÷ uniform chance ≥ 10, ÷ random level-1 TIN edges ≥ 5, ÷ bent level-1 edges ≥ 3.
Two columns say why where a target is missed: "outline needs", the vertices of an outline within the
level's tolerance of level 0's (Douglas-Peucker), against the outline edges the level keeps; "vertices
kept", the share of a jittered level's vertices within its tolerance of the unjittered level's vertices;
"weak unst/all", of the jittered runs' unstable length and of all their length, the share on edges below
the threshold plus WEAK_MARGIN (near-threshold angles).
Only some samples: BENCH_LEVELS_SAMPLES=name,name; another low threshold: BENCH_LEVELS_LOW=degrees; other
MeshLab options than the plugin's: BENCH_LEVELS_QECD=name=value,name=value (QecdOptions' fields, such as
planar_quadric=True,optimal_placement=False); other runs of the stability check (core/stability.py, as
tinedges:edgehierarchy runs it): BENCH_LEVELS_RUNS=count, 0 without it. "edges" are the edges kept,
"unstable" those the check left out.
"""

import ast
import os

import numpy as np

from .common import chosen_samples, row

LEVELS = "1000000, 0.2, 0.2, 0.2, 0.2"
THRESHOLD = 35.0
STRUCTURE_DISTANCE = 3.0  # metres from a level-1 edge
STRUCTURE_MIN_FACES, STRUCTURE_SHARE = 500, 0.75
JITTER, STABLE_SHARE = 0.01, 0.8
WEAK_MARGIN = 5.0  # degrees: an edge below the threshold plus this is a weak one
JITTER_SEEDS = (0, 1, 2, 3)  # one seed's figure varies by ±10 points at level 5 (bench/RESULTS.md)
TARGET_SLACK, TARGET_SLACK_FACES = 0.01, 2
RATIO_TARGETS = {"chance": 10.0, "tin_edges": 5.0, "bent": 3.0}
RATIO_SAMPLES = ("isprs_samp53_quarry_utm32.laz", "ignlidarhd_0292_6833_decimated_LA93.laz")
SAMPLES = (
    "isprs_samp53_quarry_utm32.laz",
    "ignlidarhd_0292_6833_decimated_LA93.laz",
    "isprs_samp11_steepslope_buildings_utm32.laz",
    "isprs_samp61_embankment_utm32.laz",
    "pdal_hexbin_crop_mountain.las",
    "lidR_Topography.laz",
    "ahn_small_startinpy.laz",
    "ignlidarhd_dense_field_LA93.laz",
    "pdal_autzen_1.2-with-color_tin.obj",
)


def ground_tin(path):
    """(vertices, faces) of the default route's level 0: the ground TIN of a point cloud, or a mesh as read."""
    from tin_edge_detection.core.cleaning import clean_mesh
    from tin_edge_detection.core.pointcloud import read_class_points
    from tin_edge_detection.core.tin_cleaning import read_clean_tin
    from tin_edge_detection.core.triangulate import triangulate

    if path.endswith(".obj"):
        tin = read_clean_tin(path)
        return tin.vertices, tin.faces
    tin = triangulate(read_class_points(path).xyz)
    return clean_mesh(tin.vertices, tin.faces)[:2]


def qecd_options():
    """The plugin's QecdOptions with BENCH_LEVELS_QECD's changes."""
    from tin_edge_detection.core.decimate import QecdOptions

    pairs = [item.split("=", 1) for item in os.environ.get("BENCH_LEVELS_QECD", "").split(",") if item]
    return QecdOptions(**{name.strip(): ast.literal_eval(value.strip()) for name, value in pairs})


def levels_of(vertices, faces):
    """The levels 1…n of the paper's sequence (MeshLab's single pass in the worker), not peeled again, as
    tinedges:edgehierarchy measures them."""
    from tin_edge_detection.core.decimate import decimate_in_worker
    from tin_edge_detection.core.levels import parse_levels
    from tin_edge_detection.core.workers.interpreter import find_interpreter

    return decimate_in_worker(find_interpreter(), vertices, faces, parse_levels(LEVELS), qecd_options())


def hierarchy_of(vertices, faces, meshes):
    """The hierarchy of the TIN (vertices (n, 3), faces (m, 3)) at 35° with detection's default low threshold
    and the stability check, as tinedges:edgehierarchy measures it (BENCH_LEVELS_RUNS: other runs, 0 off)."""
    import functools

    from tin_edge_detection.core.hierarchy_run import HierarchySettings, edge_hierarchy, stability_runs
    from tin_edge_detection.core.hysteresis import default_low_threshold
    from tin_edge_detection.core.level_decimation import LevelDecimation
    from tin_edge_detection.core.levels import parse_levels
    from tin_edge_detection.core.stability import DEFAULT_RUNS, StabilityCheck
    from tin_edge_detection.core.workers.interpreter import find_interpreter

    low = float(os.environ.get("BENCH_LEVELS_LOW", default_low_threshold(THRESHOLD)))  # 0: 35° alone
    check = StabilityCheck(runs=int(os.environ.get("BENCH_LEVELS_RUNS", DEFAULT_RUNS)))
    again = functools.partial(LevelDecimation(parse_levels(LEVELS), qecd_options()).again, find_interpreter())
    runs = stability_runs(vertices, faces, meshes, check, again)
    settings = HierarchySettings(threshold=THRESHOLD, low=low, stability=check)
    return edge_hierarchy(meshes, len(meshes), settings, runs=runs)


def outline_touching_share(vertices, faces, level):
    """The share of a level's selected length on edges with an end on the outline (fans from the outline)."""
    from scipy.spatial import cKDTree

    from tin_edge_detection.core.outline import outline

    edge = outline(vertices, faces)
    lengths = level.segments().lengths()
    if len(edge) == 0 or len(lengths) == 0:
        return 0.0
    ends = cKDTree(np.concatenate([edge.start, edge.end]))
    touches = (ends.query(level.start[:, :2])[0] == 0) | (ends.query(level.end[:, :2])[0] == 0)
    return float(lengths[touches].sum() / max(lengths.sum(), 1e-12))


def stability(reference, jittered):
    """Per level: the share of the jittered run's selected length within the level's tolerance of the
    unjittered run's edges (issue #21: the edges keep their length near the unjittered ones)."""
    from tin_edge_detection.core.hierarchy import length_near

    return [length_near(b.segments(), a.segments(), a.tolerance) for a, b in zip(reference.levels, jittered.levels)]


def jittered(vertices, seed):
    """(n, 3) the vertices with uniform ±JITTER in z."""
    shake = np.random.default_rng(seed).uniform(-JITTER, JITTER, len(vertices))
    return vertices + np.column_stack([np.zeros((len(vertices), 2)), shake])


def vertices_kept(reference, shaken, tolerances):
    """Per level: the share of the jittered level's vertices within the level's tolerance (plan) of a vertex of
    the unjittered level: where the decimation itself moves, the edges cannot stay."""
    from scipy.spatial import cKDTree

    return [
        float((cKDTree(a[:, :2]).query(b[:, :2])[0] <= tolerance).mean())
        for (a, _), (b, _), tolerance in zip(reference, shaken, tolerances)
    ]


def weak_lengths(reference, shaken):
    """Per level: (k, 4) the jittered run's length that is unstable (farther than the level's tolerance from
    the unjittered run's edges) and all of it, each on weak edges (below THRESHOLD + WEAK_MARGIN) and in all."""
    from tin_edge_detection.core.segments import near_pairs, piece_centres, pieces_of

    figures = []
    for a, b in zip(reference.levels, shaken.levels):
        segments = b.segments()
        lengths = segments.lengths()
        pieces = pieces_of(segments, a.tolerance / 4.0)
        points, owner = piece_centres(segments, pieces)
        far = np.ones(len(points), dtype=bool)
        far[near_pairs(points, a.segments(), a.tolerance)[0]] = False
        unstable = np.bincount(owner[far], minlength=len(lengths)) * lengths / np.maximum(pieces, 1)
        weak = b.angle < THRESHOLD + WEAK_MARGIN
        figures.append([unstable[weak].sum(), unstable.sum(), lengths[weak].sum(), lengths.sum()])
    return np.array(figures)


def stability_range(meshes, result, vertices, faces):
    """Per level: (lowest, highest) over JITTER_SEEDS of the edges' stability and of vertices_kept, and over all
    seeds together (the share of the unstable length on weak edges, the share of all length on them)."""
    tolerances = [level.tolerance for level in result.levels]
    edges, kept, weak = [], [], 0.0
    for seed in JITTER_SEEDS:
        moved = jittered(vertices, seed)
        shaken = levels_of(moved, faces)
        found = hierarchy_of(moved, faces, shaken)
        edges.append(stability(result, found))
        kept.append(vertices_kept(meshes, shaken, tolerances))
        weak = weak + weak_lengths(result, found)
    shares = list(zip(weak[:, 0] / np.maximum(weak[:, 1], 1e-12), weak[:, 2] / np.maximum(weak[:, 3], 1e-12)))
    return [list(zip(np.min(f, axis=0), np.max(f, axis=0))) for f in (edges, kept)] + [shares]


def outline_ring(vertices, faces):
    """(r, 2) the outline's vertices in order around it, or None when it is not one loop."""
    from tin_edge_detection.core.outline import outline

    edge = outline(vertices, faces)
    points, index = np.unique(np.concatenate([edge.start, edge.end]), axis=0, return_inverse=True)
    pairs = index.reshape(2, -1).T
    neighbours = {}
    for a, b in pairs.tolist():
        neighbours.setdefault(a, []).append(b)
        neighbours.setdefault(b, []).append(a)
    if any(len(n) != 2 for n in neighbours.values()):
        return None
    ring, previous = [pairs[0, 0]], None
    while len(ring) <= len(pairs):
        step = next(n for n in neighbours[ring[-1]] if n != previous)
        if step == ring[0]:
            break
        previous = ring[-1]
        ring.append(step)
    return points[ring] if len(ring) == len(pairs) else None


def douglas_peucker_count(points, distance):
    """How many of the open polyline's points (p, 2) Douglas-Peucker keeps within `distance`."""
    from tin_edge_detection.core.segments import point_segment_distance

    keep, spans = 2, [(0, len(points) - 1)]
    while spans:
        i, j = spans.pop()
        if j <= i + 1:
            continue
        inner = points[i + 1 : j]
        gap = point_segment_distance(
            inner, np.repeat(points[i : i + 1], len(inner), 0), np.repeat(points[j : j + 1], len(inner), 0)
        )
        far = int(np.argmax(gap))
        if gap[far] > distance:
            keep += 1
            spans += [(i, i + 1 + far), (i + 1 + far, j)]
    return keep


def outline_needs(ring, distance):
    """The vertices of an outline within `distance` of the ring (r, 2) by Douglas-Peucker from its two
    farthest-apart points (an upper bound of the fewest); None without a ring."""
    if ring is None:
        return None
    far = int(np.argmax(np.linalg.norm(ring - ring[0], axis=1)))
    closed = np.vstack([ring[far:], ring[:1]])
    return douglas_peucker_count(ring[: far + 1], distance) + douglas_peucker_count(closed, distance) - 2


def targets(input_faces):
    from tin_edge_detection.core.levels import expected_faces, parse_levels

    return expected_faces(parse_levels(LEVELS), input_faces)


def on_target(faces, target):
    return abs(faces - target) <= max(TARGET_SLACK * target, TARGET_SLACK_FACES)


def sample(name, path):
    from tin_edge_detection.core.hierarchy import BASELINES, length_near
    from tin_edge_detection.core.outline import outline, outline_deviation

    vertices, faces = ground_tin(path)
    meshes = levels_of(vertices, faces)
    result = hierarchy_of(vertices, faces, meshes)
    stable, kept, weak = stability_range(meshes, result, vertices, faces)
    original = outline(vertices, faces)
    ring = outline_ring(vertices, faces)
    finest = result.levels[0].segments()
    print(f"\n  {name}: {len(faces):,} faces at level 0, {len(original):,} boundary edges; {LEVELS}, {THRESHOLD:g}°")
    row(
        "level: faces / target",
        "outline edges",
        "outline needs",
        "outline dev m",
        "tolerance m",
        "edges",
        "unstable",
        "≤3 m of L1 %",
        "on outline %",
        "jitter-stable %",
        "vertices kept %",
        "weak unst/all %",
        "persist %",
        *(f"÷ {key}" for key in BASELINES),
    )
    failures = []
    for k, ((v, f), level, target, steady, held, faint) in enumerate(
        zip(meshes, result.levels, targets(len(faces)), stable, kept, weak), 1
    ):
        needs = outline_needs(ring, level.tolerance)
        deviation = outline_deviation(original, outline(v, f))
        near = length_near(level.segments(), finest, STRUCTURE_DISTANCE)
        ratios = [result.persistence.ratio(key)[k - 1] for key in BASELINES]
        row(
            f"{k}: {len(f):,} / {target:,}",
            f"{len(outline(v, f)):,}",
            "–" if needs is None else f"{needs:,}",
            f"{deviation:.2f}",
            f"{level.tolerance:.2f}",
            f"{len(level.angle):,}",
            f"{level.unstable:,}",
            f"{100 * near:.0f}",
            f"{100 * outline_touching_share(v, f, level):.0f}",
            f"{100 * steady[0]:.0f}–{100 * steady[1]:.0f}",
            f"{100 * held[0]:.0f}–{100 * held[1]:.0f}",
            f"{100 * faint[0]:.0f} / {100 * faint[1]:.0f}",
            f"{100 * result.persistence.detected[k - 1]:.2f}",
            *(f"{r:.1f}" for r in ratios) if k > 1 else ("",) * len(ratios),
        )
        failures += [f"level {k} misses its target"] * (not on_target(len(f), target))
        failures += [f"level {k}'s outline strays past its tolerance"] * (deviation > level.tolerance)
        failures += [f"level {k}: edges off structure"] * (len(f) >= STRUCTURE_MIN_FACES and near < STRUCTURE_SHARE)
        failures += [f"level {k} unstable under jitter"] * (steady[0] < STABLE_SHARE)
    if name in RATIO_SAMPLES:
        failures += [
            f"level {len(meshes)}: detected ÷ {key} below {goal:g}"
            for key, goal in RATIO_TARGETS.items()
            if result.persistence.ratio(key)[-1] < goal
        ]
    row("targets", "met" if not failures else "NOT MET: " + "; ".join(failures))


def main():
    from tin_edge_detection.core.errors import MeshError

    if os.environ.get("BENCH_LEVELS_QECD"):
        print(f"  MeshLab's options: {qecd_options()}")
    for name, path in chosen_samples(SAMPLES):
        try:
            sample(name, path)
        except MeshError as exc:  # the OBJ's 1,670 faces at 0.2⁴: a level of one or two faces
            print(f"\n  {name}: not measured: {exc}")
