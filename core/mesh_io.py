"""Reading and writing triangle meshes (PLY, OBJ, STL, OFF).

trimesh reads the formats, with all of its own processing switched off, so
that every change to the mesh is made (and counted) in core/cleaning.py.
"""
import os
import re
from typing import Optional, Tuple

import numpy as np

from .errors import MeshError
from .files import atomic_output
from .geometry import index_dtype
from .ply_map import map_ply

MESH_EXTENSIONS = (".ply", ".obj", ".stl", ".off")
_CRS_COMMENT = re.compile(rb"^comment crs (.+)$", re.MULTILINE)


def read_mesh(path: str) -> Tuple[np.ndarray, np.ndarray]:
    """(vertices (n, 3) float64, faces (m, 3) int32 where it fits) of a PLY/OBJ/STL/OFF file."""
    if os.path.isdir(path):
        raise MeshError(f"{path} is a folder, not a mesh file")
    if not os.path.isfile(path):
        raise MeshError(f"Mesh file not found: {path}")
    ext = os.path.splitext(path)[1].lower()
    if ext not in MESH_EXTENSIONS:
        raise MeshError(f"Unsupported mesh format '{ext}': use one of {', '.join(MESH_EXTENSIONS)}")
    mapped = map_ply(path) if ext == ".ply" else None
    if mapped is not None:  # the plugin's own layout: one copy of each block, 7x faster than trimesh's parser
        vertices, faces = (np.array(block) for block in mapped)
        del mapped
    else:
        vertices, faces = _read_with_trimesh(path)
    validate_mesh(vertices, faces, os.path.basename(path))
    return vertices, faces.astype(index_dtype(len(vertices)), copy=False)


def _read_with_trimesh(path):
    import trimesh

    try:
        # not force="mesh": that copies and re-hashes even a single mesh through a Scene (0.4 s per 1M faces)
        loaded = trimesh.load(path, process=False, validate=False, maintain_order=True)
        if isinstance(loaded, trimesh.Scene):
            loaded = loaded.to_mesh()
    except Exception as exc:  # trimesh raises many types on corrupt input
        raise MeshError(f"Cannot read mesh {os.path.basename(path)}: {exc or type(exc).__name__}") from exc
    faces = np.asarray(getattr(loaded, "faces", np.empty((0, 3))), dtype=np.int64).reshape(-1, 3)
    vertices = np.asarray(getattr(loaded, "vertices", np.empty((0, 3))), dtype=np.float64).reshape(-1, 3)
    return vertices, faces


def validate_mesh(vertices: np.ndarray, faces: np.ndarray, name: str = "mesh") -> None:
    """MeshError unless faces (m, 3) refer to vertices (n, 3) that exist, with finite coordinates."""
    if len(faces) == 0:
        what = "a point cloud" if len(vertices) else "empty, or not a mesh"
        raise MeshError(f"{name} has no faces (it is {what}); a triangle mesh (TIN) is needed")
    if faces.min() < 0 or faces.max() >= len(vertices):
        raise MeshError(f"{name} is corrupt: faces refer to vertices past the {len(vertices):,} it holds")
    referenced = np.zeros(len(vertices), dtype=bool)
    referenced[faces.ravel()] = True  # a mask, not np.unique: no sort of every corner
    used = vertices[referenced]
    if not np.isfinite(used).all():
        bad = int((~np.isfinite(used)).any(axis=1).sum())
        raise MeshError(f"{name} has {bad:,} vertices with NaN or infinite coordinates")


def declared_faces(path: str) -> Optional[int]:
    """The face count a PLY, OFF or binary STL declares before its data, or None."""
    ext = os.path.splitext(path)[1].lower()
    try:
        with open(path, "rb") as handle:
            head = handle.read(4096)
        if ext == ".ply":
            match = re.search(rb"^element face (\d+)", head, re.MULTILINE)
            return int(match.group(1)) if match else None
        if ext == ".off":
            numbers = re.search(rb"\A\s*OFF\s+(\d+)\s+(\d+)", head)
            return int(numbers.group(2)) if numbers else None
        if ext == ".stl" and not head.lstrip().startswith(b"solid") and len(head) >= 84:
            return int(np.frombuffer(head[80:84], "<u4")[0])
    except OSError:
        return None
    return None


def write_ply(path: str, vertices: np.ndarray, faces: np.ndarray, crs_wkt: Optional[str] = None) -> None:
    """Binary little-endian PLY of vertices (n, 3) as doubles and faces (m, 3); the CRS goes into a header comment."""
    comments = ""
    if crs_wkt:
        comments = "comment crs " + " ".join(crs_wkt.split()) + "\n"
    header = (
        "ply\nformat binary_little_endian 1.0\n"
        "comment written by TIN Edge Detection\n"
        f"{comments}"
        f"element vertex {len(vertices)}\n"
        "property double x\nproperty double y\nproperty double z\n"
        f"element face {len(faces)}\n"
        "property list uchar int vertex_indices\n"
        "end_header\n"
    ).encode("utf-8")
    face_records = np.empty(len(faces), dtype=[("n", "u1"), ("v", "<i4", (3,))])
    face_records["n"] = 3
    face_records["v"] = faces
    with atomic_output(path) as handle:
        handle.write(header)
        # the arrays' own buffers, not byte copies of them
        handle.write(np.ascontiguousarray(vertices, dtype="<f8").data)
        handle.write(face_records.data)


def read_ply_crs(path: str) -> Optional[str]:
    """The CRS (WKT or authority id) stored in a PLY header comment, or None."""
    if not path.lower().endswith(".ply"):
        return None
    with open(path, "rb") as handle:
        head = handle.read(65536)
    end = head.find(b"end_header")
    match = _CRS_COMMENT.search(head[: end if end >= 0 else len(head)])
    return match.group(1).decode("utf-8", "replace").strip() if match else None


def write_obj(path: str, vertices: np.ndarray, faces: np.ndarray) -> None:
    """Wavefront OBJ of the given faces (m, 3), with only the vertices (n, 3) they use."""
    used, inverse = np.unique(faces, return_inverse=True)
    with atomic_output(path, "w") as handle:
        handle.write("# written by TIN Edge Detection\n")
        np.savetxt(handle, vertices[used], fmt="v %.6f %.6f %.6f")
        np.savetxt(handle, inverse.reshape(-1, 3) + 1, fmt="f %d %d %d")
