"""tinedges:edgehierarchy — edges at every decimation level, and how far up each one survives."""
import os

import numpy as np
from qgis.core import (
    Qgis,
    QgsProcessing,
    QgsProcessingException,
    QgsProcessingMultiStepFeedback,
    QgsProcessingOutputNumber,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterFolderDestination,
    QgsProcessingParameterNumber,
    QgsProcessingParameterString,
)
from qgis.PyQt.QtCore import QMetaType

from ..core.dihedral import EDGE_KINDS, convexity_names, dihedral_angles
from ..core.errors import MeshError
from ..core.hierarchy import default_tolerance, level_colour, persistence
from ..core.histogram import analyse_angles
from ..core.levels import parse_levels
from ..core.cleaning import read_clean_mesh
from ..core.mesh_io import declared_faces
from ..core.report import write_html
from ..core.wkb import segments_wkb
from .base import (
    TinEdgesAlgorithm,
    add_edge_type_input,
    check_mesh_input,
    resolve_mesh_input,
    run_core,
)
from .decimate_mesh import add_decimation_parameter
from .output import (
    LevelStyle,
    MeshLayerStyle,
    discard_output,
    make_fields,
    output_crs,
    transform_xyz,
    write_features,
    write_table,
)
from .parameters import PointCloudInput, add_mesh_input
from .suggestions import add_method_input, chosen_method, method_help, method_label

EDGE_FIELDS = (
    ("level", QMetaType.Type.Int),
    ("angle_deg", QMetaType.Type.Double),
    ("convexity", QMetaType.Type.QString),
    ("length_3d", QMetaType.Type.Double),
    ("persistence", QMetaType.Type.Int),
)
SUMMARY_FIELDS = (
    ("level", QMetaType.Type.Int),
    ("faces", QMetaType.Type.LongLong),
    ("vertices", QMetaType.Type.LongLong),
    ("interior_edges", QMetaType.Type.LongLong),
    ("threshold", QMetaType.Type.Double),
    ("edges_above", QMetaType.Type.LongLong),
    ("percent_above", QMetaType.Type.Double),
    ("tolerance", QMetaType.Type.Double),
)


