"""The hull peel (core/hull.py): what it leaves of an uneven survey, and its cost on the real samples (issue 23).

An uneven survey (synthetic.uneven: a jittered field `ratio` times denser than the forest beside it, a
terrace in the forest) at density ratios 2x to 100x, its TIN peeled by one global median edge (the rule
before issue 23), by the local spacing (the triangulation's rule) and by the local spacing with the angle
limit of a mesh made elsewhere (detection's rule). Per ratio and rule (synthetic.uneven.PeelFigures): the
share of the forest inside its outline that stays; the share of the TIN east of the field that stays, the
hull's slivers beyond the outline counted too; the share of those slivers peeled; the area peeled more
than one sparse spacing inside; the terrace's completeness with the peel and without.

Then the TIN of every real sample: faces peeled and seconds (best of BEST_OF), the local rule against the
global median, measured in the same run.
"""

import os

import numpy as np

from .common import SHARED_DATA, row, timed

RATIOS = (2, 5, 10, 20, 25, 40, 60, 100)
BEST_OF = 7
SAMPLES = (
    "isprs_samp53_quarry_utm32.laz",
    "ignlidarhd_0292_6833_decimated_LA93.laz",
    "isprs_samp61_embankment_utm32.laz",
    "isprs_samp11_steepslope_buildings_utm32.laz",
    "pdal_hexbin_crop_mountain.las",
    "lidR_Topography.laz",
    "ahn_small_startinpy.laz",
    "ignlidarhd_dense_field_LA93.laz",
)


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
    row("ratio, rule", "forest kept", "hull kept", "beyond peeled", "inner peeled", "terrace", "unpeeled")
    for ratio in RATIOS:
        survey = uneven_survey(ratio)
        raw = triangulate(survey.points, peel_hull_faces=False)
        for name, keep_of in rules():
            figures = peel_figures(survey, raw.vertices, raw.faces, keep_of(raw.vertices, raw.faces))
            row(
                f"{ratio}x, {name}",
                f"{100 * figures.kept:.3f} %",
                f"{100 * figures.hull_kept:.1f} %",
                f"{100 * figures.beyond_peeled:.0f} %",
                f"{figures.inner_peeled:.0f} m²",
                f"{figures.terrace:.2f}",
                f"{figures.terrace_unpeeled:.2f}",
            )


def best_seconds(function, *args):
    seconds, result = min((timed(function, *args) for _ in range(BEST_OF)), key=lambda pair: pair[0])
    return seconds, result


def sample_costs():
    from tin_edge_detection.core.hull import peel_hull
    from tin_edge_detection.core.pointcloud import read_class_points
    from tin_edge_detection.core.triangulate import triangulate

    print(f"The real samples' TINs: faces peeled and seconds (best of {BEST_OF})")
    row("sample", "faces", "global peeled", "local peeled", "global s", "local s", "local / global")
    for name in SAMPLES:
        path = os.path.join(SHARED_DATA, name)
        if not os.path.isfile(path):
            print(f"  {name}: not available, skipped")
            continue
        raw = triangulate(read_class_points(path).xyz, peel_hull_faces=False)
        global_seconds, global_keep = best_seconds(global_median_keep, raw.vertices, raw.faces)
        local_seconds, peel = best_seconds(peel_hull, raw.vertices, raw.faces)
        row(
            name[:48],
            f"{len(raw.faces):,}",
            f"{int((~global_keep).sum()):,}",
            f"{peel.removed:,}",
            f"{global_seconds:.3f}",
            f"{local_seconds:.3f}",
            f"{local_seconds / global_seconds:.1f}",
        )


def main():
    density_sweep()
    sample_costs()
