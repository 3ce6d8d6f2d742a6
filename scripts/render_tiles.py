"""Render docs/tiled_region.png: IGN's 1 km² sample cut into 2x2 tiles, run as a region, edges coloured by tile.

The tiles are written to a temporary folder, tinedges:tiledworkflow runs on them and the map is drawn
by QGIS's renderer around the corner where the four tiles meet, with the cuts dashed.
Run: .venv/bin/python scripts/render_tiles.py [path of ignlidarhd_0292_6833_decimated_LA93.laz]
"""

import os
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "build", "qgis-plugins"))
sys.path.insert(0, ROOT)
SAMPLE = os.path.join(os.path.dirname(ROOT), "shared", "data", "ignlidarhd_0292_6833_decimated_LA93.laz")
TARGET = os.path.join(ROOT, "docs", "tiled_region.png")
TILE_COLOURS = ("#1b9e77", "#d95f02", "#7570b3", "#e7298a")
WINDOW = 220.0  # metres around the corner where the tiles meet


def _edges_by_tile(layer, names):
    from qgis.core import QgsCategorizedSymbolRenderer, QgsRendererCategory, QgsSymbol
    from qgis.PyQt.QtGui import QColor

    categories = []
    for name, colour in zip(names, TILE_COLOURS):
        symbol = QgsSymbol.defaultSymbol(layer.geometryType())
        symbol.setColor(QColor(colour))
        symbol.setWidth(0.6)
        categories.append(QgsRendererCategory(name, symbol, name))
    layer.setRenderer(QgsCategorizedSymbolRenderer("tile", categories))


def _cuts_layer(x, y, crs):
    from qgis.core import QgsFeature, QgsGeometry, QgsLineSymbol, QgsPointXY, QgsSingleSymbolRenderer, QgsVectorLayer

    layer = QgsVectorLayer(f"LineString?crs={crs.authid()}", "cuts", "memory")
    features = []
    for line in (((x, y - 1e4), (x, y + 1e4)), ((x - 1e4, y), (x + 1e4, y))):
        feature = QgsFeature()
        feature.setGeometry(QgsGeometry.fromPolylineXY([QgsPointXY(*p) for p in line]))
        features.append(feature)
    layer.dataProvider().addFeatures(features)
    layer.setRenderer(
        QgsSingleSymbolRenderer(QgsLineSymbol.createSimple({"color": "#222222", "width": "0.4", "line_style": "dash"}))
    )
    return layer


def _render(layers, extent, crs):
    from qgis.core import QgsMapRendererParallelJob, QgsMapSettings
    from qgis.PyQt.QtCore import QSize
    from qgis.PyQt.QtGui import QColor

    settings = QgsMapSettings()
    settings.setLayers(layers)
    settings.setDestinationCrs(crs)
    settings.setExtent(extent)
    settings.setOutputSize(QSize(900, 900))
    settings.setBackgroundColor(QColor("white"))
    job = QgsMapRendererParallelJob(settings)
    job.start()
    job.waitForFinished()
    job.renderedImage().save(TARGET, "PNG")


def main(sample):
    from qgis.core import QgsApplication, QgsRectangle, QgsVectorLayer

    from synthetic import split_las

    app = QgsApplication([], False)
    app.initQgis()
    sys.path.append(os.path.join(QgsApplication.pkgDataPath(), "python", "plugins"))
    import processing
    from processing.core.Processing import Processing

    from tin_edge_detection.processing_provider.provider import TinEdgesProvider

    Processing.initialize()
    provider = TinEdgesProvider()
    QgsApplication.processingRegistry().addProvider(provider)
    folder = tempfile.mkdtemp(prefix="tinedges-tiles-")
    paths = split_las(sample, folder)
    result = processing.run(
        "tinedges:tiledworkflow",
        {
            "INPUT": ";".join(paths),
            "OUTPUT_FOLDER": os.path.join(folder, "results"),
            "THRESHOLD": 20.0,
            "EDGES": os.path.join(folder, "edges.gpkg"),
            "SUMMARY": "TEMPORARY_OUTPUT",
        },
    )
    edges = QgsVectorLayer(result["EDGES"], "edges", "ogr")
    _edges_by_tile(edges, sorted({f["tile"] for f in edges.getFeatures()}))
    from tin_edge_detection.core.region.layout import read_layout

    x, y = read_layout(paths)[0].core[2:]
    cuts = _cuts_layer(x, y, edges.crs())
    _render([cuts, edges], QgsRectangle(x - WINDOW, y - WINDOW, x + WINDOW, y + WINDOW), edges.crs())
    print(f"wrote {TARGET}: {result['EDGE_COUNT']:,} edges from {result['TILES']} tiles")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else SAMPLE)
