"""Input parameters that take, besides QGIS layers, the files core reads itself.

QGIS accepts a layer parameter's value only if the file loads as a layer: OBJ,
STL and OFF meshes never do, LAS/LAZ only with the PDAL provider, and loading a
mesh hands its header to MDAL unchecked. These parameters let such paths through
to core, which reads and checks them, so that the inputs can be required (not
"[optional]") and their file dialogs offer the files in every QGIS build.
"""

from qgis.core import (
    Qgis,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterCrs,
    QgsProcessingParameterEnum,
    QgsProcessingParameterMeshLayer,
    QgsProcessingParameterMultipleLayers,
    QgsProcessingParameterNumber,
    QgsProcessingParameterPointCloudLayer,
)

from ..core.hull import PEEL_ALPHA, PEEL_FLAT_ANGLE
from ..core.hysteresis import HYSTERESIS_BY_DEFAULT, default_low_threshold
from ..core.i18n import tr_noop
from ..core.mesh_io import MESH_EXTENSIONS
from ..core.pointcloud import LAS_EXTENSIONS
from ..core.stability import DEFAULT_NOISE, DEFAULT_RUNS, SHAKEN_FACES, StabilityCheck
from ..core.tin_cleaning import DEFAULT_CLEANING
from .i18n import tr, tr_format
from .inputs import is_file_path, is_las_path, mesh_entries


class _CoreReadsFiles:
    """Accepts the paths that core reads (by extension), and files core refuses in words, without loading them."""

    EXTENSIONS = ()
    FILE_FILTER = ""

    def checkValueIsAcceptable(self, value, context=None):
        if self._reads(value) or is_file_path(value):
            return True
        return super().checkValueIsAcceptable(value, context)

    def createFileFilter(self):
        return ";;".join((tr(self.FILE_FILTER), super().createFileFilter()))

    def _reads(self, value):
        return isinstance(value, str) and value.lower().endswith(self.EXTENSIONS)

    # the history and the qgis_process command of a run: a path core reads is written as it is (QGIS would open
    # it to find its source: a LAS/LAZ file without PDAL as a mesh and with OGR, each printing an error)
    def valueAsJsonObject(self, value, context):
        return value if self._reads(value) else super().valueAsJsonObject(value, context)

    def valueAsString(self, value, context):
        return (value, True) if self._reads(value) else super().valueAsString(value, context)

    def clone(self):
        """The same parameter as this class (the dialog's widgets work on clones)."""
        copy = type(self)(self.name(), self.description())
        copy.setFlags(self.flags())
        copy.setHelp(self.help())
        copy.setDefaultValue(self.defaultValue())
        copy.setMetadata(self.metadata())
        return copy


class MeshInput(_CoreReadsFiles, QgsProcessingParameterMeshLayer):
    """A mesh layer or a PLY, OBJ, STL or OFF file; a LAS/LAZ path is refused without being opened."""

    EXTENSIONS = MESH_EXTENSIONS
    FILE_FILTER = tr_noop("TIN meshes (*.ply *.obj *.stl *.off)")

    def checkValueIsAcceptable(self, value, context=None):
        return not is_las_path(value) and super().checkValueIsAcceptable(value, context)


class PointCloudInput(_CoreReadsFiles, QgsProcessingParameterPointCloudLayer):
    """A point cloud layer or a LAS, LAZ or COPC file, read by laspy with or without QGIS's PDAL provider."""

    EXTENSIONS = LAS_EXTENSIONS
    FILE_FILTER = tr_noop("LAS, LAZ and COPC point clouds (*.las *.laz *.copc.laz)")


class _EntryList(_CoreReadsFiles):
    """Layers and files; a string may join paths with ';' (a path may hold ';' too). Paths are read and checked
    by core, with clearer messages; layers are QGIS's to check."""

    LAYER_TYPE = None

    def __init__(self, name, description):
        super().__init__(name, description, self.LAYER_TYPE)

    def refuses(self, entry):
        """An entry refused without being read."""
        return False

    def checkValueIsAcceptable(self, value, context=None):
        entries = mesh_entries(value)
        if not entries:
            return bool(self.flags() & Qgis.ProcessingParameterFlag.Optional)
        layers = [entry for entry in entries if not isinstance(entry, str)]
        return not any(self.refuses(entry) for entry in entries) and (
            not layers or QgsProcessingParameterMultipleLayers.checkValueIsAcceptable(self, layers, context)
        )


