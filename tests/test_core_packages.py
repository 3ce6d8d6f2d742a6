"""core.workers.packages: the pins, the profile folder, the version check and the pip run (real pip, a wheelhouse)."""

import os
import subprocess
import sys

import pytest

from tin_edge_detection.core.errors import Canceled
from tin_edge_detection.core.workers import packages
from tin_edge_detection.core.workers.packages import (
    REQUIREMENTS,
    InstallError,
    Problem,
    Requirement,
    check,
    describe,
    folder_name,
    holds_pymeshlab,
    install,
    packages_folder,
    parse_requirements,
    pins_for,
    pip_command,
    pip_environment,
    read_requirements,
    version_folder,
    worker_pins,
)

LASPY = Requirement("laspy", "2.7.0")


def fake_distribution(site, name, version):
    """A dist-info folder as pip leaves it, enough for importlib.metadata."""
    info = site / f"{name.replace('-', '_')}-{version}.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {name}\nVersion: {version}\n", encoding="utf-8")


def test_the_shipped_requirements_are_six_exact_pins():
    names = [requirement.name for requirement in read_requirements()]
    assert names == ["trimesh", "laspy", "lazrs", "startinpy", "pymeshlab", "fast-simplification"]


def test_a_line_that_is_not_an_exact_pin_is_refused():
    assert parse_requirements("# c\n\nlaspy==2.7.0  # LAS\n") == [LASPY]
    with pytest.raises(ValueError, match="line 2 is not an exact pin"):
        parse_requirements("laspy==2.7.0\ntrimesh>=4\n")


def test_the_folder_name_changes_with_the_pins_and_the_python_but_not_their_order():
    one = [LASPY, Requirement("trimesh", "5.2.4")]
    name = folder_name(one, (3, 11))
    assert name.startswith("tinedges-packages-py311-") and len(name) == len("tinedges-packages-py311-") + 12
    assert folder_name(one[::-1], (3, 11)) == name
    assert folder_name([LASPY, Requirement("trimesh", "5.2.5")], (3, 11)) != name
    assert folder_name(one, (3, 12)) != name
    assert packages_folder("/p/profiles/default", one, (3, 11)) == os.path.join("/p/profiles/default", "python", name)


def test_check_reports_missing_and_other_versions_and_takes_the_first_on_the_path(tmp_path):
    first, second = tmp_path / "first", tmp_path / "second"
    fake_distribution(first, "trimesh", "4.0.1")
    fake_distribution(second, "trimesh", "5.2.4")
    fake_distribution(second, "laspy", "2.7.0")
    pins = [Requirement("trimesh", "5.2.4"), LASPY, Requirement("startinpy", "0.12.3")]
    problems = check(pins, [str(first), str(second)])
    assert problems == [Problem(pins[0], "4.0.1"), Problem(pins[2], None)]
    assert describe(problems) == "trimesh 5.2.4 (4.0.1 installed), startinpy 0.12.3"
    assert check(pins[:2], [str(second), str(first)]) == []


def test_names_compare_as_pip_normalises_them(tmp_path):
    fake_distribution(tmp_path, "Foo_Bar", "1.0")
    assert check([Requirement("foo-bar", "1.0")], [str(tmp_path)]) == []


def test_the_pip_command_pins_without_dependencies_and_goes_offline_with_a_wheelhouse():
    online = pip_command("/q/python3", "/t", [LASPY])
    assert online[:4] == ["/q/python3", "-m", "pip", "install"]
    assert {"--no-deps", "--target", "/t", "laspy==2.7.0"} <= set(online) and "--no-index" not in online
    offline = pip_command("/q/python3", "/t", [LASPY], "/wheels")
    assert offline[-3:] == ["--no-index", "--find-links", "/wheels"]


def test_a_python_pymeshlab_has_no_wheel_for_installs_the_other_pins(monkeypatch):
    monkeypatch.setattr(packages, "PYMESHLAB_PYTHONS", ((3, 10), (3, 13)))
    pins = read_requirements()
    assert pins_for(pins, (3, 13)) == pins
    assert [pin.name for pin in pins_for(pins, (3, 14))] == [
        "trimesh",
        "laspy",
        "lazrs",
        "startinpy",
        "fast-simplification",
    ]


def test_the_wheelhouse_pymeshlab_wheels_are_for_pythons_it_is_said_to_hold(wheelhouse):
    tags = [name.split("-")[2] for name in os.listdir(wheelhouse) if name.startswith("pymeshlab-")]
    assert tags and all(holds_pymeshlab((3, int(tag[3:]))) for tag in tags)


def test_a_worker_on_another_python_gets_numpy_and_scipy_at_qgis_versions(tmp_path):
    fake_distribution(tmp_path, "numpy", "2.4.6")
    fake_distribution(tmp_path, "scipy", "1.16.3")
    fake_distribution(tmp_path, "matplotlib", "3.10.9")  # QGIS's process only
    assert worker_pins([LASPY], [str(tmp_path)]) == [
        LASPY,
        Requirement("numpy", "2.4.6"),
        Requirement("scipy", "1.16.3"),
    ]


