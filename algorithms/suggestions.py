"""The threshold-suggestion methods of core.histogram.SUGGESTION_METHODS as the algorithms show them, translated."""

from qgis.core import QgsProcessingParameterEnum

from ..core.histogram import DEFAULT_METHOD, SUGGESTION_METHODS
from .base import tr

SUGGESTION_CHOICES = tuple(SUGGESTION_METHODS)  # the enum's order


def method_label(name):
    return tr(SUGGESTION_METHODS[name].label)


def method_help():
    """{method name: how it works}, translated; for the help and the report."""
    return {name: tr(method.help) for name, method in SUGGESTION_METHODS.items()}


def add_method_input(algorithm, name, description, help_text, advanced=False):
    """The choice of a suggestion method, one option per registered method."""
    options = [method_label(method) for method in SUGGESTION_CHOICES]
    parameter = QgsProcessingParameterEnum(
        name, description, options, defaultValue=SUGGESTION_CHOICES.index(DEFAULT_METHOD)
    )
    algorithm.add(parameter, help_text, advanced)


def chosen_method(algorithm, parameters, name, context):
    """The name of the method chosen in the enum parameter `name`."""
    return SUGGESTION_CHOICES[algorithm.parameterAsEnum(parameters, name, context)]
