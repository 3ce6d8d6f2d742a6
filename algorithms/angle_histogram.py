"""tinedges:anglehistogram — histograms and CDFs of the dihedral angles per level, and threshold suggestions."""

import os

from qgis.core import (
    Qgis,
    QgsMapLayer,
    QgsMeshLayer,
    QgsProcessingException,
    QgsProcessingMultiStepFeedback,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFileDestination,
    QgsProcessingUtils,
    QgsProperty,
)
from qgis.PyQt.QtCore import QMetaType

from ..core.dihedral import dihedral_angles
from ..core.errors import MeshError
from ..core.histogram import (
    SUGGESTION_METHODS,
    analyse_angles,
    check_bin_width,
    check_suggestion_parameters,
    check_threshold,
)
from ..core.hysteresis import low_threshold
from ..core.mesh_io import MESH_EXTENSIONS
from ..core.report import IMAGE_FORMATS, write_html, write_image
from .base import TinEdgesAlgorithm, run_core, tr_noop
from .cleaning import add_cleaning_inputs, cleaning_options, read_tin
from .i18n import error_text, format_number, language, localise, tr_format
from .inputs import MESH_CRS, check_mesh_input, mesh_entries, mesh_input_from
from .parameters import MeshListInput, add_mesh_crs_input, number_parameter
from .suggestions import SUGGESTION_CHOICES, add_method_input, chosen_method, method_help, method_label

BIN_FIELDS = (
    ("level", QMetaType.Type.Int),
    ("bin_start", QMetaType.Type.Double),
    ("bin_end", QMetaType.Type.Double),
    ("count", QMetaType.Type.LongLong),
    ("relative_frequency", QMetaType.Type.Double),
    ("cumulative", QMetaType.Type.Double),
)
SUMMARY_FIELDS = (
    ("level", QMetaType.Type.Int),
    ("mesh", QMetaType.Type.QString),
    ("faces", QMetaType.Type.LongLong),
    ("interior_edges", QMetaType.Type.LongLong),
    ("threshold", QMetaType.Type.Double),
    ("edges_above", QMetaType.Type.LongLong),
    ("percent_above", QMetaType.Type.Double),
    ("mean", QMetaType.Type.Double),
    ("median", QMetaType.Type.Double),
    ("p90", QMetaType.Type.Double),
    ("p95", QMetaType.Type.Double),
    ("p99", QMetaType.Type.Double),
) + tuple((method.field, QMetaType.Type.Double) for method in SUGGESTION_METHODS.values())


def _mesh_layer_or_path(value, context):
    """One entry as a mesh layer (a layer, its id or name) or as a mesh file path.

    A path with a mesh file's extension is kept as a path, so that core reads
    OBJ, STL and OFF, which QGIS cannot open as layers, and no file is loaded twice.
    """
    if isinstance(value, QgsProperty):
        value = value.valueAsString(context.expressionContext())
    if isinstance(value, QgsMapLayer):
        return value
    value = str(value)
    if value.lower().endswith(MESH_EXTENSIONS):
        return value
    layer = QgsProcessingUtils.mapLayerFromString(value, context, True, QgsProcessingUtils.LayerHint.Mesh)
    return layer if isinstance(layer, QgsMeshLayer) else value


