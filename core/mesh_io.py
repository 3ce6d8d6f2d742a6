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

from .errors import MeshError, check_canceled
from .resources import BYTES_PER_FACE_DETECT, check_memory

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
    if os.path.isdir(path):
        raise MeshError(f"{path} is a folder, not a mesh file")
    if not os.path.isfile(path):
        raise MeshError(f"Mesh file not found: {path}")
    ext = os.path.splitext(path)[1].lower()
    if ext not in MESH_EXTENSIONS:
        raise MeshError(f"Unsupported mesh format '{ext}': use one of {', '.join(MESH_EXTENSIONS)}")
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
    del loaded
    validate_mesh(vertices, faces, os.path.basename(path))
    return vertices, faces.astype(index_dtype(len(vertices)))


def validate_mesh(vertices, faces, name="mesh"):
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


def local_frame(vertices):
    """Vertices relative to their minimum corner, so national-grid coordinates keep their precision."""
    origin = column_min(vertices)
    return origin, vertices - origin


def column_min(values):
    """The minimum of each column of a 2-D array, taken column by column: 4x faster than min(axis=0)."""
    return np.array([values[:, k].min() for k in range(values.shape[1])])


def _row_hash(rows):
    """A 64-bit hash of each row of a 2-D float or int array (equal rows, equal hash)."""
    if rows.dtype.kind == "f":
        rows = rows.astype(np.float64) + 0.0  # -0.0 becomes 0.0, which it equals
    bits = np.ascontiguousarray(rows).view(np.uint64) if rows.dtype.itemsize == 8 else rows.astype(np.uint64)
    h = np.full(len(rows), 0x9E3779B97F4A7C15, dtype=np.uint64)
    for column in bits.T:
        h ^= column
        h *= np.uint64(0xBF58476D1CE4E5B9)
        h ^= h >> np.uint64(31)
    return h


def _sorted_corners(faces):
    """Each face's vertex ids in ascending order, by column min/max (faster than np.sort per row)."""
    low = np.minimum(np.minimum(faces[:, 0], faces[:, 1]), faces[:, 2])
    high = np.maximum(np.maximum(faces[:, 0], faces[:, 1]), faces[:, 2])
    middle = faces.sum(axis=1, dtype=np.int64) - low - high
    return np.column_stack([low, middle.astype(faces.dtype), high])


def _packed_key(corners, n_vertices):
    """An exact int64 key of sorted corners while n_vertices**3 fits, else None."""
    if n_vertices >= 2**21:
        return None
    key = corners[:, 0].astype(np.int64)
    for column in (1, 2):
        key *= n_vertices
        key += corners[:, column]
    return key


def first_occurrence(rows, exact_key=None):
    """For each row, the index of the first row equal to it (rows (k, c), any dtype).

    One stable sort of a single key: an exact one when given, else a row hash.
    Rows are compared only where their hashes are equal, and a hash collision
    (not seen in practice) falls back to a lexicographic sort.
    """
    key = _row_hash(rows) if exact_key is None else exact_key
    order = np.argsort(key, kind="stable")
    sorted_key = key[order]
    del key
    starts = np.ones(len(rows), dtype=bool)
    np.not_equal(sorted_key[1:], sorted_key[:-1], out=starts[1:])
    del sorted_key
    if exact_key is None:
        equal = np.flatnonzero(~starts[1:])
        if (rows[order[equal + 1]] != rows[order[equal]]).any():
            order = np.lexsort(rows.T[::-1])
            ordered = rows[order]
            starts[1:] = (ordered[1:] != ordered[:-1]).any(axis=1)
    group_starts = np.flatnonzero(starts)
    del starts
    first = np.minimum.reduceat(order, group_starts)
    rep = np.empty(len(rows), dtype=np.int64)
    rep[order] = np.repeat(first, np.diff(np.r_[group_starts, len(rows)]))
    return rep


