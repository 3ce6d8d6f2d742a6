"""core.histogram and core.report: exact bins, statistics, threshold suggestions, the report files."""

import html
import html.parser
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from synthetic import grid_mesh, step_profile
from tests.helpers import PLUGIN_PATH
from tin_edge_detection.core import histogram, report
from tin_edge_detection.core.cleaning import clean_mesh
from tin_edge_detection.core.dihedral import dihedral_angles
from tin_edge_detection.core.errors import MeshError

METHOD_HELP = {name: f"how {name} works" for name in histogram.SUGGESTION_METHODS}


def staircase(noise=0.0, seed=1):
    """Flat treads and 45° risers (2 m up over 2 m) along x; 7 rows of cells along y."""
    x = np.arange(0.0, 25.0)
    y = np.arange(0.0, 8.0)
    z = np.tile(step_profile(x, [(4, 6, 2), (10, 12, 2), (16, 18, 2)]), (len(y), 1))
    z = z + np.random.default_rng(seed).normal(0.0, noise, z.shape) if noise else z
    vertices, faces = grid_mesh(x, y, z)
    return dihedral_angles(*clean_mesh(vertices, faces)[:2]), len(faces)


def terraces(noise, seed=1):
    """Seven 45° risers across a 60 x 40 m grid, with height noise: near-flat edges plus 45° edges."""
    x = np.arange(0.0, 60.0)
    y = np.arange(0.0, 40.0)
    z = np.tile(step_profile(x, [(x0, x0 + 2, 2) for x0 in range(5, 55, 8)]), (len(y), 1))
    z = z + np.random.default_rng(seed).normal(0.0, noise, z.shape)
    return dihedral_angles(*clean_mesh(*grid_mesh(x, y, z))[:2])


def test_staircase_bins_are_exact():
    table, _ = staircase()
    # every riser meets its two treads along 7 vertical grid edges: 3 risers x 2 x 7 edges at 45°, the rest 0°
    risers = 3 * 2 * 7
    assert set(np.unique(table.angle_deg)) == {0.0, 45.0}
    for width, bin_of_45 in ((1.0, 44), (0.5, 89), (2.0, 22), (10.0, 4), (7.0, 6)):
        hist = histogram.bin_angles(table.angle_deg, width)
        expected = np.zeros(len(hist.counts), dtype=np.int64)
        expected[0] = table.interior_edges - risers
        expected[bin_of_45] = risers
        assert hist.counts.tolist() == expected.tolist(), width
        assert hist.starts[bin_of_45] < 45.0 <= hist.ends[bin_of_45]
        assert hist.total == table.interior_edges


def test_bins_are_closed_on_the_right():
    hist = histogram.bin_angles([0.0, 1.0, 1.0 + 1e-12, 2.5, 179.0, 180.0], 1.0)
    assert len(hist.counts) == 180
    assert hist.counts[0] == 2  # [0, 1] holds 0 and 1
    assert hist.counts[1] == 1  # (1, 2]
    assert hist.counts[2] == 1  # (2, 3]
    assert hist.counts[178] == 1 and hist.counts[179] == 1
    assert hist.cumulative[-1] == 1.0
    assert hist.relative.sum() == pytest.approx(1.0)


def test_bin_limits_read_as_written_and_end_at_180():
    assert histogram.bin_edges(0.1)[3] == 0.3
    assert len(histogram.bin_edges(0.1)) == 1801
    seven = histogram.bin_edges(7.0)
    assert seven[-1] == 180.0 and seven[-2] == 175.0 and len(seven) == 27


def test_counts_agree_with_a_brute_force_count_and_with_select():
    rng = np.random.default_rng(5)
    angles = np.r_[rng.gamma(2.0, 4.0, 20000).clip(0, 180), np.arange(0.0, 180.5, 0.5), [0.0] * 50]
    hist = histogram.bin_angles(angles, 0.5)
    brute = [int(((angles > a) & (angles <= b)).sum()) for a, b in zip(hist.starts, hist.ends)]
    brute[0] += int((angles == 0).sum())
    assert hist.counts.tolist() == brute
    # the share above any bin end is exactly 1 - CDF there
    above = len(angles) - np.cumsum(hist.counts)
    assert above.tolist() == [int((angles > end).sum()) for end in hist.ends]


