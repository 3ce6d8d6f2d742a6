"""The level files of a decimation: one PLY per level beside each other, how they are named, found and loaded.

decimatemesh writes them; edgehierarchy finds and loads them again, so the name pattern lives here once.
"""

import os
import re

from .styles import MAX_MESHES, MeshLayerStyle, level_layer_name

LEVEL_FILE = "{stem}_level{number}_{faces}faces.ply"


def level_file(folder, mesh, number, faces):
    """The path of level `number` (with `faces` faces) of `mesh` in `folder`."""
    return os.path.join(folder, LEVEL_FILE.format(stem=_stem(mesh), number=number, faces=faces))


def _stem(mesh):
    """The input's file name without its extension, which every level file starts with."""
    return os.path.splitext(os.path.basename(mesh.path))[0]


def level_files_in(folder, mesh):
    """The level files of `mesh` that this algorithm wrote into `folder`, finest first: [(path, faces)]."""
    pattern = re.compile(re.escape(_stem(mesh)) + r"_level(\d+)_(\d+)faces\.ply")
    found = sorted(
        (int(m.group(1)), int(m.group(2)), name) for name in os.listdir(folder) if (m := pattern.fullmatch(name))
    )
    return [(os.path.join(folder, name), faces) for _, faces, name in found]


def load_levels(context, mesh, paths, face_counts, first=1):
    """Load level files as mesh layers named 'Level <n> (<faces> faces)', with the input's CRS, the finest
    on top and the only one switched on (styles.MeshLayerStyle)."""
    for number, (path, faces) in enumerate(zip(paths, face_counts), first):
        MeshLayerStyle.load(context, path, level_layer_name(number, faces), mesh.crs, rank=MAX_MESHES - number)
