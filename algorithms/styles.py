"""How results look when loaded: graduated and per-level colours, mesh layers with CRS and 3D renderers."""

import numpy as np
from qgis.core import (
    Qgis,
    QgsApplication,
    QgsCategorizedSymbolRenderer,
    QgsCoordinateReferenceSystem,
    QgsGradientColorRamp,
    QgsGraduatedSymbolRenderer,
    QgsProcessingContext,
    QgsProcessingLayerPostProcessorInterface,
    QgsProcessingUtils,
    QgsProject,
    QgsReadWriteContext,
    QgsRendererCategory,
    QgsRendererRange,
    QgsStyle,
    QgsSymbol,
)
from qgis.PyQt.QtGui import QColor
from qgis.PyQt.QtXml import QDomDocument

from .i18n import format_number, tr_format

LIFT = 0.3  # metres the 3D edge lines float above the surface, so that none hides beneath it


_POST_PROCESSORS = []  # Processing keeps only a raw pointer, so Python holds them


class GraduatedStyle(QgsProcessingLayerPostProcessorInterface):
    """Colours a loaded layer by a numeric field, light to dark."""

    def __init__(self, field, breaks, width=0.6):
        super().__init__()
        self.field, self.breaks, self.width = field, breaks, width

    def postProcessLayer(self, layer, context, feedback):  # noqa: N802 (QGIS API name)
        if not layer or not layer.isValid():
            return
        ramp = QgsStyle.defaultStyle().colorRamp("Reds") or QgsGradientColorRamp(QColor("#fcbba1"), QColor("#67000d"))
        ranges = []
        count = len(self.breaks) - 1
        for k, (lo, hi) in enumerate(zip(self.breaks[:-1], self.breaks[1:])):
            symbol = QgsSymbol.defaultSymbol(layer.geometryType())
            symbol.setColor(ramp.color(0.25 + 0.75 * k / max(count - 1, 1)))
            if layer.geometryType() == Qgis.GeometryType.Line:
                symbol.setWidth(self.width)
            ranges.append(QgsRendererRange(lo, hi, symbol, f"{format_number(lo, 'g')}–{format_number(hi, 'g')}°"))
        layer.setRenderer(QgsGraduatedSymbolRenderer(self.field, ranges))
        layer.triggerRepaint()

        set_line_3d_renderer(layer, [(None, QColor("#c0392b"))])

    @staticmethod
    def attach(context, destination, field, breaks):
        if context.willLoadLayerOnCompletion(destination):
            _attach(context.layerToLoadOnCompletionDetails(destination), GraduatedStyle(field, breaks))


def _attach(details, processor):
    _POST_PROCESSORS.append(processor)  # one each: the context deletes every layer's post-processor
    details.setPostProcessor(processor)


def _renderer_3d_registry():
    """QGIS's 3D renderer registry, with the 3D library's renderers registered (qgis_process has not)."""
    registry = QgsApplication.renderer3DRegistry()
    if registry.rendererMetadata("mesh") is None:
        try:
            from qgis._3d import Qgs3D

            Qgs3D.initialize()
        except ImportError:
            return None
    return registry


def set_line_3d_renderer(layer, rules):
    """3D lines at absolute altitude, lifted by LIFT; rules: (filter expression or None, colour)."""
    if _renderer_3d_registry() is None or layer.geometryType() != Qgis.GeometryType.Line:
        return
    from qgis._3d import QgsLine3DSymbol, QgsRuleBased3DRenderer, QgsSimpleLineMaterialSettings

    root = QgsRuleBased3DRenderer.Rule(None)
    for expression, colour in rules:
        symbol = QgsLine3DSymbol()
        symbol.setAltitudeClamping(Qgis.AltitudeClamping.Absolute)
        symbol.setOffset(LIFT)
        symbol.setRenderAsSimpleLines(True)
        symbol.setWidth(2.0)
        material = QgsSimpleLineMaterialSettings()
        material.setAmbient(colour)
        symbol.setMaterialSettings(material)
        root.appendChild(QgsRuleBased3DRenderer.Rule(symbol, expression or ""))
    layer.setRenderer3D(QgsRuleBased3DRenderer(root))


