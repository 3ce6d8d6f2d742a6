"""Render docs/tin_edges_3d.png: the quarry's ground TIN with its edges above 35° in a QGIS 3D map view.

The paper could not overlay its lines on the model (they hid beneath it); here the edges are lifted by
styles.LIFT and drawn over the shaded mesh, seen from above and at 45°. QGIS's Python has no offscreen 3D
engine, so the script starts the QGIS desktop under Xvfb with Mesa's software OpenGL and runs itself inside
it (`qgis --code`), opening a real 3D map view: `.venv/bin/python scripts/render_3d.py` (run by make figures).
"""

import os
import subprocess
import sys
import tempfile

# QGIS runs the file with exec() in its __main__, where __file__ is unset: the launcher passes the root
ROOT = os.environ.get("TINEDGES_3D_ROOT") or os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLUGIN_PATH = os.path.join(ROOT, "build", "qgis-plugins")
SHARED_DATA = os.environ.get("TINEDGES_SHARED_DATA") or os.path.join(os.path.dirname(ROOT), "shared", "data")
QUARRY = os.path.join(SHARED_DATA, "isprs_samp53_quarry_utm32.laz")
TARGET = os.path.join(ROOT, "docs", "tin_edges_3d.png")
THRESHOLD = 35
VIEWS = ((0.0, "from above"), (45.0, "at 45°"))  # camera pitch in degrees (0 looks straight down)
SIZE = (1000, 800)  # pixels of each view


def launch():
    """Start the QGIS desktop under Xvfb with software OpenGL, running this file; a fresh profile each time."""
    if not os.path.isfile(QUARRY):
        sys.exit(f"the quarry sample is not available: {QUARRY}")
    with tempfile.TemporaryDirectory(prefix="tinedges-3d-") as work:
        env = {
            **os.environ,
            "LIBGL_ALWAYS_SOFTWARE": "1",
            "QT_QPA_PLATFORM": "xcb",
            "QGIS_PLUGINPATH": PLUGIN_PATH,
            "TINEDGES_3D_WORK": work,
            "TINEDGES_3D_ROOT": ROOT,
        }
        command = [
            "xvfb-run",
            "-a",
            "-s",
            "-screen 0 1600x1200x24",
            "qgis",
            "--nologo",
            "--noversioncheck",
            "--noplugins",
            "--skipbadlayers",
            "--profiles-path",
            work,
            "--code",
            os.path.join(ROOT, "scripts", "render_3d.py"),
        ]
        proc = subprocess.run(command, env=env, timeout=600)
        if proc.returncode != 0 or not os.path.isfile(os.path.join(work, "done")):
            sys.exit(f"the 3D view was not rendered (QGIS exited with {proc.returncode})")
    print(TARGET)


def make_layers(work):
    """The demo's TIN and edges through processing.run, loaded and styled as the algorithms load them."""
    import processing
    from processing.core.Processing import Processing
    from qgis.core import QgsApplication, QgsCoordinateReferenceSystem, QgsMeshLayer, QgsProject, QgsVectorLayer
    from qgis.PyQt.QtGui import QColor

    from tin_edge_detection.algorithms.styles import set_line_3d_renderer, set_mesh_3d_renderer
    from tin_edge_detection.processing_provider.provider import TinEdgesProvider

    Processing.initialize()
    provider = TinEdgesProvider()
    QgsApplication.processingRegistry().addProvider(provider)
    tin = processing.run(
        "tinedges:triangulateground", {"INPUT": QUARRY, "OUTPUT": os.path.join(work, "ground_tin.ply")}
    )["OUTPUT"]
    edges = processing.run(
        "tinedges:detectedges", {"INPUT": tin, "THRESHOLD": THRESHOLD, "EDGES": os.path.join(work, "edges.gpkg")}
    )["EDGES"]
    project = QgsProject.instance()
    crs = QgsCoordinateReferenceSystem("EPSG:32632")
    project.setCrs(crs)
    mesh = QgsMeshLayer(tin, "Ground TIN", "mdal")
    mesh.setCrs(crs)
    lines = QgsVectorLayer(edges, f"Edges above {THRESHOLD}°", "ogr")
    assert mesh.isValid() and lines.isValid() and lines.featureCount() > 0, (tin, edges)
    project.addMapLayers([mesh, lines])
    set_mesh_3d_renderer(mesh)
    set_line_3d_renderer(lines, [(None, QColor("#e31a1c"))])
    return provider, mesh


