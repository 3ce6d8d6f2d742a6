"""Detected lines against reference lines: completeness, correctness and quality (Heipke et al. 1997).

Both sets are cut into pieces of at most a quarter of the buffer; a piece is
matched when its centre lies within the buffer (in plan) of the other set, and
carries its length. Completeness is the share of the reference length that
has a detected line within the buffer, correctness the share of the detected
length that has the reference within the buffer, and quality the matched
detected length over the detected length plus the unmatched reference length.
"""

from dataclasses import dataclass
from typing import Tuple

import numpy as np

from .errors import MeshError
from .i18n import Message
from .segments import Segments, near_pairs, piece_centres, pieces_of


@dataclass(frozen=True)
class LineMatch:
    buffer: float
    reference_length: float
    detected_length: float
    matched_reference: float  # reference length within the buffer of a detected line
    matched_detected: float  # detected length within the buffer of the reference
    rms_offset: float  # RMS distance of the matched detected length to the reference; NaN without a match

    @property
    def completeness(self) -> float:
        return self.matched_reference / self.reference_length if self.reference_length else float("nan")

    @property
    def correctness(self) -> float:
        return self.matched_detected / self.detected_length if self.detected_length else float("nan")

    @property
    def quality(self) -> float:
        denominator = self.detected_length + self.reference_length - self.matched_reference
        return self.matched_detected / denominator if denominator else float("nan")


def _within(lines: Segments, other: Segments, buffer: float) -> Tuple[float, np.ndarray, np.ndarray]:
    """(matched length, distances (q,) and lengths (q,) of the matched pieces) of `lines` near `other`."""
    pieces = pieces_of(lines, buffer / 4.0)
    centres, owner = piece_centres(lines, pieces)
    weight = lines.lengths()[owner] / pieces[owner]
    point, _, gap = near_pairs(centres, other, buffer)
    nearest = np.full(len(centres), np.inf)
    np.minimum.at(nearest, point, gap)
    matched = np.isfinite(nearest)
    return float(weight[matched].sum()), nearest[matched], weight[matched]


def match_lines(detected: Segments, reference: Segments, buffer: float) -> LineMatch:
    """LineMatch of detected against reference Segments (convexity unused) within `buffer` (map units)."""
    if not buffer > 0:
        raise MeshError(Message("The buffer must be positive, not {}", buffer))
    matched_reference, _, _ = _within(reference, detected, buffer)
    matched_detected, gap, weight = _within(detected, reference, buffer)
    rms = float(np.sqrt((weight * gap**2).sum() / weight.sum())) if len(weight) else float("nan")
    return LineMatch(
        buffer,
        float(reference.lengths().sum()),
        float(detected.lengths().sum()),
        matched_reference,
        matched_detected,
        rms,
    )
