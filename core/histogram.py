"""Histograms of dihedral angles, their statistics and suggested threshold angles.

Every count is exact over all interior edges (no sampling, no row limit).
Bins are closed on the right: the first holds [0, w], the others (a, b]. So
the cumulative share at a bin end b is the share of edges with angle <= b,
and 1 minus it is exactly the share that `EdgeTable.select(b)` keeps.
"""

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from .errors import MeshError
from .i18n import Message, shown_number, tr_noop

MAX_ANGLE = 180.0
MAD_SCALE = 1.4826  # makes the MAD estimate the standard deviation of a normal distribution


def check_bin_width(bin_width):
    if not np.isfinite(bin_width) or bin_width <= 0:
        raise MeshError(Message("The bin width must be a positive number of degrees, not {:g}", bin_width))
    if bin_width > 90:
        raise MeshError(Message("The bin width must be at most 90 degrees (two bins), not {:g}", bin_width))


def check_threshold(threshold):
    if not np.isfinite(threshold) or not 0.0 <= threshold <= MAX_ANGLE:
        raise MeshError(Message("The threshold angle must lie between 0 and 180 degrees, not {:g}", threshold))


def check_suggestion_parameters(mad_k, top_percent):
    if not np.isfinite(mad_k) or mad_k <= 0:
        raise MeshError(Message("The MAD factor k must be positive, not {:g}", mad_k))
    if not np.isfinite(top_percent) or not 0.0 < top_percent < 100.0:
        raise MeshError(Message("The top-p percentage must lie between 0 and 100 (exclusive), not {:g}", top_percent))


@dataclass(frozen=True)
class AngleHistogram:
    edges: np.ndarray  # (n + 1,) bin limits in degrees, 0 .. 180
    counts: np.ndarray  # (n,) int64, interior edges in each bin

    @property
    def total(self):
        return int(self.counts.sum())

    @property
    def starts(self):
        return self.edges[:-1]

    @property
    def ends(self):
        return self.edges[1:]

    @property
    def centres(self):
        return 0.5 * (self.edges[:-1] + self.edges[1:])

    @property
    def relative(self):
        return self.counts / self.total

    @property
    def cumulative(self):
        """Share of edges with an angle up to each bin end."""
        return np.cumsum(self.counts) / self.total

    def coarsened(self, max_bins):
        """At most `max_bins` bins, each merging whole bins of this one: the counts stay exact at its limits."""
        factor = math.ceil(len(self.counts) / max_bins)
        if factor <= 1:
            return self
        starts = np.arange(0, len(self.counts), factor)
        return AngleHistogram(
            edges=np.r_[self.edges[starts], self.edges[-1]], counts=np.add.reduceat(self.counts, starts)
        )


def bin_edges(bin_width):
    """Bin limits from 0 to 180 at the given width; the last bin ends at 180."""
    check_bin_width(bin_width)
    n_bins = int(np.ceil(round(MAX_ANGLE / bin_width, 9)))
    # rounding keeps limits such as 0.3 (not 0.30000000000000004) as users read them in the table
    edges = np.round(np.arange(n_bins + 1) * float(bin_width), 9)
    edges[-1] = MAX_ANGLE
    return edges


def bin_angles(angles, bin_width):
    """Exact counts of the angles in [0, w], (w, 2w], ... (.., 180]."""
    edges = bin_edges(bin_width)
    angles = _checked_angles(angles)
    # side="left" puts an angle equal to a limit into the bin that ends there
    index = np.maximum(np.searchsorted(edges, angles, side="left") - 1, 0)
    counts = np.bincount(index, minlength=len(edges) - 1).astype(np.int64)
    return AngleHistogram(edges=edges, counts=counts)


def _checked_angles(angles):
    angles = np.asarray(angles, dtype=np.float64).ravel()
    if len(angles) == 0:
        raise MeshError(
            Message("The mesh has no interior edges (no two faces share an edge); there are no angles to count")
        )
    if not np.isfinite(angles).all() or angles.min() < 0 or angles.max() > MAX_ANGLE:
        raise MeshError(Message("Dihedral angles must be finite and lie between 0 and 180 degrees"))
    return angles


@dataclass(frozen=True)
class AngleStatistics:
    interior_edges: int
    mean: float
    median: float
    p90: float
    p95: float
    p99: float
    maximum: float
    mad: float  # median absolute deviation from the median, unscaled


def angle_statistics(angles):
    """Exact statistics of all angles (percentiles interpolate linearly, as numpy's default)."""
    angles = _checked_angles(angles)
    median, p90, p95, p99 = np.percentile(angles, [50, 90, 95, 99])
    return AngleStatistics(
        interior_edges=len(angles),
        mean=float(angles.mean()),
        median=float(median),
        p90=float(p90),
        p95=float(p95),
        p99=float(p99),
        maximum=float(angles.max()),
        mad=float(np.median(np.abs(angles - median))),
    )