def test_statistics_are_exact():
    rng = np.random.default_rng(2)
    angles = rng.gamma(2.0, 4.0, 5001)
    stats = histogram.angle_statistics(angles)
    assert stats.interior_edges == 5001
    assert stats.mean == pytest.approx(angles.mean())
    assert stats.median == np.median(angles)
    assert (stats.p90, stats.p95, stats.p99) == tuple(np.percentile(angles, [90, 95, 99]))
    assert stats.maximum == angles.max()
    assert stats.mad == np.median(np.abs(angles - np.median(angles)))


def test_rosin_picks_the_corner_below_the_line():
    # a straight fall from the peak, then a flat tail: the corner is bin 5, (5, 6]
    counts = np.array([100, 80, 60, 40, 20, 2, 2, 2, 2, 2, 2, 1] + [0] * 168)
    hist = histogram.AngleHistogram(histogram.bin_edges(1.0), counts)
    assert histogram.rosin_threshold(hist) == 6.0


def test_otsu_matches_a_brute_force_within_class_variance():
    rng = np.random.default_rng(4)
    counts = rng.integers(0, 1000, 180)
    hist = histogram.AngleHistogram(histogram.bin_edges(1.0), counts)
    x = hist.centres
    within = []
    for k in range(179):
        lo, hi = counts[: k + 1], counts[k + 1 :]
        variance = 0.0
        for part, xs in ((lo, x[: k + 1]), (hi, x[k + 1 :])):
            if part.sum():
                mean = (part * xs).sum() / part.sum()
                variance += (part * (xs - mean) ** 2).sum()
        within.append(variance)
    assert histogram.otsu_threshold(hist) == hist.ends[int(np.argmin(within))]


def test_mad_and_top_percent_rules():
    stats = histogram.angle_statistics([1.0, 2.0, 3.0, 4.0, 100.0])
    assert stats.median == 3.0 and stats.mad == 1.0
    assert histogram.mad_threshold(stats, 3.0) == pytest.approx(3.0 + 3.0 * 1.4826)
    assert histogram.mad_threshold(stats, 1000.0) == 180.0
    angles = np.arange(100.0)
    cut = histogram.top_percent_threshold(angles, 5.0)
    assert (angles > cut).sum() == 5


def test_every_suggestion_lands_between_the_modes_of_a_bimodal_sample():
    rng = np.random.default_rng(3)
    flat = np.abs(rng.normal(4.0, 1.0, 190000))
    steep = rng.normal(45.0, 3.0, 10000)
    level = histogram.analyse_angles("bimodal", 1, np.r_[flat, steep], 1.0, top_percent=5.0)
    low, high = np.percentile(flat, 99), np.percentile(steep, 1)
    for name, value in level.suggestions.items():
        assert low < value < high, (name, value, low, high)


def test_every_suggestion_lands_between_the_modes_of_a_noisy_terrace_mesh():
    table = terraces(noise=0.01)
    steep = table.angle_deg > 20.0  # the risers' edges; the gap between the modes is wide
    share = 100.0 * steep.mean()
    for width in (0.5, 1.0):
        level = histogram.analyse_angles("terraces", 1, table.angle_deg, width, top_percent=share)
        low, high = np.percentile(table.angle_deg[~steep], 95), np.percentile(table.angle_deg[steep], 5)
        for name, value in level.suggestions.items():
            assert low < value < high, (width, name, value, low, high)


def test_analysis_counts_like_select_and_defaults_to_its_suggestion():
    table = terraces(noise=0.01)
    given = histogram.analyse_angles("t", 4602, table.angle_deg, 1.0, threshold=30.0)
    assert given.edges_above == int(table.select(30.0).sum())
    assert given.percent_above == 100.0 * given.edges_above / table.interior_edges
    assert given.faces == 4602 and given.interior_edges == table.interior_edges
    for method in histogram.SUGGESTION_METHODS:
        level = histogram.analyse_angles("t", 1, table.angle_deg, 1.0, method=method)
        assert level.threshold == level.suggestions[method]
        assert level.edges_above == level.suggestions_above[method] == int(table.select(level.threshold).sum())
    assert given.suggestion_label("mad") == "median + 3·1.4826·MAD"
    assert given.suggestion_label("top_percent") == "top 5 %"


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: histogram.bin_angles([1.0], 0.0), "bin width must be a positive"),
        (lambda: histogram.bin_angles([1.0], -1.0), "bin width must be a positive"),
        (lambda: histogram.bin_angles([1.0], float("nan")), "bin width must be a positive"),
        (lambda: histogram.bin_angles([1.0], 91.0), "at most 90"),
        (lambda: histogram.bin_angles([], 1.0), "no interior edges"),
        (lambda: histogram.bin_angles([np.nan], 1.0), "finite"),
        (lambda: histogram.analyse_angles("m", 1, [1.0], 1.0, threshold=-1.0), "between 0 and 180"),
        (lambda: histogram.analyse_angles("m", 1, [1.0], 1.0, threshold=180.5), "between 0 and 180"),
        (lambda: histogram.analyse_angles("m", 1, [1.0], 1.0, mad_k=0.0), "k must be positive"),
        (lambda: histogram.analyse_angles("m", 1, [1.0], 1.0, top_percent=100.0), "between 0 and 100"),
        (lambda: histogram.analyse_angles("m", 1, [1.0], 1.0, method="guess"), "Unknown suggestion method"),
    ],
)
def test_bad_settings_are_clear_errors(call, message):
    with pytest.raises(MeshError, match=message):
        call()


