"""Figures and the stand-alone HTML report of the angle histograms.

Figures are built with matplotlib's object API (matplotlib.figure.Figure),
which renders through Agg/SVG canvases without pyplot: inside QGIS no GUI
backend is touched and no other plugin's backend choice is changed.

Every text the reader sees, numbers too, is made with `show`: it turns a tr_noop string or a
core.i18n.Message into the reader's text. The default, str, gives English; the algorithms pass
algorithms.i18n.localise, which translates and writes the numbers in the user's locale.
"""

import html
import io
import math
import os
import re

import matplotlib
import numpy as np
from matplotlib.figure import Figure
from matplotlib.legend_handler import HandlerTuple
from matplotlib.lines import Line2D
from matplotlib.text import Text as FigureText
from matplotlib.ticker import Formatter
from matplotlib.transforms import blended_transform_factory

from .errors import MeshError
from .files import atomic_output
from .hierarchy import level_colour
from .histogram import SUGGESTION_METHODS
from .i18n import Message, shown_number, tr_noop

IMAGE_FORMATS = (".png", ".svg")
BAR_COLOUR = "#9ecae1"
BAR_EDGE = "#6baed6"
CDF_COLOUR = "#08519c"
RIM_COLOUR = "#4d4d4d"
MAX_DRAWN_BINS = 720  # bars a panel draws at most: finer bins are merged in the figures, the tables keep them
CDF_VIEW = 0.98  # the x axis ends where every level's CDF has passed this share
PANEL_SIZE = (7.2, 4.0)  # inches


def plain_text(figure):
    """Every text of the figure shown as written: a file name such as 'dollar $\\foo$.ply' is no mathtext."""
    for text in figure.findobj(FigureText):
        text.set_parse_math(False)
    return figure


def degrees(show, value, spec):
    return shown_number(show, value, spec) + "°"


class TickLabels(Formatter):
    """Tick labels with as many decimals as the ticks need (0, 2.5, 5.0 → 0.0, 2.5, 5.0), written by `show`."""

    def __init__(self, show):
        self.show = show

    def __call__(self, x, pos=None):
        ticks = np.asarray(self.locs if len(self.locs) else [x], dtype=float)
        decimals = next((d for d in range(6) if np.allclose(ticks, np.round(ticks, d), rtol=0, atol=1e-9)), 6)
        return shown_number(self.show, x, f".{decimals}f")


def show_ticks(show, *axes):
    for ax in axes:
        ax.xaxis.set_major_formatter(TickLabels(show))
        ax.yaxis.set_major_formatter(TickLabels(show))


def level_label(number, level):
    return Message("Level {} — {}", number, level.name)


def default_mark(label, is_default):
    return Message("{} (default)", label) if is_default else label


def x_limit(levels):
    """A common right end for every plot: past CDF_VIEW, the threshold and every suggestion."""
    reach = 0.0
    for level in levels:
        cumulative = level.histogram.cumulative
        seen = level.histogram.ends[min(int(np.searchsorted(cumulative, CDF_VIEW)), len(cumulative) - 1)]
        reach = max(reach, seen, level.threshold, *level.suggestions.values())
    step = 10.0 if reach > 30 else 5.0
    return float(min(180.0, step * math.ceil(reach * 1.08 / step)))


def draw_level(ax, number, level, method, x_max, show=str, fontsize=9):
    """Relative-frequency bars, the CDF on a twin axis, the threshold dashed black, every suggestion marked."""
    handles = _draw_histogram(ax, level, x_max, show, fontsize)
    ax.axvline(level.threshold, color="black", linestyle="--", linewidth=1.5, zorder=4, gid="threshold")
    handles.append(
        Line2D(
            [],
            [],
            color="black",
            linestyle="--",
            linewidth=1.5,
            label=show(Message("Threshold {:.4g}° ({:.2f} % above)", level.threshold, level.percent_above)),
        )
    )
    handles += _draw_suggestions(ax, level, method, show)
    ax.legend(handles=handles, loc="center right", fontsize=fontsize - 1.5, framealpha=0.92, edgecolor="#cccccc")
    title = Message(
        "{}: {:,} interior edges, {:,} faces", level_label(number, level), level.interior_edges, level.faces
    )
    ax.set_title(
        show(title),
        fontsize=fontsize + 0.5,
        loc="left",
    )


