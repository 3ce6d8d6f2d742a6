"""What every TIN Edge Detection algorithm shares: tr(), groups, parameters with help, inputs, core calls,
and the one place a run ends early."""

import os
import threading

from qgis.core import (
    Qgis,
    QgsApplication,
    QgsProcessingAlgorithm,
    QgsProcessingException,
    QgsProcessingOutputNumber,
)
from qgis.PyQt.QtGui import QIcon

from ..core import ICON
from ..core.cleaning import read_clean_mesh
from ..core.errors import Canceled, MeshError, check_canceled
from ..core.i18n import tr_noop
from ..core.interrupt import sigint_cancels
from ..core.workers.interpreter import find_interpreter
from ..core.workers.launch import WorkerError
from .dependencies import missing_message
from .i18n import error_text, localise, tr, tr_format
from .inputs import (
    geometry_type_refusal,
    is_las_path,
    lying_mesh_header,
    mesh_entries,
    missing_point_cloud_refusal,
    number_or_crs_refusal,
    point_cloud_refusal,
    resolve_mesh_input,
)
from .run_outputs import RunOutputs
from .settings import configured_interpreter
from .styles import arrange_outputs

_STEPS = threading.local()  # how many run_step calls are running in this thread

GROUPS = {
    "tin": tr_noop("TIN creation and decimation"),
    "edges": tr_noop("Edge detection"),
}


class TinEdgesAlgorithm(QgsProcessingAlgorithm):
    """Base class: subclasses set NAME, GROUP, display_name(), short_help() and run().

    processAlgorithm runs process() with the run's outputs (run_outputs.RunOutputs) and
    handles, in this one place, what ends a run early: a cancel or an error removes
    what the run wrote and leaves what was there before.
    """

    NAME = ""
    GROUP = "edges"
    MESH_INPUTS = ()  # names of the mesh parameters (algorithms/parameters.py)
    NO_INPUT = tr_noop("No input mesh was given.")

    def tr(self, text):
        return tr(text)

    def createInstance(self):
        return type(self)()

    def name(self):
        return self.NAME

    def displayName(self):
        return self.display_name()

    def group(self):
        return tr(GROUPS[self.GROUP])

    def groupId(self):
        return self.GROUP

    def shortHelpString(self):
        return self.short_help()

    def icon(self):
        return QIcon(ICON)

    def add(self, parameter, help_text, advanced=False, optional=False):
        """Add a parameter with its help text (every parameter has one), under Advanced or optional if asked."""
        parameter.setHelp(help_text)
        for wanted, flag in (
            (advanced, Qgis.ProcessingParameterFlag.Advanced),
            (optional, Qgis.ProcessingParameterFlag.Optional),
        ):
            if wanted:
                parameter.setFlags(parameter.flags() | flag)
        self.addParameter(parameter)
        return parameter

    def add_number_outputs(self, outputs):
        """Numeric outputs from (name, description) pairs."""
        for name, description in outputs:
            self.addOutput(QgsProcessingOutputNumber(name, description))

    def canExecute(self):
        """Not while a pinned Python package is missing: the message says which and how to install them."""
        message = missing_message()
        return not message, message

    def checkParameterValues(self, parameters, context):
        """Clear messages first; the mesh and point cloud parameters let the files core reads through."""
        message = self.refusal(parameters, context)
        if message:
            return False, message
        return super().checkParameterValues(parameters, context)

    def refusal(self, parameters, context):
        """Why the parameters cannot run, in words; None when they can (as far as can be told before reading)."""
        ready, message = self.canExecute()  # qgis_process and processing.run do not ask canExecute()
        if not ready:
            return message
        if not self.input_given(parameters):
            return tr(self.NO_INPUT)
        for name in self.MESH_INPUTS:
            clouds = [entry for entry in mesh_entries(parameters.get(name)) if is_las_path(entry)]
            if clouds:
                return point_cloud_refusal(self, name, clouds[0])
        entries = [entry for name in self.MESH_INPUTS for entry in mesh_entries(parameters.get(name))]
        message = (
            lying_mesh_header(entries)
            or missing_point_cloud_refusal(self, parameters, context)
            or geometry_type_refusal(self, parameters, context)
            or number_or_crs_refusal(self, parameters, context)
            or self._low_above_high(parameters, context)
        )
        if message:
            return message
        try:
            self.check_settings(parameters, context)
        except MeshError as exc:
            return error_text(exc)
        return None

    def check_settings(self, parameters, context):
        """Raise MeshError for a setting core would refuse; subclasses check theirs."""

    def _low_above_high(self, parameters, context):
        """A hysteresis low threshold above the threshold, which would quietly turn hysteresis off."""
        if not (self.parameterDefinition("LOW_THRESHOLD") and self.parameterDefinition("THRESHOLD")):
            return None
        if any(parameters.get(name) in (None, "") for name in ("LOW_THRESHOLD", "THRESHOLD")):
            return None  # a threshold left to the suggestion
        low = self.parameterAsDouble(parameters, "LOW_THRESHOLD", context)
        high = self.parameterAsDouble(parameters, "THRESHOLD", context)
        if low <= high:
            return None
        return tr_format(
            "The low threshold ({:g}°) lies above the threshold angle ({:g}°): give it below, or 0 for no hysteresis.",
            low,
            high,
        )

    def input_given(self, parameters):
        return all(parameters.get(name) not in (None, "") for name in self.MESH_INPUTS)

    def prepareAlgorithm(self, parameters, context, feedback):
        """The mesh input's file and CRS, looked up on the thread that owns the layers (each run has its
        own instance); the CRS override is the MESH_CRS parameter, where there is one."""
        crs = self.parameterAsCrs(parameters, "MESH_CRS", context) if self.parameterDefinition("MESH_CRS") else None
        self._mesh = resolve_mesh_input(self, parameters, "INPUT", context, crs) if self.MESH_INPUTS else None
        return True

    def input_paths(self):
        """The files this run reads: no output may be written over one."""
        mesh = getattr(self, "_mesh", None)
        return [mesh.path] if mesh is not None else []

    def processAlgorithm(self, parameters, context, feedback):
        outputs = RunOutputs(self, parameters, context)
        loading = set(context.layersToLoadOnCompletion())
        try:
            outputs.protect(self.input_paths())
            outputs.claim_parameters()
            with sigint_cancels(feedback.cancel):
                results = self.process(parameters, context, feedback, outputs)
            check_canceled(feedback.isCanceled)
            outputs.commit()
            arrange_outputs(self, context, results)
            self.report_files(results, feedback)
        except Canceled as exc:
            outputs.discard()
            message = self.tr("Canceled: nothing this run wrote is kept, and what was there before is unchanged.")
            # in QGIS desktop as QGIS's own algorithms end a canceled run: no error, no results (its dialog says
            # the run did not complete); elsewhere no success either: qgis_process exits with an error, a
            # script gets an exception (and so does a step's cancel without the user's)
            if not feedback.isCanceled() or QgsApplication.platform() != "desktop":
                raise QgsProcessingException(message) from exc
            feedback.pushWarning(message)
            forget_layers(context, loading)
            return {}
        except (MeshError, WorkerError) as exc:
            outputs.discard()
            raise QgsProcessingException(error_text(exc)) from exc
        except MemoryError as exc:
            outputs.discard()
            raise QgsProcessingException(self.tr("Not enough memory for this mesh.")) from exc
        except OSError as exc:  # a full disk, a folder that cannot be written
            outputs.discard()
            shown = outputs.user_path(exc.filename) if exc.filename else ", ".join(outputs.staged_paths())
            raise QgsProcessingException(tr_format("Cannot write or read {}: {}", shown, exc.strerror or exc)) from exc
        except BaseException:
            outputs.discard()
            raise
        return results

    def report_files(self, results, feedback):
        """The files the run wrote, where they are now, under the dialog's labels (a layer only in memory,
        or a number, is in QGIS's results below)."""
        written = [
            tr_format("{}: {}", definition.description(), value)
            for definition in self.destinationParameterDefinitions()
            if isinstance(value := results.get(definition.name()), str) and os.path.exists(value.split("|")[0])
        ]
        if written and not getattr(_STEPS, "running", 0):  # a step's files are its caller's to say
            feedback.pushInfo(self.tr("Written:") + "".join(f"\n  {line}" for line in written))

    def process(self, parameters, context, feedback, outputs):
        """The algorithm's work: its results; every output goes through `outputs`."""
        raise NotImplementedError

    def read_mesh(self, feedback, path, shown=None, **kwargs):
        """A mesh read and cleaned as every algorithm measures meshes, its cleaning in the log:
        (vertices, faces, CleanReport). shown: the path the log names, where the file is read before it is
        published there."""
        feedback.pushInfo(tr_format("Reading {}", shown or path))
        vertices, faces, report = run_core(feedback, read_clean_mesh, path, **kwargs)
        for line in report.lines():
            feedback.pushInfo(localise(line))
        return vertices, faces, report

    def display_name(self):
        raise NotImplementedError

    def short_help(self):
        raise NotImplementedError


