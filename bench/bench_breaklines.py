"""Thresholds against ground truth: synthetic terrains with known breaklines, sampled as LiDAR.

Every scene of synthetic.scenes (vineyard terraces, quarry benches, a road embankment, a
road cut, a stream cut) is sampled as in SURVEYS (ground points per m², height noise,
gaps, at national-grid coordinates), triangulated, decimated with the paper's levels
and measured at every level: the edges each threshold method selects, against the
scene's breaklines within a buffer of one point spacing (core.evaluate.match_lines:
completeness, correctness, quality after Heipke et al. 1997, and their F1, the
harmonic mean of completeness and correctness, by which the defaults are chosen).
Methods: fixed thresholds of 20° to 40° (the paper's 35° among them), each
suggestion of the level's own angle histogram, and each of those as the high
threshold of hysteresis (core.hysteresis, low = half of it). Measured: each
level's selected edges, and the level-1 edges that persist to each level (core.hierarchy,
the rule of tinedges:edgehierarchy). Printed: the means over scenes and surveys per
method and level; per scene at level 1; and where each suggestion lands on the real
quarry sample against the paper's 35°.
"""

import os

import numpy as np

from .bench_hierarchy import decimated_levels
from .common import SHARED_DATA, row

SURVEYS = ((2.0, 0.10), (8.0, 0.05), (20.0, 0.03))  # (points per m², noise σ m)
# BENCH_SURVEYS=2 (or 2,8): only the surveys of those densities, for a bounded run on a shared machine
DENSITIES = tuple(float(d) for d in os.environ.get("BENCH_SURVEYS", "").split(",") if d)
GAPS = 6
LEVELS = "1000000, 0.2, 0.2, 0.2, 0.2"
PAPER_THRESHOLD = 35.0
FIXED_THRESHOLDS = (20.0, 25.0, 30.0, 35.0, 40.0)
QUARRY = "isprs_samp53_quarry_utm32.laz"


def methods():
    from tin_edge_detection.core.histogram import SUGGESTION_METHODS

    names = [f"{t:g}°" for t in FIXED_THRESHOLDS] + list(SUGGESTION_METHODS)
    return names + [f"{name} + hysteresis" for name in names]


def thresholds(analysis):
    """method -> (high, low or None) on one level."""
    from tin_edge_detection.core.hysteresis import low_threshold

    single = {**{f"{t:g}°": t for t in FIXED_THRESHOLDS}, **analysis.suggestions}
    both = {f"{name} + hysteresis": (high, low_threshold(high)) for name, high in single.items()}
    return {**{name: (high, None) for name, high in single.items()}, **both}


def level_selections(vertices, faces):
    """(method -> Segments of the edges it selects, the median edge length) of one level."""
    from tin_edge_detection.core.dihedral import dihedral_angles
    from tin_edge_detection.core.histogram import analyse_angles
    from tin_edge_detection.core.hysteresis import select_hysteresis
    from tin_edge_detection.core.segments import Segments

    table = dihedral_angles(vertices, faces)
    analysis = analyse_angles("level", len(faces), table.angle_deg, 1.0)
    selections = {}
    for name, (high, low) in thresholds(analysis).items():
        mask = table.select(high) if low is None else select_hysteresis(table, high, low)
        ev = table.edge_vertices[mask]
        selections[name] = Segments(vertices[ev[:, 0], :2], vertices[ev[:, 1], :2], table.convexity[mask])
    return selections, float(np.median(table.edge_lengths()))


def scene_scores(scene, density, noise, seed):
    """{"level": [method -> LineMatch] per level (1 = the TIN), "persisting": [method -> LineMatch of the
    level-1 edges that persist to level k] for k = 2..n} for one scene and survey."""
    from synthetic.scenes import Survey, sample
    from tin_edge_detection.core.cleaning import clean_mesh
    from tin_edge_detection.core.decimate import QecdOptions
    from tin_edge_detection.core.evaluate import match_lines
    from tin_edge_detection.core.hierarchy import default_tolerance, persistence
    from tin_edge_detection.core.levels import parse_levels
    from tin_edge_detection.core.triangulate import triangulate

    survey = Survey(density, noise, GAPS, seed)
    points, reference = sample(scene, survey)
    tin = triangulate(points)
    vertices, faces, _ = clean_mesh(tin.vertices, tin.faces)
    meshes = decimated_levels(vertices, faces, parse_levels(LEVELS), QecdOptions())[1:]
    measured = [level_selections(v, f) for v, f, *_ in meshes]
    tolerances = [default_tolerance(measured[0][1], len(meshes[0][1]), len(f)) for _, f, *_ in meshes]
    scores = {
        "level": [
            {name: match_lines(segments, reference, survey.spacing) for name, segments in m.items()}
            for m, _ in measured
        ],
        "persisting": [{} for _ in meshes[1:]],
    }
    for name, finest in measured[0][0].items():
        found = persistence(finest, [m[name] for m, _ in measured[1:]], tolerances[1:])
        for k, scored in enumerate(scores["persisting"], 2):
            scored[name] = match_lines(finest.subset(np.flatnonzero(found >= k)), reference, survey.spacing)
    return scores


