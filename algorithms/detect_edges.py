"""tinedges:detectedges — edges where adjacent triangles meet at more than a threshold angle."""

import numpy as np
from qgis.core import (
    Qgis,
    QgsFields,
    QgsProcessingException,
    QgsProcessingMultiStepFeedback,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFileDestination,
    QgsVectorFileWriter,
)
from qgis.PyQt.QtCore import QMetaType

from ..core.dihedral import CONCAVE, CONVEX, CONVEXITIES, convexity_names, dihedral_angles
from ..core.generalise import GENERALISE_TOLERANCE, generalise
from ..core.geometry import index_dtype, plan_edge_lengths
from ..core.hysteresis import DEFAULT_THRESHOLD, select_hysteresis
from ..core.mesh_io import write_obj
from ..core.polylines import merge_segments
from ..core.strip import STRIP_HALF_WIDTH, select_across_strip
from ..core.wkb import linestring_wkb, segments_wkb, triangles_wkb
from .base import TinEdgesAlgorithm, run_core
from .cleaning import add_cleaning_inputs, cleaning_options, read_tin
from .i18n import tr_format
from .inputs import MESH_CRS, check_mesh_input, require_crs
from .parameters import (
    add_edge_type_input,
    add_low_threshold_input,
    add_mesh_crs_input,
    add_mesh_input,
    low_threshold_of,
    number_parameter,
)
from .sinks import make_fields, output_crs, transform_xyz, write_features
from .styles import GraduatedStyle, angle_breaks

SEGMENT_FIELDS = (
    ("angle_deg", QMetaType.Type.Double),
    ("convexity", QMetaType.Type.QString),
    ("face_a", QMetaType.Type.LongLong),
    ("face_b", QMetaType.Type.LongLong),
    ("length_3d", QMetaType.Type.Double),
)
LINE_FIELDS = (
    ("line_id", QMetaType.Type.LongLong),
    ("convexity", QMetaType.Type.QString),
    ("segments", QMetaType.Type.LongLong),
    ("length_3d", QMetaType.Type.Double),
    ("mean_angle", QMetaType.Type.Double),
    ("max_angle", QMetaType.Type.Double),
)
FACE_FIELDS = (("face_id", QMetaType.Type.LongLong), ("max_angle", QMetaType.Type.Double))


class OutputPoints:
    """The used vertices in the output CRS, indexed by mesh vertex id: only those are transformed
    and held, not a copy of every vertex (a 32M-face mesh has 16M)."""

    def __init__(self, vertices, used, points):
        self.points = points
        self.position = np.full(len(vertices), -1, dtype=index_dtype(len(used)))
        self.position[used] = np.arange(len(used))

    def index(self, vertex_ids):
        return self.position[vertex_ids]

    def __getitem__(self, vertex_ids):
        return self.points[self.position[vertex_ids]]


def _output_points(table, selected, face_ids, crs_pair, context):
    """The vertices the outputs use (of the selected edges and of the faces asked for), transformed."""
    used = [table.edge_vertices[selected].ravel()]
    if face_ids is not None:
        used.append(table.faces[face_ids].ravel())
    used = np.unique(np.concatenate(used))
    return OutputPoints(table.vertices, used, transform_xyz(table.vertices[used], *crs_pair, context))