def _draw_histogram(ax, level, x_max, show, fontsize):
    """The bars (drawn at most MAX_DRAWN_BINS wide) and the CDF on a twin axis: their legend handles."""
    hist = level.histogram.coarsened(MAX_DRAWN_BINS)
    bars = ax.bar(
        hist.starts,
        100.0 * hist.relative,
        width=np.diff(hist.edges),
        align="edge",
        color=BAR_COLOUR,
        edgecolor=BAR_EDGE,
        linewidth=0.4,
        label=show(tr_noop("Relative frequency")),
        zorder=2,
    )
    ax.set_xlim(0.0, x_max)
    ax.set_ylim(0.0, 100.0 * hist.relative.max() * 1.12)
    ax.set_xlabel(show(tr_noop("Dihedral angle (°)")), fontsize=fontsize)
    ax.set_ylabel(show(Message("Relative frequency (%), {:g}° bins", hist.edges[1] - hist.edges[0])), fontsize=fontsize)
    ax.grid(axis="y", color="#e6e6e6", linewidth=0.6, zorder=0)
    ax.set_axisbelow(True)
    ax.tick_params(labelsize=fontsize - 1)

    cdf_ax = ax.twinx()
    (cdf,) = cdf_ax.plot(
        np.r_[0.0, hist.ends],
        100.0 * np.r_[0.0, hist.cumulative],
        color=CDF_COLOUR,
        linewidth=1.8,
        label=show(tr_noop("Cumulative (CDF)")),
        zorder=3,
        gid="cdf",
    )
    cdf_ax.set_ylim(0.0, 102.0)
    cdf_ax.set_ylabel(show(tr_noop("Cumulative share of edges (%)")), fontsize=fontsize, color=CDF_COLOUR)
    cdf_ax.tick_params(axis="y", colors=CDF_COLOUR, labelsize=fontsize - 1)
    show_ticks(show, ax, cdf_ax)
    return [bars, cdf]


def _draw_suggestions(ax, level, method, show):
    """Every suggested threshold as a line in its registry style, with a staggered marker: legend handles."""
    handles = []
    top = blended_transform_factory(ax.transData, ax.transAxes)
    for rank, (name, value) in enumerate(level.suggestions.items()):
        colour, marker, dashes = SUGGESTION_METHODS[name].style
        ax.axvline(value, color=colour, linestyle=dashes, linewidth=1.3, zorder=4, gid=f"suggestion-{name}")
        # staggered markers keep suggestions that coincide apart
        ax.plot(
            [value],
            [0.96 - 0.06 * rank],
            marker=marker,
            color=colour,
            markersize=6,
            transform=top,
            clip_on=False,
            zorder=5,
            linestyle="none",
        )
        share = level.percent_of(level.suggestions_above[name])
        label = default_mark(level.suggestion_label(name, show), name == method)
        handles.append(
            Line2D(
                [],
                [],
                color=colour,
                linestyle=dashes,
                marker=marker,
                markersize=5,
                linewidth=1.3,
                label=show(Message("{}: {:.1f}° ({:.1f} % above)", label, value, share)),
            )
        )
    return handles