def test_a_single_flat_bin_still_gives_suggestions():
    _table, faces = staircase()
    flat = histogram.analyse_angles("flat", faces, np.zeros(10), 1.0)
    assert flat.suggestions["rosin"] == flat.suggestions["otsu"] == 1.0
    assert flat.suggestions["mad"] == flat.suggestions["top_percent"] == 0.0
    assert flat.edges_above == 0


# ---- the report ----


class _Page(html.parser.HTMLParser):
    """Collects the figures, element ids and the style of the first path in every threshold group."""

    def __init__(self):
        super().__init__()
        self.figures, self.ids, self.threshold_styles, self.external = [], set(), {}, []
        self._open_threshold = None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "figure":
            self.figures.append((attrs.get("class"), attrs.get("id")))
        if "id" in attrs:
            self.ids.add(attrs["id"])
            if attrs["id"].endswith("threshold"):
                self._open_threshold = attrs["id"]
        if tag == "path" and self._open_threshold:
            self.threshold_styles[self._open_threshold] = attrs.get("style", "")
            self._open_threshold = None
        if tag in ("img", "script", "link", "iframe") or attrs.get("src"):
            self.external.append(tag)

    def handle_startendtag(self, tag, attrs):
        self.handle_starttag(tag, attrs)


def _levels():
    table, faces = staircase(noise=0.01)
    coarse = terraces(noise=0.02)
    return [
        histogram.analyse_angles("steps.ply", faces, table.angle_deg, 1.0, threshold=30.0),
        histogram.analyse_angles("terraces coarse.obj", 4602, coarse.angle_deg, 1.0, threshold=30.0),
    ]


@pytest.mark.slow
def test_html_report_stands_alone_with_one_figure_per_level(tmp_path):
    levels = _levels()
    path = tmp_path / "report.html"
    report.write_html(str(path), levels, "rosin", [("Bin width", "1°")], METHOD_HELP, ["A note on counts."])
    text = path.read_text(encoding="utf-8")
    page = _Page()
    page.feed(text)
    page.close()
    assert page.figures == [("level", "level-1"), ("level", "level-2"), ("overlay", "cdf-overlay")]
    assert not page.external
    for number in (1, 2):
        style = page.threshold_styles[f"level-{number}-threshold"]
        assert "stroke: #000000" in style and "stroke-dasharray" in style
        for name in histogram.SUGGESTION_METHODS:
            assert f"level-{number}-suggestion-{name}" in page.ids
    assert "overlay-threshold" in page.ids
    assert "overlay-cdf-level-1" in page.ids and "overlay-cdf-level-2" in page.ids
    # ids stay unique across the inline figures
    all_ids = [value for key, value in _attributes(text) if key == "id"]
    assert len(all_ids) == len(set(all_ids))
    assert "terraces coarse.obj" in text and "how rosin works" in text and "A note on counts." in text
    assert f"{levels[0].edges_above:,}" in text
    assert not [n for n in os.listdir(tmp_path) if n.startswith(".")]


