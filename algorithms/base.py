"""What every TIN Edge Detection algorithm shares: tr(), groups, help, checks, core calls."""
import math
import os
from dataclasses import dataclass

from qgis.core import (
    Qgis,
    QgsCoordinateReferenceSystem,
    QgsMeshLayer,
    QgsProcessingAlgorithm,
    QgsProcessingException,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterCrs,
    QgsProcessingParameterEnum,
    QgsProperty,
    QgsProviderRegistry,
    QgsSettings,
)
from qgis.PyQt.QtCore import QCoreApplication
from qgis.PyQt.QtGui import QIcon

from ..core.child import WorkerError
from ..core.interpreter import INTERPRETER_SETTING, find_interpreter
from ..core.errors import Canceled, MeshError
from ..core.hull import PEEL_ALPHA, PEEL_FLAT_ANGLE
from ..core.i18n import tr_noop
from ..core.mesh_io import MESH_EXTENSIONS, read_ply_crs
from ..core.pointcloud import LAS_EXTENSIONS

PLUGIN_DIR = os.path.dirname(os.path.dirname(__file__))

TRANSLATION_CONTEXT = "TinEdgeDetection"  # one context, so scripts/translations.py can collect every string


def tr(text):
    return QCoreApplication.translate(TRANSLATION_CONTEXT, text)


GROUPS = {
    "tin": tr_noop("TIN creation and decimation"),
    "edges": tr_noop("Edge detection"),
}


class TinEdgesAlgorithm(QgsProcessingAlgorithm):
    """Base class: subclasses set NAME, GROUP, display_name() and short_help()."""

    NAME = ""
    GROUP = "edges"
    MESH_INPUTS = ()  # names of the mesh parameters (algorithms/parameters.py)

    def tr(self, text):
        return tr(text)

    def createInstance(self):  # noqa: N802 (QGIS API name)
        return type(self)()

    def name(self):
        return self.NAME

    def displayName(self):  # noqa: N802
        return self.display_name()

    def group(self):
        return tr(GROUPS[self.GROUP])

    def groupId(self):  # noqa: N802
        return self.GROUP

    def shortHelpString(self):  # noqa: N802
        return self.short_help()

    def icon(self):
        return QIcon(os.path.join(PLUGIN_DIR, "icons", "tin_edges.svg"))

    def checkParameterValues(self, parameters, context):  # noqa: N802
        """Clear messages first; the mesh and point cloud parameters let the files core reads through."""
        message = self.refusal(parameters, context)
        if message:
            return False, message
        return super().checkParameterValues(parameters, context)

    def refusal(self, parameters, context):
        """Why the parameters cannot run, in words; None when they can (as far as can be told before reading)."""
        if not self.input_given(parameters):
            return self.tr("No input mesh was given.")
        for name in self.MESH_INPUTS:
            clouds = [entry for entry in mesh_entries(parameters.get(name)) if is_las_path(entry)]
            if clouds:
                return point_cloud_refusal(self, name, clouds[0])
        return number_or_crs_refusal(self, parameters, context)

    def input_given(self, parameters):
        return all(parameters.get(name) not in (None, "") for name in self.MESH_INPUTS)

    def display_name(self):
        raise NotImplementedError

    def short_help(self):
        raise NotImplementedError


@dataclass(frozen=True)
class MeshInput:
    path: str
    crs: QgsCoordinateReferenceSystem  # invalid until known
    fallback_crs: QgsCoordinateReferenceSystem  # the project's if projected, for files without one


def add_parameter(algorithm, parameter, help_text, advanced=False):
    """Add a parameter with its help text (every parameter has one), under Advanced if asked."""
    parameter.setHelp(help_text)
    if advanced:
        parameter.setFlags(parameter.flags() | Qgis.ProcessingParameterFlag.Advanced)
    algorithm.addParameter(parameter)


def add_edge_type_input(algorithm, name):
    """The all / convex / concave choice, in core.dihedral.EDGE_KINDS order."""
    options = [tr("All"), tr("Convex only (crests, rims)"), tr("Concave only (valleys, toes)")]
    add_parameter(algorithm, QgsProcessingParameterEnum(name, tr("Edges to keep"), options, defaultValue=0),
                  tr("Convex edges bend down (a terrace rim), concave edges bend up (the foot of a wall)."))


def add_mesh_crs_input(algorithm, name, help_text):
    add_parameter(algorithm, QgsProcessingParameterCrs(name, tr("Mesh CRS (override)"), optional=True),
                  help_text, advanced=True)


def add_peel_hull_input(algorithm, name):
    """On by default: the rule of core/hull.py, which the triangulation and the detection share."""
    add_parameter(algorithm, QgsProcessingParameterBoolean(name, tr("Peel slivers off the data's edge"), True), tr(
        "A Delaunay TIN covers the convex hull of its points, so along the data's edge it spans slivers and "
        "long triangles whose steep, arbitrary angles show as false breaklines. On: a triangle on the edge is "
        "removed when the circle through its corners (in plan) has a radius over {:g} times the median edge "
        "length, and so on inwards while the triangles behind it are as bad (an alpha shape from the data's "
        "own point spacing). Gaps inside the data stay spanned; the log says how many were removed. In a "
        "mesh made elsewhere, which may be decimated, only flat ones go (an angle over {:g}°)."
    ).format(PEEL_ALPHA, PEEL_FLAT_ANGLE), advanced=True)


