"""The hull peel (core/hull.py): what it leaves of an uneven survey, and its cost on the real samples (issue 23).

An uneven survey (synthetic.uneven: a jittered field `ratio` times denser than the forest beside it, a
terrace in the forest) at density ratios 2x to 100x, its TIN peeled by one global median edge (the rule
before issue 23), by the local spacing (the triangulation's rule) and by the local spacing with the angle
limit of a mesh made elsewhere (detection's rule). Per ratio and rule (synthetic.uneven.PeelFigures): the
share of the forest inside its outline that stays; the share of the TIN east of the field that stays, the
hull's slivers beyond the outline counted too; the share of those slivers peeled; the area peeled more
than one sparse spacing inside; the terrace's completeness with the peel and without; the faces between
the field and the forest, those bad by the local radius rule, and those peeled.

Then the TIN of every real sample: faces peeled and seconds (best of BEST_OF), the local rule against the
global median, measured in the same run; with BENCH_PEEL_BEFORE=<git revision>, also core/hull.py's
peel_hull as it was at that revision, interleaved with today's (BENCH_PEEL_BEFORE=f42340e python -m bench peel).
"""

import os

import numpy as np

from .bench_boundary import SAMPLES  # the point clouds whose hull the peel is for
from .common import ROOT, available_samples, row, timed

RATIOS = (2, 5, 10, 20, 25, 40, 60, 100)
BEST_OF = 21  # the machine is shared: fewer runs left the ratios varying by half


def global_median_keep(vertices, faces):
    """(m,) bool: the rule before issue 23, one radius for the whole mesh, PEEL_ALPHA median plan edges."""
    from tin_edge_detection.core.geometry import plan_measures
    from tin_edge_detection.core.hull import PEEL_ALPHA, reached_from_hull

    lengths, radius = plan_measures(vertices, faces)
    bad = np.isfinite(radius) & (radius > PEEL_ALPHA * np.median(lengths))
    keep = ~reached_from_hull(faces, bad, len(vertices))
    return keep if keep.any() else ~keep


def rules():
    from tin_edge_detection.core.hull import PEEL_FLAT_ANGLE, peel_hull

    return (
        ("global median", global_median_keep),
        ("local spacing", lambda vertices, faces: peel_hull(vertices, faces).keep),
        ("local, flat only", lambda vertices, faces: peel_hull(vertices, faces, flat_angle=PEEL_FLAT_ANGLE).keep),
    )


def density_sweep():
    from synthetic.uneven import peel_figures, uneven_survey
    from tin_edge_detection.core.triangulate import triangulate

    print("An uneven survey: what each rule leaves of the forest (shares of area; terrace: completeness)")
    row(
        "ratio, rule",
        "forest kept",
        "hull kept",
        "beyond peeled",
        "inner peeled",
        "terrace",
        "unpeeled",
        "border/bad/peel",
    )
    for ratio in RATIOS:
        survey = uneven_survey(ratio)
        raw = triangulate(survey.points, peel_hull_faces=False)
        for name, keep_of in rules():
            keep = keep_of(raw.vertices, raw.faces)
            figures = peel_figures(survey, raw.vertices, raw.faces, keep)
            row(
                f"{ratio}x, {name}",
                f"{100 * figures.kept:.3f} %",
                f"{100 * figures.hull_kept:.1f} %",
                f"{100 * figures.beyond_peeled:.0f} %",
                f"{figures.inner_peeled:.0f} m²",
                f"{figures.terrace:.2f}",
                f"{figures.terrace_unpeeled:.2f}",
                "{} / {} / {}".format(*border_faces(raw.vertices, raw.faces, keep)),
            )


def hull_at(revision):
    """core/hull.py as it was at a git revision, a module beside today's (its relative imports resolve in core)."""
    import subprocess
    import types

    show = ["git", "show", f"{revision}:core/hull.py"]
    source = subprocess.run(show, cwd=ROOT, capture_output=True, text=True, check=True).stdout
    module = types.ModuleType("tin_edge_detection.core.hull_before")
    module.__package__ = "tin_edge_detection.core"
    exec(compile(source, f"{revision}:core/hull.py", "exec"), module.__dict__)
    return module


def border_faces(vertices, faces, keep):
    """Faces with corners both in the field and in the forest: how many, how many bad by the local rule's
    radius (before any round), how many of those the peel took."""
    from synthetic.uneven import WIDTH
    from tin_edge_detection.core.geometry import plan_measures
    from tin_edge_detection.core.hull import PEEL_ALPHA, middle_of_corners, vertex_spacing

    in_field = (vertices[faces][:, :, 0] < WIDTH).sum(axis=1)
    border = (in_field > 0) & (in_field < 3)
    lengths, radius = plan_measures(vertices, faces)
    local = middle_of_corners(vertex_spacing(lengths, faces, len(vertices)), faces)
    bad = np.isfinite(radius) & (radius > PEEL_ALPHA * local)
    return int(border.sum()), int((border & bad).sum()), int((border & ~keep).sum())


def best_seconds(functions, *args):
    """Each function's best seconds of BEST_OF runs, the functions taking turns (so that load falls on each
    alike), and its first result."""
    seconds, results = [np.inf] * len(functions), []
    for _ in range(BEST_OF):
        for i, function in enumerate(functions):
            elapsed, result = timed(function, *args)
            seconds[i] = min(seconds[i], elapsed)
            results.append(result)
    return seconds, results[: len(functions)]


def sample_costs():
    from tin_edge_detection.core.hull import peel_hull
    from tin_edge_detection.core.pointcloud import read_class_points
    from tin_edge_detection.core.triangulate import triangulate

    before = os.environ.get("BENCH_PEEL_BEFORE")
    functions = [global_median_keep, lambda vertices, faces: peel_hull(vertices, faces).keep]
    if before:
        previous = hull_at(before)
        functions.append(lambda vertices, faces: previous.peel_hull(vertices, faces).keep)
    print(f"The real samples' TINs: faces peeled and seconds (best of {BEST_OF})")
    row(
        "sample",
        "faces",
        "global peeled",
        "local peeled",
        "global s",
        "local s",
        "local / global",
        *([f"{before} s", "same faces"] if before else []),
    )
    for name, path in available_samples(SAMPLES):
        raw = triangulate(read_class_points(path).xyz, peel_hull_faces=False)
        seconds, keeps = best_seconds(functions, raw.vertices, raw.faces)
        row(
            name[:48],
            f"{len(raw.faces):,}",
            f"{int((~keeps[0]).sum()):,}",
            f"{int((~keeps[1]).sum()):,}",
            f"{seconds[0]:.3f}",
            f"{seconds[1]:.3f}",
            f"{seconds[1] / seconds[0]:.1f}",
            *([f"{seconds[2]:.3f}", str(np.array_equal(keeps[1], keeps[2]))] if before else []),
        )


def main():
    density_sweep()
    sample_costs()