@pytest.mark.slow
def test_a_method_added_to_the_registry_is_computed_labelled_and_drawn(tmp_path, monkeypatch):
    median = histogram.SuggestionMethod(
        "median",
        "The median",
        "the median",
        "Half of the edges are steeper.",
        "suggest_median",
        ("#123456", "x", (0, (2, 2))),
        lambda level: level.statistics.median,
    )
    monkeypatch.setitem(histogram.SUGGESTION_METHODS, "median", median)
    table, faces = staircase(noise=0.01)
    level = histogram.analyse_angles("steps.ply", faces, table.angle_deg, 1.0, method="median")
    assert level.threshold == level.suggestions["median"] == pytest.approx(np.median(table.angle_deg))
    assert level.suggestions_above["median"] == int((table.angle_deg > level.threshold).sum())
    assert median.output == "SUGGESTED_MEDIAN" and level.suggestion_label("median") == "the median"
    help_text = {**METHOD_HELP, "median": median.help}
    text = report.report_html([level], "median", [], help_text)
    page = _Page()
    page.feed(text)
    assert "level-1-suggestion-median" in page.ids
    assert "<dt>The median (default)</dt><dd>Half of the edges are steeper.</dd>" in text
    assert "<th>the median</th>" in text


def _attributes(text):
    found = []

    class Collect(html.parser.HTMLParser):
        def handle_starttag(self, tag, attrs):
            found.extend(attrs)

    Collect().feed(text)
    return found


@pytest.mark.slow
def test_one_level_has_no_overlay(tmp_path):
    path = tmp_path / "one.html"
    report.write_html(str(path), _levels()[:1], "otsu", [], METHOD_HELP)
    page = _Page()
    page.feed(path.read_text(encoding="utf-8"))
    assert page.figures == [("level", "level-1")]


@pytest.mark.slow
def test_figure_files(tmp_path):
    levels = _levels()
    png = tmp_path / "figure.png"
    report.write_image(str(png), levels, "rosin")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    svg = tmp_path / "figure.svg"
    report.write_image(str(svg), levels, "rosin")
    root = ET.parse(svg).getroot()
    assert root.tag.endswith("svg")
    with pytest.raises(MeshError, match="PNG or SVG"):
        report.write_image(str(tmp_path / "figure.jpg"), levels, "rosin")
    assert not (tmp_path / "figure.jpg").exists()


def test_x_axis_covers_the_threshold_and_every_suggestion():
    levels = _levels()
    limit = report.x_limit(levels)
    assert limit <= 180.0
    for level in levels:
        assert limit >= max(level.threshold, *level.suggestions.values())
        assert level.histogram.cumulative[int(np.searchsorted(level.histogram.ends, limit))] >= report.CDF_VIEW


