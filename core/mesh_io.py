"""Reading, cleaning and writing triangle meshes.

trimesh reads the formats, with all of its own processing switched off, so
that every change to the mesh is made (and counted) here.
"""
import os
import re
import tempfile
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np

from .errors import MeshError

MESH_EXTENSIONS = (".ply", ".obj", ".stl", ".off")


@dataclass(frozen=True)
class CleanReport:
    vertices_in: int
    faces_in: int
    merged_vertices: int
    degenerate_faces: int
    duplicate_faces: int
    unreferenced_vertices: int
    vertices_out: int
    faces_out: int

    def lines(self):
        return [
            f"Mesh before cleaning: {self.vertices_in:,} vertices, {self.faces_in:,} faces",
            f"Merged {self.merged_vertices:,} duplicate vertices, dropped {self.degenerate_faces:,} "
            f"degenerate (zero-area) faces, {self.duplicate_faces:,} duplicate faces and "
            f"{self.unreferenced_vertices:,} unreferenced vertices",
            f"Mesh after cleaning: {self.vertices_out:,} vertices, {self.faces_out:,} faces",
        ]


def read_mesh(path):
    """Return (vertices float64 (n, 3), faces int64 (m, 3)) of a PLY/OBJ/STL/OFF file."""
    if not os.path.isfile(path):
        raise MeshError(f"Mesh file not found: {path}")
    ext = os.path.splitext(path)[1].lower()
    if ext not in MESH_EXTENSIONS:
        raise MeshError(f"Unsupported mesh format '{ext}': use one of {', '.join(MESH_EXTENSIONS)}")
    import trimesh

    try:
        loaded = trimesh.load(path, force="mesh", process=False, validate=False, maintain_order=True)
    except Exception as exc:  # trimesh raises many types on corrupt input
        raise MeshError(f"Cannot read mesh {os.path.basename(path)}: {exc or type(exc).__name__}") from exc
    faces = np.asarray(getattr(loaded, "faces", np.empty((0, 3))), dtype=np.int64).reshape(-1, 3)
    vertices = np.asarray(getattr(loaded, "vertices", np.empty((0, 3))), dtype=np.float64).reshape(-1, 3)
    validate_mesh(vertices, faces, os.path.basename(path))
    return vertices, faces


def validate_mesh(vertices, faces, name="mesh"):
    if len(faces) == 0:
        what = "a point cloud" if len(vertices) else "empty"
        raise MeshError(f"{name} has no faces (it is {what}); a triangle mesh (TIN) is needed")
    if faces.min() < 0 or faces.max() >= len(vertices):
        raise MeshError(f"{name} is corrupt: faces refer to vertices past the {len(vertices):,} it holds")
    used = vertices[np.unique(faces)]
    if not np.isfinite(used).all():
        bad = int((~np.isfinite(used)).any(axis=1).sum())
        raise MeshError(f"{name} has {bad:,} vertices with NaN or infinite coordinates")


def local_frame(vertices):
    """Vertices relative to their minimum corner, so national-grid coordinates keep their precision."""
    origin = vertices.min(axis=0)
    return origin, vertices - origin


def first_occurrence(rows):
    """For each row, the index of the first row equal to it (rows (k, c), any dtype)."""
    order = np.lexsort(rows.T[::-1])
    ordered = rows[order]
    starts = np.ones(len(rows), dtype=bool)
    starts[1:] = (ordered[1:] != ordered[:-1]).any(axis=1)
    group = np.cumsum(starts) - 1
    # lexsort is stable, so the first member of each group is its smallest index
    first = order[starts]
    rep = np.empty(len(rows), dtype=np.int64)
    rep[order] = first[group]
    return rep


def face_cross(local_vertices, faces):
    """Un-normalised face normals (cross products), in the local frame."""
    v0 = local_vertices[faces[:, 0]]
    return np.cross(local_vertices[faces[:, 1]] - v0, local_vertices[faces[:, 2]] - v0)


def clean_mesh(vertices, faces):
    """Merge duplicate vertices, drop degenerate and duplicate faces and unused vertices.

    The survivors keep their input order, so face numbers stay comparable.
    """
    n_in, m_in = len(vertices), len(faces)
    rep = first_occurrence(vertices)
    merged = int((rep != np.arange(n_in)).sum())
    if merged:
        faces = rep[faces]

    _, local = local_frame(vertices)
    cross = face_cross(local, faces)
    longest2 = np.max(
        [((local[faces[:, i]] - local[faces[:, (i + 1) % 3]]) ** 2).sum(axis=1) for i in range(3)], axis=0
    )
    # |cross| = |a||b| sin(angle): below 1e-12 of the longest edge squared the face has no area
    degenerate = (cross**2).sum(axis=1) <= (1e-12 * longest2) ** 2
    degenerate |= (faces[:, 0] == faces[:, 1]) | (faces[:, 1] == faces[:, 2]) | (faces[:, 2] == faces[:, 0])
    keep = ~degenerate
    if not keep.any():
        raise MeshError(f"All {m_in:,} faces are degenerate (zero area); nothing is left to measure")
    faces = faces[keep]

    face_rep = first_occurrence(np.sort(faces, axis=1))
    unique_faces = face_rep == np.arange(len(faces))
    faces = faces[unique_faces]

    used = np.zeros(n_in, dtype=bool)
    used[faces.ravel()] = True
    kept_vertices = int(used.sum())
    new_index = np.cumsum(used) - 1
    report = CleanReport(
        vertices_in=n_in,
        faces_in=m_in,
        merged_vertices=merged,
        degenerate_faces=int(degenerate.sum()),
        duplicate_faces=int((~unique_faces).sum()),
        unreferenced_vertices=n_in - merged - kept_vertices,
        vertices_out=kept_vertices,
        faces_out=len(faces),
    )
    return vertices[used], new_index[faces], report


def temporary_sibling(path):
    """A new, closed temporary file beside `path`, with the same extension."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=os.path.splitext(path)[1], dir=folder)
    os.close(fd)
    return tmp


@contextmanager
def atomic_output(path, mode="wb"):
    """Write to a temporary file beside `path`, renamed over it only on success."""
    tmp = temporary_sibling(path)
    try:
        with open(tmp, mode) as handle:
            yield handle
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def write_ply(path, vertices, faces, crs_wkt=None):
    """Binary little-endian PLY with double vertices; the CRS goes into a header comment."""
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
        handle.write(np.ascontiguousarray(vertices, dtype="<f8").tobytes())
        handle.write(face_records.tobytes())


_CRS_COMMENT = re.compile(rb"^comment crs (.+)$", re.MULTILINE)


def read_ply_crs(path):
    """The CRS (WKT or authority id) stored in a PLY header comment, or None."""
    if not path.lower().endswith(".ply"):
        return None
    with open(path, "rb") as handle:
        head = handle.read(65536)
    end = head.find(b"end_header")
    match = _CRS_COMMENT.search(head[: end if end >= 0 else len(head)])
    return match.group(1).decode("utf-8", "replace").strip() if match else None


def write_obj(path, vertices, faces):
    """Wavefront OBJ of the given faces, with only the vertices they use."""
    used, inverse = np.unique(faces, return_inverse=True)
    with atomic_output(path, "w") as handle:
        handle.write("# written by TIN Edge Detection\n")
        np.savetxt(handle, vertices[used], fmt="v %.6f %.6f %.6f")
        np.savetxt(handle, inverse.reshape(-1, 3) + 1, fmt="f %d %d %d")
