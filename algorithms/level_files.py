"""The level files of a decimation: one PLY per level beside each other, how they are named, written and loaded.

decimatemesh and edgehierarchy both write and load them, so the name pattern lives here once.
"""

import os

from qgis.core import Qgis

from ..core.errors import check_canceled
from ..core.mesh_io import write_ply
from .styles import MAX_MESHES, MeshLayerStyle, level_layer_name

LEVEL_FILE = "{stem}_level{number}_{faces}faces.ply"


def level_file(folder, mesh, number, faces):
    """The path of level `number` (with `faces` faces) of `mesh` in `folder`."""
    return os.path.join(folder, LEVEL_FILE.format(stem=_stem(mesh), number=number, faces=faces))


def _stem(mesh):
    """The input's file name without its extension, which every level file starts with."""
    return os.path.splitext(os.path.basename(mesh.path))[0]


def load_levels(context, mesh, paths, face_counts, first=1):
    """Load level files as mesh layers named 'Level <n> (<faces> faces)', with the input's CRS, the finest
    on top and the only one switched on (styles.MeshLayerStyle)."""
    for number, (path, faces) in enumerate(zip(paths, face_counts), first):
        MeshLayerStyle.load(context, path, level_layer_name(number, faces), mesh.crs, rank=MAX_MESHES - number)


def write_levels(outputs, folder, mesh, meshes, is_canceled, progress=None):
    """One PLY per level (meshes: [(vertices (n, 3), faces (m, 3))], level 1 first), staged in `outputs` and
    published when the run completes, with the input's CRS: their final paths."""
    crs_wkt = mesh.crs.toWkt(Qgis.CrsWktVariant.Preferred) if mesh.crs.isValid() else None
    paths = []
    for number, (vertices, faces) in enumerate(meshes, 1):
        check_canceled(is_canceled)
        path = level_file(folder, mesh, number, len(faces))
        write_ply(outputs.file(path), vertices, faces, crs_wkt)
        paths.append(path)
        if progress is not None:
            progress(number / len(meshes))
    return paths
