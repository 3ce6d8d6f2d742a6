"""Builders and probes shared by several test modules (test modules do not import each other)."""

import functools
import json
import os
import stat
import subprocess

import numpy as np
import pytest
from scipy.spatial import Delaunay

from synthetic import terrace_quarry_terrain
from tests import PLUGIN_PATH, ROOT
from tin_edge_detection.core.decimate import BOUNDARY_WEIGHT, EXT_LIBS
from tin_edge_detection.core.region.job import TileParams
from tin_edge_detection.core.workers.interpreter import find_interpreter

# the real samples: ../shared/data beside the repository, or where TINEDGES_SHARED_DATA says
SHARED_DATA = os.environ.get("TINEDGES_SHARED_DATA") or os.path.join(os.path.dirname(ROOT), "shared", "data")
WHEELHOUSE = os.path.join(ROOT, "build", "wheelhouse")
SYSTEM_PYTHON = "/usr/bin/python3"
SJTSK = (-600000.0, -1200000.0)  # S-JTSK (EPSG:5514) coordinates, negative and large
REAL_SAMPLES = sorted(
    name for name in (os.listdir(SHARED_DATA) if os.path.isdir(SHARED_DATA) else []) if name.endswith((".las", ".laz"))
) or ["isprs_samp53_quarry_utm32.laz"]


# ---------------------------------------------------------------- meshes and TINs


def hundred_k_mesh():
    """A 100,352-face terrace-and-quarry TIN whose minimum corner is the origin."""
    vertices, faces = terrace_quarry_terrain(size=224.0, spacing=1.0)
    vertices[:, 2] -= vertices[:, 2].min()
    return vertices, faces


def jittered_grid(nx, ny, spacing=1.0, jitter=0.3, seed=0, origin=(0.0, 0.0)):
    rng = np.random.default_rng(seed)
    xx, yy = np.meshgrid(np.arange(nx) * spacing, np.arange(ny) * spacing)
    xy = np.column_stack([xx.ravel(), yy.ravel()]) + rng.uniform(-jitter, jitter, (nx * ny, 2)) * spacing
    z = 100.0 + np.sin(xy[:, 0] / 7.0) * 5.0 + rng.normal(0.0, 0.1, nx * ny)
    return np.column_stack([xy + origin, z])


def face_set(faces):
    return {tuple(f) for f in np.sort(faces, axis=1).tolist()}


def scipy_faces(vertices):
    return Delaunay(vertices[:, :2] - vertices[:, :2].min(axis=0)).simplices


def xy_cross(vertices, faces):
    local = vertices[:, :2] - vertices[:, :2].min(axis=0)
    a, b, c = local[faces[:, 0]], local[faces[:, 1]], local[faces[:, 2]]
    return (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])


def scipy_tin(path):
    """Ground points triangulated by scipy (Qhull), each face turned counter-clockwise."""
    import laspy
    from scipy.spatial import Delaunay

    cloud = laspy.read(path)
    ground = np.asarray(cloud.classification) == 2
    xyz = np.column_stack([cloud.x, cloud.y, cloud.z])[ground]
    xyz = xyz[np.unique(xyz[:, :2], axis=0, return_index=True)[1]]
    faces = Delaunay(xyz[:, :2] - xyz[:, :2].min(axis=0)).simplices.astype(np.int64)
    d = xyz[:, :2] - xyz[:, :2].min(axis=0)
    a, b, c = d[faces[:, 0]], d[faces[:, 1]], d[faces[:, 2]]
    clockwise = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]) < 0
    faces[clockwise] = faces[clockwise][:, ::-1]
    return xyz, faces


def mesh_and_cloud(folder, mesh, cloud_size, cloud_spacing):
    """A mesh (vertices, faces) as a PLY in EPSG:32632 and a synthetic LAZ there: {"mesh": path, "cloud": path}."""
    from synthetic import write_synthetic_las
    from tin_edge_detection.core.mesh_io import write_ply

    paths = {"mesh": str(folder / "terrain.ply"), "cloud": str(folder / "survey.laz")}
    write_ply(paths["mesh"], *mesh, "EPSG:32632")
    write_synthetic_las(
        paths["cloud"], size=cloud_size, spacing=cloud_spacing, origin=(450000.0, 5400000.0), epsg=32632
    )
    return paths


# ---------------------------------------------------------------- the worker process


# the plugin's default decimation as MeshLab's filter arguments, for the independent run (direct_pymeshlab)
DEFAULT_QECD = {"preserveboundary": False, "boundaryweight": BOUNDARY_WEIGHT, "preservenormal": True}


