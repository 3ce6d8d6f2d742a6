"""Writing results through QGIS: CRS, transforms, batched sinks, styles, clean-up."""
import os

import numpy as np
from qgis.core import (
    QgsCoordinateTransform,
    QgsFeature,
    QgsFeatureSink,
    QgsGeometry,
    QgsGradientColorRamp,
    QgsGraduatedSymbolRenderer,
    QgsLineString,
    QgsProcessingException,
    QgsProcessingLayerPostProcessorInterface,
    QgsProcessingUtils,
    QgsRendererRange,
    QgsStyle,
    QgsSymbol,
    QgsWkbTypes,
)
from qgis.PyQt.QtGui import QColor

BATCH = 20000


def output_crs(context, mesh_crs):
    """Results go in the project CRS; without a project CRS, in the mesh's."""
    project = context.project()
    if project is not None and project.crs().isValid():
        return project.crs()
    return mesh_crs


def transform_xyz(xyz, source_crs, target_crs, context):
    """Transform (n, 3) coordinates in one C++ call; Z is passed through."""
    if len(xyz) == 0 or not source_crs.isValid() or not target_crs.isValid() or source_crs == target_crs:
        return xyz
    transform = QgsCoordinateTransform(source_crs, target_crs, context.transformContext())
    line = QgsLineString(xyz[:, 0].tolist(), xyz[:, 1].tolist(), xyz[:, 2].tolist())
    line.transform(transform)
    wkb = bytes(line.asWkb())
    coords = np.frombuffer(wkb, dtype="<f8", offset=9).reshape(-1, 3)
    if not np.isfinite(coords).all():
        raise QgsProcessingException(
            f"The mesh cannot be transformed from {source_crs.authid()} to {target_crs.authid()}: "
            "some coordinates fall outside the target CRS."
        )
    return coords.copy()


def write_features(sink, fields, wkbs, attributes, feedback, progress_range=(0.0, 100.0)):
    """Add features in batches; returns False when canceled."""
    lo, hi = progress_range
    total = max(len(wkbs), 1)
    batch = []
    for i, (wkb, values) in enumerate(zip(wkbs, attributes)):
        feature = QgsFeature(fields)
        geometry = QgsGeometry()
        geometry.fromWkb(wkb)
        feature.setGeometry(geometry)
        feature.setAttributes(values)
        batch.append(feature)
        if len(batch) == BATCH:
            if feedback.isCanceled():
                return False
            if not sink.addFeatures(batch, QgsFeatureSink.Flag.FastInsert):
                raise QgsProcessingException(f"Could not write features: {sink.lastError()}")
            batch = []
            feedback.setProgress(lo + (hi - lo) * (i + 1) / total)
    if batch and not sink.addFeatures(batch, QgsFeatureSink.Flag.FastInsert):
        raise QgsProcessingException(f"Could not write features: {sink.lastError()}")
    feedback.setProgress(hi)
    return not feedback.isCanceled()


def discard_output(destination, context):
    """Remove a half-written file output (after a cancel); memory layers need nothing."""
    layer = QgsProcessingUtils.mapLayerFromString(destination, context, False)
    if layer is not None:
        return
    path = destination.split("|")[0]
    if os.path.isfile(path):
        os.remove(path)


_POST_PROCESSORS = []  # Processing keeps only a raw pointer, so Python holds them


class GraduatedStyle(QgsProcessingLayerPostProcessorInterface):
    """Colours a loaded layer by a numeric field, light to dark."""

    def __init__(self, field, breaks, width=0.6):
        super().__init__()
        self.field, self.breaks, self.width = field, breaks, width

    def postProcessLayer(self, layer, context, feedback):  # noqa: N802 (QGIS API name)
        if not layer or not layer.isValid():
            return
        ramp = QgsStyle.defaultStyle().colorRamp("Reds") or QgsGradientColorRamp(
            QColor("#fcbba1"), QColor("#67000d")
        )
        ranges = []
        count = len(self.breaks) - 1
        for k, (lo, hi) in enumerate(zip(self.breaks[:-1], self.breaks[1:])):
            symbol = QgsSymbol.defaultSymbol(layer.geometryType())
            symbol.setColor(ramp.color(0.25 + 0.75 * k / max(count - 1, 1)))
            if layer.geometryType() == QgsWkbTypes.GeometryType.LineGeometry:
                symbol.setWidth(self.width)
            ranges.append(QgsRendererRange(lo, hi, symbol, f"{lo:g}–{hi:g}°"))
        layer.setRenderer(QgsGraduatedSymbolRenderer(self.field, ranges))
        layer.triggerRepaint()

    @staticmethod
    def attach(context, destination, field, breaks):
        if not context.willLoadLayerOnCompletion(destination):
            return
        style = GraduatedStyle(field, breaks)
        _POST_PROCESSORS.append(style)
        context.layerToLoadOnCompletionDetails(destination).setPostProcessor(style)


def angle_breaks(threshold, largest):
    """Class breaks from the threshold up to the largest angle, at tidy steps."""
    top = max(float(largest), threshold + 1.0)
    edges = np.unique(np.r_[threshold, [a for a in (30, 45, 60, 90, 120) if threshold < a < top], np.ceil(top)])
    return [float(b) for b in edges]