def is_mesh_path(value):
    return isinstance(value, str) and value.lower().endswith(MESH_EXTENSIONS)


def is_las_path(value):
    return isinstance(value, str) and value.lower().endswith(LAS_EXTENSIONS)


def is_file_path(value):
    """A file's path, not a layer's id or name: core reads it and says what is wrong with it, and no layer
    is loaded for it (QGIS would hand any file to MDAL, OGR and GDAL in turn)."""
    return isinstance(value, str) and os.path.isfile(value)


def split_paths(text):
    """The paths of a ';'-separated list, where a path may itself hold ';'.

    From each part on, the fewest parts that join into an existing file are one
    path; a part that starts no existing file stays a path of its own.
    """
    parts = text.split(";")
    paths, start = [], 0
    while start < len(parts):
        end = next((end for end in range(start + 1, len(parts) + 1)
                    if os.path.isfile(";".join(parts[start:end]).strip())), start + 1)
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
        if definition.type() in NUMBER_TYPES and not math.isfinite(algorithm.parameterAsDouble(parameters, name,
                                                                                                 context)):
            return tr("{} must be a finite number, not {}.").format(definition.description(), value)
        if definition.type() == "crs" and not algorithm.parameterAsCrs(parameters, name, context).isValid():
            return tr("{}: '{}' is not a coordinate reference system QGIS knows. Give one such as EPSG:5514, "
                      "or leave it empty.").format(definition.description(), value)
    return None


def point_cloud_refusal(algorithm, name, path):
    return tr(
        "{} is a point cloud (LAS/LAZ), but '{}' takes a TIN mesh: a mesh layer or a PLY, OBJ, STL or OFF file. "
        "Triangulate the point cloud first with 'Triangulate ground points' (tinedges:triangulateground), or give "
        "it to 'Edge hierarchy across decimation levels' (tinedges:edgehierarchy), which triangulates it itself."
    ).format(os.path.basename(path), algorithm.parameterDefinition(name).description())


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


def check_mesh_input(algorithm, mesh):
    """Validate the file in processAlgorithm (where exceptions reach the user intact)."""
    path = mesh.path
    if not path:
        raise QgsProcessingException(algorithm.tr("No input mesh was given."))
    if os.path.isdir(path):
        raise QgsProcessingException(algorithm.tr("{} is a folder, not a mesh file.").format(path))
    if not os.path.isfile(path):
        raise QgsProcessingException(algorithm.tr("Mesh file not found: {}").format(path))
    if not path.lower().endswith(MESH_EXTENSIONS):
        raise QgsProcessingException(
            algorithm.tr("Unsupported mesh format: {}. Use PLY, OBJ, STL or OFF.").format(os.path.basename(path))
        )
    if mesh.crs.isValid():
        refuse_geographic(algorithm, mesh.crs)
        return mesh
    try:
        crs = crs_from_text(read_ply_crs(path))
    except OSError as exc:
        raise QgsProcessingException(algorithm.tr("Cannot read {}: {}").format(path, exc)) from exc
    refuse_geographic(algorithm, crs)
    return MeshInput(path, crs if crs.isValid() else mesh.fallback_crs, mesh.fallback_crs)


def projected_project_crs(context):
    """The project's CRS where it can hold terrain coordinates; invalid where it is unset or geographic
    (an empty project has EPSG:4326: metres labelled as degrees would be wrong)."""
    crs = context.project().crs() if context.project() else QgsCoordinateReferenceSystem()
    return crs if crs.isValid() and not crs.isGeographic() else QgsCoordinateReferenceSystem()


def refuse_geographic(algorithm, crs):
    """Data in degrees (a geographic CRS) is refused: with heights in metres, triangle normals and
    lengths would mean nothing."""
    if crs.isValid() and crs.isGeographic():
        raise QgsProcessingException(algorithm.tr(
            "The data is in a geographic CRS ({}), in degrees: with heights in metres, the angles between "
            "triangles would be meaningless. Reproject it to a projected CRS (for example the national grid "
            "or UTM, in metres) first."
        ).format(crs.authid() or crs.description()))


def configured_interpreter():
    """The Python set in the provider setting, or '' to use the one beside QGIS's Python."""
    return str(QgsSettings().value(INTERPRETER_SETTING, "", type=str) or "").strip()


def helper_interpreter(algorithm, feedback):
    """The Python for a second process (core/worker.py), or None, said in the log, when none runs."""
    try:
        return find_interpreter(configured_interpreter())
    except WorkerError as exc:
        feedback.pushInfo(algorithm.tr("No second process: {}").format(exc))
        return None


def run_core(algorithm, feedback, function, *args, **kwargs):
    """Call a core function with the feedback's progress and cancel check.

    Returns None when the user canceled; a MeshError becomes a QgsProcessingException.
    """
    try:
        return function(
            *args, progress=lambda fraction: feedback.setProgress(100.0 * fraction), is_canceled=feedback.isCanceled, **kwargs
        )
    except Canceled:
        return None
    except MeshError as exc:
        raise QgsProcessingException(str(exc)) from exc
    except MemoryError as exc:
        raise QgsProcessingException(algorithm.tr("Not enough memory for this mesh.")) from exc
