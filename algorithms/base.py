"""What every TIN Edge Detection algorithm shares: tr(), groups, parameters with help, inputs, core calls,
and the one place a run ends early."""

import math
import os
from dataclasses import dataclass

from qgis.core import (
    Qgis,
    QgsCoordinateReferenceSystem,
    QgsMeshLayer,
    QgsProcessingAlgorithm,
    QgsProcessingException,
    QgsProcessingOutputNumber,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterCrs,
    QgsProcessingParameterEnum,
    QgsProcessingParameterNumber,
    QgsProperty,
    QgsProviderRegistry,
    QgsSettings,
)
from qgis.PyQt.QtGui import QIcon

from ..core.child import WorkerError
from ..core.cleaning import read_clean_mesh
from ..core.errors import Canceled, MeshError, check_canceled
from ..core.hull import PEEL_ALPHA, PEEL_FLAT_ANGLE
from ..core.i18n import tr_noop
from ..core.interpreter import INTERPRETER_SETTING, find_interpreter
from ..core.levels import parse_levels
from ..core.mesh_header import check_mesh_header
from ..core.mesh_io import MESH_EXTENSIONS, read_ply_crs
from ..core.pointcloud import LAS_EXTENSIONS
from .i18n import error_text, localise, tr, tr_format
from .run_outputs import RunOutputs
from .sinks import projected_project_crs

PLUGIN_DIR = os.path.dirname(os.path.dirname(__file__))

GROUPS = {
    "tin": tr_noop("TIN creation and decimation"),
    "edges": tr_noop("Edge detection"),
}


class TinEdgesAlgorithm(QgsProcessingAlgorithm):
    """Base class: subclasses set NAME, GROUP, display_name(), short_help() and run().

    processAlgorithm runs process() with the run's outputs (run_outputs.RunOutputs) and
    handles, in this one place, what ends a run early: a cancel or an error removes
    what the run wrote and leaves what was there before.
    """

    NAME = ""
    GROUP = "edges"
    MESH_INPUTS = ()  # names of the mesh parameters (algorithms/parameters.py)
    NO_INPUT = tr_noop("No input mesh was given.")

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

    def add(self, parameter, help_text, advanced=False, optional=False):
        """Add a parameter with its help text (every parameter has one), under Advanced or optional if asked."""
        parameter.setHelp(help_text)
        for wanted, flag in (
            (advanced, Qgis.ProcessingParameterFlag.Advanced),
            (optional, Qgis.ProcessingParameterFlag.Optional),
        ):
            if wanted:
                parameter.setFlags(parameter.flags() | flag)
        self.addParameter(parameter)
        return parameter

    def add_number_outputs(self, outputs):
        """Numeric outputs from (name, description) pairs."""
        for name, description in outputs:
            self.addOutput(QgsProcessingOutputNumber(name, description))

    def canExecute(self):  # noqa: N802 (QGIS API name)
        """Not while a pinned Python package is missing: the message says which and how to install them."""
        from .dependencies import missing_message  # it needs this module's tr()

        message = missing_message()
        return not message, message

    def checkParameterValues(self, parameters, context):  # noqa: N802
        """Clear messages first; the mesh and point cloud parameters let the files core reads through."""
        message = self.refusal(parameters, context)
        if message:
            return False, message
        return super().checkParameterValues(parameters, context)

    def refusal(self, parameters, context):
        """Why the parameters cannot run, in words; None when they can (as far as can be told before reading)."""
        ready, message = self.canExecute()  # qgis_process and processing.run do not ask canExecute()
        if not ready:
            return message
        if not self.input_given(parameters):
            return tr(self.NO_INPUT)
        for name in self.MESH_INPUTS:
            clouds = [entry for entry in mesh_entries(parameters.get(name)) if is_las_path(entry)]
            if clouds:
                return point_cloud_refusal(self, name, clouds[0])
        entries = [entry for name in self.MESH_INPUTS for entry in mesh_entries(parameters.get(name))]
        message = lying_mesh_header(entries) or number_or_crs_refusal(self, parameters, context)
        if message:
            return message
        try:
            self.check_settings(parameters, context)
        except MeshError as exc:
            return error_text(exc)
        return None

    def check_settings(self, parameters, context):
        """Raise MeshError for a setting core would refuse; subclasses check theirs."""

    def input_given(self, parameters):
        return all(parameters.get(name) not in (None, "") for name in self.MESH_INPUTS)

    def prepareAlgorithm(self, parameters, context, feedback):  # noqa: N802
        """The mesh input's file and CRS, looked up on the thread that owns the layers (each run has its
        own instance); the CRS override is the MESH_CRS parameter, where there is one."""
        crs = self.parameterAsCrs(parameters, "MESH_CRS", context) if self.parameterDefinition("MESH_CRS") else None
        self._mesh = resolve_mesh_input(self, parameters, "INPUT", context, crs) if self.MESH_INPUTS else None
        return True

    def input_paths(self):
        """The files this run reads: no output may be written over one."""
        mesh = getattr(self, "_mesh", None)
        return [mesh.path] if mesh is not None else []

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
        outputs = RunOutputs(self, parameters, context)
        try:
            outputs.protect(self.input_paths())
            outputs.claim_parameters()
            results = self.process(parameters, context, feedback, outputs)
            check_canceled(feedback.isCanceled)
            outputs.commit()
        except Canceled as exc:
            outputs.discard()
            raise QgsProcessingException(
                self.tr("Canceled: nothing this run wrote is kept, and what was there before is unchanged.")
            ) from exc
        except (MeshError, WorkerError) as exc:
            outputs.discard()
            raise QgsProcessingException(error_text(exc)) from exc
        except MemoryError as exc:
            outputs.discard()
            raise QgsProcessingException(self.tr("Not enough memory for this mesh.")) from exc
        except OSError as exc:  # a full disk, a folder that cannot be written
            outputs.discard()
            raise QgsProcessingException(
                tr_format("Cannot write or read {}: {}", exc.filename or "", exc.strerror or exc)
            ) from exc
        except BaseException:
            outputs.discard()
            raise
        return results

    def process(self, parameters, context, feedback, outputs):
        """The algorithm's work: its results; every output goes through `outputs`."""
        raise NotImplementedError

    def read_mesh(self, feedback, path, **kwargs):
        """A mesh read and cleaned as every algorithm measures meshes, its cleaning in the log:
        (vertices, faces, CleanReport)."""
        feedback.pushInfo(tr_format("Reading {}", path))
        vertices, faces, report = run_core(feedback, read_clean_mesh, path, **kwargs)
        for line in report.lines():
            feedback.pushInfo(localise(line))
        return vertices, faces, report

    def display_name(self):
        raise NotImplementedError

    def short_help(self):
        raise NotImplementedError