def draw_overlay(ax, levels, x_max, show=str, fontsize=9):
    """Every level's CDF on one axis in the paper's level colours, with the threshold dashed black."""
    handles, labels = [], []
    for number, level in enumerate(levels, start=1):
        hist = level.histogram.coarsened(MAX_DRAWN_BINS)
        x, y = np.r_[0.0, hist.ends], 100.0 * np.r_[0.0, hist.cumulative]
        # a dark rim below keeps the light colours of fine levels visible on white
        (rim,) = ax.plot(x, y, color=RIM_COLOUR, linewidth=3.4, solid_capstyle="butt")
        (line,) = ax.plot(
            x,
            y,
            color=level_colour(number, len(levels)),
            linewidth=2.0,
            solid_capstyle="butt",
            gid=f"cdf-level-{number}",
        )
        handles.append((rim, line))
        labels.append(show(Message("{} ({:,} edges)", level_label(number, level), level.interior_edges)))
    thresholds = sorted({level.threshold for level in levels})
    for rank, threshold in enumerate(thresholds):
        ax.axvline(
            threshold,
            color="black",
            linestyle="--",
            linewidth=1.5,
            gid="threshold" if rank == 0 else f"threshold-{rank + 1}",
        )
    handles.append(Line2D([], [], color="black", linestyle="--", linewidth=1.5))
    labels.append(show(Message("Threshold {}", ", ".join(degrees(show, t, ".4g") for t in thresholds))))
    ax.set_xlim(0.0, x_max)
    ax.set_ylim(0.0, 102.0)
    ax.set_xlabel(show(tr_noop("Dihedral angle (°)")), fontsize=fontsize)
    ax.set_ylabel(show(tr_noop("Cumulative share of edges (%)")), fontsize=fontsize)
    ax.tick_params(labelsize=fontsize - 1)
    show_ticks(show, ax)
    ax.grid(color="#e6e6e6", linewidth=0.6)
    ax.legend(
        handles,
        labels,
        handler_map={tuple: HandlerTuple(ndivide=None)},
        loc="lower right",
        fontsize=fontsize - 1.5,
        framealpha=0.92,
        edgecolor="#cccccc",
    )
    title = show(tr_noop("All levels: cumulative distribution of the angles"))
    ax.set_title(title, fontsize=fontsize + 0.5, loc="left")


def level_figure(number, level, method, x_max, show=str):
    figure = Figure(figsize=PANEL_SIZE, layout="constrained")
    draw_level(figure.add_subplot(), number, level, method, x_max, show)
    return plain_text(figure)


def overlay_figure(levels, x_max, show=str):
    figure = Figure(figsize=PANEL_SIZE, layout="constrained")
    draw_overlay(figure.add_subplot(), levels, x_max, show)
    return plain_text(figure)


def combined_figure(levels, method, show=str):
    """One panel per level and, with several levels, the CDF overlay: two panels a row."""
    x_max = x_limit(levels)
    panels = len(levels) + (1 if len(levels) > 1 else 0)
    columns = 1 if panels == 1 else 2
    rows = math.ceil(panels / columns)
    figure = Figure(figsize=(PANEL_SIZE[0] * columns, PANEL_SIZE[1] * rows), layout="constrained")
    axes = figure.subplots(rows, columns, squeeze=False).ravel()
    for number, (ax, level) in enumerate(zip(axes, levels), start=1):
        draw_level(ax, number, level, method, x_max, show)
    if len(levels) > 1:
        draw_overlay(axes[len(levels)], levels, x_max, show)
    for ax in axes[panels:]:
        ax.set_visible(False)
    return plain_text(figure)


def svg_markup(figure, prefix):
    """The figure as an inline <svg> element whose ids all start with `prefix`, unique within a page."""
    buffer = io.StringIO()
    with matplotlib.rc_context({"svg.fonttype": "none", "svg.hashsalt": prefix}):
        figure.savefig(buffer, format="svg", metadata={"Date": None})
    text = buffer.getvalue()
    text = text[text.index("<svg") :]
    # without a fixed size the viewBox lets the page scale the figure
    text = re.sub(r'^<svg([^>]*?) width="[^"]+" height="[^"]+"', r"<svg\1", text, count=1)
    text = re.sub(r'\bid="([^"]+)"', rf'id="{prefix}\1"', text)
    text = re.sub(r'href="#([^"]+)"', rf'href="#{prefix}\1"', text)
    return re.sub(r"url\(#([^)]+)\)", rf"url(#{prefix}\1)", text)