def test_a_folder_of_another_python_is_the_sibling_of_the_same_pins():
    folder = packages_folder("/p/default", [LASPY], (3, 14))
    sibling = version_folder(folder, (3, 13))
    assert sibling == packages_folder("/p/default", [LASPY], (3, 13))
    assert version_folder(sibling, (3, 14)) == folder
    assert version_folder("/opt/ext-libs", (3, 13)) == "/opt/ext-libs"  # not a packages folder: as it is


def test_pip_keeps_the_proxy_and_its_own_settings_but_nothing_else():
    env = pip_environment(
        {"PATH": "/bin"}, {"HTTPS_PROXY": "p", "PIP_INDEX_URL": "i", "PYTHONPATH": "x", "QGIS_PREFIX_PATH": "q"}
    )
    assert env == {"PATH": "/bin", "HTTPS_PROXY": "p", "PIP_INDEX_URL": "i"}


def one_pin(tmp_path, line="laspy==2.7.0\n"):
    path = tmp_path / "requirements.txt"
    path.write_text(line, encoding="utf-8")
    return str(path)


@pytest.mark.slow
def test_install_from_a_wheelhouse_makes_the_check_pass(tmp_path, wheelhouse):
    folder = str(tmp_path / "profile" / "python" / "packages")
    fractions, lines = [], []
    install(
        sys.executable, folder, dict(os.environ), one_pin(tmp_path), wheelhouse, fractions.append, on_line=lines.append
    )
    assert check([LASPY], [folder]) == []
    assert os.path.isfile(os.path.join(folder, "laspy", "__init__.py"))
    assert fractions == sorted(fractions) and fractions[-1] == 1.0 and len(fractions) >= 3
    assert any(line.startswith("Successfully installed laspy") for line in lines)
    assert os.listdir(os.path.dirname(folder)) == ["packages"]  # no staging folder left


@pytest.mark.slow
def test_a_failed_install_keeps_the_previous_folder_and_returns_pips_log(tmp_path, wheelhouse):
    folder = tmp_path / "packages"
    fake_distribution(folder, "laspy", "2.6.0")
    with pytest.raises(InstallError, match="pip failed") as raised:
        install(sys.executable, str(folder), dict(os.environ), one_pin(tmp_path, "laspy==0.0.1\n"), wheelhouse)
    assert "laspy==0.0.1" in raised.value.log
    assert check([Requirement("laspy", "2.6.0")], [str(folder)]) == []
    assert os.listdir(tmp_path) == ["packages", "requirements.txt"]


def test_a_canceled_install_leaves_nothing(tmp_path, wheelhouse):
    with pytest.raises(Canceled):
        install(
            sys.executable,
            str(tmp_path / "packages"),
            dict(os.environ),
            REQUIREMENTS,
            wheelhouse,
            is_canceled=lambda: True,
        )
    assert os.listdir(tmp_path) == []


def test_an_interpreter_that_does_not_start_says_so(tmp_path):
    with pytest.raises(InstallError, match="Cannot start"):
        install(str(tmp_path / "no-python"), str(tmp_path / "packages"), {}, REQUIREMENTS)


def test_the_worker_child_takes_the_package_folders_of_its_parent(tmp_path, monkeypatch):
    from tin_edge_detection.core.workers import packages
    from tin_edge_detection.core.workers.launch import clean_environment, worker_command

    fake = tmp_path / "packages" / "pymeshlab"
    fake.mkdir(parents=True)
    meshset = "class MeshSet:\n    def meshing_decimation_quadric_edge_collapse(self):\n        pass\n"
    (fake / "__init__.py").write_text(meshset, encoding="utf-8")  # as a pymeshlab whose filters loaded
    monkeypatch.setattr(packages, "_ACTIVE", [])
    monkeypatch.setattr(sys, "path", list(sys.path))
    packages.activate(str(tmp_path / "packages"))
    command = worker_command("/usr/bin/python3", "--check")  # QGIS's Python, without the venv's ext-libs
    assert command[2:] == ["--check", "--path", str(tmp_path / "packages")]
    done = subprocess.run(command, capture_output=True, text=True, env=clean_environment())
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith(f"pymeshlab from {fake} ")


def test_a_python_without_pip_says_so(tmp_path):
    python = tmp_path / "python3"
    python.write_text('#!/bin/sh\necho "$0: No module named pip" >&2\nexit 1\n', encoding="utf-8")
    python.chmod(0o755)
    with pytest.raises(InstallError, match="has no pip: install pip for QGIS's Python"):
        install(str(python), str(tmp_path / "packages"), {}, REQUIREMENTS)
    assert sorted(os.listdir(tmp_path)) == ["python3"]
