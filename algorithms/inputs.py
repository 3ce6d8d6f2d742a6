"""What the algorithms' inputs hold: paths and lists of paths, the mesh file and CRS behind a mesh parameter,
and the refusals QGIS's own checks let through (NaN numbers, unknown CRSs, lying mesh headers, degrees)."""

import math
import os
from dataclasses import dataclass, replace

from qgis.core import (
    Qgis,
    QgsCoordinateReferenceSystem,
    QgsMeshLayer,
    QgsProcessingException,
    QgsProcessingUtils,
    QgsProperty,
    QgsProviderRegistry,
    QgsWkbTypes,
)

from ..core.errors import MeshError
from ..core.i18n import tr_noop
from ..core.levels import parse_levels
from ..core.mesh_header import check_mesh_header
from ..core.mesh_io import MESH_EXTENSIONS, read_ply_crs
from ..core.pointcloud import LAS_EXTENSIONS
from .i18n import error_text, tr, tr_format
from .sinks import projected_project_crs


@dataclass(frozen=True)
class MeshInput:
    path: str
    crs: QgsCoordinateReferenceSystem  # invalid until known
    fallback_crs: QgsCoordinateReferenceSystem  # the project's if projected, for files without one


def is_mesh_path(value):
    return isinstance(value, str) and value.lower().endswith(MESH_EXTENSIONS)


def is_las_path(value):
    return isinstance(value, str) and value.lower().endswith(LAS_EXTENSIONS)


def lying_mesh_header(entries):
    """The message for the first mesh file among entries whose header cannot fit the file, else None.

    Before any reader sizes its arrays from the header (core/mesh_header.py).
    """
    try:
        for entry in entries:
            if is_mesh_path(entry):
                check_mesh_header(entry)
    except MeshError as exc:
        return error_text(exc)
    return None


def is_file_path(value):
    """A file's path, not a layer's id or name: core reads it and says what is wrong with it, and no layer
    is loaded for it (QGIS would hand any file to MDAL, OGR and GDAL in turn)."""
    return isinstance(value, str) and os.path.isfile(value)


def split_paths(text):
    """The paths of a ';'-separated list, where a path may itself hold ';'.

    From each part on, the fewest parts that join into an existing file or folder
    are one path; a part that starts none stays a path of its own.
    """
    parts = text.split(";")
    paths, start = [], 0
    while start < len(parts):
        end = next(
            (end for end in range(start + 1, len(parts) + 1) if os.path.exists(";".join(parts[start:end]).strip())),
            start + 1,
        )
        paths.append(";".join(parts[start:end]).strip())
        start = end
    return [path for path in paths if path]


def mesh_entries(value):
    """The entries of a multiple-layer value, which may also be one layer or a string of ';'-joined paths."""
    if value is None:
        return []
    entries = []
    for entry in value if isinstance(value, (list, tuple)) else [value]:
        entries += split_paths(entry) if isinstance(entry, str) else [entry]
    return [entry for entry in entries if entry is not None and entry != ""]


NUMBER_TYPES = ("number", "distance", "duration", "scale")


def number_or_crs_refusal(algorithm, parameters, context):
    """A message for a number that is NaN or infinite, or a CRS that QGIS does not know; else None.

    QGIS lets both through: NaN passes every range check, and an unknown CRS becomes "no CRS".
    """
    for definition in algorithm.parameterDefinitions():
        name, value = definition.name(), parameters.get(definition.name())
        if value is None or isinstance(value, (QgsProperty, QgsCoordinateReferenceSystem)) or value == "":
            continue
        if definition.type() in NUMBER_TYPES and not math.isfinite(
            algorithm.parameterAsDouble(parameters, name, context)
        ):
            return tr_format("{} must be a finite number, not {}.", definition.description(), value)
        if definition.type() == "crs" and not algorithm.parameterAsCrs(parameters, name, context).isValid():
            return tr_format(
                "{}: '{}' is not a coordinate reference system QGIS knows. Give one such as EPSG:5514, "
                "or leave it empty.",
                definition.description(),
                value,
            )
    return None


