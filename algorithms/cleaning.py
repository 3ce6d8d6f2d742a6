"""The cleaning pipeline of core/tin_cleaning.py as the algorithms add its parameters, read them and log it.

Every algorithm that builds or reads a TIN calls add_cleaning_inputs in initAlgorithm
and cleaning_options in process, then reads its meshes with read_tin (or
triangulates with the options), so that every route cleans alike, on the same defaults.
"""

from ..core.tin_cleaning import DEFAULT_CLEANING, CleaningOptions, read_clean_tin
from .base import run_core
from .i18n import localise, tr_format
from .parameters import add_max_edge_input, add_peel_hull_input

PEEL_HULL, MAX_EDGE = "PEEL_HULL", "MAX_EDGE_LENGTH"


def add_cleaning_inputs(algorithm, triangulates=False):
    """PEEL_HULL, and for an algorithm that triangulates points MAX_EDGE_LENGTH."""
    if triangulates:
        add_max_edge_input(algorithm, MAX_EDGE)
    add_peel_hull_input(algorithm, PEEL_HULL)


def cleaning_options(algorithm, parameters, context):
    """The CleaningOptions of a run: the parameters the algorithm has, the defaults for the others."""

    def given(name):
        return algorithm.parameterDefinition(name) is not None

    return CleaningOptions(
        peel_hull=algorithm.parameterAsBoolean(parameters, PEEL_HULL, context)
        if given(PEEL_HULL)
        else DEFAULT_CLEANING.peel_hull,
        max_edge_length=algorithm.parameterAsDouble(parameters, MAX_EDGE, context)
        if given(MAX_EDGE)
        else DEFAULT_CLEANING.max_edge_length,
    )


def read_tin(feedback, path, options, shown=None, **kwargs):
    """A mesh read, cleaned and peeled (core.tin_cleaning.read_clean_tin), its cleaning in the log: a CleanTin.

    shown: the path the log names, where the file is read before it is published there (a staged level)."""
    feedback.pushInfo(tr_format("Reading {}", shown or path))
    tin = run_core(feedback, read_clean_tin, path, options, **kwargs)
    for line in tin.lines():
        feedback.pushInfo(localise(line))
    return tin