def direct_pymeshlab(tmp_path, vertices, faces, steps, **common):
    """Decimate with pymeshlab directly, independently of core.decimate, in a plain /usr/bin/python3.

    steps: one dict of filter arguments per level; common: arguments of every level
    (the rest are pymeshlab's own defaults, which are MeshLab's).
    """
    if not os.path.isfile(SYSTEM_PYTHON):
        pytest.skip(f"{SYSTEM_PYTHON} is needed for the independent pymeshlab run")
    source, result = tmp_path / "direct-in.npz", tmp_path / "direct-out.npz"
    np.savez(source, vertices=vertices, faces=faces)
    script = (
        "import json, sys\n"
        "import numpy as np\n"
        "import pymeshlab\n"
        "data = np.load(sys.argv[1])\n"
        "mesh_set = pymeshlab.MeshSet()\n"
        "mesh_set.add_mesh(pymeshlab.Mesh(data['vertices'], data['faces'].astype(np.int32)))\n"
        "out = {}\n"
        "for k, step in enumerate(json.loads(sys.argv[3])):\n"
        "    mesh_set.meshing_decimation_quadric_edge_collapse(**step, **json.loads(sys.argv[4]))\n"
        "    out[f'v{k}'] = mesh_set.current_mesh().vertex_matrix()\n"
        "    out[f'f{k}'] = mesh_set.current_mesh().face_matrix()\n"
        "np.savez(sys.argv[2], **out)\n"
    )
    done = subprocess.run(
        [SYSTEM_PYTHON, "-c", script, str(source), str(result), json.dumps(steps), json.dumps(common)],
        capture_output=True,
        text=True,
        env={"PATH": os.environ.get("PATH", ""), "PYTHONPATH": EXT_LIBS},
    )
    assert done.returncode == 0, done.stderr
    with np.load(result) as data:
        return [(data[f"v{k}"], data[f"f{k}"]) for k in range(len(steps))]


def worker_children():
    """PIDs of this process's children that run the decimation worker (Linux /proc)."""
    pids = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as handle:
                parent = int(handle.read().rsplit(")", 1)[1].split()[1])
            with open(f"/proc/{entry}/cmdline", "rb") as handle:
                command = handle.read()
        except (OSError, ValueError, IndexError):
            continue
        if parent == os.getpid() and b"worker.py" in command:
            pids.append(int(entry))
    return pids


def fake_python(folder, name, job_code, check_too=False):
    """A test double of the interpreter: real Python for the version probe (and for --check unless
    check_too), and `job_code` (Python without single quotes) instead of the worker's job."""
    real = find_interpreter()
    path = os.path.join(folder, name)
    check = "" if check_too else f'case "$2" in --check) exec "{real}" "$@";; esac\n'
    with open(path, "w") as handle:
        handle.write(
            f'#!/bin/sh\ncase "$1" in -c) exec "{real}" "$@";; esac\n{check}exec "{real}" -c \'{job_code}\' "$@"\n'
        )
    os.chmod(path, os.stat(path).st_mode | stat.S_IEXEC)
    return path


# a worker that dies like a segfaulting pymeshlab, after it has started to report
CRASHING_JOB = (
    'import os, sys; print("PROGRESS 0.0", flush=True); '
    'sys.stderr.write("simulated crash inside pymeshlab\\n"); sys.stderr.flush(); os.abort()'
)
# the real worker, in a Python where pymeshlab cannot be imported
NO_PYMESHLAB = (
    'import runpy, sys; sys.modules["pymeshlab"] = None; sys.argv = sys.argv[1:]; '
    'runpy.run_path(sys.argv[0], run_name="__main__")'
)


# ---------------------------------------------------------------- tiles (test_core_region, test_alg_tiled_workflow)

IGN = "ignlidarhd_0292_6833_decimated_LA93.laz"
QUARRY = "isprs_samp53_quarry_utm32.laz"
# the seam test's triangulation: the defaults (50 m halo, the hull peeled, no maximum edge length), as the single run's
SEAM_PARAMS = TileParams()


def edge_keys(start, end):
    """Each edge as its two XY(Z) end points in sorted order, for set comparison."""
    return [tuple(sorted((tuple(a), tuple(b)))) for a, b in zip(np.asarray(start).tolist(), np.asarray(end).tolist())]


def single_run_edges(path, params):
    """The edges of one run on the whole file, as the tiles' parameters make them: {edge_keys key: angle}."""
    from tin_edge_detection.core.dihedral import dihedral_angles
    from tin_edge_detection.core.hysteresis import select_hysteresis
    from tin_edge_detection.core.pointcloud import read_class_points
    from tin_edge_detection.core.triangulate import triangulate

    tin = triangulate(
        read_class_points(path, params.classes).xyz,
        max_edge_length=params.max_edge_length,
        peel_hull_faces=params.peel_hull,
    )  # as core.region.job triangulates a tile
    table = dihedral_angles(tin.vertices, tin.faces)
    if params.low > 0:
        mask = select_hysteresis(table, params.threshold, params.low, params.convexity)
    else:
        mask = table.select(params.threshold, params.convexity)
    ev = table.edge_vertices[mask]
    return dict(zip(edge_keys(tin.vertices[ev[:, 0]], tin.vertices[ev[:, 1]]), table.angle_deg[mask]))


def table_rows(layer):
    """Every feature's attributes of a table layer, in order."""
    return [feature.attributes() for feature in layer.getFeatures()]


# ---------------------------------------------------------------- real samples and qgis_process


def shared_sample(name):
    """Path of a real sample in ../shared/data, or skip the test with the reason."""
    path = os.path.join(SHARED_DATA, name)
    if not os.path.isfile(path):
        pytest.skip(f"real sample {name} not available ({SHARED_DATA} is absent)")
    return path


