"""Detected lines against reference lines: completeness, correctness and quality (Heipke et al. 1997).

Both sets are cut into pieces of at most a quarter of the buffer; a piece is
matched when its centre lies within the buffer (in plan) of the other set, and
carries its length. Completeness is the share of the reference length that
has a detected line within the buffer, correctness the share of the detected
length that has the reference within the buffer, and quality the matched
detected length over the detected length plus the unmatched reference length.

Memory stays bounded: the pieces are measured a chunk at a time, each part of a
chunk no larger than what its candidate pairs allow, counted in the other set's
k-d tree (a wide buffer puts every piece near every other), and a buffer so fine
that the pieces would take too long and too much memory is refused, with the
finest buffer that can be measured.
"""

from dataclasses import dataclass
from typing import Tuple

import numpy as np

from .errors import MeshError
from .i18n import Message
from .segments import SegmentIndex, Segments, piece_centres, pieces_of

PIECES_LIMIT = 4_000_000  # pieces of both sets together: about a minute and 0.5 GB to measure
CHUNK_PIECES = 1 << 20  # pieces measured at once
CHUNK_PAIRS = 1 << 22  # candidate (piece, piece of the other set) pairs of one chunk, at the most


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
        return _share(self.matched_reference, self.reference_length)

    @property
    def correctness(self) -> float:
        return _share(self.matched_detected, self.detected_length)

    @property
    def quality(self) -> float:
        return _share(self.matched_detected, self.detected_length + self.reference_length - self.matched_reference)


def _share(part: float, whole: float) -> float:
    """part / whole, never above 1 (a sum of piece lengths can pass its whole by a rounding); NaN for no whole."""
    return min(part / whole, 1.0) if whole > 0 else float("nan")


def _within(lines: Segments, other: Segments, buffer: float) -> Tuple[float, np.ndarray, np.ndarray]:
    """(matched length, distances (q,) and lengths (q,) of the matched pieces) of `lines` near `other`."""
    pieces = pieces_of(lines, buffer / 4.0)
    index = SegmentIndex(other, buffer)
    lengths, matched, gaps, weights = lines.lengths(), 0.0, [], []
    for chunk in _chunks(pieces, CHUNK_PIECES):
        centres, owner = piece_centres(lines.subset(chunk), pieces[chunk])
        weight = lengths[chunk][owner] / pieces[chunk][owner]
        nearest = np.full(len(centres), np.inf)
        for part in _chunks(index.candidates(centres), CHUNK_PAIRS):  # the pairs each part weighs, at the most
            point, _, gap = index.near_pairs(centres[part])
            np.minimum.at(nearest, part[point], gap)
        near = np.isfinite(nearest)
        matched += float(weight[near].sum())
        gaps.append(nearest[near])
        weights.append(weight[near])
    return matched, np.concatenate(gaps or [np.zeros(0)]), np.concatenate(weights or [np.zeros(0)])


def _chunks(pieces: np.ndarray, budget: int):
    """Index arrays of consecutive segments whose pieces (s,) add up to about `budget` (one segment at least)."""
    ends = np.cumsum(pieces)
    first = 0
    while first < len(pieces):
        last = max(int(np.searchsorted(ends, ends[first] - pieces[first] + budget, side="right")), first + 1)
        yield np.arange(first, last)
        first = last


def _check_pieces(detected: Segments, reference: Segments, buffer: float) -> None:
    """Refuse a buffer that would cut the lines into more pieces than fit in memory, naming the finest that fits."""
    count = int(pieces_of(detected, buffer / 4.0).sum() + pieces_of(reference, buffer / 4.0).sum())
    if count > PIECES_LIMIT:
        length = float(detected.lengths().sum() + reference.lengths().sum())
        raise MeshError(
            Message(
                "A buffer of {:g} cuts the {:,.0f} map units of lines into {:,} pieces, more than the {:,} it can "
                "measure: give a buffer of at least {:.3g}",
                buffer,
                length,
                count,
                PIECES_LIMIT,
                4.0 * length / PIECES_LIMIT,
            )
        )


def match_lines(detected: Segments, reference: Segments, buffer: float) -> LineMatch:
    """LineMatch of detected against reference Segments (convexity unused) within `buffer` (map units)."""
    if not buffer > 0:
        raise MeshError(Message("The buffer must be positive, not {}", buffer))
    _check_pieces(detected, reference, buffer)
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
