"""How results look when loaded: graduated and per-level colours, mesh layers with CRS and 3D renderers,
their names, and their place in the layer tree (lines above faces above meshes above tables; one mesh shown)."""

import os

import numpy as np
from qgis.core import (
    Qgis,
    QgsApplication,
    QgsCategorizedSymbolRenderer,
    QgsCoordinateReferenceSystem,
    QgsGradientColorRamp,
    QgsGraduatedSymbolRenderer,
    QgsMapLayer,
    QgsProcessingContext,
    QgsProcessingLayerPostProcessorInterface,
    QgsProcessingParameterFeatureSink,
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

from .i18n import format_number, tr, tr_format

LIFT = 0.3  # metres the 3D edge lines float above the surface, so that none hides beneath it


_POST_PROCESSORS = []  # Processing keeps only a raw pointer, so Python holds them

# Processing puts a layer with a greater sort key above one with a lesser key (0 is "unsorted": below all)
SORT_BASE = {"table": 1000, "mesh": 2000, "polygon": 3000, "line": 4000}
SINK_KINDS = {
    Qgis.ProcessingSourceType.VectorLine: "line",
    Qgis.ProcessingSourceType.VectorPolygon: "polygon",
    Qgis.ProcessingSourceType.Vector: "table",
}
MAX_MESHES = 999  # a mesh's fineness rank stays below this, inside its kind's band


def sort_key(kind, rank=0):
    """The layer's place in the tree: its kind's band, and within it a greater rank higher."""
    return SORT_BASE[kind] + min(int(rank), MAX_MESHES)


def level_layer_name(number, faces):
    """A decimation level's mesh layer, as the level table and the log name it."""
    return tr_format("Level {} ({:,} faces)", number, faces)


def tin_layer_name(source, project=None):
    """A triangulation's mesh layer, after its input: a file's name without the extension, a project
    layer's name (source: a path, a layer or a layer id); 'Ground TIN' when there is neither."""
    layer = project.mapLayer(source) if project is not None and isinstance(source, str) else source
    if isinstance(layer, QgsMapLayer):
        return tr_format("{} (TIN)", layer.name())
    stem = os.path.splitext(os.path.basename(source or ""))[0] if isinstance(source, str) else ""
    return tr_format("{} (TIN)", stem) if stem else tr("Ground TIN")


def arrange_outputs(algorithm, context, results):
    """The layers of the algorithm's outputs in their places (sort_key): a mesh by its fineness, a vector
    output by its geometry; also over the order a model gives its outputs."""
    for definition in algorithm.destinationParameterDefinitions():
        value = results.get(definition.name())
        if not isinstance(value, str) or not context.willLoadLayerOnCompletion(value):
            continue
        details = context.layerToLoadOnCompletionDetails(value)
        processor = details.postProcessor()
        if isinstance(processor, MeshLayerStyle):
            details.layerSortKey = sort_key("mesh", processor.rank)
        elif isinstance(definition, QgsProcessingParameterFeatureSink) and definition.dataType() in SINK_KINDS:
            details.layerSortKey = sort_key(SINK_KINDS[definition.dataType()])


class GraduatedStyle(QgsProcessingLayerPostProcessorInterface):
    """Colours a loaded layer by a numeric field, light to dark."""

    def __init__(self, field, breaks, width=0.6):
        super().__init__()
        self.field, self.breaks, self.width = field, breaks, width

    def postProcessLayer(self, layer, context, feedback):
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
    """Gives a loaded mesh layer its CRS (QGIS's PLY reader leaves it empty) and a 3D renderer; of the meshes
    loaded together (one run, or every step of a model) only the finest stays switched on, so that the meshes
    do not hide each other and the edges above them."""

    def __init__(self, crs, rank):
        super().__init__()
        self.crs = QgsCoordinateReferenceSystem(crs)
        self.rank = rank

    def postProcessLayer(self, layer, context, feedback):
        if layer is None or not layer.isValid():
            return
        if self.crs.isValid():
            layer.setCrs(self.crs)
        set_mesh_3d_renderer(layer)
        node = (layer.project() or context.project() or QgsProject.instance()).layerTreeRoot().findLayer(layer)
        if node is not None:
            node.setItemVisibilityChecked(self.rank >= max(_mesh_ranks(context), default=self.rank))

    @staticmethod
    def load(context, path, name, crs, rank=MAX_MESHES, output_name=None):
        """Load a mesh file as a layer when the algorithm completes; rank: its fineness among the meshes
        loaded with it (greater: finer, drawn higher; the TIN of a point cloud is the finest)."""
        details = QgsProcessingContext.LayerDetails(
            name, context.project(), output_name or name, QgsProcessingUtils.LayerHint.Mesh
        )
        details.forceName = True
        details.layerSortKey = sort_key("mesh", rank)
        _attach(details, MeshLayerStyle(crs, rank))
        context.addLayerToLoadOnCompletion(path, details)


def _mesh_ranks(context):
    """The ranks of the meshes the context loads."""
    processors = (details.postProcessor() for details in context.layersToLoadOnCompletion().values())
    return [processor.rank for processor in processors if isinstance(processor, MeshLayerStyle)]


class LevelStyle(QgsProcessingLayerPostProcessorInterface):
    """Edges of several levels: one colour per level, in 2D and in 3D (see core.hierarchy.LEVEL_RAMP)."""

    def __init__(self, colours, width=0.7):
        super().__init__()
        self.colours, self.width = colours, width  # {level: "#rrggbb"}, finest first

    def postProcessLayer(self, layer, context, feedback):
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