class MeshListInput(_EntryList, QgsProcessingParameterMultipleLayers):
    """Mesh layers and mesh files; a point cloud path is refused without being opened."""

    LAYER_TYPE = Qgis.ProcessingSourceType.Mesh
    EXTENSIONS = MESH_EXTENSIONS
    FILE_FILTER = MeshInput.FILE_FILTER

    def refuses(self, entry):
        return is_las_path(entry)


class TileListInput(_EntryList, QgsProcessingParameterMultipleLayers):
    """Point cloud tiles: layers, LAS/LAZ/COPC files, .vpc files and folders of tiles (a folder or a list of
    files is no layer: QGIS alone would refuse it). The dialog's picker offers the project's point cloud
    layers, files, and a folder's tile and .vpc files."""

    LAYER_TYPE = Qgis.ProcessingSourceType.PointCloud
    FILE_FILTER = tr_noop("LAS, LAZ and COPC tiles, virtual point clouds (*.las *.laz *.copc.laz *.vpc)")


def add_mesh_input(algorithm, name, description, optional=False):
    """A required mesh input that also takes PLY, OBJ, STL and OFF paths."""
    parameter = MeshInput(name, description, optional=optional)
    parameter.setHelp(
        tr(
            "A TIN as a mesh layer, or a mesh file (PLY, OBJ, STL or OFF), "
            "such as the output of the triangulation or decimation algorithms."
        )
    )
    algorithm.addParameter(parameter)


def number_parameter(name, description, default, minimum=None, maximum=None, optional=False):
    """A real-number parameter, its bounds by name."""
    bounds = {key: value for key, value in (("minValue", minimum), ("maxValue", maximum)) if value is not None}
    return QgsProcessingParameterNumber(
        name, description, Qgis.ProcessingNumberParameterType.Double, default, optional, **bounds
    )


def add_edge_type_input(algorithm, name):
    """The all / convex / concave choice, in core.dihedral.CONVEXITIES order."""
    options = [tr("All"), tr("Convex only (crests, rims)"), tr("Concave only (valleys, toes)")]
    algorithm.add(
        QgsProcessingParameterEnum(name, tr("Edges to keep"), options, defaultValue=0),
        tr("Convex edges bend down (a terrace rim), concave edges bend up (the foot of a wall)."),
    )


def add_low_threshold_input(algorithm, name, more_help=""):
    """The low threshold of hysteresis (core.hysteresis): empty is the default rule, 0 keeps one threshold."""
    algorithm.add(
        number_parameter(
            name,
            tr("Low threshold for hysteresis (degrees; empty = half the threshold, 0 = off)"),
            None,
            0.0,
            180.0,
            optional=True,
        )
        if HYSTERESIS_BY_DEFAULT
        else number_parameter(name, tr("Low threshold for hysteresis (degrees, 0 = off)"), 0.0, 0.0, 180.0),
        tr(
            "Above 0, the edges above the threshold are kept together with the edges above this low threshold "
            "that connect to them through edges of the same convexity (hysteresis, as Canny's on images): a "
            "rim is followed through its weaker stretches, weak edges on their own stay out."
        )
        + more_help,
    )


def low_threshold_of(algorithm, parameters, name, context, threshold):
    """The low threshold of a run (0 = off): the one given, else core.hysteresis.default_low_threshold."""
    if parameters.get(name) in (None, ""):
        return default_low_threshold(threshold)
    return algorithm.parameterAsDouble(parameters, name, context)


STABILITY_RUNS, STABILITY_NOISE = "STABILITY_RUNS", "STABILITY_NOISE"