def index_dtype(count):
    """int32 indices where they fit: half the memory and faster gathers than int64."""
    return np.int32 if count < 2**31 - 1 else np.int64


BLOCK = 1 << 21  # faces per block where a computation would otherwise hold several (m, 3) temporaries


def cross_rows(a, b):
    """Row-wise cross product; column arithmetic is several times faster than np.cross here."""
    out = np.empty_like(a)
    out[:, 0] = a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1]
    out[:, 1] = a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2]
    out[:, 2] = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return out


def face_cross(local_vertices, faces, longest=False):
    """Un-normalised face normals (cross products) in the local frame, in blocks to bound memory.

    With longest=True also the squared length of each face's longest edge.
    """
    cross = np.empty((len(faces), 3))
    longest2 = np.empty(len(faces)) if longest else None
    for lo in range(0, len(faces), BLOCK):
        block = faces[lo : lo + BLOCK]
        v0, v1, v2 = (local_vertices[block[:, i]] for i in range(3))
        e01, e02 = v1 - v0, v2 - v0
        cross[lo : lo + BLOCK] = cross_rows(e01, e02)
        if longest:
            longest2[lo : lo + BLOCK] = np.maximum(
                np.maximum((e01**2).sum(axis=1), (e02**2).sum(axis=1)), ((v2 - v1) ** 2).sum(axis=1)
            )
    return (cross, longest2) if longest else cross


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
    cross, longest2 = face_cross(local, faces, longest=True)
    del local
    # |cross| = |a||b| sin(angle): below 1e-12 of the longest edge squared the face has no area
    degenerate = (cross**2).sum(axis=1) <= (1e-12 * longest2) ** 2
    degenerate |= (faces[:, 0] == faces[:, 1]) | (faces[:, 1] == faces[:, 2]) | (faces[:, 2] == faces[:, 0])
    del cross, longest2
    keep = ~degenerate
    if not keep.any():
        raise MeshError(f"All {m_in:,} faces are degenerate (zero area); nothing is left to measure")
    faces = faces[keep]

    corners = _sorted_corners(faces)
    face_rep = first_occurrence(corners, exact_key=_packed_key(corners, n_in))
    del corners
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
    return vertices[used], new_index.astype(index_dtype(kept_vertices))[faces], report


def declared_faces(path):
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


def read_clean_mesh(path, progress=None, is_canceled=None, bytes_per_face=BYTES_PER_FACE_DETECT):
    """read_mesh then clean_mesh: (vertices, faces, CleanReport), as every algorithm measures meshes.

    The memory the following work needs (bytes_per_face) is checked first, from the
    face count the file declares, or else right after reading.
    """
    declared = declared_faces(path)
    what = f"{os.path.basename(path)} ({{:,}} faces)"
    if declared:
        check_memory(declared, bytes_per_face, what.format(declared))
    vertices, faces = read_mesh(path)
    if not declared:
        check_memory(len(faces), bytes_per_face, what.format(len(faces)))
    if progress is not None:
        progress(0.5)
    check_canceled(is_canceled)
    return clean_mesh(vertices, faces)


def temporary_sibling(path):
    """A new, closed temporary file beside `path`, with the same extension."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=os.path.splitext(path)[1], dir=folder)
    os.close(fd)
    return tmp


def publish(tmp, path):
    """Rename a finished temporary file over `path`, with the mode a new file gets (not mkstemp's 0600)."""
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)
    os.replace(tmp, path)


@contextmanager
def atomic_output(path, mode="wb"):
    """Write to a temporary file beside `path`, renamed over it only on success."""
    tmp = temporary_sibling(path)
    try:
        with open(tmp, mode) as handle:
            yield handle
        publish(tmp, path)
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
        # the arrays' own buffers, not byte copies of them
        handle.write(np.ascontiguousarray(vertices, dtype="<f8").data)
        handle.write(face_records.data)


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