class AngleHistogramAlgorithm(TinEdgesAlgorithm):
    NAME = "anglehistogram"
    GROUP = "edges"
    MESH_INPUTS = ("INPUT",)  # a list here, every entry read and checked by core
    NO_INPUT = tr_noop("No input meshes were given: add one or more mesh layers or PLY, OBJ, STL or OFF files.")
    INPUT, BIN_WIDTH, THRESHOLD, METHOD, MAD_K, TOP_PERCENT = (
        "INPUT",
        "BIN_WIDTH",
        "THRESHOLD",
        "METHOD",
        "MAD_K",
        "TOP_PERCENT",
    )
    OUTPUT_HTML, OUTPUT_IMAGE, BINS, SUMMARY = "OUTPUT_HTML", "OUTPUT_IMAGE", "BINS", "SUMMARY"

    def display_name(self):
        return self.tr("Angle histograms and threshold suggestion")

    def row_limit_note(self):
        return self.tr(
            "Counts are exact over all interior edges, at any mesh size. The paper's level-1 totals (1,048,575 "
            "edges in every dataset) are the row limit of a spreadsheet (2²⁰ − 1 rows), not the real count: a TIN "
            "of 1,000,000 faces has about 1,500,000 interior edges (three edges a face, nearly all shared by two "
            "faces), so its totals and percentages differ from the paper's Tab. 5."
        )

    def short_help(self):
        methods = "".join(f"<li>{text}</li>" for text in method_help().values())
        return tr_format(
            "Histograms of the dihedral angles of one or more TINs — for example the levels of a decimation — to "
            "choose the threshold of <i>Detect edges</i>, as the paper's Fig. 7–9 and Tab. 5 do. For each level the "
            "HTML report shows the relative frequency of the angles (bars), their cumulative distribution (line, "
            "second axis), the threshold as a black dashed line and every suggested threshold; a last plot overlays "
            "the CDFs of all levels. Tables give the bins and, per level, the faces, interior edges, edges above "
            "the threshold, mean, median, 90th/95th/99th percentiles and the suggestions.<br><br>"
            "The meshes are read, cleaned, peeled and measured exactly as <i>Detect edges</i> does, so the counts "
            "and the percentage above a threshold equal its output for the same mesh. Bins are closed on the right, "
            "[0, w], (w, 2w], …, so the CDF at a bin end is the share of edges at or below that angle.<br><br>"
            "{}<br><br>"
            "Threshold suggestions, side by side because on real terrain they disagree:<ul>{}</ul>"
            "The default suggestion is the top 5 %: against synthetic surveys with known breaklines it has the "
            "best F1 of the suggestions over the decimation levels, and on the quarry sample it proposes the "
            "paper's 35°. Rosin's threshold is the noise floor: below it lie the near-coplanar edges of smooth "
            "ground and noise, above it breaklines and rough ground alike, so it bounds the threshold from below. "
            "Otsu assumes two classes, the MAD rule Gaussian noise and a k. With the suggestion comes a low "
            "threshold for hysteresis, half of it, which <i>Detect edges</i> uses by default. The output "
            "<i>Suggested threshold</i> (first level, chosen method) can feed <i>Detect edges</i> in a model.",
            self.row_limit_note(),
            methods,
        )

    def initAlgorithm(self, config=None):
        self.add(
            MeshListInput(self.INPUT, self.tr("Input TIN meshes (levels)")),
            self.tr(
                "One or more TINs, as mesh layers or PLY, OBJ, STL or OFF files, in level order, finest first: for "
                "example the input TIN and the decimation algorithm's levels (its Level files output). "
                "Each becomes one level of the report."
            ),
        )
        self.add(
            number_parameter(self.BIN_WIDTH, self.tr("Bin width (degrees)"), 1.0, 0.001, 90.0),
            self.tr("Width of the histogram bins; the paper's figures use 1°."),
        )
        self.add(
            number_parameter(
                self.THRESHOLD, self.tr("Threshold angle to mark and count (degrees)"), None, 0.0, 180.0, optional=True
            ),
            self.tr(
                "Drawn as a black dashed line and counted on every level (edges above it, and their percentage). "
                "Empty: the first level's suggested threshold (by the method below) is used for all levels."
            ),
        )
        add_method_input(
            self,
            self.METHOD,
            self.tr("Suggestion to output"),
            self.tr(
                "Which suggestion becomes the output Suggested threshold (and the threshold, when none is given). "
                "All of them are computed, tabulated and drawn."
            ),
        )
        self.add(
            number_parameter(self.MAD_K, self.tr("k of median + k·1.4826·MAD"), 3.0, 0.01),
            self.tr("How many robust standard deviations above the median angle (default 3)."),
            advanced=True,
        )
        self.add(
            number_parameter(self.TOP_PERCENT, self.tr("p of the top p % rule"), 5.0, 0.001, 99.999),
            self.tr("The share of the steepest edges that the top-p rule keeps, in percent (default 5)."),
            advanced=True,
        )
        add_cleaning_inputs(self)
        add_mesh_crs_input(
            self,
            MESH_CRS,
            self.tr(
                "The CRS of the meshes' coordinates. Empty: each mesh layer's CRS, else the CRS stored in a PLY "
                "written by this plugin, else the project CRS."
            ),
        )
        self._add_outputs()

    def _add_outputs(self):
        """The outputs: layers, files and the numbers a model can pass on."""
        self.add(
            QgsProcessingParameterFileDestination(
                self.OUTPUT_HTML,
                self.tr("Report"),
                self.tr("HTML files (*.html)"),
            ),
            self.tr("A stand-alone HTML page: the summary tables and the figures, embedded as SVG."),
        )
        self.add(
            QgsProcessingParameterFileDestination(
                self.OUTPUT_IMAGE,
                self.tr("Figure as PNG or SVG"),
                self.tr("PNG image (*.png);;SVG image (*.svg)"),
                optional=True,
                createByDefault=False,
            ),
            self.tr("All levels' panels and the CDF overlay in one image, by the file's extension."),
        )
        self.add(
            QgsProcessingParameterFeatureSink(
                self.BINS,
                self.tr("Histogram bins"),
                Qgis.ProcessingSourceType.Vector,
                optional=True,
            ),
            self.tr(
                "A table without geometry: level, bin_start, bin_end, count, relative_frequency and cumulative (the "
                "share of the level's edges at or below bin_end)."
            ),
        )
        self.add(
            QgsProcessingParameterFeatureSink(
                self.SUMMARY,
                self.tr("Summary per level"),
                Qgis.ProcessingSourceType.Vector,
                optional=True,
            ),
            self.tr(
                "A table without geometry, one row a level: mesh, faces, interior edges, threshold, edges above it and "
                "their percentage, mean, median, p90, p95, p99 and each suggested threshold (as the paper's Tab. 5)."
            ),
        )
        self.add_number_outputs(
            (
                ("SUGGESTED_THRESHOLD", self.tr("Suggested threshold (first level, chosen method)")),
                ("SUGGESTED_LOW_THRESHOLD", self.tr("Suggested low threshold for hysteresis (half the suggested)")),
                ("THRESHOLD_USED", self.tr("Threshold marked and counted")),
                ("PERCENT_ABOVE", self.tr("Edges above the threshold, first level (%)")),
                ("LEVELS", self.tr("Levels")),
            )
            + tuple(
                (method.output, tr_format("Suggested threshold, first level: {}", method_label(name)))
                for name, method in SUGGESTION_METHODS.items()
            )
        )

    def input_given(self, parameters):
        return bool(mesh_entries(parameters.get(self.INPUT)))

    def check_settings(self, parameters, context):
        self._settings(parameters, context)

    def _settings(self, parameters, context):
        """(bin width, threshold or None, method, k, p), checked; raises MeshError."""
        bin_width = self.parameterAsDouble(parameters, self.BIN_WIDTH, context)
        check_bin_width(bin_width)
        threshold = parameters.get(self.THRESHOLD)
        if threshold is not None and not (isinstance(threshold, str) and not threshold.strip()):
            threshold = self.parameterAsDouble(parameters, self.THRESHOLD, context)
            check_threshold(threshold)
        else:
            threshold = None
        mad_k = self.parameterAsDouble(parameters, self.MAD_K, context)
        top_percent = self.parameterAsDouble(parameters, self.TOP_PERCENT, context)
        check_suggestion_parameters(mad_k, top_percent)
        method = chosen_method(self, parameters, self.METHOD, context)
        return bin_width, threshold, method, mad_k, top_percent

    def prepareAlgorithm(self, parameters, context, feedback):
        # Layers are looked up on the thread that owns them; each run has its own instance.
        override = self.parameterAsCrs(parameters, MESH_CRS, context)
        self._meshes = [
            mesh_input_from(_mesh_layer_or_path(value, context), context, override)
            for value in mesh_entries(parameters.get(self.INPUT))
        ]
        return True

    def input_paths(self):
        return [mesh.path for mesh in self._meshes]

    def process(self, parameters, context, feedback, outputs):
        if not self._meshes:
            raise QgsProcessingException(self.tr("No input meshes were given."))
        bin_width, threshold, method, mad_k, top_percent = self._settings(parameters, context)
        html_path = self.parameterAsFileOutput(parameters, self.OUTPUT_HTML, context)
        image_path = self.parameterAsFileOutput(parameters, self.OUTPUT_IMAGE, context)
        if image_path and os.path.splitext(image_path)[1].lower() not in IMAGE_FORMATS:
            raise QgsProcessingException(
                tr_format(
                    "The figure can be written as PNG or SVG: use a .png or .svg file, not {}",
                    os.path.basename(image_path),
                )
            )
        meshes = [check_mesh_input(self, mesh, feedback) for mesh in self._meshes]
        self._cleaning = cleaning_options(self, parameters, context)
        steps = QgsProcessingMultiStepFeedback(2 * len(meshes) + 1, feedback)
        levels = []
        for number, mesh in enumerate(meshes, start=1):
            # without a threshold, the first level's suggestion is counted on every level, as the paper used one
            level_threshold = levels[0].threshold if threshold is None and levels else threshold
            levels.append(self._analyse(number, mesh, steps, (bin_width, level_threshold, mad_k, top_percent, method)))
            self._log_level(number, levels[-1], feedback)
        if threshold is None:
            feedback.pushInfo(
                tr_format(
                    "No threshold given: the first level's {} suggestion, {:.4g}°, is marked and "
                    "counted on every level.",
                    method_label(method),
                    levels[0].threshold,
                )
            )

        steps.setCurrentStep(2 * len(meshes))
        results = self._write_tables(outputs, parameters, levels)
        settings = self._report_settings(levels, bin_width, threshold, method, mad_k, top_percent)
        try:
            notes = [self.row_limit_note()]
            write_html(outputs.file(html_path), levels, method, settings, method_help(), notes, localise, language())
            if image_path:
                write_image(outputs.file(image_path), levels, method, localise)
        except (OSError, MeshError) as exc:
            raise QgsProcessingException(tr_format("Cannot write the report: {}", error_text(exc))) from exc
        results[self.OUTPUT_HTML] = html_path
        if image_path:
            results[self.OUTPUT_IMAGE] = image_path
        first = levels[0]
        feedback.pushInfo(
            tr_format(
                "Suggested for detection: threshold {:.4g}°, low threshold for hysteresis {:.4g}° (the first "
                "level's {} suggestion and half of it).",
                first.suggestions[method],
                low_threshold(first.suggestions[method]),
                method_label(method),
            )
        )
        results.update(
            SUGGESTED_THRESHOLD=first.suggestions[method],
            SUGGESTED_LOW_THRESHOLD=low_threshold(first.suggestions[method]),
            THRESHOLD_USED=first.threshold,
            PERCENT_ABOVE=first.percent_above,
            LEVELS=len(levels),
            **{SUGGESTION_METHODS[name].output: value for name, value in first.suggestions.items()},
        )
        return results

    def _report_settings(self, levels, bin_width, threshold, method, mad_k, top_percent):
        """The (label, value) rows at the top of the report."""
        version = self.provider().versionInfo() if self.provider() else ""
        return [
            (self.tr("Levels"), ", ".join(level.name for level in levels)),
            (self.tr("Bin width"), format_number(bin_width, "g") + "°"),
            (
                self.tr("Threshold"),
                format_number(levels[0].threshold, ".4g")
                + "°"
                + (
                    ""
                    if threshold is not None
                    else tr_format(" (the first level's {} suggestion)", method_label(method))
                ),
            ),
            (self.tr("Suggestion parameters"), tr_format("k = {:g}, p = {:g} %", mad_k, top_percent)),
            (self.tr("Made by"), f"tinedges:anglehistogram, TIN Edge Detection {version}".strip()),
        ]

    def _analyse(self, number, mesh, steps, settings):
        """The angle analysis of one level; settings: (bin width, threshold or None, k, p, method)."""
        steps.setCurrentStep(2 * number - 2)
        tin = read_tin(steps, mesh.path, self._cleaning)
        faces = tin.faces
        steps.setCurrentStep(2 * number - 1)
        table = run_core(steps, dihedral_angles, tin.vertices, faces)
        del tin
        bin_width, threshold, mad_k, top_percent, method = settings
        try:
            return analyse_angles(
                os.path.basename(mesh.path),
                len(faces),
                table.angle_deg,
                bin_width,
                threshold,
                mad_k,
                top_percent,
                method,
            )
        except MeshError as exc:
            raise QgsProcessingException(
                tr_format("Level {} ({}): {}", number, os.path.basename(mesh.path), error_text(exc))
            ) from exc

    def _write_tables(self, outputs, parameters, levels):
        """The bins and summary tables that were asked for: {name: destination}."""
        tables = ((self.BINS, BIN_FIELDS, self._bin_rows), (self.SUMMARY, SUMMARY_FIELDS, self._summary_rows))
        return {
            name: outputs.table(name, fields, rows(levels))
            for name, fields, rows in tables
            if parameters.get(name) is not None
        }

    def _log_level(self, number, level, feedback):
        suggestions = ", ".join(
            f"{level.suggestion_label(name, localise)} {format_number(value, '.2f')}°"
            for name, value in level.suggestions.items()
        )
        feedback.pushInfo(
            tr_format(
                "Level {}: {:,} faces, {:,} interior edges, {:,} above {:.4g}° ({:.2f} %); "
                "median {:.2f}°, p95 {:.2f}°; "
                "suggestions: {}",
                number,
                level.faces,
                level.interior_edges,
                level.edges_above,
                level.threshold,
                level.percent_above,
                level.statistics.median,
                level.statistics.p95,
                suggestions,
            )
        )

    @staticmethod
    def _bin_rows(levels):
        rows = []
        for number, level in enumerate(levels, start=1):
            hist = level.histogram
            rows += [
                [number, start, end, count, relative, cumulative]
                for start, end, count, relative, cumulative in zip(
                    hist.starts.tolist(),
                    hist.ends.tolist(),
                    hist.counts.tolist(),
                    hist.relative.tolist(),
                    hist.cumulative.tolist(),
                )
            ]
        return rows

    @staticmethod
    def _summary_rows(levels):
        return [
            [
                number,
                level.name,
                level.faces,
                level.interior_edges,
                level.threshold,
                level.edges_above,
                level.percent_above,
                level.statistics.mean,
                level.statistics.median,
                level.statistics.p90,
                level.statistics.p95,
                level.statistics.p99,
            ]
            + [level.suggestions[name] for name in SUGGESTION_CHOICES]
            for number, level in enumerate(levels, start=1)
        ]
