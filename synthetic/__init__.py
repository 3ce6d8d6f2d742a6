"""Synthetic terrain with known edges, and LAS files of it, for the tests, the benchmarks and the demo.

A package of its own beside the plugin's, so that tests/ and bench/ both use it without importing each other,
and `make package` leaves it out of the zip.
"""

import os

import numpy as np

from tin_edge_detection.core.pointcloud import GEOKEY_PROJECTED, GROUND, HIGH_VEGETATION


def grid_mesh(x, y, z):
    """TIN of a height grid z (len(y), len(x)); each cell is split along the same diagonal."""
    xx, yy = np.meshgrid(np.asarray(x, float), np.asarray(y, float))
    vertices = np.column_stack([xx.ravel(), yy.ravel(), np.asarray(z, float).ravel()])
    nx = len(x)
    i, j = np.meshgrid(np.arange(nx - 1), np.arange(len(y) - 1))
    v00 = (j * nx + i).ravel()
    v10, v01, v11 = v00 + 1, v00 + nx, v00 + nx + 1
    faces = np.concatenate([np.column_stack([v00, v10, v11]), np.column_stack([v00, v11, v01])])
    return vertices, faces


def step_profile(x, steps):
    """Piecewise-linear heights: steps is a list of (x_start, x_end, rise) risers."""
    z = np.zeros_like(np.asarray(x, float))
    for x0, x1, rise in steps:
        z += rise * np.clip((x - x0) / (x1 - x0), 0.0, 1.0)
    return z


TERRACE_RISERS = ((30.0, 32.0, 2.5), (60.0, 62.0, 2.5), (90.0, 92.0, 2.5))
TERRACE_RIM_LINES = tuple(x for riser in TERRACE_RISERS for x in riser[:2])
BUMP_HALF_WIDTH = 1.0


def terraces_with_bumps(seed=3, bumps=30):
    """Three 2.5 m terrace risers (rim and toe lines at x = TERRACE_RIM_LINES) on a 120 × 80 m grid of
    1 m, `bumps` small pyramids (0.3 m high, 2 m wide) away from them, and 3 cm of noise.
    Returns (vertices, faces, bump centres [(x, y)])."""
    x, y = np.arange(0.0, 121.0), np.arange(0.0, 81.0)
    xx, yy = np.meshgrid(x, y)
    z = step_profile(xx, TERRACE_RISERS)
    rng = np.random.default_rng(seed)
    centres = []
    while len(centres) < bumps:
        bx, by = rng.integers(5, 116), rng.integers(5, 76)
        if min(abs(bx - line) for line in TERRACE_RIM_LINES) > BUMP_HALF_WIDTH + 4:
            centres.append((bx, by))
    for bx, by in centres:
        z += np.clip(0.3 - 0.3 * np.maximum(abs(xx - bx), abs(yy - by)) / BUMP_HALF_WIDTH, 0.0, None)
    z += rng.normal(0.0, 0.03, z.shape)
    vertices, faces = grid_mesh(x, y, z)
    return vertices, faces, centres


def terrace_quarry_terrain(size=400.0, spacing=2.0, noise=0.05, seed=7):
    """A vineyard-terrace slope beside a quarry with stepped benches.

    Terraces: 6 risers of 2.5 m over 2 m on the western half, running north-south.
    Quarry: a pit in the east with three 8 m benches and near-vertical walls.
    Noise: Gaussian height jitter (m), as on real ground points.
    """
    rng = np.random.default_rng(seed)
    x = np.arange(0.0, size + spacing / 2, spacing)
    y = np.arange(0.0, size + spacing / 2, spacing)
    xx, yy = np.meshgrid(x, y)
    half = size / 2
    risers = [(half * k / 7, half * k / 7 + 2.0, 2.5) for k in range(1, 7)]
    z = 150.0 + step_profile(xx, risers) + 0.01 * yy
    # quarry: rings of distance from the pit centre, each bench 8 m down over a 2 m wall
    r = np.hypot(xx - 0.72 * size, yy - 0.5 * size)
    for ring in (0.22, 0.15, 0.08):
        wall = ring * size
        z -= 8.0 * np.clip((wall - r) / 2.0, 0.0, 1.0)
    z += rng.normal(0.0, noise, z.shape) if noise else 0.0
    return grid_mesh(x, y, z)


