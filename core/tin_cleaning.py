"""The one cleaning pipeline every algorithm runs on a TIN before it measures it: its options and defaults.

Two ways in: a TIN triangulated here (core/triangulate.py: duplicates merged, then the
maximum edge length, then the peel by the plan circumradius alone) and a mesh read from
a file (core/cleaning.py's record cleaning, then the peel of flat triangles only, since
a mesh made elsewhere may be a decimated level whose boundary is lined with real needles,
core/hull.py). The peel runs to a fixed point, so a TIN triangulated here and read back
is peeled no further: triangulateground + detectedges, edgehierarchy, anglehistogram and
each tile of tiledworkflow give the same faces.
"""

from dataclasses import dataclass
from typing import List, Optional, Tuple

import numpy as np

from .cleaning import CleanReport, read_clean_mesh
from .errors import CancelCheck, Progress
from .hull import PEEL_ALPHA, PEEL_FLAT_ANGLE, peel_hull
from .i18n import Message
from .resources import BYTES_PER_FACE_DETECT


@dataclass(frozen=True)
class CleaningOptions:
    """What every route cleans; the defaults are the plugin's, here once."""

    peel_hull: bool = True  # the hull's slivers and long triangles (core/hull.py)
    max_edge_length: float = 0.0  # plan length over which a triangulated face is dropped; 0 = off


DEFAULT_CLEANING = CleaningOptions()


@dataclass(frozen=True)
class CleanTin:
    vertices: np.ndarray  # (n, 3) float64
    faces: np.ndarray  # (m, 3) int
    report: CleanReport
    peeled: int = 0  # faces peeled from the hull
    peel_radius: float = 0.0  # the radius limit at the median local spacing; 0: no peel

    def lines(self) -> List[Message]:
        """The cleaning and the peel as log lines."""
        return self.report.lines() + ([peel_line(self.peeled, self.peel_radius)] if self.peel_radius else [])


def peel_line(peeled: int, radius: float) -> Message:
    """The log line of a peel, on every route."""
    return Message(
        "Peeled {:,} slivers and long triangles off the data's edge (plan circumradius over {:g} local point "
        "spacings, {:.3g} at the median spacing)",
        peeled,
        PEEL_ALPHA,
        radius,
    )


def peel_mesh(vertices: np.ndarray, faces: np.ndarray, options: CleaningOptions) -> Tuple[np.ndarray, int, float]:
    """(faces (m', 3), peeled, radius at the median spacing) of a mesh made elsewhere: flat triangles only."""
    if not options.peel_hull:
        return faces, 0, 0.0
    peel = peel_hull(vertices, faces, flat_angle=PEEL_FLAT_ANGLE)
    return (faces[peel.keep] if peel.removed else faces), peel.removed, peel.radius


def read_clean_tin(
    path: str,
    options: CleaningOptions = DEFAULT_CLEANING,
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
    bytes_per_face: int = BYTES_PER_FACE_DETECT,
) -> CleanTin:
    """A mesh file read, its records cleaned (core/cleaning.read_clean_mesh) and its hull peeled."""
    vertices, faces, report = read_clean_mesh(path, progress, is_canceled, bytes_per_face)
    faces, peeled, radius = peel_mesh(vertices, faces, options)
    return CleanTin(vertices, faces, report, peeled, radius)
