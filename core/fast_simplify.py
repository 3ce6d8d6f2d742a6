"""The fast first reduction of a patch: fast-simplification's quadric decimation (Forstmann's), the only module
that imports it.

At 32M faces MeshLab's QECD takes about 17 µs a face and 500 bytes a face; this engine takes a fifth of the
time and half the memory, so each patch is first brought down by it to a quarter of its faces (never below
eight times its MeshLab target, where MeshLab's result would grow rough), and MeshLab's QECD does the rest
(core/patch_decimate.py). The levels the user analyses are MeshLab's.
"""

from typing import Tuple

import numpy as np

ENGINE = "fast-simplification"


def engine_version() -> str:
    """The installed version of the engine, for the log and the level table ("" when it is not installed)."""
    from importlib import metadata

    try:
        return metadata.version(ENGINE)
    except metadata.PackageNotFoundError:
        return ""


def fast_reduce(vertices: np.ndarray, faces: np.ndarray, target: int) -> Tuple[np.ndarray, np.ndarray]:
    """(vertices (k, 3) float64, faces (t, 3) int32) reduced towards `target` faces from vertices (n, 3) and
    faces (m, 3), the open boundary kept: no edge touching a boundary vertex collapses, so the boundary
    vertices (a patch's cuts among them) keep their coordinates bit for bit.

    vertices should be relative to a nearby origin: the quadrics are badly conditioned at national-grid
    coordinates (as MeshLab's are, core/decimate.py)."""
    import fast_simplification

    points, triangles = fast_simplification.simplify(
        np.ascontiguousarray(vertices, dtype=np.float64),
        np.ascontiguousarray(faces, dtype=np.int32),
        target_count=int(target),
        preserve_border=True,
    )
    return points, triangles.astype(np.int32)
