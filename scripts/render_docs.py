"""Render docs/edge_hierarchy.png from the demo's outputs through a real QGIS print layout.

Run `make demo` first; then: .venv/bin/python scripts/render_docs.py
"""

import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "build", "qgis-plugins"))
OUT = os.path.join(ROOT, "demo-output")
TARGET = os.path.join(ROOT, "docs", "edge_hierarchy.png")


def main():
    from qgis.core import (
        QgsApplication,
        QgsColorRampShader,
        QgsCoordinateReferenceSystem,
        QgsLayout,
        QgsLayoutExporter,
        QgsLayoutItemLabel,
        QgsLayoutItemLegend,
        QgsLayoutItemMap,
        QgsLayoutItemScaleBar,
        QgsLayoutPoint,
        QgsLayoutSize,
        QgsMeshDatasetIndex,
        QgsMeshLayer,
        QgsProject,
        QgsStyle,
        QgsUnitTypes,
        QgsVectorLayer,
    )
    from qgis.PyQt.QtGui import QFont

    app = QgsApplication([], False)
    app.initQgis()
    from tin_edge_detection.algorithms.styles import LevelStyle
    from tin_edge_detection.core.hierarchy import level_colour

    project = QgsProject.instance()
    crs = QgsCoordinateReferenceSystem("EPSG:32632")
    mesh = QgsMeshLayer(os.path.join(OUT, "ground_tin.ply"), "Ground TIN (elevation)", "mdal")
    mesh.setCrs(crs)
    settings = mesh.rendererSettings()
    settings.setActiveScalarDatasetGroup(0)
    scalar = settings.scalarSettings(0)
    metadata = mesh.datasetGroupMetadata(QgsMeshDatasetIndex(0, 0))
    low, high = metadata.minimum(), metadata.maximum()
    shader = scalar.colorRampShader()
    ramp = QgsStyle.defaultStyle().colorRamp("Greys")
    ramp.invert()  # low ground dark
    shader.setSourceColorRamp(ramp)
    shader.setMinimumValue(low)
    shader.setMaximumValue(high)
    shader.classifyColorRamp(8, -1)
    shader.setColorRampType(QgsColorRampShader.Type.Interpolated)
    scalar.setColorRampShader(shader)
    scalar.setClassificationMinimumMaximum(low, high)
    settings.setScalarSettings(0, scalar)
    mesh.setRendererSettings(settings)

    edges = QgsVectorLayer(os.path.join(OUT, "edges_all_levels.gpkg"), "Edges by level", "ogr")
    levels = sorted({f["level"] for f in edges.getFeatures()})
    LevelStyle({n: level_colour(n, len(levels)) for n in levels}).postProcessLayer(edges, None, None)
    project.addMapLayers([mesh, edges])

    layout = QgsLayout(project)
    layout.initializeDefaults()
    page = layout.pageCollection().page(0)
    page.setPageSize(QgsLayoutSize(200, 170, QgsUnitTypes.LayoutUnit.LayoutMillimeters))
    item = QgsLayoutItemMap(layout)
    item.attemptMove(QgsLayoutPoint(5, 14, QgsUnitTypes.LayoutUnit.LayoutMillimeters))
    item.attemptResize(QgsLayoutSize(140, 150, QgsUnitTypes.LayoutUnit.LayoutMillimeters))
    item.setCrs(crs)
    item.setLayers([edges, mesh])
    extent = mesh.extent()
    item.zoomToExtent(extent)
    layout.addLayoutItem(item)

    title = QgsLayoutItemLabel(layout)
    title.setText("Edge hierarchy, ISPRS quarry sample: edges above 35° at each decimation level")
    title.setFont(QFont("DejaVu Sans", 11))
    title.attemptMove(QgsLayoutPoint(5, 4, QgsUnitTypes.LayoutUnit.LayoutMillimeters))
    title.attemptResize(QgsLayoutSize(190, 8, QgsUnitTypes.LayoutUnit.LayoutMillimeters))
    layout.addLayoutItem(title)

    legend = QgsLayoutItemLegend(layout)
    legend.setLinkedMap(item)
    legend.setTitle("")
    legend.setAutoUpdateModel(False)
    root = legend.model().rootGroup()
    root.clear()
    root.addLayer(edges)
    legend.attemptMove(QgsLayoutPoint(148, 14, QgsUnitTypes.LayoutUnit.LayoutMillimeters))
    layout.addLayoutItem(legend)

    bar = QgsLayoutItemScaleBar(layout)
    bar.setLinkedMap(item)
    bar.applyDefaultSize()
    bar.attemptMove(QgsLayoutPoint(148, 140, QgsUnitTypes.LayoutUnit.LayoutMillimeters))
    layout.addLayoutItem(bar)

    exporter = QgsLayoutExporter(layout)
    image_settings = QgsLayoutExporter.ImageExportSettings()
    image_settings.dpi = 150
    result = exporter.exportToImage(TARGET, image_settings)
    if result != QgsLayoutExporter.ExportResult.Success:
        sys.exit(f"export failed: {result}")
    print(f"wrote {os.path.relpath(TARGET, ROOT)}")


if __name__ == "__main__":
    main()
