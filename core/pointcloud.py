"""Reading classified LiDAR points from LAS/LAZ files with laspy, chunk by chunk.

Only the kept points' coordinates stay in memory (24 bytes each); the rest of
every record is dropped with its chunk, so files of tens of millions of points
read in bounded memory.
"""

import os
from dataclasses import dataclass
from typing import TYPE_CHECKING, Iterable, List, Optional, Tuple

import numpy as np

from .errors import CancelCheck, MeshError, Progress, check_canceled
from .i18n import Message, tr_noop
from .resources import BYTES_PER_POINT_TRIANGULATE, check_memory

if TYPE_CHECKING:
    import laspy

LAS_EXTENSIONS = (".las", ".laz")
GROUND, HIGH_VEGETATION = 2, 5
CHUNK_POINTS = 2_000_000
GEOKEY_GEOGRAPHIC, GEOKEY_PROJECTED = 2048, 3072
ASPRS_CLASSES = {  # names marked for the parameter's options, which the algorithms translate
    0: tr_noop("never classified"),
    1: tr_noop("unclassified"),
    2: tr_noop("ground"),
    3: tr_noop("low vegetation"),
    4: tr_noop("medium vegetation"),
    5: tr_noop("high vegetation"),
    6: tr_noop("building"),
    7: tr_noop("low point (noise)"),
    8: tr_noop("model key / reserved"),
    9: tr_noop("water"),
    10: tr_noop("rail"),
    11: tr_noop("road surface"),
    12: tr_noop("overlap / reserved"),
    13: tr_noop("wire guard"),
    14: tr_noop("wire conductor"),
    15: tr_noop("transmission tower"),
    16: tr_noop("wire connector"),
    17: tr_noop("bridge deck"),
    18: tr_noop("high noise"),
}


@dataclass(frozen=True)
class ClassPoints:
    xyz: np.ndarray  # (n, 3) float64, the kept points in file order
    points_read: int  # every point of the file
    points_in_classes: int  # of the wanted classes, before the extent clip
    header_points: int = 0  # the count the header announces, when it differs from the points the file holds

    def lines(self) -> List[Message]:
        """A warning line when the header's point count was wrong."""
        if not self.header_points or self.header_points == self.points_read:
            return []
        return [
            Message(
                "The file's header announces {0:,} points, but the file holds {1:,}: all {1:,} were read",
                self.header_points,
                self.points_read,
            )
        ]


def class_label(code: int) -> str:
    """An ASPRS class code with its name, such as '2 (ground)'."""
    name = ASPRS_CLASSES.get(int(code))
    return f"{int(code)} ({name})" if name else str(int(code))


def las_crs(header: "laspy.LasHeader") -> str:
    """The CRS of a LAS header: its WKT record, else its GeoTIFF EPSG key, else ""."""
    import laspy

    records = list(header.vlrs) + list(header.evlrs or [])
    for record in records:
        if isinstance(record, laspy.vlrs.known.WktCoordinateSystemVlr) and record.string.strip():
            return record.string.strip()
    for record in records:
        if isinstance(record, laspy.vlrs.known.GeoKeyDirectoryVlr):
            keys = {key.id: key.value_offset for key in record.geo_keys if key.tiff_tag_location == 0}
            for key_id in (GEOKEY_PROJECTED, GEOKEY_GEOGRAPHIC):
                # codes 1024..32766 are EPSG codes; 32767 means user-defined
                if 1024 <= keys.get(key_id, 0) <= 32766:
                    return f"EPSG:{keys[key_id]}"
    return ""


def las_file_crs(path: str) -> str:
    """The CRS stored in a LAS/LAZ file (WKT or "EPSG:n"), or ""; reads the header only."""
    with _open(path) as reader:
        return las_crs(reader.header)