def test_histogram_and_report_import_without_qgis():
    code = (
        f"import sys; sys.path.insert(0, {PLUGIN_PATH!r})\n"
        "import tin_edge_detection.core.histogram, tin_edge_detection.core.report\n"
        "assert not [m for m in sys.modules if m.startswith(('qgis', 'PyQt', 'matplotlib.pyplot'))], 'pulled in QGIS'\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True)


@pytest.mark.slow
def test_fine_bins_are_drawn_merged_and_the_counts_stay_exact():
    table, faces = staircase(noise=0.01)
    fine = histogram.analyse_angles("fine.ply", faces, table.angle_deg, 0.001, threshold=30.0)
    merged_width = 180.0 / report.MAX_DRAWN_BINS
    coarse = histogram.analyse_angles("fine.ply", faces, table.angle_deg, merged_width, threshold=30.0)
    drawn = fine.histogram.coarsened(report.MAX_DRAWN_BINS)
    assert len(fine.histogram.counts) == 180_000 and len(drawn.counts) == report.MAX_DRAWN_BINS
    np.testing.assert_allclose(drawn.edges, coarse.histogram.edges)
    np.testing.assert_array_equal(drawn.counts, coarse.histogram.counts)
    assert fine.histogram.coarsened(200_000) is fine.histogram
    fine_page = report.report_html([fine, fine], "rosin", [], METHOD_HELP)
    coarse_page = report.report_html([coarse, coarse], "rosin", [], METHOD_HELP)
    assert len(fine_page) < 1.1 * len(coarse_page)  # the figures draw as many bars either way
    assert f"The bars merge the 0.001° bins into {merged_width:g}° ones" in fine_page
    assert "The bars merge" not in coarse_page


@pytest.mark.slow
def test_file_names_that_look_like_mathtext_are_shown_as_written(tmp_path):
    table, faces = staircase()
    name = "dollar $\\foo$.ply"
    level = histogram.analyse_angles(name, faces, table.angle_deg, 1.0)
    report.write_image(str(tmp_path / "figure.png"), [level, level], "rosin")
    report.write_image(str(tmp_path / "figure.svg"), [level, level], "rosin")
    page = html.unescape(report.report_html([level, level], "rosin", [], METHOD_HELP))
    assert page.count(f"Level 1 — {name}") >= 3  # the panel's title, the overlay's legend, the caption
    assert f"Level 1 — {name}" in (tmp_path / "figure.svg").read_text(encoding="utf-8")


def shout(text):
    """A stand-in for the algorithms' localise: its texts are upper case and its numbers have a decimal comma;
    like a translation, it keeps a template's {fields}."""
    return re.sub(
        r"\{\w*\}|[^{]+", lambda part: part[0] if part[0][0] == "{" else part[0].upper().replace(".", ","), str(text)
    )


class _Visible(html.parser.HTMLParser):
    """The texts a reader of the page sees: all but the <style> sheets and the figures' <metadata>."""

    def __init__(self, text):
        super().__init__()
        self.hidden, self.texts = 0, []
        self.feed(text)

    def handle_starttag(self, tag, attrs):
        self.hidden += tag in ("style", "metadata")

    def handle_endtag(self, tag):
        self.hidden -= tag in ("style", "metadata")

    def handle_data(self, data):
        if not self.hidden and data.strip():
            self.texts.append(data.strip())


def _shown_levels():
    """Two levels, the second binned finer than the figures draw (its caption says so)."""
    table, faces = staircase(noise=0.01)
    return [
        histogram.analyse_angles("steps.ply", faces, table.angle_deg, 1.0, threshold=30.0),
        histogram.analyse_angles("terraces.obj", 4602, terraces(noise=0.02).angle_deg, 0.1, threshold=30.0),
    ]


@pytest.mark.slow
def test_every_text_of_the_report_page_is_made_by_show():
    levels = _shown_levels()
    page = report.report_html(
        levels,
        "rosin",
        [("BIN WIDTH", "1°")],
        {name: name.upper() for name in histogram.SUGGESTION_METHODS},
        ["A NOTE"],
        show=shout,
        language="sk",
    )
    assert '<html lang="sk">' in page
    texts = _Visible(page).texts
    names = [level.name for level in levels]
    assert [text for text in texts if text != shout(text)] == names  # the Mesh column's file names, as written
    for text in ("DIHEDRAL ANGLE HISTOGRAMS", "EDGES PER LEVEL", "MESH", "INTERIOR EDGES", "P95", "DIHEDRAL ANGLE (°)"):
        assert text in texts
    assert "ROSIN (UNIMODAL) (DEFAULT)" in texts and "MEDIAN + 3·1,4826·MAD" in texts  # a heading, a table header
    assert shout(f"{levels[0].percent_above:.2f}") in texts and shout(f"{levels[1].statistics.p95:.2f}°") in texts
    assert any(text.startswith("LEVEL 2 — TERRACES,OBJ: RELATIVE FREQUENCY") for text in texts)  # a caption
    assert any("THE BARS MERGE THE 0,1° BINS" in text for text in texts)
    assert shout(f"{levels[0].threshold:.4g}") + "°" in texts  # a table cell


@pytest.mark.slow
def test_every_text_of_the_figure_is_made_by_show():
    figure = report.combined_figure(_shown_levels(), "otsu", shout)
    figure.draw_without_rendering()  # lays out the tick labels
    texts = [text.get_text() for text in figure.findobj(report.FigureText) if text.get_visible() and text.get_text()]
    assert [text for text in texts if text != shout(text)] == []
    assert {"DIHEDRAL ANGLE (°)", "CUMULATIVE SHARE OF EDGES (%)", "RELATIVE FREQUENCY (%), 0,3° BINS"} <= set(texts)
    assert any(text.startswith("OTSU (DEFAULT): ") for text in texts)  # a legend entry
    axes = figure.axes[0]
    assert {"0", "20", "40"} <= {label.get_text() for label in axes.get_xticklabels()}


def test_tick_labels_have_the_decimals_the_ticks_need_in_shows_numbers():
    labels = report.TickLabels(shout)
    labels.set_locs([0.0, 2.5, 5.0])
    assert [labels(x) for x in (0.0, 2.5, 5.0)] == ["0,0", "2,5", "5,0"]
    labels.set_locs([0.0, 20.0, 40.0])
    assert labels(20.0) == "20" and report.TickLabels(str)(0.125) == "0.125"
