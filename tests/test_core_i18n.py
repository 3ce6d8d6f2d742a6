"""Core's user-visible text as data (core.i18n.Message): English by str(), every template marked for translation
and translated into Slovak in i18n/, and whole across processes."""

import importlib.util
import os
import pickle

import numpy as np
import pytest

from tests.helpers import ROOT
from tin_edge_detection.core.cleaning import CleanReport
from tin_edge_detection.core.decimate import QecdOptions
from tin_edge_detection.core.errors import MeshError
from tin_edge_detection.core.hierarchy import BASELINES, Persistence
from tin_edge_detection.core.i18n import Message
from tin_edge_detection.core.levels import DecimationStep, parse_levels
from tin_edge_detection.core.patch_decimate import AUTOMATIC_PATCHES_FACES, choose_method
from tin_edge_detection.core.pointcloud import ClassPoints
from tin_edge_detection.core.triangulate import TWO_CORES, Tin


def load_translations_script():
    spec = importlib.util.spec_from_file_location("translations", os.path.join(ROOT, "scripts", "translations.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def every_log_line():
    """One of each line the core reports' lines() give, and each reason of choose_method."""
    tin = Tin(np.zeros((3, 3)), np.zeros((1, 3), int), 9, 1, 2, 3, TWO_CORES, 4, 5.0)
    shares = {name: np.array([1.0, 0.1, 0.01]) for name in BASELINES}
    persistence = Persistence(np.array([1, 2]), np.array([1.0, 0.5, 0.25]), shares, dict.fromkeys(shares, 100))
    reasons = [
        choose_method(faces, [DecimationStep(faces=10**6)], QecdOptions(), requested, available)[1]
        for faces, requested, available in (
            (10**7, "single", None),
            (10**7, "patches", None),
            (AUTOMATIC_PATCHES_FACES - 1, "automatic", 64 * 2**30),
            (AUTOMATIC_PATCHES_FACES, "automatic", 64 * 2**30),
            (10**7, "automatic", 2**30),
        )
    ]
    with pytest.raises(MeshError) as refused:
        choose_method(10**7, [DecimationStep(share=0.5)], QecdOptions(), "patches_fast", None)
    reasons.append(refused.value.args[0])
    return [
        *CleanReport(10, 9, 1, 1, 1, 1, 8, 7, short_faces=2).lines(),
        *tin.lines(),
        *persistence.lines(),
        *ClassPoints(np.zeros((2, 3)), 5, 2, header_points=7).lines(),
        *reasons,
    ]


def test_a_message_reads_as_english_and_keeps_its_arguments():
    message = Message("{:,} of {:.1f} GiB", 1234567, 1.25)
    assert str(message) == "1,234,567 of 1.2 GiB"
    assert message == Message("{:,} of {:.1f} GiB", 1234567, 1.25) != Message("{:,} of {:.1f} GiB", 1, 1.25)
    assert str(Message("a {brace} stays as given")) == "a {brace} stays as given"  # no arguments, no formatting


def test_a_mesh_error_message_crosses_processes_whole():
    with pytest.raises(MeshError) as raised:
        parse_levels("1000000, lots")
    copy = pickle.loads(pickle.dumps(raised.value))
    assert copy.args[0] == Message("Level {} ('{}') is not a number", 2, "lots")
    assert str(copy) == "Level 2 ('lots') is not a number"


def test_every_log_line_is_marked_and_translated_into_slovak():
    script = load_translations_script()
    marked = script.collect()
    slovak = script.read_translations(os.path.join(ROOT, "i18n", "tin_edge_detection_sk.ts"))
    lines = every_log_line()
    assert len(lines) == 4 + 6 + 2 + 1 + 6
    assert all(isinstance(line, Message) for line in lines)
    assert len({line.template for line in lines[-6:]}) == 6  # each reason of choose_method, and its refusal
    templates = {line.template for line in lines}
    assert templates <= set(marked)
    assert templates <= set(slovak)
