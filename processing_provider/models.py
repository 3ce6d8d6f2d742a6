"""The shipped graphical models (models/*.model3) as the provider registers them, and the toolbox's
*Edit Model…* on them, which opens a copy in the modeler (saved into the user's models, never over the
plugin's file)."""

import os
import re

from qgis.core import Qgis, QgsApplication, QgsProcessingModelAlgorithm, QgsProcessingParameterFile, QgsProcessingUtils
from qgis.PyQt.QtGui import QIcon

from ..algorithms.dependencies import missing_message
from ..algorithms.i18n import error_text, tr
from ..algorithms.inputs import number_or_crs_refusal
from ..algorithms.run_outputs import outputs_refusal
from ..algorithms.styles import arrange_outputs
from ..core import PLUGIN_DIR
from ..core.errors import MeshError
from ..core.i18n import tr_noop

MODELS_DIR = os.path.join(PLUGIN_DIR, "models")
ICONS_DIR = os.path.join(PLUGIN_DIR, "icons")
EDIT_HINT = tr_noop(
    "To adapt it, right-click it in the Processing Toolbox and choose Edit Model…: a copy opens in the "
    "modeler and is saved among your own models."
)


def model_files():
    return [os.path.join(MODELS_DIR, name) for name in sorted(os.listdir(MODELS_DIR)) if name.endswith(".model3")]


class ShippedModel(QgsProcessingModelAlgorithm):
    """A model file with a clean id (its file name's letters and digits: tinedges:tinedgeworkflow) and
    its own icon (icons/<file name>.svg); the model's name stays its display name."""

    def __init__(self, path):
        super().__init__()
        self.path = path
        self.stem = os.path.splitext(os.path.basename(path))[0]
        self.loaded = self.fromFile(path)
        self._translate()

    def _translate(self):
        """The file's English texts (processing_provider/model_texts.py) in the user's language: in the dialog
        (the parameters' and outputs' descriptions and help) and in the modeler (the steps' and outputs' boxes)."""
        help_content = {key: tr(text) if isinstance(text, str) else text for key, text in self.helpContent().items()}
        help_content["ALG_DESC"] = " ".join(filter(None, (help_content.get("ALG_DESC"), tr(EDIT_HINT))))
        self.setHelpContent(help_content)
        for definition in self.parameterDefinitions():
            definition.setDescription(tr(definition.description()))
            # the modeler keeps an input's help in the help content; show it in the dialog too
            definition.setHelp(tr(definition.help()) or help_content.get(definition.name(), ""))
            if isinstance(definition, QgsProcessingParameterFile):
                definition.setFileFilter(tr(definition.fileFilter()))
        for output in self.outputDefinitions():
            output.setDescription(tr(output.description()))
        for child_id in self.childAlgorithms():
            step = self.childAlgorithm(child_id)  # the model's own step, not a copy
            step.setDescription(tr(step.description()))
            outputs = step.modelOutputs()
            for output in outputs.values():
                output.setDescription(tr(output.description()))
            step.setModelOutputs(outputs)

    def displayName(self):
        """Translated where shown: the model's name and group stay the file's (the group is also its id)."""
        return tr(super().displayName())

    def group(self):
        return tr(super().group())

    def name(self):
        return re.sub(r"[^a-z0-9]", "", self.stem.lower())

    def canExecute(self):
        """Not while its steps cannot run for lack of a Python package (QGIS does not ask them)."""
        message = missing_message()
        return (False, message) if message else super().canExecute()

    def checkParameterValues(self, parameters, context):
        """Every step's settings and every output, before the first step runs: a step that refuses its
        settings after the others have written files would leave them behind."""
        ready, message = self.canExecute()  # qgis_process and processing.run do not ask canExecute()
        message = (
            message
            if not ready
            else number_or_crs_refusal(self, parameters, context)
            or self._step_refusal(parameters, context)
            or outputs_refusal(self, parameters, context)
        )
        return (False, message) if message else super().checkParameterValues(parameters, context)

    def _step_refusal(self, parameters, context):
        """What a step would refuse in the settings it takes from the model's inputs and its own values."""
        for child_id in self.childAlgorithms():
            step = self.childAlgorithm(child_id)
            algorithm = step.algorithm()
            if algorithm is None or not hasattr(algorithm, "check_settings"):
                continue
            known = _known_values(step, parameters)
            message = number_or_crs_refusal(algorithm, known, context)
            if message:
                return f"{tr(step.description())}: {message}"
            try:
                algorithm.check_settings(known, context)
            except MeshError as exc:
                return f"{tr(step.description())}: {error_text(exc)}"
        return None

    def processAlgorithm(self, parameters, context, feedback):
        """Outputs not given go to temporary files: the model itself would leave them out, and its steps would
        get no path (qgis_process and processing.run pass only what the user gave)."""
        temporary = {
            output.name(): _temporary_file(output, context)
            for output in self.destinationParameterDefinitions()
            if output.name() not in parameters
        }
        results = super().processAlgorithm({**temporary, **parameters}, context, feedback)
        self._name_layers(results, context)
        arrange_outputs(self, context, results)
        return results

    def _name_layers(self, results, context):
        """The outputs' layers under the dialog's labels, in the user's language: the model would name them
        after its output names or their files (level_table, edges). A layer its step named (a TIN after its
        point cloud) keeps its name."""
        for output in self.destinationParameterDefinitions():
            value = results.get(output.name())
            if isinstance(value, str) and context.willLoadLayerOnCompletion(value):
                details = context.layerToLoadOnCompletionDetails(value)
                if not details.forceName:
                    details.name, details.forceName = output.description(), True

    def createInstance(self):
        return ShippedModel(self.path)

    def svgIconPath(self):
        return os.path.join(ICONS_DIR, self.stem + ".svg")

    def icon(self):
        return QIcon(self.svgIconPath())