def print_means(results, names, part, title, first_level):
    levels = len(next(iter(results.values()))[part])
    print(f"\n  mean over scenes and surveys: completeness / correctness / quality, {title}")
    row("method", *[f"level {k}" for k in range(first_level, first_level + levels)])
    for name in names:
        cells = []
        for k in range(levels):
            scores = [runs[part][k][name] for runs in results.values()]
            cells.append(
                "/".join(
                    f"{np.nanmean([getattr(s, m) for s in scores]):.2f}"
                    for m in ("completeness", "correctness", "quality")
                )
            )
        row(name, *cells)


def f1(match):
    """The harmonic mean of completeness and correctness; 0 where nothing matched."""
    c, r = match.completeness, match.correctness
    return 2 * c * r / (c + r) if c + r > 0 else 0.0


def print_f1(results, names, part, title, first_level):
    levels = len(next(iter(results.values()))[part])
    print(f"\n  mean F1 over scenes and surveys, {title}")
    row("method", *[f"level {k}" for k in range(first_level, first_level + levels)])
    for name in names:
        row(name, *[f"{np.nanmean([f1(runs[part][k][name]) for runs in results.values()]):.3f}" for k in range(levels)])


def print_level_one(results, names):
    print("\n  quality at level 1, per scene and survey")
    keys = list(results)
    for start in range(0, len(keys), 6):
        part = keys[start : start + 6]
        row("method" if start == 0 else "", *[f"{k[0][:10]} {k[1]:g}/m²" for k in part])
        for name in names:
            row(name, *[f"{results[k]['level'][0][name].quality:.2f}" for k in part])


def quarry_suggestions():
    from tin_edge_detection.core.cleaning import clean_mesh
    from tin_edge_detection.core.dihedral import dihedral_angles
    from tin_edge_detection.core.histogram import analyse_angles
    from tin_edge_detection.core.pointcloud import read_class_points
    from tin_edge_detection.core.triangulate import triangulate

    path = os.path.join(SHARED_DATA, QUARRY)
    if not os.path.isfile(path):
        print(f"\n  {QUARRY} not in {SHARED_DATA}: no quarry comparison")
        return
    tin = triangulate(read_class_points(path).xyz)
    vertices, faces, _ = clean_mesh(tin.vertices, tin.faces)
    table = dihedral_angles(vertices, faces)
    analysis = analyse_angles("quarry", len(faces), table.angle_deg, 1.0, PAPER_THRESHOLD)
    print(f"\n  the quarry sample's TIN ({len(faces):,} faces): each suggestion against the paper's 35°")
    row("method", "threshold °", "− 35°", "edges above %")
    for name, value in analysis.suggestions.items():
        row(
            name,
            f"{value:.1f}",
            f"{value - PAPER_THRESHOLD:+.1f}",
            f"{analysis.percent_of(analysis.suggestions_above[name]):.1f}",
        )
    row("35°", f"{PAPER_THRESHOLD:.1f}", "+0.0", f"{analysis.percent_above:.1f}")


def main():
    from synthetic.scenes import SCENES

    names = methods()
    results = {}
    for seed, scene in enumerate(SCENES):
        for density, noise in SURVEYS:
            if DENSITIES and density not in DENSITIES:
                continue
            results[scene.name, density, noise] = scene_scores(scene, density, noise, seed)
            first = results[scene.name, density, noise]["level"][0]
            best = max(names, key=lambda n: first[n].quality)
            print(
                f"  {scene.name}, {density:g} points/m², σ {100 * noise:g} cm: best at level 1 {best} "
                f"(quality {first[best].quality:.2f})",
                flush=True,
            )
    print_means(results, names, "level", "of each level's edges", 1)
    print_means(results, names, "persisting", "of the level-1 edges that persist to the level", 2)
    print_f1(results, names, "level", "of each level's edges", 1)
    print_f1(results, names, "persisting", "of the level-1 edges that persist to the level", 2)
    print_level_one(results, names)
    quarry_suggestions()