def number_parameter(name, description, default, minimum=None, maximum=None, optional=False):
    """A real-number parameter, its bounds by name."""
    bounds = {key: value for key, value in (("minValue", minimum), ("maxValue", maximum)) if value is not None}
    return QgsProcessingParameterNumber(
        name, description, Qgis.ProcessingNumberParameterType.Double, default, optional, **bounds
    )


@dataclass(frozen=True)
class MeshInput:
    path: str
    crs: QgsCoordinateReferenceSystem  # invalid until known
    fallback_crs: QgsCoordinateReferenceSystem  # the project's if projected, for files without one


def add_edge_type_input(algorithm, name):
    """The all / convex / concave choice, in core.dihedral.EDGE_KINDS order."""
    options = [tr("All"), tr("Convex only (crests, rims)"), tr("Concave only (valleys, toes)")]
    algorithm.add(
        QgsProcessingParameterEnum(name, tr("Edges to keep"), options, defaultValue=0),
        tr("Convex edges bend down (a terrace rim), concave edges bend up (the foot of a wall)."),
    )


def add_low_threshold_input(algorithm, name, more_help=""):
    """The low threshold of hysteresis (core.hysteresis); 0 keeps one threshold."""
    algorithm.add(
        number_parameter(name, tr("Low threshold for hysteresis (degrees, 0 = off)"), 0.0, 0.0, 180.0),
        tr(
            "Above 0, the edges above the threshold are kept together with the edges above this low threshold "
            "that connect to them through edges of the same convexity (hysteresis, as Canny's on images): a "
            "rim is followed through its weaker stretches, weak edges on their own stay out."
        )
        + more_help,
    )


def add_mesh_crs_input(algorithm, name, help_text):
    algorithm.add(QgsProcessingParameterCrs(name, tr("Mesh CRS (override)"), optional=True), help_text, advanced=True)


def add_peel_hull_input(algorithm, name):
    """On by default: the rule of core/hull.py, which the triangulation and the detection share."""
    algorithm.add(
        QgsProcessingParameterBoolean(name, tr("Peel slivers off the data's edge"), True),
        tr_format(
            "A Delaunay TIN covers the convex hull of its points, so along the data's edge it spans slivers and "
            "long triangles whose steep, arbitrary angles show as false breaklines. On: a triangle on the edge is "
            "removed when the circle through its corners (in plan) has a radius over {:g} times the median edge "
            "length, and so on inwards while the triangles behind it are as bad (an alpha shape from the data's "
            "own point spacing). Gaps inside the data stay spanned; the log says how many were removed. In a "
            "mesh made elsewhere, which may be decimated, only flat ones go (an angle over {:g}°).",
            PEEL_ALPHA,
            PEEL_FLAT_ANGLE,
        ),
        advanced=True,
    )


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


def check_mesh_input(algorithm, mesh):
    """Validate the file in processAlgorithm (where exceptions reach the user intact)."""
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
    if mesh.crs.isValid():
        refuse_geographic(algorithm, mesh.crs)
        return mesh
    try:
        crs = crs_from_text(read_ply_crs(path))
    except OSError as exc:
        raise QgsProcessingException(tr_format("Cannot read {}: {}", path, exc)) from exc
    refuse_geographic(algorithm, crs)
    return MeshInput(path, crs if crs.isValid() else mesh.fallback_crs, mesh.fallback_crs)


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


def configured_interpreter():
    """The Python set in the provider setting, or '' to use the one beside QGIS's Python."""
    return str(QgsSettings().value(INTERPRETER_SETTING, "", type=str) or "").strip()


def helper_interpreter(algorithm, feedback):
    """The Python for a second process (core/worker.py), or None, said in the log, when none runs."""
    try:
        return find_interpreter(configured_interpreter())
    except WorkerError as exc:
        feedback.pushInfo(tr_format("No second process: {}", exc))
        return None


def run_core(feedback, function, *args, **kwargs):
    """Call a core function with the feedback's progress and cancel check; its Canceled, MeshError and
    MemoryError reach TinEdgesAlgorithm.processAlgorithm."""
    return function(
        *args,
        progress=lambda fraction: feedback.setProgress(100.0 * fraction),
        is_canceled=feedback.isCanceled,
        **kwargs,
    )


def levels_of(algorithm, parameters, context):
    """The LEVELS parameter parsed (core.levels); raises MeshError for a bad sequence."""
    return parse_levels(algorithm.parameterAsString(parameters, "LEVELS", context))