def open_view(iface, mesh):
    """A 3D map view of the project's layers without the flat terrain plane (it would cut the TIN)."""
    from qgis.PyQt.QtWidgets import QApplication

    canvas = iface.createNewMapCanvas3D("TIN and edges")
    for window in QApplication.topLevelWidgets():  # the view opens in its own window; no window manager sizes it
        if window.isVisible() and window is not iface.mainWindow():
            window.setGeometry(0, 0, *SIZE)
    settings = canvas.mapSettings()
    settings.setTerrainRenderingEnabled(False)
    settings.setExtent(mesh.extent())
    return canvas


def look_at(canvas, pitch):
    """The camera on the TIN's centre at mid height (world coordinates: x east, y up, z south of the origin)."""
    from qgis.core import QgsVector3D

    scene, controller = canvas.scene(), canvas.cameraController()
    scene.viewZoomFull()
    heights = scene.elevationRange()
    centre = QgsVector3D(0.0, (heights.lower() + heights.upper()) / 2, 0.0)
    controller.setLookingAtPoint(centre, controller.distance() * 0.68, pitch, 0.0)


def when_ready(canvas, then, polls=0):
    """Call then() once the scene has no pending jobs (polled: the scene has no 'loaded' signal), at most 2 min."""
    from qgis.PyQt.QtCore import QTimer

    scene = canvas.scene()
    if (polls > 10 and scene is not None and scene.totalPendingJobsCount() == 0) or polls > 600:
        QTimer.singleShot(1500, then)  # a few frames after the last job
    else:
        QTimer.singleShot(200, lambda: when_ready(canvas, then, polls + 1))


def capture(canvas):
    from qgis.PyQt.QtGui import QGuiApplication

    return QGuiApplication.primaryScreen().grabWindow(canvas.winId()).toImage()


def compose(images, captions):
    """The views side by side with a caption under each."""
    from qgis.PyQt.QtCore import QRect, Qt
    from qgis.PyQt.QtGui import QColor, QFont, QImage, QPainter

    width, height, caption = images[0].width(), images[0].height(), 40
    sheet = QImage(width * len(images), height + caption, QImage.Format.Format_RGB32)
    sheet.fill(QColor("white"))
    painter = QPainter(sheet)
    painter.setFont(QFont("DejaVu Sans", 16))
    for k, (image, text) in enumerate(zip(images, captions)):
        painter.drawImage(k * width, 0, image)
        painter.drawText(QRect(k * width, height, width, caption), Qt.AlignmentFlag.AlignCenter, text)
    painter.end()
    return sheet


def render_in_qgis():
    """Inside the QGIS desktop: build the layers, open the 3D view, take each camera pitch, save, quit."""
    from qgis.utils import iface

    work = os.environ["TINEDGES_3D_WORK"]
    sys.path.insert(0, PLUGIN_PATH)
    provider, mesh = make_layers(work)
    from tin_edge_detection.algorithms.styles import LIFT

    canvas = open_view(iface, mesh)
    images = []

    def next_view():
        if images:
            images[-1] = capture(canvas)
        if len(images) == len(VIEWS):
            compose(images, [f"{text}, edges above {THRESHOLD}° lifted {LIFT:g} m" for _, text in VIEWS]).save(TARGET)
            open(os.path.join(work, "done"), "w").close()
            os._exit(0)  # QGIS 3.40 crashes in its layer tree when it quits with layers added from --code
        look_at(canvas, VIEWS[len(images)][0])
        images.append(None)
        when_ready(canvas, next_view)

    when_ready(canvas, next_view)
    render_in_qgis.keep = (provider, canvas)  # Python must hold the provider and the canvas while QGIS runs


if os.environ.get("TINEDGES_3D_WORK"):  # run by QGIS's --code
    try:
        render_in_qgis()
    except Exception:  # QGIS would show it in a dialog and wait for a click that never comes
        import traceback

        traceback.print_exc()
        sys.stderr.flush()
        os._exit(1)
elif __name__ == "__main__":
    launch()
