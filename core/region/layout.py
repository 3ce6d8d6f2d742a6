"""The tile layout of a region: each tile's bounds from its LAS/LAZ header, its core, its halo.

The input is a folder of tiles, a list of files, or a virtual point cloud
(.vpc, the STAC-like JSON that QGIS writes). Bounds come from the headers (or
the .vpc's proj:bbox), never from the file names.

Each tile owns a core: half-open boxes [x0, x1) x [y0, y1) that share their
cuts with the neighbours, so that every point of the plane lies in at most one
core (an edge belongs to the tile that holds its midpoint, and a seam edge is
kept exactly once). A cut lies midway between the facing header bounds of two
neighbours (headers hold the points' extremes, so there is a small gap between
them); the outer sides of the region are open to infinity.
"""

import json
import os
from dataclasses import dataclass
from typing import List, Optional, Sequence, Tuple, Union

import numpy as np

from ..errors import MeshError
from ..i18n import Message
from ..pointcloud import LAS_EXTENSIONS

VPC_EXTENSION = ".vpc"
# header bounds of two neighbours closer than this share of the smaller tile's size face one cut
CUT_GAP_SHARE = 0.25


@dataclass(frozen=True)
class Tile:
    name: str  # the file name without its extension, unique in the layout
    path: str
    bounds: Tuple[float, float, float, float]  # (xmin, ymin, xmax, ymax) of its points, from the header
    points: int  # every point of the file, from the header
    core: Optional[Tuple[float, float, float, float]] = None  # (x0, y0, x1, y1), half-open, +-inf outwards


def _las_files(folder):
    names = sorted(n for n in os.listdir(folder) if n.lower().endswith(LAS_EXTENSIONS))
    if not names:
        raise MeshError(Message("The folder {} holds no LAS or LAZ file", folder))
    return [os.path.join(folder, n) for n in names]


def _header_tile(path):
    import laspy

    if not os.path.isfile(path):
        raise MeshError(Message("Tile not found: {}", path))
    try:
        with laspy.open(path) as reader:
            header = reader.header
            (x0, y0, _), (x1, y1, _) = header.mins, header.maxs
            count = int(header.point_count)
    except Exception as exc:  # laspy raises several types on a bad header
        raise MeshError(Message("Cannot read the header of {}: {}", os.path.basename(path), exc)) from exc
    bounds = (float(x0), float(y0), float(x1), float(y1))
    if not (np.isfinite(bounds).all() and bounds[0] <= bounds[2] and bounds[1] <= bounds[3]):
        raise MeshError(
            Message(
                "The header of {} gives the bounds {}, which are not a box: the file is damaged, or was written "
                "without its bounds (rewrite it with its bounds, for example with PDAL)",
                os.path.basename(path),
                ", ".join(f"{value:g}" for value in bounds),
            )
        )
    return Tile(_tile_name(path), path, bounds, count)


def _tile_name(path):
    name = os.path.basename(path)
    for ending in (".copc.laz",) + LAS_EXTENSIONS:
        if name.lower().endswith(ending):
            return name[: -len(ending)]
    return name


def _vpc_tiles(path):
    """The tiles a virtual point cloud lists: asset hrefs (relative to the .vpc) and proj:bbox bounds.

    A feature without proj:bbox is measured from its file's header (the STAC
    bbox is in WGS 84 degrees, not in the points' CRS).
    """
    try:
        with open(path, encoding="utf-8") as handle:
            features = json.load(handle)["features"]
        if not isinstance(features, list):
            raise TypeError(f"its features are a {type(features).__name__}, not a list")
        return [_vpc_tile(path, feature) for feature in features]
    except MeshError:
        raise
    except (OSError, ValueError, KeyError, TypeError, AttributeError, IndexError) as exc:
        raise MeshError(
            Message("{} is not a virtual point cloud (a STAC JSON with features): {}", os.path.basename(path), exc)
        ) from exc


def _vpc_tile(path, feature):
    """The tile of one feature of a .vpc; the TypeError, ValueError … of a malformed one say what is wrong."""
    assets = feature.get("assets", {})
    href = next((a["href"] for a in assets.values() if "href" in a and "data" in a.get("roles", ["data"])), None)
    if href is None:
        raise MeshError(Message("A feature of {} has no data asset: {}", os.path.basename(path), feature.get("id")))
    if not isinstance(href, str):
        raise TypeError(f"the asset href {href!r} is not a path")
    tile_path = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(path)), href))
    box = feature.get("properties", {}).get("proj:bbox")
    if box is None:
        return _header_tile(tile_path)
    if not isinstance(box, list) or len(box) not in (4, 6):
        raise ValueError(f"proj:bbox {box!r} is not 4 or 6 numbers")
    half = len(box) // 2  # 2D (4 numbers) or 3D (6 numbers)
    bounds = (float(box[0]), float(box[1]), float(box[half]), float(box[half + 1]))
    if not all(np.isfinite(bounds)) or bounds[0] > bounds[2] or bounds[1] > bounds[3]:
        raise ValueError(f"proj:bbox {box!r} is not a box")
    count = int(feature.get("properties", {}).get("pc:count", 0))
    return Tile(_tile_name(tile_path), tile_path, bounds, count)