def _open(path):
    import laspy

    if not os.path.isfile(path):
        raise MeshError(Message("Point cloud file not found: {}", path))
    if not path.lower().endswith(LAS_EXTENSIONS):
        raise MeshError(Message("{} is not a LAS or LAZ file (.las, .laz, .copc.laz)", os.path.basename(path)))
    # LAZ 1.4 compresses fields in separate layers: decode only those read here
    wanted = laspy.DecompressionSelection
    # lazrs decompresses the chunks of a LAZ on every core: 0.27 s against 0.43 s per 1.25M points here
    backend = laspy.LazBackend.LazrsParallel if laspy.LazBackend.LazrsParallel.is_available() else None
    try:
        return laspy.open(
            path,
            laz_backend=backend,
            decompression_selection=wanted.XY_RETURNS_CHANNEL | wanted.Z | wanted.CLASSIFICATION,
        )
    except MemoryError:
        raise
    except Exception as exc:  # laspy raises several types on a bad header
        raise MeshError(
            Message("Cannot read {}: it is not a valid LAS/LAZ file ({})", os.path.basename(path), exc)
        ) from exc


def _check_extent_overlaps(header, extent, name):
    xmin, ymin, xmax, ymax = extent
    (x0, y0, _), (x1, y1, _) = header.mins, header.maxs
    if xmin > x1 or xmax < x0 or ymin > y1 or ymax < y0:
        raise MeshError(
            Message(
                "The extent ({:.2f}, {:.2f}) – ({:.2f}, {:.2f}) misses the data of {}, which covers "
                "({:.2f}, {:.2f}) – ({:.2f}, {:.2f})",
                xmin,
                ymin,
                xmax,
                ymax,
                name,
                x0,
                y0,
                x1,
                y1,
            )
        )


def inside_extent(xyz: np.ndarray, extent: Tuple[float, float, float, float]) -> np.ndarray:
    """Mask of the points (n, 3) whose XY lies inside extent (xmin, ymin, xmax, ymax), borders included."""
    xmin, ymin, xmax, ymax = extent
    x, y = xyz[:, 0], xyz[:, 1]
    return (x >= xmin) & (x <= xmax) & (y >= ymin) & (y <= ymax)


def _chunks(reader, chunk_points, name, total):
    """The reader's chunks; MeshError when one cannot be decoded (corrupt or truncated data)."""
    chunks = reader.chunk_iterator(chunk_points)
    read = 0
    while True:
        try:
            chunk = next(chunks, None)
        except MemoryError:
            raise
        except Exception as exc:  # lazrs / laspy errors on corrupt or truncated data
            raise MeshError(
                Message(
                    "{} is corrupt or truncated: reading failed after {:,} of {:,} points ({})", name, read, total, exc
                )
            ) from exc
        if chunk is None or len(chunk) == 0:
            return
        read += len(chunk)
        yield chunk


def _scaled(chunk, select, scale, offset):
    """(k, 3) float64 coordinates of the selected points of a chunk."""
    xyz = np.empty((int(select.sum()), 3))
    for axis, raw in enumerate((chunk.X, chunk.Y, chunk.Z)):
        xyz[:, axis] = np.asarray(raw)[select] * scale[axis] + offset[axis]
    return xyz


def _no_class_points(name, wanted_names, histogram):
    present = np.flatnonzero(histogram)
    held = "; ".join(f"class {class_label(c)}: {histogram[c]:,}" for c in present) or Message("no points at all")
    return MeshError(Message("{} has no point of class {}. It holds {}", name, wanted_names, held))


LAZ_VARIABLE_CHUNKS = 0xFFFFFFFF


def _records_held(reader, path):
    """The points an uncompressed LAS holds by its size (between the point data and any EVLR), or None."""
    header = reader.header
    if header.are_points_compressed:
        return None  # LAZ: known only once decompressed
    end = header.start_of_first_evlr or os.path.getsize(path)
    return max(end - header.offset_to_point_data, 0) // header.point_format.size


