"""A new user's path: the zip unzipped into a fresh QGIS profile, the Install button, then the model.

QGIS here is QGIS's own Python (/usr/bin/python3) with nothing beside the plugin: the test venv's ext-libs
are not on its path. Packages come from a local wheelhouse (the wheelhouse fixture of tests/conftest.py), offline.
"""

import configparser
import json
import os
import subprocess
import zipfile

import pytest

from tests.helpers import ROOT

QGIS_PYTHON = "/usr/bin/python3"
SCRIPT = os.path.join(ROOT, "tests", "fresh_qgis.py")
PINS = (
    "trimesh 5.2.4",
    "laspy 2.7.0",
    "lazrs 0.8.2",
    "startinpy 0.12.3",
    "pymeshlab 2025.7.post1",
    "fast-simplification 0.2.0",
)

pytestmark = pytest.mark.skipif(
    not os.path.exists(os.path.join(ROOT, ".git")), reason="make package archives the git HEAD"
)


@pytest.fixture(scope="module")
def config(tmp_path_factory):
    """QGIS's configuration root with one profile, 'default', holding only the unzipped plugin."""
    subprocess.run(["make", "-s", "package"], cwd=ROOT, check=True, capture_output=True)
    version = configparser.ConfigParser()
    version.read(os.path.join(ROOT, "metadata.txt"))
    archive = os.path.join(ROOT, "dist", f"tin_edge_detection-{version['general']['version']}.zip")
    root = tmp_path_factory.mktemp("qgis-config")
    plugins = root / "profiles" / "default" / "python" / "plugins"
    plugins.mkdir(parents=True)
    zipfile.ZipFile(archive).extractall(plugins)
    subprocess.run(
        ["qgis_process", "plugins", "enable", "tin_edge_detection"],
        check=True,
        capture_output=True,
        env=user_environment(root),
    )
    return root


def user_environment(config, **extra):
    """A user's environment: no test venv, no plugin path, no developer's ext-libs."""
    kept = {key: os.environ[key] for key in ("PATH", "HOME", "LANG", "TMPDIR") if key in os.environ}
    return {**kept, "QT_QPA_PLATFORM": "offscreen", "QGIS_CUSTOM_CONFIG_PATH": str(config), **extra}


def fresh_qgis(config, action, **extra):
    proc = subprocess.run(
        [QGIS_PYTHON, SCRIPT, action],
        capture_output=True,
        text=True,
        timeout=900,
        env=user_environment(config, **extra),
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "Traceback" not in proc.stderr, proc.stderr
    return json.loads(proc.stdout.strip().splitlines()[-1])


def qgis_process(config, *args):
    return subprocess.run(
        ["qgis_process", *args], capture_output=True, text=True, timeout=900, env=user_environment(config)
    )


def test_a_fresh_profile_says_which_packages_are_missing_and_how_to_get_them(config):
    state = fresh_qgis(config, "check")
    assert not os.path.exists(state["folder"])
    assert state["before"].pop("tinedges:installdependencies") == [True, ""]
    messages = {message for ok, message in state["before"].values() if not ok}
    assert {
        "tinedges:triangulateground",
        "tinedges:decimatemesh",
        "tinedges:detectedges",
        "tinedges:anglehistogram",
        "tinedges:edgehierarchy",
        "tinedges:tinedgeworkflow",
    } <= set(state["before"])
    assert all(not ok for ok, _ in state["before"].values())
    (message,) = messages  # every algorithm, the model too, says the same one sentence
    assert all(pin in message for pin in PINS)
    assert "Install" in message and "tinedges:installdependencies" in message
    assert message.count(". ") == 0 and "Traceback" not in message


def test_qgis_process_refuses_to_run_with_the_sentence_and_no_traceback(config, tmp_path):
    import synthetic
    from tin_edge_detection.core.mesh_io import write_ply

    terrain = str(tmp_path / "terrain.ply")
    write_ply(terrain, *synthetic.terrace_quarry_terrain(size=40.0, spacing=2.0), "EPSG:32632")
    proc = qgis_process(
        config,
        "run",
        "tinedges:detectedges",
        "--",
        f"INPUT={terrain}",
        "THRESHOLD=30",
        f"EDGES={tmp_path / 'edges.gpkg'}",
    )
    assert proc.returncode != 0
    assert not (tmp_path / "edges.gpkg").exists()
    assert "laspy 2.7.0" in proc.stdout + proc.stderr
    assert "Traceback" not in proc.stdout + proc.stderr


def test_install_from_a_wheelhouse_then_the_model_runs_end_to_end(config, wheelhouse, tmp_path):
    state = fresh_qgis(config, "install", TINEDGES_WHEELHOUSE=wheelhouse)
    assert state["installed"] and state["failures"] == []
    assert all(ok for ok, _ in state["after"].values()), state["after"]
    folder = state["folder"]
    assert os.path.dirname(folder) == os.path.join(state["profile"].rstrip("/"), "python")  # not in plugins/
    assert state["laspy"].startswith(folder)
    assert fresh_qgis(config, "check")["before"] == state["after"]  # found again at the next start

    from synthetic import write_synthetic_las

    cloud = str(tmp_path / "survey.laz")
    write_synthetic_las(cloud, size=200.0, spacing=2.0, origin=(450000.0, 5400000.0), epsg=32632)
    edges = tmp_path / "edges.gpkg"
    proc = qgis_process(
        config,
        "--json",
        "run",
        "tinedges:tinedgeworkflow",
        "--",
        f"pointcloud={cloud}",
        "threshold=30",
        "levels=0.2,0.2",
        f"edges={edges}",
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "Traceback" not in proc.stdout + proc.stderr
    log = json.loads(proc.stdout[proc.stdout.index("{") :])["log"]
    assert "Decimating with pymeshlab in /usr/bin/python3" in str(log)
    from qgis.core import QgsVectorLayer

    assert QgsVectorLayer(str(edges)).featureCount() > 0


def test_qgis_process_users_install_with_one_command(config, wheelhouse):
    proc = qgis_process(
        config, "--json", "run", "tinedges:installdependencies", "--", f"WHEELHOUSE={wheelhouse}", "REINSTALL=true"
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    results = json.loads(proc.stdout[proc.stdout.index("{") :])["results"]
    state = fresh_qgis(config, "check")
    assert results["FOLDER"] == state["folder"] and os.path.isdir(os.path.join(state["folder"], "pymeshlab"))
    assert results["INSTALLED"] == ", ".join(
        [
            "trimesh==5.2.4",
            "laspy==2.7.0",
            "lazrs==0.8.2",
            "startinpy==0.12.3",
            "pymeshlab==2025.7.post1",
            "fast-simplification==0.2.0",
        ]
    )
    assert all(ok for ok, _ in state["before"].values())
    # the old folder replaced, nothing half-made left beside it
    beside = [name for name in os.listdir(os.path.dirname(state["folder"])) if name.startswith("tinedges-")]
    assert beside == [os.path.basename(state["folder"])]
