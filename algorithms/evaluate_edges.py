"""tinedges:evaluateedges — detected lines against reference breaklines: completeness, correctness, quality."""

import math

import numpy as np
from qgis.core import (
    Qgis,
    QgsAbstractGeometry,
    QgsCoordinateTransform,
    QgsCsException,
    QgsProcessingException,
    QgsProcessingOutputNumber,
    QgsProcessingParameterDistance,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterField,
    QgsWkbTypes,
)
from qgis.PyQt.QtCore import QMetaType

from ..core.errors import check_canceled
from ..core.evaluate import match_lines
from ..core.segments import Segments
from .base import TinEdgesAlgorithm
from .i18n import tr, tr_format

TABLE_FIELDS = (
    ("level", QMetaType.Type.QString),
    ("detected_length", QMetaType.Type.Double),
    ("reference_length", QMetaType.Type.Double),
    ("completeness", QMetaType.Type.Double),
    ("correctness", QMetaType.Type.Double),
    ("quality", QMetaType.Type.Double),
    ("rms_offset", QMetaType.Type.Double),
)
ALL_LINES = "all"


class EvaluateEdgesAlgorithm(TinEdgesAlgorithm):
    NAME = "evaluateedges"
    GROUP = "edges"
    DETECTED, REFERENCE, BUFFER, LEVEL_FIELD, TABLE = "DETECTED", "REFERENCE", "BUFFER", "LEVEL_FIELD", "TABLE"
    NUMBERS = ("COMPLETENESS", "CORRECTNESS", "QUALITY", "RMS_OFFSET")

    def display_name(self):
        return self.tr("Evaluate edges against reference lines")

    def short_help(self):
        return self.tr(
            "Measures detected edges against reference breaklines (surveyed, or drawn from an orthophoto), "
            "as Heipke et al. (1997) measure road extraction. Both are compared in plan within a buffer: "
            "<b>completeness</b> is the share of the reference length with a detected line within the buffer, "
            "<b>correctness</b> the share of the detected length with the reference within the buffer, "
            "<b>quality</b> the matched detected length over the detected length plus the unmatched "
            "reference length, and the <b>RMS offset</b> the root mean square distance of the matched "
            "detected length to the reference.<br><br>"
            "With a level field (the edge hierarchy's 'level'), every level is measured on its own, one row "
            "each in the table; the output numbers are those of the lowest level. A buffer of one point "
            "spacing is the usual choice."
        )

    def initAlgorithm(self, config=None):
        line = [Qgis.ProcessingSourceType.VectorLine]
        self.add(
            QgsProcessingParameterFeatureSource(self.DETECTED, self.tr("Detected edges"), line),
            self.tr(
                "A line layer of detected edges, such as the output of 'Detect edges' or of "
                "'Edge hierarchy across decimation levels'."
            ),
        )
        self.add(
            QgsProcessingParameterFeatureSource(self.REFERENCE, self.tr("Reference lines"), line),
            self.tr("The true breaklines, any line layer; it is reprojected to the detected edges' CRS."),
        )
        self.add(
            QgsProcessingParameterDistance(self.BUFFER, self.tr("Buffer"), 1.0, self.DETECTED, False, 1e-9),
            self.tr(
                "How far (in plan, in the detected layer's units) a detected line may lie from the "
                "reference and still count as found: one point spacing of the survey is usual."
            ),
        )
        self.add(
            QgsProcessingParameterField(
                self.LEVEL_FIELD, self.tr("Level field"), "level", self.DETECTED, optional=True
            ),
            self.tr(
                "A field that groups the detected edges (the decimation level): each value is measured on "
                "its own. Empty, or absent from the layer: all edges together."
            ),
        )
        self.add(
            QgsProcessingParameterFeatureSink(
                self.TABLE, self.tr("Evaluation table"), Qgis.ProcessingSourceType.Vector
            ),
            self.tr(
                "One row per level (or one for all edges): detected and reference length, completeness, "
                "correctness, quality and RMS offset."
            ),
        )
        for name, label in zip(
            self.NUMBERS, (self.tr("Completeness"), self.tr("Correctness"), self.tr("Quality"), self.tr("RMS offset"))
        ):
            self.addOutput(QgsProcessingOutputNumber(name, label))

    def process(self, parameters, context, feedback, outputs):
        detected = self.parameterAsSource(parameters, self.DETECTED, context)
        reference = self.parameterAsSource(parameters, self.REFERENCE, context)
        if detected is None or reference is None:
            raise QgsProcessingException(self.tr("Both the detected edges and the reference lines are needed."))
        buffer = self.parameterAsDouble(parameters, self.BUFFER, context)
        field = self.parameterAsString(parameters, self.LEVEL_FIELD, context)
        if field and detected.fields().indexOf(field) < 0:
            feedback.pushInfo(
                tr_format("The detected edges have no field '{}': all of them are measured together", field)
            )
            field = ""
        to_detected = QgsCoordinateTransform(reference.sourceCrs(), detected.sourceCrs(), context.transformContext())
        truth, _ = self._segments(reference, "", to_detected, buffer, feedback, (0.0, 20.0))
        lines, groups = self._segments(detected, field, None, buffer, feedback, (20.0, 80.0))
        if not len(truth):
            raise QgsProcessingException(self.tr("The reference layer holds no line."))
        if not len(lines):  # nothing detected: nothing found, measured as such
            feedback.pushWarning(self.tr("The detected edges hold no line: completeness and quality are 0."))
        levels = sorted(set(groups), key=_level_order) or [ALL_LINES]
        rows, first = [], None
        for number, value in enumerate(levels, 1):
            match = match_lines(lines.subset(np.flatnonzero(groups == value)), truth, buffer)
            first = first or match
            rows.append(
                [
                    str(value),
                    match.detected_length,
                    match.reference_length,
                    _number(match.completeness),
                    _number(match.correctness),
                    _number(match.quality),
                    _number(match.rms_offset),
                ]
            )
            feedback.pushInfo(
                tr_format(
                    "{}: completeness {:.3f}, correctness {:.3f}, quality {:.3f}, RMS offset {:.3f}",
                    value,
                    match.completeness,
                    match.correctness,
                    match.quality,
                    match.rms_offset,
                )
            )
            feedback.setProgress(80.0 + 20.0 * number / len(levels))
        results = {self.TABLE: outputs.table(self.TABLE, TABLE_FIELDS, rows)}
        if first is not None:
            results.update(zip(self.NUMBERS, (first.completeness, first.correctness, first.quality, first.rms_offset)))
        return results

    def _segments(self, source, field, transform, buffer, feedback, band):
        """Segments (convexity 0) of every line part, curves followed within a hundredth of the buffer, and the
        group value of each (ALL_LINES without a field)."""
        starts, ends, groups = [], [], []
        total = max(source.featureCount(), 1)
        for count, feature in enumerate(source.getFeatures()):
            check_canceled(feedback.isCanceled)
            geometry = feature.geometry()
            if QgsWkbTypes.isCurvedType(geometry.wkbType()):  # an arc's vertices are its control points
                tolerance = QgsAbstractGeometry.SegmentationToleranceType.MaximumDifference
                geometry.convertToStraightSegment(buffer / 100.0, tolerance)
            if transform is not None and transform.isValid() and not transform.isShortCircuited():
                try:
                    geometry.transform(transform)
                except QgsCsException as exc:
                    raise QgsProcessingException(self._crs_error(source, transform)) from exc
            value = feature[field] if field else ALL_LINES
            for part in geometry.constParts():
                xy = np.array([(point.x(), point.y()) for point in part.vertices()], float).reshape(-1, 2)
                if len(xy) > 1:
                    starts.append(xy[:-1])
                    ends.append(xy[1:])
                    groups += [value] * (len(xy) - 1)
            feedback.setProgress(band[0] + (band[1] - band[0]) * count / total)
        empty = np.zeros((0, 2))
        start = np.concatenate(starts) if starts else empty
        end = np.concatenate(ends) if ends else empty
        if not (np.isfinite(start).all() and np.isfinite(end).all()):
            raise QgsProcessingException(self._crs_error(source, transform))
        return Segments(start, end, np.zeros(len(start), dtype=np.int64)), np.array(groups, dtype=object)

    def _crs_error(self, source, transform):
        """A layer whose coordinates are not numbers once in the detected edges' CRS (or before)."""
        if transform is None:
            return tr_format(
                "The layer {} has coordinates that are not numbers (NaN or infinite).", source.sourceName()
            )
        return tr_format(
            "The reference lines cannot be brought from their CRS ({}) to the detected edges' ({}): give the "
            "reference layer its true CRS (Layer Properties > Source).",
            transform.sourceCrs().authid() or transform.sourceCrs().description() or tr("none"),
            transform.destinationCrs().authid() or transform.destinationCrs().description() or tr("none"),
        )


def _level_order(value):
    """Levels in numeric order where they are numbers."""
    try:
        return (0, float(value), "")
    except (TypeError, ValueError):
        return (1, 0.0, str(value))


def _number(value):
    return None if value is None or math.isnan(value) else float(value)