def add_stability_inputs(algorithm):
    """The stability check of the coarse levels (core/stability.py): its runs and the z noise they add."""
    algorithm.add(
        QgsProcessingParameterNumber(
            STABILITY_RUNS,
            tr("Stability check: runs with z shaken (0 = off)"),
            Qgis.ProcessingNumberParameterType.Integer,
            DEFAULT_RUNS,
            minValue=0,
            maxValue=20,
        ),
        tr_format(
            "MeshLab removes edges in the order of their cost, and on flat ground a centimetre of noise in z "
            "changes that order, so a level of a few hundred faces can draw other edges from nearly the same "
            "data. The check decimates the levels after level 1 this many times more from it, each time with z "
            "moved at random by up to the noise below, and keeps at each of those levels only the edges that "
            "at least half of the runs draw too (by the persistence rule's match). Level 1 is not checked. "
            "Where level 1 has more than {:,} faces, the runs start from the first level that has no more, and "
            "check the levels after it, so that a run costs a fraction of the decimation. The log and the "
            "summary give how many edges each level left out. 0 keeps every edge of every level.",
            SHAKEN_FACES,
        ),
        advanced=True,
    )
    algorithm.add(
        number_parameter(STABILITY_NOISE, tr("Stability check: z noise (± map units)"), DEFAULT_NOISE, 0.0),
        tr(
            "How far the check moves each vertex of level 1 up or down, at most (uniformly). The default, 1 cm, "
            "lies well inside the noise of airborne LiDAR, so an edge that a move this small takes away is not "
            "structure of its level."
        ),
        advanced=True,
    )


def stability_of(algorithm, parameters, context):
    """The stability check a run asks for."""
    return StabilityCheck(
        runs=algorithm.parameterAsInt(parameters, STABILITY_RUNS, context),
        noise=algorithm.parameterAsDouble(parameters, STABILITY_NOISE, context),
    )


def add_mesh_crs_input(algorithm, name, help_text):
    algorithm.add(QgsProcessingParameterCrs(name, tr("Mesh CRS (override)"), optional=True), help_text, advanced=True)


def add_points_crs_input(algorithm, name):
    """The CRS of points that carry none (or a wrong one); inputs.data_or_project_crs says what happens without."""
    algorithm.add(
        QgsProcessingParameterCrs(name, tr("CRS of the points (override)"), optional=True),
        tr(
            "The CRS of the point coordinates. Empty: the CRS the data carries, else the project CRS where it is "
            "projected; without either the run stops, since metres must not be labelled as degrees."
        ),
        advanced=True,
    )


def add_max_edge_input(algorithm, name):
    """The maximum plan edge length of a triangulation (core.tin_cleaning.CleaningOptions)."""
    algorithm.add(
        number_parameter(
            name, tr("Maximum triangle edge length (0 = off)"), DEFAULT_CLEANING.max_edge_length, 0.0, 1e9
        ),
        tr(
            "Remove triangles with an edge longer than this, measured in plan view (X, Y) so that steep walls "
            "stay: the long triangles across data gaps, as CloudCompare's maximum edge length or LAStools' "
            "concavity do. In map units; 0 keeps every triangle (the peel below handles the data's edge)."
        ),
    )


def add_peel_hull_input(algorithm, name):
    """On by default: the rule of core/hull.py, which every route shares (core/tin_cleaning.py)."""
    algorithm.add(
        QgsProcessingParameterBoolean(name, tr("Peel slivers off the data's edge"), DEFAULT_CLEANING.peel_hull),
        tr_format(
            "A Delaunay TIN covers the convex hull of its points, so along the data's edge it spans slivers and "
            "long triangles whose steep, arbitrary angles show as false breaklines. On: a triangle on the edge is "
            "removed when the circle through its corners (in plan) has a radius over {:g} times the local point "
            "spacing (of the points at its corners, so that sparse ground beside dense ground stays), and so on "
            "inwards while the triangles behind it are as bad (an alpha shape from the data's own spacing). A "
            "data gap that touches the data's edge is removed; a gap inside the data stays spanned. The log says "
            "how many were removed. In a mesh made elsewhere, which may be decimated, only flat ones go (an "
            "angle over {:g}°).",
            PEEL_ALPHA,
            PEEL_FLAT_ANGLE,
        ),
        advanced=True,
    )
