"""tinedges:triangulateground — a 2.5D Delaunay TIN of LiDAR ground points, vector points or a DEM."""

import math
import os

import numpy as np
from qgis.core import (
    Qgis,
    QgsCoordinateReferenceSystem,
    QgsFeatureRequest,
    QgsPointCloudLayer,
    QgsProcessing,
    QgsProcessingException,
    QgsProcessingMultiStepFeedback,
    QgsProcessingParameterBand,
    QgsProcessingParameterEnum,
    QgsProcessingParameterExtent,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterField,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterRasterLayer,
    QgsProviderRegistry,
    QgsRasterRange,
    QgsRectangle,
    QgsWkbTypes,
)

from ..core.errors import check_canceled
from ..core.mesh_io import write_ply
from ..core.pointcloud import (
    ASPRS_CLASSES,
    GROUND,
    LAS_EXTENSIONS,
    inside_extent,
    las_file_crs,
    read_class_points,
)
from ..core.triangulate import DUPLICATE_RULES, SPLIT_MIN_POINTS, grid_points, triangulate
from .base import TinEdgesAlgorithm, helper_interpreter, run_core
from .cleaning import add_cleaning_inputs, cleaning_options
from .i18n import localise, tr_format
from .inputs import CRS, crs_from_text, data_or_project_crs, is_file_path, is_las_path, require_crs
from .parameters import PointCloudInput, add_points_crs_input
from .sinks import projected_project_crs
from .styles import MeshLayerStyle, tin_layer_name

RASTER_STRIP_CELLS = 4_000_000  # cells read per block from a DEM
FEATURE_CHECK_EVERY = 10_000


def _valid_cells(raw, no_data_ranges, no_data_value):
    """(heights float64, valid mask) of a block of a band: finite, outside the no-data ranges and value."""
    values = raw.astype(np.float64)
    valid = np.isfinite(values) & ~_in_ranges(values, no_data_ranges)
    if no_data_value is not None:
        valid &= raw != raw.dtype.type(no_data_value)  # compared in the band's own type, as it was stored
    return values, valid


def rotated_geotransform(layer):
    """(path, GDAL geotransform) of a raster layer whose grid is rotated, else None."""
    if layer.providerType() != "gdal":
        return None
    from osgeo import gdal

    path = QgsProviderRegistry.instance().decodeUri("gdal", layer.source()).get("path") or layer.source()
    dataset = gdal.Open(path)
    transform = dataset.GetGeoTransform() if dataset is not None else None
    return (path, transform) if transform and (transform[2] or transform[4]) else None


def _in_ranges(values, ranges):
    """True where a value lies in one of the layer's user no-data ranges (QgsRasterRange)."""
    bounds = QgsRasterRange.BoundsType
    inside = np.zeros(values.shape, dtype=bool)
    for limits in ranges:
        lo, hi, kind = limits.min(), limits.max(), limits.bounds()
        with_min = kind in (bounds.IncludeMinAndMax, bounds.IncludeMin)
        with_max = kind in (bounds.IncludeMinAndMax, bounds.IncludeMax)
        above = True if math.isnan(lo) else (values >= lo if with_min else values > lo)
        below = True if math.isnan(hi) else (values <= hi if with_max else values < hi)
        inside |= above & below
    return inside