def write_image(path, levels, method, show=str, dpi=150):
    """The combined figure as PNG or SVG, by the file's extension."""
    extension = os.path.splitext(path)[1].lower()
    if extension not in IMAGE_FORMATS:
        raise MeshError(
            Message("The figure can be written as PNG or SVG, not '{}'", extension or os.path.basename(path))
        )
    figure = combined_figure(levels, method, show)
    with atomic_output(path) as handle:
        figure.savefig(handle, format=extension[1:], dpi=dpi, metadata={"Date": None} if extension == ".svg" else {})


EDGE_COLUMNS = (  # the paper's Tab. 5: (header, cell(number, level, show))
    (tr_noop("Level"), lambda n, lv, show: shown_number(show, n, "d")),
    (tr_noop("Mesh"), lambda n, lv, show: lv.name),
    (tr_noop("Faces"), lambda n, lv, show: shown_number(show, lv.faces, ",")),
    (tr_noop("Interior edges"), lambda n, lv, show: shown_number(show, lv.interior_edges, ",")),
    (tr_noop("Threshold"), lambda n, lv, show: degrees(show, lv.threshold, ".4g")),
    (tr_noop("Edges above"), lambda n, lv, show: shown_number(show, lv.edges_above, ",")),
    (tr_noop("% above"), lambda n, lv, show: shown_number(show, lv.percent_above, ".2f")),
)
STATISTIC_COLUMNS = (
    (tr_noop("Level"), lambda n, lv, show: shown_number(show, n, "d")),
    (tr_noop("Mean"), lambda n, lv, show: degrees(show, lv.statistics.mean, ".2f")),
    (tr_noop("Median"), lambda n, lv, show: degrees(show, lv.statistics.median, ".2f")),
    (tr_noop("P90"), lambda n, lv, show: degrees(show, lv.statistics.p90, ".2f")),
    (tr_noop("P95"), lambda n, lv, show: degrees(show, lv.statistics.p95, ".2f")),
    (tr_noop("P99"), lambda n, lv, show: degrees(show, lv.statistics.p99, ".2f")),
)
TEXT_COLUMNS = (tr_noop("Mesh"),)  # aligned left


def shown_columns(columns, show):
    """The columns with their headers as the reader reads them."""
    return tuple((show(label), cell) for label, cell in columns)


def suggestion_columns(levels, show=str):
    """(header, cell(number, level, show)) per suggestion, labelled with its parameters as the reader reads them."""
    return tuple(
        (
            levels[0].suggestion_label(name, show),
            lambda n, lv, show, name=name: degrees(show, lv.suggestions[name], ".2f"),
        )
        for name in SUGGESTION_METHODS
    )


def table_html(levels, columns, css_class, show=str):
    """columns: (header as shown, cell(number, level, show))."""
    esc = html.escape
    left = {show(label) for label in TEXT_COLUMNS}
    align = [' class="text"' if header in left else "" for header, _ in columns]
    rows = ["<tr>" + "".join(f"<th{a}>{esc(header)}</th>" for a, (header, _) in zip(align, columns)) + "</tr>"]
    rows += [
        "<tr>"
        + "".join(f"<td{a}>{esc(cell(number, level, show))}</td>" for a, (_, cell) in zip(align, columns))
        + "</tr>"
        for number, level in enumerate(levels, start=1)
    ]
    return f'<div class="scroll"><table class="{css_class}">' + "".join(rows) + "</table></div>"


def level_caption(number, level, show=str):
    text = show(
        Message(
            "{}: relative frequency of the dihedral angles (bars) and their cumulative distribution (line). The "
            "black dashed line marks the threshold, {:.4g}°, which {:,} of {:,} interior edges exceed ({:.2f} %); "
            "the coloured lines mark the suggested thresholds.",
            level_label(number, level),
            level.threshold,
            level.edges_above,
            level.interior_edges,
            level.percent_above,
        )
    )
    drawn = level.histogram.coarsened(MAX_DRAWN_BINS)
    if drawn is not level.histogram:
        width, drawn_width = level.histogram.edges[1], drawn.edges[1]
        merged = Message(
            "The bars merge the {:g}° bins into {:g}° ones; the tables count the {:g}° bins.", width, drawn_width, width
        )
        text += " " + show(merged)
    return text


