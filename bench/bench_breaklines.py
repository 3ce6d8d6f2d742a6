"""Thresholds against ground truth: synthetic terrains with known breaklines, sampled as LiDAR.

Every scene of tests.scenes (vineyard terraces, quarry benches, a road embankment, a
road cut, a stream cut) is sampled as in SURVEYS (ground points per m², height noise,
gaps, at national-grid coordinates), triangulated, decimated with the paper's levels
and measured at every level: the edges each threshold method selects, against the
scene's breaklines within a buffer of one point spacing (core.evaluate.match_lines:
completeness, correctness, quality after Heipke et al. 1997). Methods: the paper's
35°, each suggestion of the level's own angle histogram, and each of those as the
high threshold of hysteresis (core.hysteresis, low = half of it). Printed: the mean
over scenes and surveys per method and level; per scene at level 1; and where each
suggestion lands on the real quarry sample against the paper's 35°.
"""
import os

import numpy as np

from .bench_hierarchy import decimated_levels
from .common import SHARED_DATA, row

SURVEYS = ((2.0, 0.10), (8.0, 0.05), (20.0, 0.03))  # (points per m², noise σ m)
GAPS = 6
LEVELS = "1000000, 0.2, 0.2, 0.2, 0.2"
PAPER_THRESHOLD = 35.0
QUARRY = "isprs_samp53_quarry_utm32.laz"


def methods():
    from tin_edge_detection.core.histogram import SUGGESTION_METHODS

    names = ["35°"] + list(SUGGESTION_METHODS)
    return names + [f"{name} + hysteresis" for name in names]


def thresholds(analysis):
    """method -> (high, low or None) on one level."""
    from tin_edge_detection.core.hysteresis import low_threshold

    single = {"35°": PAPER_THRESHOLD, **analysis.suggestions}
    both = {f"{name} + hysteresis": (high, low_threshold(high)) for name, high in single.items()}
    return {**{name: (high, None) for name, high in single.items()}, **both}


def level_scores(vertices, faces, reference, buffer):
    """method -> LineMatch of one level's selected edges."""
    from tin_edge_detection.core.dihedral import dihedral_angles
    from tin_edge_detection.core.evaluate import match_lines
    from tin_edge_detection.core.histogram import analyse_angles
    from tin_edge_detection.core.hysteresis import select_hysteresis
    from tin_edge_detection.core.segments import Segments

    table = dihedral_angles(vertices, faces)
    analysis = analyse_angles("level", len(faces), table.angle_deg, 1.0)
    scores = {}
    for name, (high, low) in thresholds(analysis).items():
        mask = table.select(high) if low is None else select_hysteresis(table, high, low)
        ev = table.edge_vertices[mask]
        detected = Segments(vertices[ev[:, 0], :2], vertices[ev[:, 1], :2], table.convexity[mask])
        scores[name] = match_lines(detected, reference, buffer)
    return scores


def scene_scores(scene, density, noise, seed):
    """[method -> LineMatch] per level (1 = the TIN) for one scene and survey."""
    from tin_edge_detection.core.decimate import QecdOptions
    from tin_edge_detection.core.levels import parse_levels
    from tin_edge_detection.core.cleaning import clean_mesh
    from tests.scenes import Survey, sample
    from tin_edge_detection.core.triangulate import triangulate

    survey = Survey(density, noise, GAPS, seed)
    points, reference = sample(scene, survey)
    tin = triangulate(points)
    vertices, faces, _ = clean_mesh(tin.vertices, tin.faces)
    meshes = decimated_levels(vertices, faces, parse_levels(LEVELS), QecdOptions())[1:]
    return [level_scores(v, f, reference, survey.spacing) for v, f, *_ in meshes]


def print_means(results, names):
    levels = len(next(iter(results.values())))
    print("\n  mean over scenes and surveys: completeness / correctness / quality, per level")
    row("method", *[f"level {k}" for k in range(1, levels + 1)])
    for name in names:
        cells = []
        for k in range(levels):
            scores = [runs[k][name] for runs in results.values()]
            cells.append("/".join(f"{np.nanmean([getattr(s, m) for s in scores]):.2f}"
                                  for m in ("completeness", "correctness", "quality")))
        row(name, *cells)


def print_level_one(results, names):
    print("\n  quality at level 1, per scene and survey")
    keys = list(results)
    for start in range(0, len(keys), 6):
        part = keys[start:start + 6]
        row("method" if start == 0 else "", *[f"{k[0][:10]} {k[1]:g}/m²" for k in part])
        for name in names:
            row(name, *[f"{results[k][0][name].quality:.2f}" for k in part])


def quarry_suggestions():
    from tin_edge_detection.core.dihedral import dihedral_angles
    from tin_edge_detection.core.histogram import analyse_angles
    from tin_edge_detection.core.cleaning import clean_mesh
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
        row(name, f"{value:.1f}", f"{value - PAPER_THRESHOLD:+.1f}",
            f"{analysis.percent_of(analysis.suggestions_above[name]):.1f}")
    row("35°", f"{PAPER_THRESHOLD:.1f}", "+0.0", f"{analysis.percent_above:.1f}")


def main():
    from tests.scenes import SCENES

    names = methods()
    results = {}
    for seed, scene in enumerate(SCENES):
        for density, noise in SURVEYS:
            results[scene.name, density, noise] = scene_scores(scene, density, noise, seed)
            best = max(names, key=lambda n: results[scene.name, density, noise][0][n].quality)
            print(f"  {scene.name}, {density:g} points/m², σ {100 * noise:g} cm: best at level 1 {best} "
                  f"(quality {results[scene.name, density, noise][0][best].quality:.2f})", flush=True)
    print_means(results, names)
    print_level_one(results, names)
    quarry_suggestions()