def missing_point_cloud_refusal(algorithm, parameters, context):
    """A point cloud value that is neither a file nor a layer of the project, said with its path (the readers
    would call it "not a LAS file"); else None."""
    for definition in algorithm.parameterDefinitions():
        value = parameters.get(definition.name())
        if definition.type() != "pointcloud" or not isinstance(value, str) or not value.strip():
            continue
        if os.path.isdir(value):
            return tr_format("{} is a folder, not a point cloud file.", value)
        if not os.path.exists(value) and QgsProcessingUtils.mapLayerFromString(value, context, False) is None:
            return tr_format("Point cloud file not found: {}", value)
    return None


_GEOMETRIES = {  # the vector layer types a source parameter may take alone, as geometry types
    int(Qgis.ProcessingSourceType.VectorPoint): Qgis.GeometryType.Point,
    int(Qgis.ProcessingSourceType.VectorLine): Qgis.GeometryType.Line,
    int(Qgis.ProcessingSourceType.VectorPolygon): Qgis.GeometryType.Polygon,
}
_TAKES = {
    Qgis.GeometryType.Point: tr_noop("'{}' takes a point layer, but {} is {}."),
    Qgis.GeometryType.Line: tr_noop("'{}' takes a line layer, but {} is {}."),
    Qgis.GeometryType.Polygon: tr_noop("'{}' takes a polygon layer, but {} is {}."),
}
_HOLDS = {
    Qgis.GeometryType.Point: tr_noop("a point layer"),
    Qgis.GeometryType.Line: tr_noop("a line layer"),
    Qgis.GeometryType.Polygon: tr_noop("a polygon layer"),
}
_NO_GEOMETRY = tr_noop("a table without geometries")


def geometry_type_refusal(algorithm, parameters, context):
    """A vector input of another geometry type than its parameter takes (QGIS checks it only for layers, not
    for paths), named; else None. One that does not load is left to QGIS's own message."""
    for definition in algorithm.parameterDefinitions():
        value = parameters.get(definition.name())
        if definition.type() != "source" or value in (None, ""):
            continue
        wanted = {_GEOMETRIES.get(data_type) for data_type in definition.dataTypes()}
        if len(wanted) != 1 or None in wanted:
            continue
        source = algorithm.parameterAsSource(parameters, definition.name(), context)
        actual = None if source is None else QgsWkbTypes.geometryType(source.wkbType())
        if actual is not None and actual not in wanted:
            shown = value if isinstance(value, str) else source.sourceName()
            holds = _HOLDS.get(actual, _NO_GEOMETRY)
            return tr_format(_TAKES[wanted.pop()], definition.description(), shown, tr(holds))
    return None


def point_cloud_refusal(algorithm, name, path):
    return tr_format(
        "{} is a point cloud (LAS/LAZ), but '{}' takes a TIN mesh: a mesh layer or a PLY, OBJ, STL or OFF file. "
        "Triangulate the point cloud first with 'Triangulate ground points' (tinedges:triangulateground), or give "
        "it to 'Edge hierarchy across decimation levels' (tinedges:edgehierarchy), which triangulates it itself.",
        os.path.basename(path),
        algorithm.parameterDefinition(name).description(),
    )


def crs_from_text(text):
    """A CRS from the WKT or authority id ("EPSG:2154") stored in a file; invalid when there is none."""
    if not text:
        return QgsCoordinateReferenceSystem()
    crs = QgsCoordinateReferenceSystem.fromWkt(text)
    return crs if crs.isValid() else QgsCoordinateReferenceSystem(text)


def resolve_mesh_input(algorithm, parameters, name, context, crs_override=None):
    """The mesh file behind a mesh-layer parameter, and its CRS; call it in prepareAlgorithm.

    The CRS is the override if valid, else the layer's, else the project's;
    check_mesh_input() later validates the file and reads a CRS stored in it.
    """
    value = parameters.get(name)
    if not (is_mesh_path(value) or is_file_path(value)):  # loading a layer would make QGIS parse the whole file
        value = algorithm.parameterAsMeshLayer(parameters, name, context)
        if value is None or not value.isValid():
            value = algorithm.parameterAsString(parameters, name, context)
    return mesh_input_from(value, context, crs_override)