def read_layout(inputs: Union[str, Sequence[str]]) -> List[Tile]:
    """The tiles of folders, .vpc files and LAS/LAZ paths, each file once, with their cores; sorted by name."""
    inputs = [inputs] if isinstance(inputs, str) else list(inputs)
    tiles = []
    for item in inputs:
        if os.path.isdir(item):
            tiles += [_header_tile(path) for path in _las_files(item)]
        elif item.lower().endswith(VPC_EXTENSION):
            tiles += _vpc_tiles(item)
        else:
            tiles.append(_header_tile(item))
    if not tiles:
        raise MeshError(Message("No tile was given: a folder of LAS/LAZ tiles, a list of files or a .vpc"))
    # a file given twice, say by its folder's files and the folder's .vpc (a folder picked in the dialog), is one tile
    tiles = list({os.path.realpath(t.path): t for t in reversed(tiles)}.values())
    names = [t.name for t in tiles]
    repeated = sorted({n for n in names if names.count(n) > 1})
    if repeated:
        raise MeshError(Message("Tile names must be unique; these appear more than once: {}", ", ".join(repeated)))
    return with_cores(sorted(tiles, key=lambda t: t.name))


def _cuts(lows, highs, min_size):
    """Each low and high bound's cut: the middle of its cluster of nearby bounds; the outer ones infinite."""
    values = np.unique(np.r_[lows, highs])
    cluster = np.r_[0, np.cumsum(np.diff(values) > CUT_GAP_SHARE * min_size)]
    first = np.r_[0, np.flatnonzero(np.diff(cluster)) + 1]
    last = np.r_[first[1:] - 1, len(values) - 1]
    middle = 0.5 * (values[first] + values[last])
    middle[0], middle[-1] = -np.inf, np.inf
    cut = middle[cluster]
    return cut[np.searchsorted(values, lows)], cut[np.searchsorted(values, highs)]


def with_cores(tiles: Sequence[Tile]) -> List[Tile]:
    """The tiles with their cores set; MeshError when two cores overlap (tiles that cover each other)."""
    bounds = np.array([t.bounds for t in tiles], dtype=np.float64)
    size = np.maximum(bounds[:, 2:] - bounds[:, :2], 1e-9)
    x0, x1 = _cuts(bounds[:, 0], bounds[:, 2], size[:, 0].min())
    y0, y1 = _cuts(bounds[:, 1], bounds[:, 3], size[:, 1].min())
    cores = np.column_stack([x0, y0, x1, y1])
    overlap = _boxes_overlap(cores, cores, closed=False)
    np.fill_diagonal(overlap, False)
    if overlap.any():
        a, b = np.argwhere(overlap)[0]
        raise MeshError(
            Message(
                "Tiles {} and {} cover the same ground: a tiled run needs tiles that meet edge to edge "
                "(remove duplicates or buffered copies)",
                tiles[a].name,
                tiles[b].name,
            )
        )
    return [Tile(t.name, t.path, t.bounds, t.points, tuple(float(v) for v in core)) for t, core in zip(tiles, cores)]


def _boxes_overlap(a, b, closed=True):
    """(len(a), len(b)) bool: boxes (x0, y0, x1, y1) that intersect (closed), or share area (open)."""
    a, b = np.asarray(a, float)[:, None, :], np.asarray(b, float)[None, :, :]
    if closed:
        return (a[..., 0] <= b[..., 2]) & (b[..., 0] <= a[..., 2]) & (a[..., 1] <= b[..., 3]) & (b[..., 1] <= a[..., 3])
    return (a[..., 0] < b[..., 2]) & (b[..., 0] < a[..., 2]) & (a[..., 1] < b[..., 3]) & (b[..., 1] < a[..., 3])


def region_crs(tiles: Sequence[Tile]) -> str:
    """The CRS the tiles' headers share (WKT or "EPSG:n", "" when none says); MeshError when they differ."""
    from ..pointcloud import las_file_crs

    found = {}
    for tile in tiles:
        found.setdefault(las_file_crs(tile.path), tile.name)
    if len(found) > 1:
        named = "; ".join(f"{name}: {crs[:60] or 'none'}" for crs, name in found.items())
        raise MeshError(Message("The tiles are not all in one CRS ({}): reproject them to one first", named))
    return next(iter(found))


def region_bounds(tiles: Sequence[Tile]) -> Tuple[float, float, float, float]:
    bounds = np.array([t.bounds for t in tiles])
    return (*bounds[:, :2].min(axis=0), *bounds[:, 2:].max(axis=0))


def halo_box(tile: Tile, halo: float) -> Tuple[float, float, float, float]:
    """The box whose points the tile's triangulation takes: its own bounds widened by the halo (metres)."""
    x0, y0, x1, y1 = tile.bounds
    return (x0 - halo, y0 - halo, x1 + halo, y1 + halo)


def sources(tiles: Sequence[Tile], tile: Tile, halo: float) -> List[str]:
    """Paths of the tiles whose points reach into the tile's halo box, the tile itself first."""
    hits = _boxes_overlap([halo_box(tile, halo)], [t.bounds for t in tiles])[0]
    return [tile.path] + [t.path for t, hit in zip(tiles, hits) if hit and t.path != tile.path]


def in_core(xy: np.ndarray, core: Sequence[float]) -> np.ndarray:
    """(n,) bool: points (n, 2) inside the half-open core [x0, x1) x [y0, y1)."""
    x0, y0, x1, y1 = core
    return (xy[:, 0] >= x0) & (xy[:, 0] < x1) & (xy[:, 1] >= y0) & (xy[:, 1] < y1)
