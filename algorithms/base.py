"""What every TIN Edge Detection algorithm shares: tr(), groups, help, core calls."""
import os
from dataclasses import dataclass

from qgis.core import (
    QgsCoordinateReferenceSystem,
    QgsProcessingAlgorithm,
    QgsProcessingException,
    QgsProcessingParameterMeshLayer,
    QgsProviderRegistry,
)
from qgis.PyQt.QtCore import QCoreApplication
from qgis.PyQt.QtGui import QIcon

from ..core.errors import Canceled, MeshError
from ..core.mesh_io import MESH_EXTENSIONS, read_ply_crs

PLUGIN_DIR = os.path.dirname(os.path.dirname(__file__))

GROUPS = {
    "tin": "TIN creation and decimation",
    "edges": "Edge detection",
}


class TinEdgesAlgorithm(QgsProcessingAlgorithm):
    """Base class: subclasses set NAME, GROUP, display_name() and short_help()."""

    NAME = ""
    GROUP = "edges"

    def tr(self, text):
        return QCoreApplication.translate(type(self).__name__, text)

    def createInstance(self):  # noqa: N802 (QGIS API name)
        return type(self)()

    def name(self):
        return self.NAME

    def displayName(self):  # noqa: N802
        return self.display_name()

    def group(self):
        return QCoreApplication.translate("TinEdgesAlgorithm", GROUPS[self.GROUP])

    def groupId(self):  # noqa: N802
        return self.GROUP

    def shortHelpString(self):  # noqa: N802
        return self.short_help()

    def icon(self):
        return QIcon(os.path.join(PLUGIN_DIR, "icons", "tin_edges.svg"))

    def display_name(self):
        raise NotImplementedError

    def short_help(self):
        raise NotImplementedError


@dataclass(frozen=True)
class MeshInput:
    path: str
    crs: QgsCoordinateReferenceSystem


def add_mesh_input(algorithm, name, description):
    parameter = QgsProcessingParameterMeshLayer(name, description)
    parameter.setHelp(
        algorithm.tr(
            "A TIN as a mesh layer, or a mesh file (PLY, OBJ, STL or OFF), "
            "such as the output of the triangulation or decimation algorithms."
        )
    )
    algorithm.addParameter(parameter)


def resolve_mesh_input(algorithm, parameters, name, context, crs_override=None):
    """The mesh file behind a mesh-layer parameter, and its CRS.

    The CRS is the override if valid, else the layer's, else the one written in
    the PLY header, else the project's.
    """
    layer = algorithm.parameterAsMeshLayer(parameters, name, context)
    crs = QgsCoordinateReferenceSystem()
    if layer is not None and layer.isValid():
        path = QgsProviderRegistry.instance().decodeUri(layer.providerType(), layer.source()).get("path")
        path = path or layer.source()
        crs = layer.crs()
    else:
        path = algorithm.parameterAsString(parameters, name, context)
    if not path:
        raise QgsProcessingException(algorithm.tr("No input mesh was given."))
    if not os.path.isfile(path):
        raise QgsProcessingException(algorithm.tr("Mesh file not found: {}").format(path))
    if not path.lower().endswith(MESH_EXTENSIONS):
        raise QgsProcessingException(
            algorithm.tr("Unsupported mesh format: {}. Use PLY, OBJ, STL or OFF.").format(os.path.basename(path))
        )
    if crs_override is not None and crs_override.isValid():
        crs = crs_override
    if not crs.isValid():
        try:
            stored = read_ply_crs(path)
        except OSError as exc:
            raise QgsProcessingException(algorithm.tr("Cannot read {}: {}").format(path, exc)) from exc
        if stored:
            crs = QgsCoordinateReferenceSystem.fromWkt(stored)
            if not crs.isValid():
                crs = QgsCoordinateReferenceSystem(stored)
    if not crs.isValid():
        crs = context.project().crs() if context.project() else QgsCoordinateReferenceSystem()
    return MeshInput(path, crs)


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
