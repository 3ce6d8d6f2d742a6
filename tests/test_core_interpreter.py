"""core.workers.interpreter: the Python beside QGIS in each layout QGIS ships in (fake trees), and the real one here."""

import os
import subprocess
import sys

import pytest

from tin_edge_detection.core.workers import interpreter, packages
from tin_edge_detection.core.workers.interpreter import (
    find_interpreter,
    interpreter_candidates,
    python_version,
    worker_versions,
)
from tin_edge_detection.core.workers.launch import WORKER, WorkerError, clean_environment


def tree(root, *files):
    """Empty files under root (a fake installation); returns root as text."""
    for name in files:
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.touch()
    return str(root)


def first(prefixes, executable, version, platform):
    existing = [c for c in interpreter_candidates(prefixes, executable, version, platform) if os.path.isfile(c)]
    return existing[0] if existing else None


def test_osgeo4w_takes_the_python_in_its_prefix(tmp_path):
    root = tree(
        tmp_path / "OSGeo4W",
        "bin/qgis-bin.exe",
        "bin/python3.exe",
        "apps/Python312/python.exe",
        "apps/Python312/python3.exe",
    )
    prefix = os.path.join(root, "apps", "Python312")
    chosen = first([prefix], os.path.join(root, "bin", "qgis-bin.exe"), (3, 12), "win32")
    assert chosen == os.path.join(prefix, "python3.exe")


def test_the_windows_installer_finds_apps_python_of_its_version_when_the_prefix_has_none(tmp_path):
    root = tree(
        tmp_path / "QGIS 3.40.5",
        "bin/qgis-ltr-bin.exe",
        "apps/Python39/python.exe",
        "apps/Python312/python.exe",
        "apps/qgis-ltr/python/qgis/__init__.py",
    )
    prefix = os.path.join(root, "apps", "qgis-ltr")
    chosen = first([prefix], os.path.join(root, "bin", "qgis-ltr-bin.exe"), (3, 12), "win32")
    assert chosen == os.path.join(root, "apps", "Python312", "python.exe")
    # without a folder of its version, the newest comes first (find_interpreter then checks its version)
    older = first([prefix], os.path.join(root, "bin", "qgis-ltr-bin.exe"), (3, 13), "win32")
    assert older == os.path.join(root, "apps", "Python312", "python.exe")


def test_the_macos_bundle_takes_contents_macos_bin_python3(tmp_path):
    app = tmp_path / "QGIS-LTR.app" / "Contents"
    tree(app, "MacOS/QGIS", "MacOS/bin/python3", "Frameworks/libqgis_core.dylib")
    chosen = first([str(app / "Frameworks")], str(app / "MacOS" / "QGIS"), (3, 11), "darwin")
    assert chosen == str(app / "MacOS" / "bin" / "python3")


def test_a_macos_bundle_with_a_python_framework(tmp_path):
    app = tmp_path / "QGIS.app" / "Contents"
    tree(app, "MacOS/QGIS", "Frameworks/Python.framework/Versions/3.12/bin/python3.12")
    chosen = first([str(app / "Resources")], str(app / "MacOS" / "QGIS"), (3, 12), "darwin")
    assert chosen == str(app / "Frameworks" / "Python.framework" / "Versions" / "3.12" / "bin" / "python3.12")


def test_linux_packages_take_the_versioned_python_of_the_prefix(tmp_path):
    usr = tree(tmp_path / "usr", "bin/qgis", "bin/python3", "bin/python3.11", "bin/python3.12")
    assert first([usr], os.path.join(usr, "bin", "qgis"), (3, 11), "linux") == os.path.join(usr, "bin", "python3.11")


def test_flatpak_takes_app_bin_python3_beside_qgis(tmp_path):
    app = tree(tmp_path / "app", "bin/qgis", "bin/python3")
    runtime = tree(tmp_path / "usr", "lib/python3.11/os.py")  # the runtime's prefix, without a python there
    assert first([runtime], os.path.join(app, "bin", "qgis"), (3, 11), "linux") == os.path.join(app, "bin", "python3")