class DetectEdgesAlgorithm(TinEdgesAlgorithm):
    NAME = "detectedges"
    GROUP = "edges"
    MESH_INPUTS = ("INPUT",)
    INPUT, THRESHOLD, EDGE_TYPE, MERGE, MIN_LENGTH, MESH_CRS, LOW_THRESHOLD = (
        "INPUT",
        "THRESHOLD",
        "EDGE_TYPE",
        "MERGE_LINES",
        "MIN_LINE_LENGTH",
        "MESH_CRS",
        "LOW_THRESHOLD",
    )
    EDGES, FACES, OUTPUT_OBJ, OUTPUT_DXF = "EDGES", "FACES", "OUTPUT_OBJ", "OUTPUT_DXF"
    PEEL_HULL, GENERALISE, ACROSS_STRIP = "PEEL_HULL", "GENERALISE", "ACROSS_STRIP"

    def display_name(self):
        return self.tr("Detect edges (dihedral angle)")

    def short_help(self):
        return self.tr(
            "Finds terrain edges (breaklines such as terrace rims, quarry walls, road cuts and embankments) "
            "in a TIN. For every interior edge shared by two triangles it measures the angle between their "
            "normals (0° = coplanar) and keeps the edges above the threshold, as in 'Edge detection using "
            "triangular network decimation'.<br><br>"
            "The mesh is cleaned first (duplicate vertices merged, duplicate and zero-area faces dropped), "
            "and every face of a 2.5D terrain is turned to face up, so that wrongly wound faces do not show "
            "as false 180° edges. The slivers and long triangles a Delaunay TIN spans along the data's edge "
            "are peeled off first, as the triangulation does. Boundary edges are never candidates; edges "
            "shared by more than two faces (non-manifold) are counted in the log.<br><br>"
            "Convex edges are crests and rims, concave edges valleys and toes of slopes. "
            "Results are written in the project CRS, or in the mesh's where the project's is geographic (in "
            "degrees) or not set; a mesh without a CRS needs one given, or a projected project CRS."
        )

    def initAlgorithm(self, config=None):
        add_mesh_input(self, self.INPUT, self.tr("Input TIN mesh"))
        self.add(
            number_parameter(self.THRESHOLD, self.tr("Threshold angle (degrees)"), DEFAULT_THRESHOLD, 0.0, 180.0),
            self.tr(
                "Edges whose dihedral angle is larger than this are selected. The paper used 30° for vineyard "
                "terraces and 35° for a quarry; the angle histogram algorithm helps to choose."
            ),
        )
        add_low_threshold_input(self, self.LOW_THRESHOLD)
        add_edge_type_input(self, self.EDGE_TYPE)
        self.add(
            QgsProcessingParameterBoolean(self.ACROSS_STRIP, self.tr("Angle accumulated across a narrow strip"), False),
            tr_format(
                "For rims rounded over two or three triangles, which no single edge angle shows: compare the "
                "threshold with the angle between the faces {:g} median edge lengths to either side of each edge "
                "(the sum of the turns along that short cross-profile), and keep an edge only where its own angle "
                "is the largest of its two triangles, so that a rounded rim gives one line. 2.5D terrain only. "
                "The outputs' angles stay each edge's own.",
                STRIP_HALF_WIDTH,
            ),
            advanced=True,
        )
        self.add(
            QgsProcessingParameterBoolean(self.MERGE, self.tr("Merge segments into breaklines"), False),
            self.tr(
                "Join connected selected edges of the same convexity into polylines, broken where three or more "
                "meet. Each line carries its length and its mean and largest angle. Off: one line per triangle edge."
            ),
        )
        self.add(
            number_parameter(self.MIN_LENGTH, self.tr("Minimum breakline length (map units)"), 0.0, 0.0),
            self.tr("With merging on, drop breaklines shorter than this (isolated noise)."),
            advanced=True,
        )
        self.add(
            QgsProcessingParameterBoolean(self.GENERALISE, self.tr("Generalise the breaklines"), False),
            tr_format(
                "With merging on, write each breakline simplified and smoothed instead of along every triangle "
                "edge, which zigzags across steep walls: Douglas–Peucker in plan within {:g} median edge length "
                "of the mesh, then one smoothing pass that moves a vertex at most half that. The kept vertices "
                "are TIN vertices (Z on the surface). Off: the raw merged edges.",
                GENERALISE_TOLERANCE,
            ),
        )
        add_cleaning_inputs(self)
        add_mesh_crs_input(
            self,
            self.MESH_CRS,
            self.tr(
                "The CRS of the mesh coordinates. Empty: the mesh layer's CRS, else the CRS stored in a PLY "
                "written by this plugin, else the project CRS."
            ),
        )
        self._add_outputs()

    def _add_outputs(self):
        """The outputs: layers, files and the numbers a model can pass on."""
        self.add(
            QgsProcessingParameterFeatureSink(self.EDGES, self.tr("Edges"), Qgis.ProcessingSourceType.VectorLine),
            self.tr("3D lines of the selected edges, with angle, convexity, faces and 3D length."),
        )
        self.add(
            QgsProcessingParameterFeatureSink(
                self.FACES,
                self.tr("Faces at the edges"),
                Qgis.ProcessingSourceType.VectorPolygon,
                optional=True,
                createByDefault=False,
            ),
            self.tr("3D triangles that touch a selected edge, with the largest selected angle at each."),
        )
        self.add(
            QgsProcessingParameterFileDestination(
                self.OUTPUT_OBJ,
                self.tr("Faces at the edges as OBJ"),
                self.tr("Wavefront OBJ (*.obj)"),
                optional=True,
                createByDefault=False,
            ),
            self.tr("The same triangles as a Wavefront OBJ mesh, as the paper's script exported."),
        )
        self.add(
            QgsProcessingParameterFileDestination(
                self.OUTPUT_DXF,
                self.tr("Edges as DXF"),
                self.tr("DXF (*.dxf)"),
                optional=True,
                createByDefault=False,
            ),
            self.tr("The selected edges as 3D DXF lines, for CAD."),
        )
        self.add_number_outputs(
            (
                ("INTERIOR_EDGES", self.tr("Interior edges")),
                ("SELECTED_EDGES", self.tr("Selected edges")),
                ("SELECTED_PERCENT", self.tr("Selected edges (%)")),
                ("OUTPUT_FEATURES", self.tr("Features written")),
            )
        )

    def process(self, parameters, context, feedback, outputs):
        threshold = self.parameterAsDouble(parameters, self.THRESHOLD, context)
        if not 0.0 <= threshold <= 180.0:
            raise QgsProcessingException(self.tr("The threshold angle must lie between 0 and 180 degrees."))
        convexity = CONVEXITIES[self.parameterAsEnum(parameters, self.EDGE_TYPE, context)]
        low = low_threshold_of(self, parameters, self.LOW_THRESHOLD, context, threshold)
        mesh = check_mesh_input(self, self._mesh, feedback)
        steps = QgsProcessingMultiStepFeedback(5, feedback)
        tin = read_tin(steps, mesh.path, cleaning_options(self, parameters, context))
        vertices, faces = tin.vertices, tin.faces
        del tin
        require_crs(self, mesh.crs, MESH_CRS)
        steps.setCurrentStep(1)
        table = run_core(steps, dihedral_angles, vertices, faces)
        del vertices, faces  # the table holds the vertices and its own oriented faces
        self._log_table(table, feedback)
        across = self.parameterAsBoolean(parameters, self.ACROSS_STRIP, context)
        if across:  # its own rule for one line per rounded rim; no hysteresis
            low = 0.0
        selected = (
            select_hysteresis(table, threshold, low, convexity)
            if low > 0
            else self._select(table, threshold, convexity, across)
        )
        n_selected = int(selected.sum())
        percent = 100.0 * n_selected / max(table.interior_edges, 1)
        if low > 0:
            feedback.pushInfo(
                tr_format(
                    "{:,} of {:,} interior edges are above {:g}° or above {:g}° joined to them ({:.2f} %)",
                    n_selected,
                    table.interior_edges,
                    threshold,
                    low,
                    percent,
                )
            )
        else:
            feedback.pushInfo(
                tr_format(
                    "{:,} of {:,} interior edges are above {:g}° ({:.2f} %)",
                    n_selected,
                    table.interior_edges,
                    threshold,
                    percent,
                )
            )

        target_crs = output_crs(context, mesh.crs, feedback)
        results = self._write_outputs(
            parameters, context, steps, outputs, table, selected, threshold, (mesh.crs, target_crs)
        )
        results.update(INTERIOR_EDGES=table.interior_edges, SELECTED_EDGES=n_selected, SELECTED_PERCENT=percent)
        return results

    def _write_outputs(self, parameters, context, steps, outputs, table, selected, threshold, crs_pair):
        """Edges, and the faces, OBJ and DXF asked for: their results."""
        merge = self.parameterAsBoolean(parameters, self.MERGE, context)
        obj_path = self.parameterAsFileOutput(parameters, self.OUTPUT_OBJ, context)
        dxf_path = self.parameterAsFileOutput(parameters, self.OUTPUT_DXF, context)
        want_faces = parameters.get(self.FACES) is not None
        face_ids, face_angle = table.face_max_angle(selected) if (want_faces or obj_path) else (None, None)
        xyz = _output_points(table, selected, face_ids, crs_pair, context)
        target_crs = crs_pair[1]

        steps.setCurrentStep(2)
        if merge:
            min_length = self.parameterAsDouble(parameters, self.MIN_LENGTH, context)
            simplify = self.parameterAsBoolean(parameters, self.GENERALISE, context)
            to_output = (lambda points: transform_xyz(points, crs_pair[0], target_crs, context)) if simplify else None
            fields, wkbs, attributes = self._breaklines(table, selected, xyz, min_length, to_output)
        else:
            fields, wkbs, attributes = self._segments(table, selected, xyz)
        sink, edges_id = outputs.sink(self.EDGES, fields, Qgis.WkbType.LineStringZ, target_crs)
        write_features(sink, fields, wkbs, attributes, steps)
        results = {self.EDGES: edges_id, "OUTPUT_FEATURES": len(wkbs)}
        angle_field = "max_angle" if merge else "angle_deg"
        GraduatedStyle.attach(context, edges_id, angle_field, angle_breaks(threshold, table.angle_deg.max(initial=0)))

        steps.setCurrentStep(3)
        face_sink, faces_id = outputs.sink(self.FACES, make_fields(FACE_FIELDS), Qgis.WkbType.PolygonZ, target_crs)
        if face_sink is not None:
            face_values = [list(v) for v in zip(face_ids.tolist(), np.round(face_angle, 6).tolist())]
            write_features(
                face_sink, make_fields(FACE_FIELDS), triangles_wkb(xyz[table.faces[face_ids]]), face_values, steps
            )
            results[self.FACES] = faces_id
            GraduatedStyle.attach(context, faces_id, "max_angle", angle_breaks(threshold, face_angle.max(initial=0)))

        steps.setCurrentStep(4)
        if obj_path:
            write_obj(outputs.file(obj_path), xyz.points, xyz.index(table.faces[face_ids]), steps.isCanceled)
            results[self.OUTPUT_OBJ] = obj_path
        if dxf_path:
            self._write_dxf(outputs.file(dxf_path, suffix=".dxf"), wkbs, target_crs, context, steps)
            results[self.OUTPUT_DXF] = dxf_path
        return results

    def _select(self, table, threshold, convexity, across_strip):
        return select_across_strip(table, threshold, convexity) if across_strip else table.select(threshold, convexity)

    def _log_table(self, table, feedback):
        feedback.pushInfo(
            tr_format(
                "{:,} interior edges, {:,} boundary edges, {:,} non-manifold edges",
                table.interior_edges,
                table.boundary_edges,
                table.non_manifold_edges,
            )
        )
        if table.is_25d:
            feedback.pushInfo(tr_format("2.5D terrain: {:,} faces turned to face up", table.flipped_faces))
        else:
            feedback.pushInfo(
                tr_format(
                    "Not single-valued in plan: oriented alike with their neighbours, {:,} faces face down (folds "
                    "such as decimation leaves, or overhangs) or the mesh has vertical faces; {:,} faces flipped",
                    table.folded_faces,
                    table.flipped_faces,
                )
            )
        if table.non_manifold_edges:
            feedback.pushWarning(
                tr_format(
                    "{:,} edges are shared by more than two faces (non-manifold); they are not measured.",
                    table.non_manifold_edges,
                )
            )
        if table.inconsistent_edges:
            feedback.pushWarning(
                tr_format(
                    "{:,} edges join faces that cannot be oriented alike (a non-orientable mesh).",
                    table.inconsistent_edges,
                )
            )

    def _segments(self, table, selected, xyz):
        ev = table.edge_vertices[selected]
        wkbs = segments_wkb(xyz[ev[:, 0]], xyz[ev[:, 1]])
        attributes = zip(
            np.round(table.angle_deg[selected], 6).tolist(),
            convexity_names(table.convexity[selected]).tolist(),
            table.face_a[selected].tolist(),
            table.face_b[selected].tolist(),
            np.round(table.edge_lengths(selected), 4).tolist(),
        )
        return make_fields(SEGMENT_FIELDS), wkbs, [list(a) for a in attributes]

    def _breaklines(self, table, selected, xyz, min_length, to_output=None):
        """Merged lines with their attributes; with to_output (mesh to output coordinates), generalised."""
        fields = make_fields(LINE_FIELDS)
        attributes, chains = [], []
        lengths = table.edge_lengths()
        for convexity in (CONVEX, CONCAVE):
            pick = np.flatnonzero(selected & (table.convexity == convexity))
            lines = merge_segments(table.edge_vertices[pick], len(table.vertices))
            if lines.count == 0:
                continue
            length = np.bincount(lines.segments, weights=lengths[pick], minlength=lines.count)
            angles = table.angle_deg[pick]
            segments = np.bincount(lines.segments, minlength=lines.count)
            mean = np.bincount(lines.segments, weights=angles, minlength=lines.count) / segments
            largest = np.zeros(lines.count)
            np.maximum.at(largest, lines.segments, angles)
            for line in np.flatnonzero(length >= min_length):
                chains.append(lines.vertex_ids[line])
                attributes.append(
                    [
                        len(attributes) + 1,
                        str(convexity_names(convexity)),
                        int(segments[line]),
                        round(float(length[line]), 4),
                        round(float(mean[line]), 6),
                        round(float(largest[line]), 6),
                    ]
                )
        if to_output is None:
            return fields, [linestring_wkb(xyz[ids]) for ids in chains], attributes
        tolerance = GENERALISE_TOLERANCE * float(np.median(plan_edge_lengths(table.vertices, table.faces)))
        simplified = generalise([table.vertices[ids] for ids in chains], tolerance)
        if simplified:
            counts = np.cumsum([len(points) for points in simplified])[:-1]
            simplified = np.split(to_output(np.concatenate(simplified)), counts)
        return fields, [linestring_wkb(points) for points in simplified], attributes

    def _write_dxf(self, path, wkbs, crs, context, feedback):
        """The edges as DXF lines into `path`, a staged file ending in .dxf (the writer insists on it)."""
        options = QgsVectorFileWriter.SaveVectorOptions()
        options.driverName = "DXF"
        writer = QgsVectorFileWriter.create(
            path, QgsFields(), Qgis.WkbType.LineStringZ, crs, context.transformContext(), options
        )
        if writer.hasError() != QgsVectorFileWriter.WriterError.NoError:
            raise QgsProcessingException(tr_format("Cannot write DXF: {}", writer.errorMessage()))
        try:
            write_features(writer, QgsFields(), wkbs, [[]] * len(wkbs), feedback)
        finally:
            del writer  # closes the file