MESH_3D_SYMBOL = {  # QgsMesh3DSymbol's XML: a light grey surface at the vertices' own heights, smoothly shaded
    "data": {"alt-clamping": "absolute", "height": "0", "add-back-faces": "1"},
    "advanced-settings": {
        "renderer-3d-enabled": "1",
        "vertical-scale": "1",
        "smoothed-triangle": "1",
        "texture-type": "0",
        "texture-single-color": "205,200,190,255",
    },
}


def set_mesh_3d_renderer(layer):
    """MeshLab-like shaded 3D surface; the mesh renderer has no Python binding, so it is made from XML."""
    registry = _renderer_3d_registry()
    if registry is None:
        return
    document = QDomDocument()
    element = document.createElement("renderer-3d")
    element.setAttribute("type", "mesh")
    element.setAttribute("layer", layer.id())
    symbol = element.appendChild(document.createElement("symbol"))
    # an empty <symbol> reads as disabled and flattened (vertical scale 0): the surface would not show
    for tag, attributes in MESH_3D_SYMBOL.items():
        child = symbol.appendChild(document.createElement(tag)).toElement()
        for name, value in attributes.items():
            child.setAttribute(name, value)
    renderer = registry.rendererMetadata("mesh").createRenderer(element, QgsReadWriteContext())
    renderer.resolveReferences(layer.project() or QgsProject.instance())
    layer.setRenderer3D(renderer)


class MeshLayerStyle(QgsProcessingLayerPostProcessorInterface):
    """Gives a loaded mesh layer its CRS (QGIS's PLY reader leaves it empty) and a 3D renderer."""

    def __init__(self, crs):
        super().__init__()
        self.crs = QgsCoordinateReferenceSystem(crs)

    def postProcessLayer(self, layer, context, feedback):  # noqa: N802 (QGIS API name)
        if layer is None or not layer.isValid():
            return
        if self.crs.isValid():
            layer.setCrs(self.crs)
        set_mesh_3d_renderer(layer)

    @staticmethod
    def load(context, path, name, crs, sort_key=0, output_name=None):
        """Load a mesh file as a layer when the algorithm completes."""
        details = QgsProcessingContext.LayerDetails(
            name, context.project(), output_name or name, QgsProcessingUtils.LayerHint.Mesh
        )
        details.forceName = True
        details.layerSortKey = sort_key
        _attach(details, MeshLayerStyle(crs))
        context.addLayerToLoadOnCompletion(path, details)


class LevelStyle(QgsProcessingLayerPostProcessorInterface):
    """Edges of several levels: one colour per level, in 2D and in 3D (see core.hierarchy.LEVEL_RAMP)."""

    def __init__(self, colours, width=0.7):
        super().__init__()
        self.colours, self.width = colours, width  # {level: "#rrggbb"}, finest first

    def postProcessLayer(self, layer, context, feedback):  # noqa: N802 (QGIS API name)
        if layer is None or not layer.isValid():
            return
        categories = []
        levels = sorted(self.colours)
        for rank, level in enumerate(levels):
            symbol = QgsSymbol.defaultSymbol(layer.geometryType())
            symbol.setColor(QColor(self.colours[level]))
            symbol.setWidth(self.width * (1.0 + 0.5 * rank))  # coarser levels drawn bolder
            symbol.symbolLayer(0).setRenderingPass(rank)  # and on top, so persistent edges read at a glance
            categories.append(QgsRendererCategory(level, symbol, tr_format("level {}", level)))
        renderer = QgsCategorizedSymbolRenderer("level", categories)
        renderer.setUsingSymbolLevels(True)
        layer.setRenderer(renderer)
        set_line_3d_renderer(layer, [(f'"level" = {level}', QColor(self.colours[level])) for level in levels])
        layer.triggerRepaint()

    @staticmethod
    def attach(context, destination, colours):
        if context.willLoadLayerOnCompletion(destination):
            _attach(context.layerToLoadOnCompletionDetails(destination), LevelStyle(colours))


def angle_breaks(threshold, largest):
    """Class breaks from the threshold up to the largest angle, at tidy steps."""
    top = max(float(largest), threshold + 1.0)
    edges = np.unique(np.r_[threshold, [a for a in (30, 45, 60, 90, 120) if threshold < a < top], np.ceil(top)])
    return [float(b) for b in edges]
