"""The decimation into levels as decimatemesh and edgehierarchy offer and run it: the DECIMATION choice, and
core.level_decimation run from QGIS's process with the worker Python, its log in the run's feedback."""

import functools
import os

from qgis.core import QgsProcessingParameterEnum, QgsProcessingUtils

from ..core.workers.interpreter import find_interpreter
from .i18n import localise
from .settings import configured_interpreter


def add_decimation_parameter(algorithm, name):
    """The choice between the single pass and patches (core/patch_decimate.py), as DECIMATION_METHODS orders them."""
    tr = algorithm.tr
    algorithm.add(
        QgsProcessingParameterEnum(
            name,
            tr("Decimation"),
            [tr("Automatic"), tr("Single pass"), tr("In patches"), tr("In patches, fast first reduction")],
            defaultValue=0,
        ),
        tr(
            "Single pass: MeshLab decimates the whole mesh in one process, as in the paper; it needs about 500 bytes "
            "of memory a face. In patches: the mesh is cut into patches decimated side by side by MeshLab in "
            "several processes (one per core, as the memory allows), each to its share of the first target with its "
            "cut vertices kept, joined exactly along the cuts, and one last MeshLab pass along the cuts reaches the "
            "exact target; it needs far less memory and uses every core, and its edges are the single pass's. In "
            "patches, fast first reduction: fast-simplification's quadric decimation first takes each patch to a "
            "quarter of its faces (never below eight times its share of the target), about five times faster than "
            "MeshLab, then MeshLab's QECD does the rest; every level is MeshLab's. It needs a first level of at most "
            "an eighth of the faces. Automatic: the single pass for meshes of up to "
            "8 million faces that fit in the free memory, else patches, with the fast first reduction where the "
            "first level keeps at most an eighth of the faces. An explicit choice is obeyed, or the run stops and "
            "says why. The log and the level table say which was used and why."
        ),
    )


def decimator(feedback, decimation):
    """decimation.run (core.level_decimation.LevelDecimation) with the configured worker Python, its log in
    `feedback`: a function of (vertices, faces, progress, is_canceled) that gives the DecimatedLevels."""
    return functools.partial(
        decimation.run,
        find_interpreter(configured_interpreter()),
        log=lambda text: feedback.pushInfo(localise(text)),
        warn=lambda text: feedback.pushWarning(localise(text)),
        # beside this session's processing folder, where the next session finds what a killed one left
        temp_dir=os.path.dirname(os.path.normpath(QgsProcessingUtils.tempFolder())),
    )


def redecimator(decimation):
    """decimation.again (the levels after one, again from it, for the stability check) with the configured
    worker Python: a core.hierarchy_run.Redecimate."""
    return functools.partial(
        decimation.again,
        find_interpreter(configured_interpreter()),
        temp_dir=os.path.dirname(os.path.normpath(QgsProcessingUtils.tempFolder())),
    )