def rosin_threshold(histogram):
    """Rosin's unimodal threshold (Rosin 2001, Pattern Recognition 34).

    A line is drawn from the histogram's peak to its last non-empty bin; the
    bin lying furthest below that line is the corner where the main body of
    near-flat edges gives way to the tail. The threshold is that bin's end.
    Only vertical distances are compared, which pick the same bin as
    perpendicular ones, so the choice does not depend on the axes' scales.
    """
    counts = histogram.counts.astype(np.float64)
    peak = int(np.argmax(counts))
    last = int(np.flatnonzero(counts)[-1])
    if last <= peak + 1:
        return float(histogram.ends[peak])
    x = histogram.centres[peak : last + 1]
    line = counts[peak] + (counts[last] - counts[peak]) * (x - x[0]) / (x[-1] - x[0])
    corner = peak + int(np.argmax(line - counts[peak : last + 1]))
    return float(histogram.ends[corner])


def otsu_threshold(histogram):
    """Otsu's threshold (Otsu 1979): the bin end that maximises the between-class variance."""
    p = histogram.relative
    x = histogram.centres
    w0 = np.cumsum(p)[:-1]
    mu0_w0 = np.cumsum(p * x)[:-1]
    mean = float((p * x).sum())
    w1 = 1.0 - w0
    valid = (w0 > 1e-12) & (w1 > 1e-12)
    if not valid.any():
        return float(histogram.ends[int(np.argmax(histogram.counts))])
    between = np.full(len(w0), -1.0)
    between[valid] = (mean * w0[valid] - mu0_w0[valid]) ** 2 / (w0[valid] * w1[valid])
    return float(histogram.ends[int(np.argmax(between))])


def mad_threshold(statistics, k=3.0):
    """Median + k * 1.4826 * MAD: k robust standard deviations above the typical angle.

    With more than half of the edges exactly coplanar the MAD is 0 and the rule gives the median.
    """
    return float(min(statistics.median + k * MAD_SCALE * statistics.mad, MAX_ANGLE))


def top_percent_threshold(angles, percent=5.0):
    """The angle that the steepest `percent` % of the edges exceed (the 100 - p percentile)."""
    return float(np.percentile(_checked_angles(angles), 100.0 - percent))


@dataclass(frozen=True)
class SuggestionInput:
    """What a suggestion method may read of one level."""

    angles: np.ndarray  # (e,) float64 degrees, every interior edge
    histogram: AngleHistogram
    statistics: AngleStatistics
    mad_k: float
    top_percent: float


@dataclass(frozen=True)
class SuggestionMethod:
    """One threshold-suggestion method: all that the enum, help, report, tables and outputs show of it.

    The strings are plain English marked with tr_noop; the algorithms translate them with tr().
    """

    name: str  # key of LevelAnalysis.suggestions
    label: str  # enum option, report heading
    parameter_label: str  # the label with this run's parameters: {k} and {p} are filled in (tr_noop where words)
    help: str
    field: str  # column of the summary tables
    style: tuple  # (colour, marker, dash pattern) of its lines in the figures, told apart in print too
    suggest: Callable[[SuggestionInput], float]  # the threshold in degrees

    @property
    def output(self):
        """The name of the algorithm output that holds the first level's suggestion."""
        return f"SUGGESTED_{self.name.upper()}"

    def label_with(self, mad_k, top_percent, show=str):
        """The label with these parameters, its text and numbers as `show` writes them (core.i18n)."""
        return show(self.parameter_label).format(
            k=shown_number(show, mad_k, "g"), p=shown_number(show, top_percent, "g")
        )