def write_synthetic_las(
    path,
    size=400.0,
    spacing=2.0,
    jitter=0.3,
    vegetation_fraction=0.25,
    noise=0.05,
    origin=(0.0, 0.0),
    epsg=None,
    seed=7,
):
    """A LAS/LAZ survey of terrace_quarry_terrain: ground (class 2) plus high vegetation (class 5).

    Ground points are the terrain's grid vertices moved by up to jitter × spacing
    in X and Y (keeping their height), so the triangulation is unique; vegetation
    points stand 2–15 m above random ground points. origin shifts the coordinates
    into a national grid. Returns (ground, vegetation) coordinates as stored.
    """
    rng = np.random.default_rng(seed + 1)
    ground, _ = terrace_quarry_terrain(size, spacing, noise, seed)
    ground[:, :2] += rng.uniform(-jitter, jitter, (len(ground), 2)) * spacing + np.asarray(origin, float)
    canopy = rng.choice(len(ground), round(vegetation_fraction * len(ground)), replace=False)
    vegetation = ground[canopy] + np.column_stack(
        [
            rng.uniform(-0.4, 0.4, (len(canopy), 2)) * spacing,
            rng.uniform(2.0, 15.0, len(canopy)),
        ]
    )
    classes = np.r_[np.full(len(ground), GROUND), np.full(len(vegetation), HIGH_VEGETATION)]
    stored = write_las(path, np.vstack([ground, vegetation]), classes, epsg=epsg)
    return stored[: len(ground)], stored[len(ground) :]


def write_las(path, xyz, classification, epsg=None, scale=0.01):
    """Write points as LAS 1.4 (point format 6), or LAZ by the extension, for test, bench and demo data.

    The CRS goes into a GeoTIFF key record as a projected EPSG code. Returns the
    coordinates as stored, rounded to the scale.
    """
    import laspy

    xyz = np.asarray(xyz, dtype=np.float64)
    header = laspy.LasHeader(point_format=6, version="1.4")
    header.scales = np.full(3, scale)
    header.offsets = np.floor(xyz.min(axis=0)) if len(xyz) else np.zeros(3)
    if epsg:
        geokeys = laspy.vlrs.known.GeoKeyDirectoryVlr()
        geokeys.geo_keys_header.number_of_keys = 2
        model = laspy.vlrs.known.GeoKeyEntryStruct()
        model.id, model.count, model.value_offset = 1024, 1, 1  # GTModelTypeGeoKey: projected
        projected = laspy.vlrs.known.GeoKeyEntryStruct()
        projected.id, projected.count, projected.value_offset = GEOKEY_PROJECTED, 1, int(epsg)
        geokeys.geo_keys = [model, projected]
        header.vlrs.append(geokeys)
    las = laspy.LasData(header)
    las.x, las.y, las.z = xyz[:, 0], xyz[:, 1], xyz[:, 2]
    las.classification = np.asarray(classification, dtype=np.uint8)
    las.write(path)
    return np.column_stack([las.x, las.y, las.z])


def sliver_fan(n=21):
    """(n² + 1, 3) points: an n x n grid of 1 m with Z = 0.1 x, and an apex 0.3 below the middle of its south edge.

    The apex spans a fan of n - 1 triangles along the grid's edge; fan triangle i
    joins (i, 0), (i + 1, 0) and the apex, and its plan circumradius is b c / 0.6
    for its two long sides b and c.
    """
    xx, yy = np.meshgrid(np.arange(float(n)), np.arange(float(n)))
    grid = np.column_stack([xx.ravel(), yy.ravel(), 0.1 * xx.ravel()])
    return np.vstack([grid, [[(n - 1) / 2.0, -0.3, -1.0]]])


def rounded_rim(bend_per_node=10.0):
    """A 1 m grid mesh, 30 x 20 cells: flat to x = 10, turning down by bend_per_node at x = 10, 11 and 12."""
    x, y = np.arange(31.0), np.arange(21.0)
    slope = np.tan(np.radians(bend_per_node * np.clip(x - 10.0, 0.0, 3.0)))  # of the cell column from x - 1 to x
    z = -np.concatenate([[0.0], np.cumsum(slope[1:])])
    return grid_mesh(x, y, np.tile(z, (len(y), 1)))


def split_las(source, folder, parts=2, cuts=None):
    """Write the file's points as parts x parts LAZ tiles cut at round coordinates; their paths.

    cuts: ((x fractions), (y fractions)) of the bounds to cut at instead, for uneven tiles."""
    import laspy

    las = laspy.read(source)
    (x0, y0), (x1, y1) = las.header.mins[:2], las.header.maxs[:2]
    fx, fy = cuts or (np.linspace(0, 1, parts + 1)[1:-1],) * 2
    xs = np.floor(x0 + np.asarray(fx) * (x1 - x0))
    ys = np.floor(y0 + np.asarray(fy) * (y1 - y0))
    column, row = np.searchsorted(xs, las.x, side="right"), np.searchsorted(ys, las.y, side="right")
    paths = []
    for i in range(len(xs) + 1):
        for j in range(len(ys) + 1):
            tile = laspy.LasData(las.header)
            tile.points = las.points[(column == i) & (row == j)]
            paths.append(os.path.join(folder, f"tile_{i}_{j}.laz"))
            tile.write(paths[-1])
    return paths