class EdgeHierarchyAlgorithm(TinEdgesAlgorithm):
    NAME = "edgehierarchy"
    GROUP = "edges"
    MESH_INPUTS = ("INPUT",)
    DECIMATION = "DECIMATION"
    INPUT, POINT_CLOUD, LEVELS, THRESHOLD_MODE, THRESHOLD, METHOD, EDGE_TYPE, TOLERANCE = (
        "INPUT", "POINT_CLOUD", "LEVELS", "THRESHOLD_MODE", "THRESHOLD", "METHOD", "EDGE_TYPE", "TOLERANCE",
    )
    LEVELS_FOLDER, EDGES, SUMMARY, REPORT = "LEVELS_FOLDER", "EDGES", "SUMMARY", "REPORT"

    def display_name(self):
        return self.tr("Edge hierarchy across decimation levels")

    def short_help(self):
        return self.tr(
            "The paper's central idea as one run: decimate a TIN into levels of detail (MeshLab's QECD), detect "
            "the edges at every level and find which of them survive. Terrace rims and quarry walls stay "
            "prominent up to the coarsest level, while minor breaks vanish after the first.<br><br>"
            "Each edge of the finest level gets a persistence: the coarsest level at which an edge of the same "
            "convexity was still detected within the tolerance (1 = found at the finest level only). All levels' "
            "edges go into one layer with a level field, coloured as in the paper (level 2 yellow, 3 orange, "
            "4 red, 5 burgundy, finer levels light), and drawn in the 3D view as lines slightly above the "
            "surface. The summary table joins the paper's Tab. 3 and Tab. 5; the report shows the angle "
            "histograms of every level.<br><br>"
            "Give a mesh, or a point cloud: its ground points are then triangulated first with the "
            "triangulation algorithm's defaults."
        )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS API name)
        add_mesh_input(self, self.INPUT, self.tr("Input TIN mesh"), optional=True)  # or the point cloud
        cloud = PointCloudInput(self.POINT_CLOUD, self.tr("Or: point cloud to triangulate first"), optional=True)
        cloud.setHelp(self.tr(
            "A LAS/LAZ point cloud used instead of a mesh: its ground points (class 2) are triangulated with "
            "the defaults of 'Triangulate ground points'."
        ))
        self.addParameter(cloud)

        levels = QgsProcessingParameterString(self.LEVELS, self.tr("Level sequence"), "1000000, 0.2, 0.2, 0.2, 0.2")
        levels.setHelp(self.tr(
            "As in the decimation algorithm: a whole number is a target face count, a number below 1 a share of "
            "the previous level. A first target at or above the input's size is capped: the input itself is "
            "level 1. The default is the paper's sequence."
        ))
        self.addParameter(levels)
        add_decimation_parameter(self, self.DECIMATION)

        mode = QgsProcessingParameterEnum(
            self.THRESHOLD_MODE, self.tr("Threshold"),
            [self.tr("One angle for every level"), self.tr("Suggested per level (angle histogram)")],
            defaultValue=0,
        )
        mode.setHelp(self.tr(
            "One angle for all levels, as in the paper, or each level's own suggestion from its angle histogram "
            "(coarser levels have larger angles)."
        ))
        self.addParameter(mode)

        threshold = QgsProcessingParameterNumber(
            self.THRESHOLD, self.tr("Threshold angle (degrees)"), Qgis.ProcessingNumberParameterType.Double,
            30.0, False, 0.0, 180.0,
        )
        threshold.setHelp(self.tr("With one angle for every level: edges above it are detected (paper: 30–35°)."))
        self.addParameter(threshold)

        add_method_input(self, self.METHOD, self.tr("Suggestion method"), self.tr(
            "With suggested thresholds: the histogram method (see 'Angle histograms')."), advanced=True)

        add_edge_type_input(self, self.EDGE_TYPE)

        tolerance = QgsProcessingParameterNumber(
            self.TOLERANCE, self.tr("Match tolerance (map units, 0 = automatic)"),
            Qgis.ProcessingNumberParameterType.Double, 0.0, False, 0.0,
        )
        tolerance.setHelp(self.tr(
            "How far (in plan) an edge of a coarser level may lie from a finest-level edge and still count as "
            "the same edge. 0: half the edge length expected at that level (the finest level's median edge "
            "length times the square root of the face ratio), since a coarse edge stands for a strip of fine "
            "triangles about one coarse edge wide."
        ))
        tolerance.setFlags(tolerance.flags() | Qgis.ProcessingParameterFlag.Advanced)
        self.addParameter(tolerance)

        folder = QgsProcessingParameterFolderDestination(self.LEVELS_FOLDER, self.tr("Folder for the level meshes"))
        folder.setHelp(self.tr("The level PLYs (and the TIN of a point cloud) are written here and loaded."))
        self.addParameter(folder)

        edges = QgsProcessingParameterFeatureSink(self.EDGES, self.tr("Edges of all levels"),
                                                  QgsProcessing.SourceType.TypeVectorLine)
        edges.setHelp(self.tr(
            "3D lines of the detected edges of every level: level, angle, convexity, 3D length, and on the "
            "finest level the persistence."
        ))
        self.addParameter(edges)

        summary = QgsProcessingParameterFeatureSink(self.SUMMARY, self.tr("Level summary"),
                                                    QgsProcessing.SourceType.TypeVector)
        summary.setHelp(self.tr(
            "One row per level: faces, vertices, interior edges, threshold, edges above it and their percent, "
            "and the match tolerance (the paper's Tab. 3 and 5)."
        ))
        self.addParameter(summary)

        report = QgsProcessingParameterFileDestination(
            self.REPORT, self.tr("Histogram report"), self.tr("HTML files (*.html)"), optional=True
        )
        report.setHelp(self.tr("The angle histograms and CDFs of every level, with the thresholds (HTML)."))
        self.addParameter(report)

        for name, description in (
            ("LEVEL_COUNT", self.tr("Levels")),
            ("FINEST_EDGES", self.tr("Edges detected at the finest level")),
            ("PERSISTENT_EDGES", self.tr("Finest-level edges that persist to the coarsest level")),
        ):
            self.addOutput(QgsProcessingOutputNumber(name, description))

    def checkParameterValues(self, parameters, context):  # noqa: N802
        try:
            parse_levels(self.parameterAsString(parameters, self.LEVELS, context))
        except MeshError as exc:
            return False, str(exc)
        return super().checkParameterValues(parameters, context)

    def input_given(self, parameters):
        return any(parameters.get(name) not in (None, "") for name in (self.INPUT, self.POINT_CLOUD))

    def prepareAlgorithm(self, parameters, context, feedback):  # noqa: N802
        self._mesh = resolve_mesh_input(self, parameters, self.INPUT, context)
        return True

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
        try:
            levels = parse_levels(self.parameterAsString(parameters, self.LEVELS, context))
        except MeshError as exc:
            raise QgsProcessingException(str(exc)) from exc
        suggested = self.parameterAsEnum(parameters, self.THRESHOLD_MODE, context) == 1
        threshold = None if suggested else self.parameterAsDouble(parameters, self.THRESHOLD, context)
        method = chosen_method(self, parameters, self.METHOD, context)
        kind = EDGE_KINDS[self.parameterAsEnum(parameters, self.EDGE_TYPE, context)]
        tolerance = self.parameterAsDouble(parameters, self.TOLERANCE, context)
        folder = self.parameterAsFileOutput(parameters, self.LEVELS_FOLDER, context)
        created = not os.path.isdir(folder)
        written = []  # the files this run put into the folder, removed again if it fails
        results = None
        try:
            results = self._run(parameters, context, feedback, levels, threshold, method, kind, tolerance,
                                folder, written)
        finally:
            if not results:
                for path in written:
                    if os.path.isfile(path):
                        os.remove(path)
                if created and os.path.isdir(folder) and not os.listdir(folder):
                    os.rmdir(folder)
        return results

    def _run(self, parameters, context, feedback, levels, threshold, method, kind, tolerance, folder, written):
        import processing

        report_path = self.parameterAsFileOutput(parameters, self.REPORT, context)
        os.makedirs(folder, exist_ok=True)
        cloud = parameters.get(self.POINT_CLOUD)
        steps = QgsProcessingMultiStepFeedback(len(levels) + 4, feedback)

        if cloud and not self._mesh.path:
            feedback.pushInfo(self.tr("Triangulating the ground points of the point cloud"))
            tin = processing.run(
                "tinedges:triangulateground", {"INPUT": cloud, "OUTPUT": os.path.join(folder, "ground_tin.ply")},
                context=context, feedback=steps, is_child_algorithm=True,
            )
            written.append(tin["OUTPUT"])
            mesh = check_mesh_input(self, resolve_mesh_input(self, {self.INPUT: tin["OUTPUT"]}, self.INPUT, context))
        else:
            mesh = check_mesh_input(self, self._mesh)
        if steps.isCanceled():
            return {}

        steps.setCurrentStep(1)
        decimation = self.parameterAsEnum(parameters, self.DECIMATION, context)
        level_files = self._decimate(mesh, levels, decimation, folder, context, steps)
        if level_files is None:
            return {}
        written += [path for path in level_files if path != mesh.path]

        measured = []
        for number, path in enumerate(level_files, 1):
            steps.setCurrentStep(1 + number)
            level = self._measure(number, path, threshold, method, kind, steps)
            if level is None:
                return {}
            measured.append(level)
            feedback.pushInfo(self.tr("Level {}: {:,} faces, {:,} of {:,} interior edges above {:.2f}°").format(
                number, level["analysis"].faces, len(level["angle"]), level["analysis"].interior_edges,
                level["analysis"].threshold))

        steps.setCurrentStep(len(levels) + 2)
        finest = measured[0]
        for level in measured:
            level["tolerance"] = tolerance or default_tolerance(
                finest["median_length"], finest["analysis"].faces, level["analysis"].faces)
        finest["persistence"] = persistence(
            (0.5 * (finest["start"][:, :2] + finest["end"][:, :2]), finest["convexity"]),
            [(m["start"][:, :2], m["end"][:, :2], m["convexity"]) for m in measured[1:]],
            [m["tolerance"] for m in measured[1:]],
        )
        persistent = int((finest["persistence"] == len(measured)).sum())
        feedback.pushInfo(self.tr("{:,} of {:,} finest-level edges persist to level {}").format(
            persistent, len(finest["angle"]), len(measured)))

        steps.setCurrentStep(len(levels) + 3)
        target_crs = output_crs(context, mesh.crs, feedback)
        edges_id = self._write_edges(parameters, context, measured, mesh.crs, target_crs, steps)
        if edges_id is None:
            return {}
        summary_id = self._write_summary(parameters, context, measured)
        results = {self.LEVELS_FOLDER: folder, self.EDGES: edges_id, self.SUMMARY: summary_id}
        if report_path:
            write_html(report_path, [m["analysis"] for m in measured], method,
                       self._report_settings(threshold, method, kind), method_help())
            results[self.REPORT] = report_path
        LevelStyle.attach(context, edges_id, {n: level_colour(n, len(measured)) for n in range(1, len(measured) + 1)})
        results.update(LEVEL_COUNT=len(measured), FINEST_EDGES=len(finest["angle"]), PERSISTENT_EDGES=persistent)
        return results

    def _decimate(self, mesh, levels, decimation, folder, context, feedback):
        """The level files, finest first; a first target at or above the input's size keeps the input.
        decimation: the choice of decimatemesh's DECIMATION (single pass or tiles)."""
        import processing

        input_faces = declared_faces(mesh.path)  # from the header: no need to read the whole mesh twice
        if input_faces is None:
            loaded = run_core(self, feedback, read_clean_mesh, mesh.path)
            if loaded is None:
                return None
            input_faces = len(loaded[1])
            del loaded
        keep_input = bool(levels[0].faces) and levels[0].faces >= input_faces
        if keep_input:
            feedback.pushInfo(self.tr("The input ({:,} faces) is level 1: the first target of {:,} faces is capped")
                              .format(input_faces, levels[0].faces))
            name = self.tr("{} level 1 ({:,} faces)").format(os.path.splitext(os.path.basename(mesh.path))[0],
                                                           input_faces)
            MeshLayerStyle.load(context, mesh.path, name, mesh.crs, sort_key=len(levels))
            levels = levels[1:]
        files = [mesh.path] if keep_input else []
        if levels:
            result = processing.run("tinedges:decimatemesh", {
                "INPUT": mesh.path, "LEVELS": ", ".join(level.text for level in levels),
                "MESH_CRS": mesh.crs if mesh.crs.isValid() else None,
                "OUTPUT_FOLDER": folder, "TABLE": "TEMPORARY_OUTPUT", "DECIMATION": decimation,
            }, context=context, feedback=feedback, is_child_algorithm=True)
            if feedback.isCanceled() or not result:
                return None
            files += result["LEVEL_FILES"]
        return files

    def _measure(self, number, path, threshold, method, kind, feedback):
        """The selected edges of one level as plain arrays (the full edge table is dropped)."""
        loaded = run_core(self, feedback, read_clean_mesh, path)
        if loaded is None:
            return None
        vertices, faces, _ = loaded
        table = run_core(self, feedback, dihedral_angles, vertices, faces)
        if table is None:
            return None
        try:
            analysis = analyse_angles(self.tr("Level {}").format(number), len(faces), table.angle_deg, 1.0,
                                      threshold, method=method)
        except MeshError as exc:
            raise QgsProcessingException(str(exc)) from exc
        selected = table.select(analysis.threshold, kind)
        ev = table.edge_vertices[selected]
        return {
            "analysis": analysis,
            "vertices": len(vertices),
            "start": vertices[ev[:, 0]],
            "end": vertices[ev[:, 1]],
            "angle": table.angle_deg[selected],
            "convexity": table.convexity[selected],
            "median_length": float(np.median(table.edge_lengths())),
        }

    def _write_edges(self, parameters, context, measured, mesh_crs, target_crs, feedback):
        fields = make_fields(EDGE_FIELDS)
        sink, edges_id = self.parameterAsSink(parameters, self.EDGES, context, fields,
                                              Qgis.WkbType.LineStringZ, target_crs)
        if sink is None:
            raise QgsProcessingException(self.invalidSinkError(parameters, self.EDGES))
        for number, level in enumerate(measured, 1):
            start = transform_xyz(level["start"], mesh_crs, target_crs, context)
            end = transform_xyz(level["end"], mesh_crs, target_crs, context)
            lengths = np.round(np.linalg.norm(level["end"] - level["start"], axis=1), 4).tolist()
            persistence_values = level.get("persistence")
            persistence_values = (persistence_values.tolist() if persistence_values is not None
                                  else [None] * len(lengths))
            attributes = [list(row) for row in zip(
                [number] * len(lengths), np.round(level["angle"], 6).tolist(),
                convexity_names(level["convexity"]).tolist(), lengths, persistence_values,
            )]
            band = (100.0 * (number - 1) / len(measured), 100.0 * number / len(measured))
            if not write_features(sink, fields, segments_wkb(start, end), attributes, feedback, band):
                del sink
                discard_output(edges_id, context)
                return None
        return edges_id

    def _write_summary(self, parameters, context, measured):
        rows = [[n, m["analysis"].faces, m["vertices"], m["analysis"].interior_edges, round(m["analysis"].threshold, 6),
                 len(m["angle"]), 100.0 * len(m["angle"]) / max(m["analysis"].interior_edges, 1),
                 round(m["tolerance"], 4)] for n, m in enumerate(measured, 1)]
        return write_table(self, parameters, self.SUMMARY, context, SUMMARY_FIELDS, rows)

    def _report_settings(self, threshold, method, kind):
        if threshold is None:
            chosen = self.tr("suggested per level ({})").format(method_label(method))
        else:
            chosen = self.tr("{:g}° at every level").format(threshold)
        return [(self.tr("Threshold"), chosen), (self.tr("Edges"), kind)]