def test_a_python_running_the_plugin_is_its_own_candidate_last(tmp_path):
    venv = tree(tmp_path / "venv", "bin/python")
    candidates = interpreter_candidates([str(tmp_path / "none")], os.path.join(venv, "bin", "python"), (3, 11), "linux")
    assert candidates[-1] == os.path.join(venv, "bin", "python")


def test_the_setting_overrides_the_search_and_must_run(tmp_path):
    assert find_interpreter(sys.executable) == sys.executable
    with pytest.raises(Exception, match="does not run"):
        find_interpreter(str(tmp_path / "python3"))


def test_inside_qgis_here_the_python_beside_it_runs_the_real_worker():
    """As in QGIS desktop on Debian: the executable is /usr/bin/qgis, the prefix /usr."""
    chosen = first([sys.base_prefix], "/usr/bin/qgis", tuple(sys.version_info[:2]), sys.platform)
    assert chosen == f"/usr/bin/python{sys.version_info[0]}.{sys.version_info[1]}"
    assert python_version(chosen) == str(tuple(sys.version_info[:2]))
    done = subprocess.run([chosen, WORKER, "--check"], capture_output=True, text=True, env=clean_environment())
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("pymeshlab from ") and f"at {chosen}" in done.stdout


def test_the_worker_takes_qgis_own_version_when_pymeshlab_has_a_wheel_for_it_else_the_newest_that_has(monkeypatch):
    monkeypatch.setattr(packages, "PYMESHLAB_PYTHONS", ((3, 10), (3, 13)))
    assert worker_versions((3, 12)) == [(3, 12), (3, 13), (3, 11), (3, 10)]
    assert worker_versions((3, 14)) == [(3, 13), (3, 12), (3, 11), (3, 10)]


def fake_debian(monkeypatch, tmp_path, versions, running):
    """/usr/bin of a Debian QGIS whose Python is `running`, with python3.X of each version in `versions`."""
    usr = tmp_path / "usr"
    tree(usr, "bin/qgis", "bin/python3", *(f"bin/python3.{minor}" for minor in versions))
    reported = {str(usr / "bin" / f"python3.{minor}"): str((3, minor)) for minor in versions}
    reported[str(usr / "bin" / "python3")] = str((3, running))
    monkeypatch.setattr(interpreter, "python_version", reported.get)
    monkeypatch.setattr(interpreter, "running_version", lambda: str((3, running)))
    monkeypatch.setattr(sys, "prefix", str(usr))
    monkeypatch.setattr(sys, "base_prefix", str(usr))
    monkeypatch.setattr(sys, "exec_prefix", str(usr))
    monkeypatch.setattr(sys, "executable", str(usr / "bin" / "qgis"))
    return usr / "bin"


def test_beside_a_qgis_whose_python_pymeshlab_lacks_the_newest_python_it_has_runs_the_worker(monkeypatch, tmp_path):
    """python3.13 beside a QGIS on Python 3.14 (here: this Python's version, one past pymeshlab's newest)."""
    running = sys.version_info[1]
    monkeypatch.setattr(packages, "PYMESHLAB_PYTHONS", ((3, 8), (3, running - 1)))
    bin_folder = fake_debian(monkeypatch, tmp_path, [running - 3, running - 1, running], running)
    assert find_interpreter() == str(bin_folder / f"python3.{running - 1}")


def test_without_a_python_pymeshlab_has_a_wheel_for_one_sentence_says_what_to_install(monkeypatch, tmp_path):
    running = sys.version_info[1]
    monkeypatch.setattr(packages, "PYMESHLAB_PYTHONS", ((3, running - 2), (3, running - 1)))
    fake_debian(monkeypatch, tmp_path, [running], running)
    with pytest.raises(WorkerError) as raised:
        find_interpreter()
    message = str(raised.value)
    assert message.startswith(f"No Python that can run pymeshlab (Python 3.{running - 2} to 3.{running - 1})")
    assert f"install python3.{running - 1} (on Debian and Ubuntu: apt install python3.{running - 1})" in message
    assert message.count(". ") == 0 and message.endswith(".")  # one sentence