def _laz_points_bound(reader, path):
    """The most points a LAZ of this size can hold, or None when its chunks are of varying size.

    Each chunk of the LASzip record's chunk size starts with one point stored whole.
    """
    import laspy

    record = next((vlr for vlr in reader.header.vlrs if isinstance(vlr, laspy.vlrs.known.LasZipVlr)), None)
    data = getattr(record, "record_data", b"")
    chunk = int.from_bytes(data[12:16], "little") if len(data) >= 16 else LAZ_VARIABLE_CHUNKS
    if chunk in (0, LAZ_VARIABLE_CHUNKS):
        return None
    data_bytes = max(os.path.getsize(path) - reader.header.offset_to_point_data, 0)
    return (data_bytes // reader.header.point_format.size) * chunk


def _check_point_count(reader, path):
    """The header's point count, made what an uncompressed file holds; MeshError when it holds fewer.

    Returns the count the header announced.
    """
    header = reader.header
    announced = int(header.point_count)
    held = _records_held(reader, path)
    wrong = Message(
        "{} is truncated or its header is wrong: the header announces {:,} points", os.path.basename(path), announced
    )
    size = os.path.getsize(path)
    if held is not None and held < announced:
        raise MeshError(
            Message("{} of {} bytes, but the file holds {:,} ({:,} bytes)", wrong, header.point_format.size, held, size)
        )
    bound = _laz_points_bound(reader, path) if held is None else None
    if bound is not None and bound < announced:
        raise MeshError(Message("{}, but a LAZ file of {:,} bytes holds {:,} at the most", wrong, size, bound))
    if held is not None and held > announced:
        header.point_count = held  # laspy reads as many points as the header's count
    return announced


def read_class_points(
    path: str,
    classes: Iterable[int] = (GROUND,),
    extent: Optional[Tuple[float, float, float, float]] = None,
    chunk_points: int = CHUNK_POINTS,
    progress: Optional[Progress] = None,
    is_canceled: Optional[CancelCheck] = None,
    allow_empty: bool = False,
) -> ClassPoints:
    """Coordinates (n, 3) float64 of the points of the given classes, optionally inside extent (xmin, ymin, xmax, ymax).

    Raises MeshError for a missing, corrupt or truncated file, and, unless
    allow_empty (a neighbour tile's halo may hold none), for no point of the
    classes (naming the classes the file does hold) and for an extent that
    holds none of them.
    """
    report = progress or (lambda fraction: None)
    name = os.path.basename(path)
    codes = sorted({int(c) for c in classes})
    if not codes or codes[0] < 0 or codes[-1] > 255:
        raise MeshError(Message("Point classes must be codes from 0 to 255, not {}", list(classes)))
    wanted = np.zeros(256, dtype=bool)
    wanted[codes] = True
    histogram = np.zeros(256, dtype=np.int64)
    kept = []
    read = in_classes = 0
    with _open(path) as reader:
        header = reader.header
        announced = _check_point_count(reader, path)
        total = int(header.point_count)
        check_memory(total, BYTES_PER_POINT_TRIANGULATE, Message("Triangulating {} ({:,} points)", name, total))
        if extent is not None and not allow_empty:
            _check_extent_overlaps(header, extent, name)
        scale, offset = np.asarray(header.scales), np.asarray(header.offsets)
        for chunk in _chunks(reader, chunk_points, name, total):
            read += len(chunk)
            classification = np.asarray(chunk.classification, dtype=np.uint8)
            histogram += np.bincount(classification, minlength=256)
            xyz = _scaled(chunk, wanted[classification], scale, offset)
            in_classes += len(xyz)
            kept.append(xyz if extent is None else xyz[inside_extent(xyz, extent)])
            report(read / max(total, 1))
            check_canceled(is_canceled)
        if read < total:
            raise MeshError(
                Message("{} is truncated: it holds {:,} of the {:,} points its header announces", name, read, total)
            )

    xyz = np.concatenate(kept) if kept else np.empty((0, 3))
    if allow_empty:
        return ClassPoints(xyz=xyz, points_read=read, points_in_classes=in_classes)
    wanted_names = ", ".join(class_label(c) for c in codes)
    if in_classes == 0:
        raise _no_class_points(name, wanted_names, histogram)
    if len(xyz) == 0:
        raise MeshError(
            Message("None of the {:,} points of class {} in {} lies inside the extent", in_classes, wanted_names, name)
        )
    return ClassPoints(xyz=xyz, points_read=read, points_in_classes=in_classes, header_points=announced)