def helper_interpreter(algorithm, feedback):
    """The Python for a second process (core/workers/worker.py), or None, said in the log, when none runs."""
    try:
        return find_interpreter(configured_interpreter())
    except WorkerError as exc:
        feedback.pushInfo(tr_format("No second process: {}", exc))
        return None


def forget_layers(context, kept):
    """Load none of the layers the run added to the context (their files were removed): only `kept`."""
    layers = context.layersToLoadOnCompletion()
    context.setLayersToLoadOnCompletion({key: details for key, details in layers.items() if key in kept})


def run_step(algorithm_id, parameters, context, feedback):
    """Another algorithm of the provider as a step of this run, as processing.run(is_child_algorithm=True)
    runs it, without its 'Results: {…}' dictionary in the log: its layers stay with the context."""
    algorithm = QgsApplication.processingRegistry().createAlgorithmById(algorithm_id)
    ready, message = algorithm.checkParameterValues(parameters, context)
    if not ready:
        raise QgsProcessingException(message)
    _STEPS.running = getattr(_STEPS, "running", 0) + 1
    try:
        results, _ = algorithm.run(parameters, context, feedback, {}, False)
    finally:
        _STEPS.running -= 1
    check_canceled(feedback.isCanceled)  # a canceled step ends with no results
    return results


def run_core(feedback, function, *args, **kwargs):
    """Call a core function with the feedback's progress and cancel check; its Canceled, MeshError and
    MemoryError reach TinEdgesAlgorithm.processAlgorithm."""
    return function(
        *args,
        progress=lambda fraction: feedback.setProgress(100.0 * fraction),
        is_canceled=feedback.isCanceled,
        **kwargs,
    )
