"""`make demo`: the paper's whole workflow headless through qgis_process, on a built-in sample.

Points -> ground TIN -> QECD levels -> edges per level with their persistence
-> angle histograms, plus the breaklines, faces, DXF and OBJ of the finest level.
The sample is ../shared/data/isprs_samp53_quarry_utm32.laz when present, else a
synthetic terrace-and-quarry survey made here (synthetic/).
"""

import csv
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLUGIN_PATH = os.path.join(ROOT, "build", "qgis-plugins")
OUT = os.path.join(ROOT, "demo-output")
QUARRY = os.path.join(os.path.dirname(ROOT), "shared", "data", "isprs_samp53_quarry_utm32.laz")
LEVELS = "1000000, 0.2, 0.2, 0.2, 0.2"  # the paper's sequence; the first target is capped at the TIN's size
sys.path.insert(0, PLUGIN_PATH)
sys.path.append(ROOT)  # for synthetic, the built-in sample

ENV = {**os.environ, "QGIS_PLUGINPATH": PLUGIN_PATH, "QT_QPA_PLATFORM": "offscreen"}


def qgis_process(algorithm, **params):
    args = [f"{key}={value}" for key, value in params.items()]
    print(f"$ qgis_process run {algorithm} -- {' '.join(args)}", flush=True)
    proc = subprocess.run(
        ["qgis_process", "--json", "run", algorithm, "--", *args], env=ENV, capture_output=True, text=True
    )
    if proc.returncode != 0:
        sys.exit(f"{algorithm} failed:\n{proc.stderr}{proc.stdout}")
    return json.loads(proc.stdout[proc.stdout.index("{") :])["results"]


def enable_plugin():
    listing = subprocess.run(["qgis_process", "plugins"], env=ENV, capture_output=True, text=True).stdout
    if "* tin_edge_detection" not in listing:
        subprocess.run(
            ["qgis_process", "plugins", "enable", "tin_edge_detection"], env=ENV, check=True, capture_output=True
        )


def sample():
    """(point cloud path, description, threshold): the quarry as the paper used 35° for its quarry."""
    if os.path.isfile(QUARRY):
        return QUARRY, "ISPRS sample 53, a quarry with benches (../shared/data)", 35
    from synthetic import write_synthetic_las

    path = os.path.join(OUT, "synthetic_terrace_quarry.laz")
    write_synthetic_las(path, origin=(450000.0, 5400000.0), epsg=32632)
    return path, "built-in synthetic terraces and quarry (synthetic/)", 30


def print_table(rows, threshold):
    """The summary as the paper's Tab. 3 and Tab. 5 read: one column per level."""
    print(f"\n{'levels':<22}" + "".join(f"{row['level']:>12}" for row in rows))
    lines = [
        ("faces", "faces", "{:,}"),
        ("vertices", "vertices", "{:,}"),
        ("total edges", "interior_edges", "{:,}"),
        (f"edges > {threshold}°", "edges_above", "{:,}"),
        ("% above", "percent_above", "{:.2f}"),
        ("folded faces", "folded_faces", "{:,}"),
        ("% of level 1 persist", "persist_percent", "{:.1f}"),
        ("% by chance", "chance_percent", "{:.1f}"),
    ]
    for label, key, form in lines:
        print(
            f"{label:<22}"
            + "".join(f"{form.format(float(row[key]) if '.' in form else int(row[key])):>12}" for row in rows)
        )


def main():
    os.makedirs(OUT, exist_ok=True)
    enable_plugin()
    cloud, description, threshold = sample()
    print(f"Sample: {description}\n  {cloud}")

    tin = qgis_process("tinedges:triangulateground", INPUT=cloud, OUTPUT=os.path.join(OUT, "ground_tin.ply"))
    print(
        f"  ground TIN: {tin['VERTICES']:,} vertices, {tin['FACES']:,} faces from {tin['POINTS_KEPT']:,} "
        f"of {tin['POINTS_READ']:,} points"
    )

    summary_path = os.path.join(OUT, "level_summary.csv")
    hierarchy = qgis_process(
        "tinedges:edgehierarchy",
        INPUT=tin["OUTPUT"],
        LEVELS=LEVELS,
        THRESHOLD=threshold,
        LEVELS_FOLDER=os.path.join(OUT, "levels"),
        EDGES=os.path.join(OUT, "edges_all_levels.gpkg"),
        SUMMARY=summary_path,
        REPORT=os.path.join(OUT, "angle_histograms.html"),
    )
    finest = qgis_process(
        "tinedges:detectedges",
        INPUT=tin["OUTPUT"],
        THRESHOLD=threshold,
        MERGE_LINES="true",
        MIN_LINE_LENGTH=10,
        EDGES=os.path.join(OUT, "breaklines.gpkg"),
        FACES=os.path.join(OUT, "edge_faces.gpkg"),
        OUTPUT_OBJ=os.path.join(OUT, "edge_faces.obj"),
        OUTPUT_DXF=os.path.join(OUT, "breaklines.dxf"),
    )
    with open(summary_path, newline="", encoding="utf-8") as handle:
        rows = list(csv.DictReader(handle))
    print_table(rows, threshold)
    print(
        f"\n{hierarchy['PERSISTENT_EDGES']:,} of {hierarchy['FINEST_EDGES']:,} level-1 edges persist to level "
        f"{hierarchy['LEVEL_COUNT']}; {finest['OUTPUT_FEATURES']:,} breaklines of 10 m or more at level 1."
    )
    print(f"\nOutputs in {OUT}:")
    for name in sorted(os.listdir(OUT)):
        print(f"  {name}")


if __name__ == "__main__":
    main()
