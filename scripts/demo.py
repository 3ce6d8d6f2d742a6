"""`make demo`: the plugin's workflow headless through qgis_process, on a built-in sample."""
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLUGIN_PATH = os.path.join(ROOT, "build", "qgis-plugins")
OUT = os.path.join(ROOT, "demo-output")
sys.path.insert(0, PLUGIN_PATH)

ENV = {**os.environ, "QGIS_PLUGINPATH": PLUGIN_PATH, "QT_QPA_PLATFORM": "offscreen"}


def qgis_process(algorithm, **params):
    args = [f"{key}={value}" for key, value in params.items()]
    print(f"$ qgis_process run {algorithm} -- {' '.join(args)}", flush=True)
    proc = subprocess.run(["qgis_process", "--json", "run", algorithm, "--", *args],
                          env=ENV, capture_output=True, text=True)
    if proc.returncode != 0:
        sys.exit(f"{algorithm} failed:\n{proc.stderr}{proc.stdout}")
    return json.loads(proc.stdout[proc.stdout.index("{"):])["results"]


def enable_plugin():
    listing = subprocess.run(["qgis_process", "plugins"], env=ENV, capture_output=True, text=True).stdout
    if "* tin_edge_detection" not in listing:
        subprocess.run(["qgis_process", "plugins", "enable", "tin_edge_detection"], env=ENV, check=True,
                       capture_output=True)


def main():
    from tin_edge_detection.core import synthetic
    from tin_edge_detection.core.mesh_io import write_ply

    os.makedirs(OUT, exist_ok=True)
    enable_plugin()
    mesh = os.path.join(OUT, "terrace_quarry_tin.ply")
    vertices, faces = synthetic.terrace_quarry_terrain()
    # a UTM 32N position, so the outputs carry a real CRS
    write_ply(mesh, vertices + [450000.0, 5400000.0, 0.0], faces, "EPSG:32632")
    print(f"Built-in terrace-and-quarry TIN: {len(vertices):,} vertices, {len(faces):,} faces -> {mesh}")

    edges = qgis_process(
        "tinedges:detectedges", INPUT=mesh, THRESHOLD=30, EDGES=os.path.join(OUT, "edges.gpkg"),
        FACES=os.path.join(OUT, "edge_faces.gpkg"), OUTPUT_DXF=os.path.join(OUT, "edges.dxf"),
    )
    lines = qgis_process(
        "tinedges:detectedges", INPUT=mesh, THRESHOLD=30, MERGE_LINES="true", MIN_LINE_LENGTH=20,
        EDGES=os.path.join(OUT, "breaklines.gpkg"),
    )
    print()
    print(f"{'interior edges':<28}{edges['INTERIOR_EDGES']:>12,}")
    print(f"{'edges above 30°':<28}{edges['SELECTED_EDGES']:>12,}  ({edges['SELECTED_PERCENT']:.2f} %)")
    print(f"{'breaklines ≥ 20 m':<28}{lines['OUTPUT_FEATURES']:>12,}")
    print(f"\nOutputs in {OUT}: {', '.join(sorted(os.listdir(OUT)))}")


if __name__ == "__main__":
    main()