def editable_copy(model):
    """The model as the modeler opens it to edit: without its file, so that saving asks for a name in the
    user's models folder (and the copy appears under Models, where QGIS's own Edit Model… works)."""
    copy = model.create()
    copy.setSourceFilePath("")
    return copy


def edit_model_action():
    """The toolbox's context menu action for the shipped models, or None without the Processing plugin."""
    try:
        from processing.gui.ContextAction import ContextAction
        from processing.modeler.ModelerDialog import ModelerDialog
    except ImportError:
        return None

    class EditShippedModel(ContextAction):
        def __init__(self):
            super().__init__()
            self.name = tr("Edit Model…")

        def isEnabled(self):
            return isinstance(self.itemData, ShippedModel)

        def execute(self):
            dialog = ModelerDialog.create(editable_copy(self.itemData))
            dialog.update_model.connect(_refresh_user_models)
            dialog.show()
            dialog.activate()

    return EditShippedModel()


def _refresh_user_models():
    provider = QgsApplication.processingRegistry().providerById("model")
    if provider is not None:
        provider.refreshAlgorithms()


def _known_values(step, parameters):
    """A step's parameters that are known before the model runs: the model's inputs and fixed values."""
    known = {}
    for name, sources in step.parameterSources().items():
        if len(sources) != 1:
            continue
        source = sources[0]
        if source.source() == Qgis.ProcessingModelChildParameterSource.ModelParameter:
            if source.parameterName() in parameters:
                known[name] = parameters[source.parameterName()]
        elif source.source() == Qgis.ProcessingModelChildParameterSource.StaticValue:
            known[name] = source.staticValue()
    return known


def _temporary_file(output, context):
    """A file in Processing's temporary folder, with the output's default format (a layer would be a memory
    layer, lost when qgis_process exits)."""
    extension = output.defaultFileExtension()
    return QgsProcessingUtils.generateTempFilename(output.name() + (f".{extension}" if extension else ""), context)
