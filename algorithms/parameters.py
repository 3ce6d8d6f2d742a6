"""Input parameters that take, besides QGIS layers, the files core reads itself.

QGIS accepts a layer parameter's value only if the file loads as a layer: OBJ,
STL and OFF meshes never do, LAS/LAZ only with the PDAL provider, and loading a
mesh hands its header to MDAL unchecked. These parameters let such paths through
to core, which reads and checks them, so that the inputs can be required (not
"[optional]") and their file dialogs offer the files in every QGIS build.
"""

from qgis.core import (
    Qgis,
    QgsProcessingParameterMeshLayer,
    QgsProcessingParameterMultipleLayers,
    QgsProcessingParameterPointCloudLayer,
)

from ..core.i18n import tr_noop
from ..core.mesh_io import MESH_EXTENSIONS
from ..core.pointcloud import LAS_EXTENSIONS
from .base import is_file_path, is_las_path, mesh_entries, tr


class _CoreReadsFiles:
    """Accepts the paths that core reads (by extension), and files core refuses in words, without loading them."""

    EXTENSIONS = ()
    FILE_FILTER = ""

    def checkValueIsAcceptable(self, value, context=None):  # noqa: N802 (QGIS API name)
        if (isinstance(value, str) and value.lower().endswith(self.EXTENSIONS)) or is_file_path(value):
            return True
        return super().checkValueIsAcceptable(value, context)

    def createFileFilter(self):  # noqa: N802
        return ";;".join((tr(self.FILE_FILTER), super().createFileFilter()))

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

    def checkValueIsAcceptable(self, value, context=None):  # noqa: N802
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

    def checkValueIsAcceptable(self, value, context=None):  # noqa: N802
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
