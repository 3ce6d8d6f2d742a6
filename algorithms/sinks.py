"""Writing features through QGIS: fields, the output CRS, coordinate transforms and batched, cancelable writes."""

import numpy as np
from qgis.core import (
    QgsCoordinateReferenceSystem,
    QgsCoordinateTransform,
    QgsFeature,
    QgsFeatureSink,
    QgsField,
    QgsFields,
    QgsGeometry,
    QgsLineString,
    QgsProcessingException,
)

from ..core.errors import check_canceled
from .i18n import tr, tr_format

BATCH = 20000  # features a sink gets at once, between two cancel checks


def make_fields(specs):
    """QgsFields from (name, QMetaType.Type) pairs."""
    fields = QgsFields()
    for name, kind in specs:
        fields.append(QgsField(name, kind))
    return fields


def projected_project_crs(context):
    """The project's CRS where it can hold terrain coordinates; invalid where it is unset or geographic
    (an empty project has EPSG:4326: metres labelled as degrees would be wrong)."""
    crs = context.project().crs() if context.project() else QgsCoordinateReferenceSystem()
    return crs if crs.isValid() and not crs.isGeographic() else QgsCoordinateReferenceSystem()


def output_crs(context, mesh_crs, feedback):
    """Results go in the project CRS; where it is geographic or unset, in the mesh's, never in degrees and
    never in none (a GeoPackage labels that as its undefined geographic SRS): the inputs' checks
    (inputs.data_or_project_crs) have stopped such a run already."""
    project = context.project().crs() if context.project() else QgsCoordinateReferenceSystem()
    target = projected_project_crs(context)
    if target.isValid():
        return target
    if not mesh_crs.isValid() or mesh_crs.isGeographic():
        raise QgsProcessingException(tr("Neither the data nor the project has a projected CRS: give the data's."))
    feedback.pushInfo(
        tr_format(
            "The results are in the mesh's CRS, {}: the project's is {}.",
            mesh_crs.authid() or mesh_crs.description(),
            tr_format("geographic ({}), in degrees", project.authid()) if project.isValid() else tr("not set"),
        )
    )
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
            tr_format(
                "The mesh cannot be transformed from {} to {}: some coordinates fall outside the target CRS.",
                source_crs.authid(),
                target_crs.authid(),
            )
        )
    return coords.copy()


def _add(sink, features):
    if not sink.addFeatures(features, QgsFeatureSink.Flag.FastInsert):
        raise QgsProcessingException(tr_format("Could not write features: {}", sink.lastError()))


def write_features(sink, fields, wkbs, attributes, feedback, progress_range=(0.0, 100.0)):
    """Add features in batches, checking for cancel before each one (core's Canceled)."""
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
            check_canceled(feedback.isCanceled)
            _add(sink, batch)
            batch = []
            feedback.setProgress(lo + (hi - lo) * (i + 1) / total)
    check_canceled(feedback.isCanceled)
    if batch:
        _add(sink, batch)
    feedback.setProgress(hi)


def table_features(fields, rows):
    """Features without geometry, one per row of values."""
    features = []
    for values in rows:
        feature = QgsFeature(fields)
        feature.setAttributes(values)
        features.append(feature)
    return features