class TriangulateGroundAlgorithm(TinEdgesAlgorithm):
    NAME = "triangulateground"
    GROUP = "tin"
    INPUT, POINTS, Z_FIELD, DEM, BAND = "INPUT", "POINTS", "Z_FIELD", "DEM", "BAND"
    CLASSES, EXTENT, DUPLICATES, MAX_EDGE, OUTPUT = "CLASSES", "EXTENT", "DUPLICATES", "MAX_EDGE_LENGTH", "OUTPUT"
    PEEL_HULL = "PEEL_HULL"
    POINTS_READ, POINTS_KEPT, DUPLICATES_MERGED, LONG_FACES_REMOVED, HULL_FACES_REMOVED, VERTICES, FACES = (
        "POINTS_READ",
        "POINTS_KEPT",
        "DUPLICATES_MERGED",
        "LONG_FACES_REMOVED",
        "HULL_FACES_REMOVED",
        "VERTICES",
        "FACES",
    )

    def display_name(self):
        return self.tr("Triangulate ground points (2.5D Delaunay TIN)")

    def short_help(self):
        return self.tr(
            "Builds a 2.5D Delaunay triangulation (TIN) of terrain points, the first step of 'Edge detection "
            "using triangular network decimation': from a LiDAR point cloud (LAS, LAZ or COPC) only the points "
            "of the chosen classes are used, by default ASPRS class 2 (ground). A vector point layer (Z from the "
            "geometry or a field) or a DEM raster band (one vertex per cell centre, no-data cells skipped) can "
            "be triangulated instead; give exactly one of the three inputs.<br><br>"
            "Points with the same X and Y are merged into one vertex (keeping the lowest, the highest or the "
            "first). The slivers and long triangles that a Delaunay triangulation spans along the data's "
            "outer edge are peeled off by a rule taken from the data's own point spacing; an optional maximum "
            "edge length also removes long triangles across data gaps. Coordinates stay in double "
            "precision.<br><br>"
            "The result is a binary PLY mesh, loaded as a mesh layer with the input's CRS (also written in the "
            "PLY header; for data without one, the CRS given, else the projected project CRS, else the run "
            "stops), ready for the decimation and edge detection algorithms. The triangulation uses "
            "startinpy. From 250,000 points on it runs on two cores: a second Python process (the one the "
            "decimation uses) triangulates the western part while QGIS triangulates the rest, and the halves "
            "are merged along the seam and checked; should that fail, one process does it all and the log "
            "says why."
        )

    def initAlgorithm(self, config=None):
        self.add(
            PointCloudInput(self.INPUT, self.tr("Input, one of three: point cloud (LAS, LAZ or COPC)"), optional=True),
            self.tr(
                "A point cloud layer backed by a LAS, LAZ or COPC file, or the path of a LAS/LAZ file. It is read "
                "in chunks, so files of tens of millions of points fit in memory."
            ),
        )
        self.add(
            QgsProcessingParameterFeatureSource(
                self.POINTS,
                self.tr("Input, one of three: vector points"),
                [Qgis.ProcessingSourceType.VectorPoint],
                optional=True,
            ),
            self.tr("A point layer; each point (or part of a multipoint) becomes a vertex."),
        )
        self.add(
            QgsProcessingParameterField(
                self.Z_FIELD,
                self.tr("Height field of the vector points"),
                parentLayerParameterName=self.POINTS,
                type=Qgis.ProcessingFieldParameterDataType.Numeric,
                optional=True,
            ),
            self.tr(
                "The field holding each point's height. Empty: the Z of the geometry. "
                "Points with no height are skipped."
            ),
        )
        self.add(
            QgsProcessingParameterRasterLayer(self.DEM, self.tr("Input, one of three: DEM raster"), optional=True),
            self.tr("A terrain raster such as a national DTM; every cell centre with a value becomes a vertex."),
        )
        self.add(
            QgsProcessingParameterBand(self.BAND, self.tr("DEM band"), 1, self.DEM, optional=True),
            self.tr("The band holding the heights."),
        )
        self._add_point_options()
        self._add_outputs()

    def _add_point_options(self):
        """Which points become vertices, and which triangles stay."""
        self.add(
            QgsProcessingParameterEnum(
                self.CLASSES,
                self.tr("Point classes to keep"),
                [f"{code} — {self.tr(name)}" for code, name in sorted(ASPRS_CLASSES.items())],
                allowMultiple=True,
                defaultValue=[GROUND],
            ),
            self.tr(
                "ASPRS classification codes of the point cloud points to triangulate; 2 is ground. "
                "Not used for vector or raster inputs."
            ),
        )
        self.add(
            QgsProcessingParameterExtent(self.EXTENT, self.tr("Clip to extent"), optional=True),
            self.tr("Only points inside this rectangle are used (the paper cut 1 × 1 km study areas)."),
        )
        self.add(
            QgsProcessingParameterEnum(
                self.DUPLICATES,
                self.tr("Points with the same X and Y"),
                [self.tr("Keep the lowest"), self.tr("Keep the highest"), self.tr("Keep the first")],
                defaultValue=0,
            ),
            self.tr(
                "A TIN has one height per position: of the points sharing X and Y, keep the lowest, the highest or "
                "the first in input order. The log reports how many were merged."
            ),
        )
        add_cleaning_inputs(self, triangulates=True)
        add_points_crs_input(self, CRS)

    def _add_outputs(self):
        """The outputs: layers, files and the numbers a model can pass on."""
        self.add(
            QgsProcessingParameterFileDestination(self.OUTPUT, self.tr("TIN mesh"), self.tr("PLY mesh (*.ply)")),
            self.tr("The TIN as a binary PLY file with double-precision vertices and the CRS in its header."),
        )
        self.add_number_outputs(
            (
                (self.POINTS_READ, self.tr("Points read")),
                (self.POINTS_KEPT, self.tr("Points kept (classes and extent)")),
                (self.DUPLICATES_MERGED, self.tr("Duplicate XY points merged")),
                (self.LONG_FACES_REMOVED, self.tr("Faces removed by the maximum edge length")),
                (self.HULL_FACES_REMOVED, self.tr("Slivers and long triangles peeled from the hull")),
                (self.VERTICES, self.tr("Vertices")),
                (self.FACES, self.tr("Faces")),
            )
        )

    def checkParameterValues(self, parameters, context):
        """Exactly one of the three inputs."""
        given = [name for name in (self.INPUT, self.POINTS, self.DEM) if parameters.get(name) not in (None, "")]
        if len(given) != 1:
            return False, self.tr("Give exactly one input: a point cloud, a vector point layer or a DEM raster.")
        return super().checkParameterValues(parameters, context)

    def prepareAlgorithm(self, parameters, context, feedback):
        # Runs on the thread that owns the layers; each run has its own instance.
        self._crs = QgsCoordinateReferenceSystem()
        self._input_path = ""  # the file read, which no output may replace
        if parameters.get(self.INPUT) not in (None, ""):
            self._read = self._read_cloud
            self._cloud_path = self.parameterAsString(parameters, self.INPUT, context)
            self._input_path = self._cloud_path
            if is_las_path(self._cloud_path) or is_file_path(self._cloud_path):  # core reads it, QGIS loads nothing
                return True
            flags = QgsProcessing.LayerOptionsFlag.SkipIndexGeneration
            layer = self.parameterAsPointCloudLayer(parameters, self.INPUT, context, flags)
            if isinstance(layer, QgsPointCloudLayer) and layer.isValid():
                decoded = QgsProviderRegistry.instance().decodeUri(layer.providerType(), layer.source())
                self._cloud_path = decoded.get("path") or layer.source()
                self._crs = layer.crs()
                self._input_path = self._cloud_path
        elif parameters.get(self.DEM) not in (None, ""):
            self._read = self._read_raster
            layer = self.parameterAsRasterLayer(parameters, self.DEM, context)
            self._raster = None
            if layer is not None and layer.isValid():
                # a clone of the provider can be read from the algorithm's thread
                provider = layer.dataProvider().clone()
                self._raster = (provider, layer.extent(), layer.width(), layer.height(), layer.name())
                self._input_path = layer.source().split("|")[0]
                self._rotated = rotated_geotransform(layer)
                self._crs = layer.crs()
        else:
            self._read = self._read_vector
        return True

    def input_paths(self):
        return [self._input_path]

    def process(self, parameters, context, feedback, outputs):
        output = self.parameterAsFileOutput(parameters, self.OUTPUT, context)
        duplicates = DUPLICATE_RULES[self.parameterAsEnum(parameters, self.DUPLICATES, context)]
        cleaning = cleaning_options(self, parameters, context)
        override = self.parameterAsCrs(parameters, CRS, context)
        if override.isValid():
            self._crs = override
        steps = QgsProcessingMultiStepFeedback(3, feedback)

        xyz, points_read, crs = self._read(parameters, context, steps)
        feedback.pushInfo(tr_format("{:,} points read, {:,} kept", points_read, len(xyz)))
        crs = require_crs(self, data_or_project_crs(self, crs, projected_project_crs(context), feedback), CRS)

        steps.setCurrentStep(1)
        # many points are triangulated on two cores, half of them in a second process
        interpreter = helper_interpreter(self, feedback) if len(xyz) >= SPLIT_MIN_POINTS else None
        tin = run_core(
            steps,
            triangulate,
            xyz,
            duplicates,
            cleaning.max_edge_length,
            interpreter=interpreter,
            peel_hull_faces=cleaning.peel_hull,
            overwrite_points=True,  # xyz is read for this run alone: its rows become the TIN's vertices
        )
        for line in tin.lines():
            feedback.pushInfo(localise(line))

        steps.setCurrentStep(2)
        write_ply(outputs.file(output), tin.vertices, tin.faces, crs.toWkt(Qgis.CrsWktVariant.Preferred))
        MeshLayerStyle.load(context, output, tin_layer_name(self._input_path), crs, output_name=self.OUTPUT)
        steps.setProgress(100)
        return {
            self.OUTPUT: output,
            self.POINTS_READ: points_read,
            self.POINTS_KEPT: len(xyz),
            self.DUPLICATES_MERGED: tin.merged_duplicates,
            self.LONG_FACES_REMOVED: tin.long_faces_removed,
            self.HULL_FACES_REMOVED: tin.hull_faces_removed,
            self.VERTICES: len(tin.vertices),
            self.FACES: len(tin.faces),
        }

    def _extent(self, parameters, context, crs):
        """The clip extent in the input's CRS as (xmin, ymin, xmax, ymax), or None."""
        if parameters.get(self.EXTENT) in (None, ""):
            return None
        box = self.parameterAsExtent(parameters, self.EXTENT, context, crs)
        if box.isNull():
            return None
        return box.xMinimum(), box.yMinimum(), box.xMaximum(), box.yMaximum()

    def _read_cloud(self, parameters, context, feedback):
        path = self._cloud_path
        if not os.path.isfile(path) or not path.lower().endswith(LAS_EXTENSIONS):
            raise QgsProcessingException(
                tr_format("The point cloud must be a LAS, LAZ or COPC file; {} is not one.", path)
            )
        crs = self._crs
        if not crs.isValid():
            crs = crs_from_text(las_file_crs(path))
        classes = self.parameterAsEnums(parameters, self.CLASSES, context) or [GROUND]
        extent = self._extent(parameters, context, crs)
        feedback.pushInfo(tr_format("Reading {}", path))
        cloud = run_core(feedback, read_class_points, path, classes, extent)
        for line in cloud.lines():
            feedback.pushWarning(localise(line))
        return cloud.xyz, cloud.points_read, crs

    def _read_vector(self, parameters, context, feedback):
        source = self.parameterAsSource(parameters, self.POINTS, context)
        if source is None:
            raise QgsProcessingException(self.invalidSourceError(parameters, self.POINTS))
        z_field = self.parameterAsString(parameters, self.Z_FIELD, context)
        if not z_field and not QgsWkbTypes.hasZ(source.wkbType()):
            raise QgsProcessingException(
                self.tr("The point layer has no Z values: choose the field that holds the heights.")
            )
        crs = self._crs if self._crs.isValid() else source.sourceCrs()
        extent = self._extent(parameters, context, crs)
        request = QgsFeatureRequest()
        if z_field:
            request.setSubsetOfAttributes([z_field], source.fields())
        else:
            request.setNoAttributes()
        if extent is not None:
            request.setFilterRect(QgsRectangle(*extent))
        x, y, z = [], [], []
        total = max(source.featureCount(), 1)
        for i, feature in enumerate(source.getFeatures(request)):
            if i % FEATURE_CHECK_EVERY == 0:
                check_canceled(feedback.isCanceled)
                feedback.setProgress(100.0 * i / total)
            height = None
            if z_field:
                value = feature[z_field]
                height = float(value) if isinstance(value, (int, float)) else math.nan
            for vertex in feature.geometry().vertices():
                x.append(vertex.x())
                y.append(vertex.y())
                z.append(vertex.z() if height is None else height)
        xyz = np.column_stack([np.asarray(x, float), np.asarray(y, float), np.asarray(z, float)])
        inside = np.isfinite(xyz[:, 2])
        if extent is not None:
            inside &= inside_extent(xyz, extent)
        if not inside.any():
            raise QgsProcessingException(
                tr_format(
                    "No point with a height was found in the vector layer{}.",
                    self.tr(" inside the extent") if extent is not None else "",
                )
            )
        return xyz[inside], len(xyz), crs

    def _read_raster(self, parameters, context, feedback):
        if self._raster is None:
            raise QgsProcessingException(self.invalidRasterError(parameters, self.DEM))
        provider, full, width, height, name = self._raster
        band = self.parameterAsInt(parameters, self.BAND, context) or 1
        if not 1 <= band <= provider.bandCount():
            raise QgsProcessingException(tr_format("The DEM has no band {}.", band))
        extent = self._extent(parameters, context, self._crs)
        if self._rotated is not None:
            return self._read_rotated(band, extent, feedback)
        xres, yres = full.width() / width, full.height() / height
        cols, rows = np.arange(width), np.arange(height)
        x_centres = full.xMinimum() + (cols + 0.5) * xres
        y_centres = full.yMaximum() - (rows + 0.5) * yres
        if extent is not None:
            xmin, ymin, xmax, ymax = extent
            cols = cols[(x_centres >= xmin) & (x_centres <= xmax)]
            rows = rows[(y_centres >= ymin) & (y_centres <= ymax)]
            if len(cols) == 0 or len(rows) == 0:
                raise QgsProcessingException(tr_format("The extent misses the cells of the DEM {}.", name))
        c0, c1 = int(cols[0]), int(cols[-1]) + 1
        strip = max(1, RASTER_STRIP_CELLS // (c1 - c0))
        no_data_ranges = provider.userNoDataValues(band)
        parts = []
        for r0 in range(int(rows[0]), int(rows[-1]) + 1, strip):
            r1 = min(r0 + strip, int(rows[-1]) + 1)
            box = QgsRectangle(
                full.xMinimum() + c0 * xres,
                full.yMaximum() - r1 * yres,
                full.xMinimum() + c1 * xres,
                full.yMaximum() - r0 * yres,
            )
            block = provider.block(band, box, c1 - c0, r1 - r0)
            try:
                raw = block.as_numpy(use_masking=False)
            except ValueError as exc:
                message = tr_format("Band {} of {} does not hold numbers.", band, name)
                raise QgsProcessingException(message) from exc
            values, valid = _valid_cells(raw, no_data_ranges, block.noDataValue() if block.hasNoDataValue() else None)
            transform = (full.xMinimum(), xres, 0.0, full.yMaximum(), 0.0, -yres)
            parts.append(grid_points(values, valid, transform, r0, c0))
            check_canceled(feedback.isCanceled)
            feedback.setProgress(100.0 * (r1 - rows[0]) / len(rows))
        return self._raster_points(parts, len(rows) * (c1 - c0), band, extent)

    def _raster_points(self, parts, cells, band, extent):
        xyz = np.concatenate(parts)
        if len(xyz) == 0:
            raise QgsProcessingException(
                tr_format(
                    "All {:,} cells of band {} of {} are no-data{}: there is nothing to triangulate.",
                    cells,
                    band,
                    self._raster[4],
                    self.tr(" inside the extent") if extent is not None else "",
                )
            )
        return xyz, cells, self._crs

    def _read_rotated(self, band, extent, feedback):
        """The cells of a rotated DEM from GDAL, each at its own centre.

        QGIS shows a rotated raster resampled onto its bounding box, whose corners
        outside the raster hold 0 where there is no no-data value: they must not
        become vertices.
        """
        from osgeo import gdal

        path, transform = self._rotated
        dataset = gdal.Open(path)  # held while its band is read: the band does not keep it alive
        raster = dataset.GetRasterBand(band)
        width, height = raster.XSize, raster.YSize
        no_data_ranges = self._raster[0].userNoDataValues(band)
        strip = max(1, RASTER_STRIP_CELLS // width)
        parts, cells = [], 0
        for r0 in range(0, height, strip):
            raw = raster.ReadAsArray(0, r0, width, min(strip, height - r0))
            values, valid = _valid_cells(raw, no_data_ranges, raster.GetNoDataValue())
            points = grid_points(values, valid, transform, r0)
            parts.append(points if extent is None else points[inside_extent(points, extent)])
            cells += raw.size
            check_canceled(feedback.isCanceled)
            feedback.setProgress(100.0 * (r0 + len(raw)) / height)
        return self._raster_points(parts, cells, band, extent)
