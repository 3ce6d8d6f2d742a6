"""Reading and writing triangle meshes (PLY, OBJ, STL, OFF).

trimesh reads the formats, with all of its own processing switched off, so
that every change to the mesh is made (and counted) in core/cleaning.py.
"""

import os
import re
import warnings
from typing import Optional, Tuple

import numpy as np

from .errors import CancelCheck, MeshError, check_canceled
from .files import atomic_output
from .geometry import blocks, index_dtype
from .i18n import Message
from .mesh_header import check_mesh_header
from .mesh_records import check_obj, first_fault, ply_short_faces, unreadable
from .obj_arrays import read_obj
from .ply_arrays import read_ply

MESH_EXTENSIONS = (".ply", ".obj", ".stl", ".off")
OBJ_ROWS = 200_000  # rows written between two cancel checks
_CRS_COMMENT = re.compile(rb"^comment crs (.+)$", re.MULTILINE)
# readers of the layouts that trimesh reads slowly (the plugin's PLY) or wrongly (an OBJ of many materials)
_OWN_READERS = {".ply": read_ply, ".obj": read_obj}


def read_mesh(path: str) -> Tuple[np.ndarray, np.ndarray]:
    """(vertices (n, 3) float64, faces (m, 3) int32 where it fits) of a PLY/OBJ/STL/OFF file."""
    return read_mesh_records(path)[:2]


def read_mesh_records(path: str) -> Tuple[np.ndarray, np.ndarray, int]:
    """read_mesh, and the number of faces with fewer than three corners it dropped (see core/mesh_records.py)."""
    if os.path.isdir(path):
        raise MeshError(Message("{} is a folder, not a mesh file", path))
    if not os.path.isfile(path):
        raise MeshError(Message("Mesh file not found: {}", path))
    ext = os.path.splitext(path)[1].lower()
    if ext not in MESH_EXTENSIONS:
        raise MeshError(Message("Unsupported mesh format '{}': use one of {}", ext, ", ".join(MESH_EXTENSIONS)))
    header = check_mesh_header(path)
    short_faces = check_obj(path) if ext == ".obj" else 0
    name = os.path.basename(path)
    own = _OWN_READERS[ext](path) if ext in _OWN_READERS else None
    if own is not None:
        vertices, faces = own
    else:
        vertices, faces, ply_short = _load(path)
        short_faces += ply_short
    if ext == ".off" and header is not None and len(faces) < header.faces:
        fault = first_fault(path)  # trimesh skips an OFF face it cannot read
        if fault:
            raise MeshError(fault)
        short_faces += header.faces - len(faces)
    try:
        validate_mesh(vertices, faces, name)
    except MeshError as exc:  # the line at fault, where a text file shows one
        raise MeshError(first_fault(path) or str(exc)) from None
    return vertices, faces.astype(index_dtype(len(vertices)), copy=False), short_faces


def _load(path):
    """(vertices, faces, PLY faces of fewer than three corners) as trimesh reads them.

    A file it cannot read is described by its first bad record where one is found.
    """
    import trimesh

    try:
        with warnings.catch_warnings():
            # numpy's reader warns, and goes on, where a text line does not hold the numbers its record needs
            warnings.filterwarnings("error", message="string or file could not be read to its end")
            # not force="mesh": that copies and re-hashes even a single mesh through a Scene (0.4 s per 1M faces)
            loaded = trimesh.load(path, process=False, validate=False, maintain_order=True)
        if isinstance(loaded, trimesh.Scene):
            loaded = loaded.to_mesh()
        faces = np.asarray(getattr(loaded, "faces", np.empty((0, 3))), dtype=np.int64).reshape(-1, 3)
        vertices = np.asarray(getattr(loaded, "vertices", np.empty((0, 3))), dtype=np.float64).reshape(-1, 3)
        return vertices, faces, ply_short_faces(loaded, os.path.basename(path))
    except MeshError:
        raise
    except Exception as exc:  # trimesh raises many types on corrupt input
        raise MeshError(first_fault(path) or unreadable(path, f"{type(exc).__name__}: {exc}")) from exc


# beyond this, the squares of products of coordinate differences (face areas squared) overflow double precision
COORDINATE_LIMIT = 1e75


def validate_mesh(vertices: np.ndarray, faces: np.ndarray, name: str = "mesh") -> None:
    """MeshError unless faces (m, 3) refer to vertices (n, 3) that exist, with finite coordinates that can be
    measured."""
    if len(faces) == 0:
        what = Message("a point cloud") if len(vertices) else Message("empty, or not a mesh")
        raise MeshError(Message("{} has no faces (it is {}); a triangle mesh (TIN) is needed", name, what))
    if faces.min() < 0:
        raise MeshError(
            Message(
                "{} is corrupt: faces refer to vertex {:,}; vertex numbers cannot be negative", name, int(faces.min())
            )
        )
    if faces.max() >= len(vertices):
        raise MeshError(
            Message(
                "{} is corrupt: faces refer to vertex {:,} (counting from 0), past the {:,} it holds",
                name,
                int(faces.max()),
                len(vertices),
            )
        )
    referenced = np.zeros(len(vertices), dtype=bool)
    referenced[faces.ravel()] = True  # a mask, not np.unique: no sort of every corner
    bad, largest = 0, 0.0
    for block in blocks(len(vertices)):  # no copy of the used vertices, nor of their absolute values
        used = vertices[block][referenced[block]]
        finite = np.isfinite(used).all(axis=1)
        bad += int(len(finite) - finite.sum())
        largest = max(largest, float(np.abs(used[finite]).max(initial=0.0)))
    if bad:
        raise MeshError(Message("{} has {:,} vertices with NaN or infinite coordinates", name, bad))
    if largest > COORDINATE_LIMIT:
        raise MeshError(
            Message(
                "{} has coordinates up to {:.3g}: beyond ±{:.0e} the face areas overflow double precision. "
                "Are the units right? Scale the mesh first.",
                name,
                largest,
                COORDINATE_LIMIT,
            )
        )


def declared_faces(path: str) -> Optional[int]:
    """The face count a PLY, OFF or binary STL declares before its data, once checked to fit; or None."""
    header = check_mesh_header(path)
    return header.faces if header else None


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
    ).encode()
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


def write_obj(
    path: str, vertices: np.ndarray, faces: np.ndarray, is_canceled: Optional[CancelCheck] = None, rows: int = OBJ_ROWS
) -> None:
    """Wavefront OBJ of the given faces (m, 3), with only the vertices (n, 3) they use; canceled between
    blocks of rows."""
    used, inverse = np.unique(faces, return_inverse=True)
    corners = inverse.reshape(-1, 3) + 1
    with atomic_output(path, "w") as handle:
        handle.write("# written by TIN Edge Detection\n")
        for values, fmt in ((vertices[used], "v %.6f %.6f %.6f"), (corners, "f %d %d %d")):
            for lo in range(0, len(values), rows):
                check_canceled(is_canceled)
                np.savetxt(handle, values[lo : lo + rows], fmt=fmt)