def qgis_process_env():
    return {**os.environ, "QGIS_PLUGINPATH": PLUGIN_PATH, "QT_QPA_PLATFORM": "offscreen"}


def enable_plugin():
    """Enable the plugin for qgis_process if it is not yet (enabling twice is an error); its environment.

    Asked once per test session: each `qgis_process plugins` call is a QGIS start-up.
    """
    _enable_plugin_once()
    return qgis_process_env()


@functools.cache
def _enable_plugin_once():
    """List, then enable if needed, under a lock: threads and xdist workers share one QGIS profile."""
    import fcntl
    import subprocess
    import tempfile

    env = qgis_process_env()
    with open(os.path.join(tempfile.gettempdir(), "tin_edge_detection-plugins-enable.lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        listing = subprocess.run(["qgis_process", "plugins"], env=env, capture_output=True, text=True).stdout
        if "* tin_edge_detection" not in listing:
            subprocess.run(
                ["qgis_process", "plugins", "enable", "tin_edge_detection"], env=env, check=True, capture_output=True
            )


def run_qgis_process(algorithm, params, timeout=600, memory_limit=None):
    """Run `qgis_process --json run ALGORITHM -- KEY=VALUE…` headless; returns (returncode, results, stderr).

    memory_limit (bytes of address space) keeps a run that would take the machine's memory from doing so.
    """
    import json
    import resource
    import subprocess

    def limit_memory():
        resource.setrlimit(resource.RLIMIT_AS, (memory_limit, memory_limit))

    env = enable_plugin()
    args = [f"{key}={value}" for key, value in params.items()]
    proc = subprocess.run(
        ["qgis_process", "--json", "run", algorithm, "--", *args],
        env=env,
        capture_output=True,
        text=True,
        timeout=timeout,
        preexec_fn=limit_memory if memory_limit else None,
    )
    results = {}
    if proc.returncode == 0:
        results = json.loads(proc.stdout[proc.stdout.index("{") :])["results"]
    return proc.returncode, results, proc.stderr


# ---------------------------------------------------------------- the shipped model

# its texts in Slovak, as the model's dialog and the modeler show them
SLOVAK_INPUTS = {
    "pointcloud": (
        "Mračno bodov (LAS/LAZ)",
        "Mračno bodov LAS, LAZ alebo COPC; jeho body terénu (trieda 2) sa striangulujú.",
    ),
    "levels": (
        "Postupnosť úrovní",
        "Úrovne decimácie: cieľové počty trojuholníkov alebo podiely (menšie ako 1) predchádzajúcej úrovne. "
        "Prispôsobte ju veľkosti vstupu: posledná úroveň by mala mať niekoľko stoviek trojuholníkov (každý krok "
        "0,2 ponechá pätinu).",
    ),
    "threshold": (
        "Prahová hodnota uhla (stupne)",
        "Na každej úrovni sa detegujú hrany, ktorých uhol medzi normálami je väčší ako táto hodnota; "
        "v histogramoch je vyznačená.",
    ),
}
SLOVAK_OUTPUTS = {
    "ground_tin": "TIN terénu",
    "level_meshes": "Siete úrovní",
    "level_summary": "Súhrn úrovní",
    "edges": "Hrany",
    "histogram_report": "Správa s histogramami",
}
SLOVAK_STEPS = {
    "triangulate": "Triangulácia",
    "hierarchy": "Hierarchia hrán",
}


def run_in_one_qgis(runs, memory_limit=None, timeout=600):
    """Refused runs [(algorithm, params)] in one QGIS process, each as qgis_process makes it (string values, the
    plugin loaded from its folder); [(succeeded, results, log and error)] in order (tests/one_qgis.py)."""
    import resource
    import tempfile

    def limit_memory():
        resource.setrlimit(resource.RLIMIT_AS, (memory_limit, memory_limit))

    with tempfile.NamedTemporaryFile("w", suffix=".json", encoding="utf-8", delete=False) as handle:
        json.dump([[algorithm, {k: str(v) for k, v in params.items()}] for algorithm, params in runs], handle)
    try:
        proc = subprocess.run(
            [SYSTEM_PYTHON, os.path.join(ROOT, "tests", "one_qgis.py"), PLUGIN_PATH, handle.name],
            env=qgis_process_env(),
            capture_output=True,
            text=True,
            timeout=timeout,
            preexec_fn=limit_memory if memory_limit else None,
        )
    finally:
        os.unlink(handle.name)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return [tuple(outcome) for outcome in json.loads(proc.stdout.strip().splitlines()[-1])]


def project_context(crs):
    """A processing context whose project has the CRS `crs` (None: no CRS)."""
    from qgis.core import QgsCoordinateReferenceSystem, QgsProcessingContext, QgsProject

    project = QgsProject()
    project.setCrs(QgsCoordinateReferenceSystem(crs) if crs else QgsCoordinateReferenceSystem())
    context = QgsProcessingContext()
    context.setProject(project)
    context.keep = project  # the context holds a bare pointer to it
    return context