def mesh_input_from(layer_or_path, context, crs_override=None):
    """The MeshInput of one value: a valid mesh layer (its file and CRS), else a file path as given."""
    crs = QgsCoordinateReferenceSystem()
    if isinstance(layer_or_path, QgsMeshLayer) and layer_or_path.isValid():
        layer = layer_or_path
        path = QgsProviderRegistry.instance().decodeUri(layer.providerType(), layer.source()).get("path")
        path = path or layer.source()
        crs = layer.crs()
    else:
        path = layer_or_path if isinstance(layer_or_path, str) else ""
    if crs_override is not None and crs_override.isValid():
        crs = crs_override
    return MeshInput(path, crs, projected_project_crs(context))


def check_mesh_input(algorithm, mesh, feedback=None):
    """Validate the file in processAlgorithm (where exceptions reach the user intact). Its CRS is the given
    one, else the one stored in a PLY, else the projected project CRS (said in feedback's log), else none:
    require_crs stops such a run once the file has been read."""
    path = mesh.path
    if not path:
        raise QgsProcessingException(algorithm.tr("No input mesh was given."))
    if os.path.isdir(path):
        raise QgsProcessingException(tr_format("{} is a folder, not a mesh file.", path))
    if not os.path.isfile(path):
        raise QgsProcessingException(tr_format("Mesh file not found: {}", path))
    if not path.lower().endswith(MESH_EXTENSIONS):
        raise QgsProcessingException(
            tr_format("Unsupported mesh format: {}. Use PLY, OBJ, STL or OFF.", os.path.basename(path))
        )
    crs = mesh.crs
    if not crs.isValid():
        try:
            crs = crs_from_text(read_ply_crs(path))
        except OSError as exc:
            raise QgsProcessingException(tr_format("Cannot read {}: {}", path, exc)) from exc
    return replace(mesh, crs=data_or_project_crs(algorithm, crs, mesh.fallback_crs, feedback))


MESH_CRS, CRS = "MESH_CRS", "CRS"  # the CRS parameters: of a mesh input (base.prepareAlgorithm reads it), of points


def data_or_project_crs(algorithm, crs, project_crs, feedback):
    """The CRS the run works in: the data's (given or stored), else the project's where it is projected, said
    in the log; else none (require_crs). Never degrees."""
    refuse_geographic(algorithm, crs)
    if crs.isValid() or not project_crs.isValid():
        return crs
    if feedback is not None:
        feedback.pushInfo(tr_format("The data has no CRS: the project's, {}, is used.", project_crs.authid()))
    return project_crs


def require_crs(algorithm, crs, parameter):
    """Stop a run whose data has no CRS (and whose project has no projected one), in one sentence that says
    how to give it: its outputs would hold metres in no CRS, which a GeoPackage labels as degrees."""
    if not crs.isValid():
        raise QgsProcessingException(no_crs_refusal(algorithm, parameter))
    return crs


def no_crs_refusal(algorithm, parameter):
    definition = algorithm.parameterDefinition(parameter)
    if definition is None:
        return tr("The data has no CRS and the project's is not projected: set a projected CRS for the project.")
    return tr_format(
        "The data has no CRS and the project's is not projected: give the data's CRS in '{}' (for example "
        "EPSG:2154), or set a projected CRS for the project.",
        definition.description(),
    )


def refuse_geographic(algorithm, crs):
    """Data in degrees (a geographic CRS) is refused: with heights in metres, triangle normals and
    lengths would mean nothing."""
    if crs.isValid() and crs.isGeographic():
        raise QgsProcessingException(
            tr_format(
                "The data is in a geographic CRS ({}), in degrees: with heights in metres, the angles between "
                "triangles would be meaningless. Reproject it to a projected CRS (for example the national grid "
                "or UTM, in metres) first.",
                crs.authid() or crs.description(),
            )
        )


def levels_of(algorithm, parameters, context):
    """The LEVELS parameter parsed (core.levels); raises MeshError for a bad sequence."""
    return parse_levels(algorithm.parameterAsString(parameters, "LEVELS", context))
