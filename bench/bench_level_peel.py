"""What reading a level back with the hull peel does to it (issue #21): a level file read as any mesh made
elsewhere (core.tin_cleaning.read_clean_tin, the peel of flat long triangles) loses, on a coarse level, one
triangle along the outline as a notch of a coarse edge's size; so tinedges:edgehierarchy, which read its level
files so until 2026-12-24, measures its levels as decimated, from the TIN it peeled once.
Per level of the default route (bench_levels): faces and outline deviation as decimated, then as read back."""

from .bench_levels import LEVELS, SAMPLES, ground_tin
from .common import chosen_samples, row


def main():
    from tin_edge_detection.core.decimate import decimate_in_worker
    from tin_edge_detection.core.levels import parse_levels
    from tin_edge_detection.core.outline import outline, outline_deviation
    from tin_edge_detection.core.tin_cleaning import DEFAULT_CLEANING, peel_mesh
    from tin_edge_detection.core.workers.interpreter import find_interpreter

    for name, path in chosen_samples(SAMPLES):
        vertices, faces = ground_tin(path)
        original = outline(vertices, faces)
        print(f"\n  {name}: {len(faces):,} faces at level 0; {LEVELS}")
        row("level", "faces", "outline dev m", "read: faces", "peeled", "read: dev m")
        levels = decimate_in_worker(find_interpreter(), vertices, faces, parse_levels(LEVELS))
        for number, (v, f) in enumerate(levels, 1):
            read, peeled, _ = peel_mesh(v, f, DEFAULT_CLEANING)
            row(
                f"{number}",
                f"{len(f):,}",
                f"{outline_deviation(original, outline(v, f)):.2f}",
                f"{len(read):,}",
                f"{peeled:,}",
                f"{outline_deviation(original, outline(v, read)):.2f}",
            )
