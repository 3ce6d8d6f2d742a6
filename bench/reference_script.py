"""The paper's reference script (edges.py of VeronikaH98/edge_detection), re-implemented for the benchmark.

Load, clean and the loop over `mesh.face_adjacency` are the published code, line for line:
the cost that matters is there. Every `mesh.faces[i]` makes a view of trimesh's
TrackedArray, whose __array_finalize__ marks the whole faces array dirty, so the next
`mesh.face_normals` read re-hashes all faces (blake2b, or xxhash when importable).

One difference: the script writes the shapefile with geopandas (shapely LineStrings,
GeoDataFrame.to_file), which is not installed here; this writes the same 3D lines with
GDAL's OGR bindings, one feature per edge. OBJ and DXF exports are left out, as in the
issue's `.shp`-only timings.
"""

import os
import time

import numpy as np
import trimesh


def angle_between_faces(mesh, face1, face2):
    try:
        normal1 = mesh.face_normals[face1]
        normal2 = mesh.face_normals[face2]
        dot_product = np.dot(normal1, normal2)
        dot_product = np.clip(dot_product, -1.0, 1.0)
        angle_rad = np.arccos(dot_product)
        angle_deg = np.degrees(angle_rad)
        return angle_deg
    except Exception as e:
        print(f"Error calculating angle between faces {face1} and {face2}: {e}")
        return 0


def remove_duplicates(mesh):
    try:
        # remove duplicate vertices
        mesh.merge_vertices()

        # remove duplicate faces
        unique_faces = mesh.unique_faces()
        mesh.update_faces(unique_faces)
    except Exception as e:
        print(f"Error removing duplicates: {e}")

    return mesh


def write_shapefile(path, vertices, shared_edges, crs):
    """Stands in for `GeoDataFrame(geometry=[LineString(...)], crs=crs).to_file(path)`."""
    from osgeo import ogr, osr

    ogr.UseExceptions()
    srs = osr.SpatialReference()
    srs.SetFromUserInput(crs)
    driver = ogr.GetDriverByName("ESRI Shapefile")
    if os.path.exists(path):
        driver.DeleteDataSource(path)
    source = driver.CreateDataSource(path)
    layer = source.CreateLayer(os.path.splitext(os.path.basename(path))[0], srs, ogr.wkbLineString25D)
    definition = layer.GetLayerDefn()
    for shared_edge in shared_edges:
        line = ogr.Geometry(ogr.wkbLineString25D)
        for x, y, z in vertices[shared_edge]:
            line.AddPoint(float(x), float(y), float(z))
        feature = ogr.Feature(definition)
        feature.SetGeometry(line)
        layer.CreateFeature(feature)
    source = None  # closes and flushes the files


def main(input, output_shp, threshold_angle, crs="EPSG:5514"):
    """Run the script's steps; returns the seconds of each step and the counts."""
    seconds = {}
    start = time.perf_counter()
    mesh = trimesh.load(input)
    if not hasattr(mesh, "faces") or not hasattr(mesh, "face_normals"):  # computes the normals once
        raise ValueError("Invalid mesh data. Ensure the input file contains a valid 3D mesh.")
    print(f"Loaded {len(mesh.vertices)} vertices and {len(mesh.faces)} faces.")
    mesh = remove_duplicates(mesh)
    print(f"After removing duplicates: {len(mesh.vertices)} vertices and {len(mesh.faces)} faces")
    seconds["load_clean"] = time.perf_counter() - start

    start = time.perf_counter()
    adjacency = mesh.face_adjacency
    seconds["adjacency"] = time.perf_counter() - start

    start = time.perf_counter()
    selected_faces = set()
    shared_edges = []

    # process each pair of adjacent faces
    for face1, face2 in adjacency:
        angle = angle_between_faces(mesh, face1, face2)
        if angle > threshold_angle:
            selected_faces.add(face1)
            selected_faces.add(face2)
            shared_edge = np.intersect1d(mesh.faces[face1], mesh.faces[face2])
            if len(shared_edge) == 2:
                shared_edges.append(shared_edge)
    seconds["loop"] = time.perf_counter() - start

    start = time.perf_counter()
    if not shared_edges:
        raise ValueError("No shared edges found between selected faces.")
    print(f"Selected {len(selected_faces)} faces.")
    mask = np.zeros(len(mesh.faces), dtype=bool)
    mask[list(selected_faces)] = True
    trimesh.Trimesh(vertices=mesh.vertices, faces=mesh.faces[mask])  # the script's selected_mesh
    np.unique(np.concatenate(shared_edges))  # the script's unused shared_edges_vertices
    write_shapefile(output_shp, mesh.vertices, shared_edges, crs)
    seconds["export"] = time.perf_counter() - start
    return {
        "seconds": seconds,
        "faces": len(mesh.faces),
        "adjacent_pairs": len(adjacency),
        "shared_edges": len(shared_edges),
        "hash": trimesh.caching.hash_fast.__name__,
    }