# in the enum's order: a new method goes at the end, so that saved models keep their choices
SUGGESTION_METHODS = {
    method.name: method
    for method in (
        SuggestionMethod(
            "rosin",
            tr_noop("Rosin (unimodal)"),
            "Rosin (unimodal)",
            tr_noop(
                "Rosin's unimodal method (Rosin 2001), the noise floor: a straight line from the histogram's peak "
                "to its last non-empty bin; the bin lying furthest below that line is the corner where the mass of "
                "near-coplanar edges (smooth ground and noise) gives way to the tail. Edges below it are noise; "
                "above it lie breaklines and the rougher ground alike (15° on the quarry sample, against the "
                "paper's 35°), so it is a floor for the threshold rather than one. No parameter."
            ),
            "suggest_rosin",
            ("#d62728", "v", (0, (1.5, 1.5))),
            lambda level: rosin_threshold(level.histogram),
        ),
        SuggestionMethod(
            "otsu",
            tr_noop("Otsu"),
            "Otsu",
            tr_noop(
                "Otsu's method (Otsu 1979): the bin end that splits the angles into the two classes with the "
                "largest between-class variance. It assumes two populations; a terrain histogram usually has one "
                "peak and a tail, so it may land anywhere in the tail."
            ),
            "suggest_otsu",
            ("#9467bd", "D", (0, (5, 2, 1, 2))),
            lambda level: otsu_threshold(level.histogram),
        ),
        SuggestionMethod(
            "mad",
            tr_noop("Median + k·1.4826·MAD"),
            tr_noop("median + {k}·1.4826·MAD"),
            tr_noop(
                "Median + k·1.4826·MAD: k robust standard deviations above the median angle (MAD = median "
                "absolute deviation from the median; 1.4826·MAD estimates the standard deviation of normal noise). "
                "It treats the near-flat edges as Gaussian noise and needs k (default 3)."
            ),
            "suggest_mad",
            ("#2ca02c", "s", (0, (3, 1.5))),
            lambda level: mad_threshold(level.statistics, level.mad_k),
        ),
        SuggestionMethod(
            "top_percent",
            tr_noop("Top p %"),
            tr_noop("top {p} %"),
            tr_noop(
                "Top p %: the angle that the steepest p % of the edges exceed (default 5 %, about the share the "
                "paper's thresholds kept: 3.85 % above 30° in Rača, 6.4 % above 35° in the quarry). It fixes the "
                "share of edges in advance instead of reading a break from the data."
            ),
            "suggest_top_p",
            ("#e6550d", "o", (0, (1, 3))),
            lambda level: top_percent_threshold(level.angles, level.top_percent),
        ),
    )
}
# chosen by F1 against the synthetic truth of bench/bench_breaklines.py (bench/RESULTS.md, issue 23): of the
# suggestions, the top 5 % has the best mean F1 over the levels (0.355, Rosin 0.311); on the quarry it proposes
# 35.1°, the paper's 35°, where Rosin proposes 15°, the noise floor
DEFAULT_METHOD = "top_percent"


@dataclass(frozen=True)
class LevelAnalysis:
    """Everything the report and the tables show for one mesh (decimation level)."""

    name: str
    faces: int
    histogram: AngleHistogram
    statistics: AngleStatistics
    suggestions: dict  # method name -> threshold in degrees, in SUGGESTION_METHODS order
    suggestions_above: dict  # method name -> interior edges above that suggestion
    threshold: float  # the threshold marked and counted
    edges_above: int
    mad_k: float
    top_percent: float

    @property
    def interior_edges(self):
        return self.statistics.interior_edges

    @property
    def percent_above(self):
        return self.percent_of(self.edges_above)

    def suggestion_label(self, name, show=str):
        """The method's name with this analysis's parameters, e.g. 'median + 3·1.4826·MAD', as `show` writes it."""
        return SUGGESTION_METHODS[name].label_with(self.mad_k, self.top_percent, show)

    def percent_of(self, edges):
        # the same expression as tinedges:detectedges' SELECTED_PERCENT, so the two agree to the bit
        return 100.0 * edges / max(self.interior_edges, 1)


def analyse_angles(name, faces, angles, bin_width, threshold=None, mad_k=3.0, top_percent=5.0, method=DEFAULT_METHOD):
    """Bin, summarise and suggest thresholds for one level's angles.

    Without a threshold, the level's own suggestion by `method` is marked and counted.
    """
    check_bin_width(bin_width)
    check_suggestion_parameters(mad_k, top_percent)
    if method not in SUGGESTION_METHODS:
        raise MeshError(Message("Unknown suggestion method '{}': use one of {}", method, ", ".join(SUGGESTION_METHODS)))
    angles = _checked_angles(angles)
    histogram = bin_angles(angles, bin_width)
    statistics = angle_statistics(angles)
    data = SuggestionInput(angles, histogram, statistics, float(mad_k), float(top_percent))
    suggestions = {name: method.suggest(data) for name, method in SUGGESTION_METHODS.items()}
    if threshold is None:
        threshold = suggestions[method]
    check_threshold(threshold)
    return LevelAnalysis(
        name=name,
        faces=int(faces),
        histogram=histogram,
        statistics=statistics,
        suggestions=suggestions,
        suggestions_above={method_name: int((angles > value).sum()) for method_name, value in suggestions.items()},
        threshold=float(threshold),
        edges_above=int((angles > threshold).sum()),
        mad_k=float(mad_k),
        top_percent=float(top_percent),
    )