STYLE = """
body { font-family: 'DejaVu Sans', Arial, Helvetica, sans-serif; margin: 1.5em auto; max-width: 1100px;
       color: #222; line-height: 1.45; padding: 0 1em; }
h1 { font-size: 1.5em; margin-bottom: 0.2em; } h2 { font-size: 1.2em; margin-top: 1.6em; }
table { border-collapse: collapse; font-size: 0.8em; margin: 0.6em 0; }
th, td { border: 1px solid #d0d0d0; padding: 0.25em 0.45em; text-align: right; }
.scroll { overflow-x: auto; }
th { background: #f0f4f8; } td.text, th.text { text-align: left; }
figure { margin: 1.2em 0; } figure svg { width: 100%; max-width: 980px; height: auto; }
figcaption { font-size: 0.85em; color: #555; }
dt { font-weight: bold; margin-top: 0.5em; } .note { font-size: 0.9em; color: #444; }
"""


def heading(text):
    return f"<h2>{html.escape(text)}</h2>"


def report_html(levels, method, settings, method_help, notes=(), show=str, language="en"):
    """The report page: settings, the summary tables, one figure per level, the CDF overlay, the methods.

    settings: (label, value) pairs shown at the top; method_help: method name -> explanation;
    notes: paragraphs of plain text shown at the end (all three as the reader reads them);
    language: the page's language, a BCP 47 tag such as 'sk-SK'.
    """
    x_max = x_limit(levels)
    esc = html.escape
    title = esc(show(tr_noop("Dihedral angle histograms")))
    parts = [
        "<!DOCTYPE html>",
        f'<html lang="{esc(language)}">',
        "<head>",
        '<meta charset="utf-8">',
        f"<title>{title}</title>",
        f"<style>{STYLE}</style>",
        "</head>",
        "<body>",
        f"<h1>{title}</h1>",
        '<table class="settings">',
    ]
    parts += [f'<tr><th class="text">{esc(k)}</th><td class="text">{esc(v)}</td></tr>' for k, v in settings]
    parts += [
        "</table>",
        heading(show(tr_noop("Edges per level"))),
        table_html(levels, shown_columns(EDGE_COLUMNS, show), "edges", show),
        heading(show(tr_noop("Angle statistics and suggested thresholds"))),
        table_html(
            levels, shown_columns(STATISTIC_COLUMNS, show) + suggestion_columns(levels, show), "statistics", show
        ),
        heading(show(tr_noop("Histograms"))),
    ]
    for number, level in enumerate(levels, start=1):
        svg = svg_markup(level_figure(number, level, method, x_max, show), f"level-{number}-")
        parts.append(
            f'<figure class="level" id="level-{number}">{svg}<figcaption>'
            f"{esc(level_caption(number, level, show))}</figcaption></figure>"
        )
    if len(levels) > 1:
        svg = svg_markup(overlay_figure(levels, x_max, show), "overlay-")
        caption = show(tr_noop("The cumulative distributions of all levels, with the threshold dashed black."))
        parts.append(f'<figure class="overlay" id="cdf-overlay">{svg}<figcaption>{esc(caption)}</figcaption></figure>')

    parts += [heading(show(tr_noop("Threshold suggestions"))), "<dl>"]
    for name, suggestion in SUGGESTION_METHODS.items():
        label = show(default_mark(Message(suggestion.label), name == method))
        parts.append(f"<dt>{esc(label)}</dt><dd>{esc(method_help[name])}</dd>")
    parts.append("</dl>")
    parts += [f'<p class="note">{esc(note)}</p>' for note in notes]
    parts += ["</body>", "</html>", ""]
    return "\n".join(parts)


def write_html(path, levels, method, settings, method_help, notes=(), show=str, language="en"):
    text = report_html(levels, method, settings, method_help, notes, show, language)
    with atomic_output(path) as handle:
        handle.write(text.encode("utf-8"))
