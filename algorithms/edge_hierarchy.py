"""tinedges:edgehierarchy — edges at every decimation level, and how far up each one survives."""

import os

import numpy as np
from qgis.core import (
    Qgis,
    QgsProcessingMultiStepFeedback,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterFolderDestination,
    QgsProcessingParameterString,
)
from qgis.PyQt.QtCore import QMetaType

from ..core.dihedral import CONVEXITIES, convexity_names
from ..core.hierarchy import BASELINES, MATCH_ANGLE_DEG, MATCH_SHARE, MAX_TOLERANCE_SPACINGS, level_colour
from ..core.hierarchy_run import HierarchySettings, hierarchy_workflow
from ..core.hysteresis import DEFAULT_THRESHOLD
from ..core.i18n import tr_noop
from ..core.level_decimation import LevelDecimation
from ..core.patch_decimate import DECIMATION_METHODS
from ..core.report import write_html
from ..core.resources import BYTES_PER_FACE_DETECT
from ..core.wkb import segments_wkb
from .base import TinEdgesAlgorithm, run_core, run_step
from .cleaning import add_cleaning_inputs, cleaning_options, read_tin
from .decimation import add_decimation_parameter, decimator, redecimator
from .i18n import language, localise, tr_format
from .inputs import MESH_CRS, check_mesh_input, levels_of, require_crs, resolve_mesh_input
from .level_files import load_levels, write_levels
from .parameters import (
    PointCloudInput,
    add_edge_type_input,
    add_low_threshold_input,
    add_mesh_crs_input,
    add_mesh_input,
    add_stability_inputs,
    low_threshold_of,
    number_parameter,
    stability_of,
)
from .sinks import make_fields, output_crs, transform_xyz, write_features
from .styles import LevelStyle, MeshLayerStyle, tin_layer_name
from .suggestions import add_method_input, chosen_method, method_help, method_label

GROUND_TIN = "ground_tin.ply"
LEVEL_NUMBERING = tr_noop(
    "Levels are numbered as in the paper's Tab. 3: the TIN is level 0, and each step of the level sequence makes "
    "the next level, 1…n, from the one before it. Each level is logged as it is decimated (its step, faces and "
    "vertices), then as it is measured (its faces and the interior edges above its threshold), and last with "
    "its match tolerance and the share of level-1 edges that persist to it, against the baselines."
)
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
    ("unstable_edges", QMetaType.Type.LongLong),
    ("folded_faces", QMetaType.Type.LongLong),
    ("persist_percent", QMetaType.Type.Double),
    ("chance_percent", QMetaType.Type.Double),
    *((f"ratio_{name}", QMetaType.Type.Double) for name in BASELINES),
)


class EdgeHierarchyAlgorithm(TinEdgesAlgorithm):
    NAME = "edgehierarchy"
    GROUP = "edges"
    MESH_INPUTS = ("INPUT",)
    NO_INPUT = tr_noop("No input was given: give a TIN mesh or a point cloud to triangulate.")
    DECIMATION = "DECIMATION"
    INPUT, POINT_CLOUD, LEVELS, THRESHOLD_MODE, THRESHOLD, METHOD, EDGE_TYPE, TOLERANCE = (
        "INPUT",
        "POINT_CLOUD",
        "LEVELS",
        "THRESHOLD_MODE",
        "THRESHOLD",
        "METHOD",
        "EDGE_TYPE",
        "TOLERANCE",
    )
    LOW_THRESHOLD = "LOW_THRESHOLD"
    LEVELS_FOLDER, EDGES, SUMMARY, REPORT = "LEVELS_FOLDER", "EDGES", "SUMMARY", "REPORT"

    def display_name(self):
        return self.tr("Edge hierarchy across decimation levels")

    def short_help(self):
        return tr_format(
            "The paper's central idea as one run: decimate a TIN into levels of detail (MeshLab's QECD), detect "
            "the edges at every level and find which of them survive. Terrace rims and quarry walls stay "
            "prominent up to the coarsest level, while minor breaks vanish after the first.<br><br>"
            "Levels are numbered as in the paper's Tab. 3: the TIN is level 0, each step of the sequence "
            "makes the next level 1…n, in the file names, the tables, the layers and the log alike. Each edge "
            "of level 1 gets a persistence: the last level k up to which it has a match at every level 2…k in "
            "turn, a match being an edge of the same convexity, running within {:g}° of its direction, within "
            "the level's tolerance of at least {:g} % of its length (1 = no match at level 2). The summary "
            "gives, per level, the share of level-1 edges that persist that far, and that share divided by "
            "the share of three baselines that reach the level by the same rule: random segments of the "
            "same lengths and directions placed uniformly inside the TIN (chance), random edges of level 1's "
            "TIN, and level 1's edges bent between half the threshold and the threshold. All levels' edges "
            "go into one layer with a level field, coloured as in the "
            "paper (level 2 yellow, 3 orange, 4 red, 5 burgundy, level 1 light), and drawn in the 3D view as "
            "lines slightly above the surface. The summary table joins the paper's Tab. 3 and Tab. 5; the "
            "report shows the angle histograms of every level.<br><br>"
            "Give a mesh, or a point cloud: its ground points are then triangulated first with the "
            "triangulation algorithm's defaults.",
            MATCH_ANGLE_DEG,
            100 * MATCH_SHARE,
        )

    def initAlgorithm(self, config=None):
        add_mesh_input(self, self.INPUT, self.tr("Input, one of two: TIN mesh"), optional=True)
        self.add(
            PointCloudInput(self.POINT_CLOUD, self.tr("Input, one of two: point cloud to triangulate"), optional=True),
            self.tr(
                "A LAS/LAZ point cloud used instead of a mesh: its ground points (class 2) are triangulated with "
                "the defaults of 'Triangulate ground points'."
            ),
        )
        self.add(
            QgsProcessingParameterString(self.LEVELS, self.tr("Level sequence"), "1000000, 0.2, 0.2, 0.2, 0.2"),
            self.tr(
                "As in the decimation algorithm: a whole number is a target face count, a number below 1 a share of "
                "the previous level; each step makes one level, level 1 from the TIN (level 0). A first target at "
                "or above the input's size leaves the input as it is: level 1 is then the input. The default is "
                "the paper's sequence, made for TINs of millions of faces; on a smaller TIN give a sequence whose "
                "last level keeps a few hundred faces or more, since levels of a hundred faces hold only a few "
                "edges."
            ),
        )
        add_decimation_parameter(self, self.DECIMATION)
        self.add(
            QgsProcessingParameterEnum(
                self.THRESHOLD_MODE,
                self.tr("Threshold"),
                [self.tr("One angle for every level"), self.tr("Suggested per level (angle histogram)")],
                defaultValue=0,
            ),
            self.tr(
                "One angle for all levels, as in the paper, or each level's own suggestion from its angle histogram "
                "(coarser levels have larger angles)."
            ),
        )
        self.add(
            number_parameter(self.THRESHOLD, self.tr("Threshold angle (degrees)"), DEFAULT_THRESHOLD, 0.0, 180.0),
            self.tr("With one angle for every level: edges above it are detected (paper: 30–35°)."),
        )
        add_method_input(
            self,
            self.METHOD,
            self.tr("Suggestion method"),
            self.tr("With suggested thresholds: the histogram method (see 'Angle histograms')."),
            advanced=True,
        )

        add_low_threshold_input(
            self,
            self.LOW_THRESHOLD,
            self.tr(" With suggested thresholds, each level's low threshold is half its suggestion instead."),
        )
        add_edge_type_input(self, self.EDGE_TYPE)
        add_cleaning_inputs(self)
        add_mesh_crs_input(
            self,
            MESH_CRS,
            self.tr(
                "The CRS of the mesh coordinates. Empty: the mesh layer's CRS, else the CRS stored in a PLY "
                "written by this plugin, else the project CRS."
            ),
        )
        self.add(
            number_parameter(self.TOLERANCE, self.tr("Match tolerance (map units, 0 = automatic)"), 0.0, 0.0),
            tr_format(
                "How far (in plan) an edge of a coarser level may lie from a level-1 edge and still count as "
                "the same edge. 0: half the edge length expected at that level (level 1's median edge "
                "length times the square root of the face ratio), since a coarse edge stands for a strip of fine "
                "triangles about one coarse edge wide, but at most {:g} times level 1's median edge length: "
                "a coarse edge on real structure runs within a few fine spacings of it, and a wider tolerance "
                "lets random segments match. The summary gives each level's tolerance.",
                MAX_TOLERANCE_SPACINGS,
            ),
            advanced=True,
        )
        add_stability_inputs(self)
        self._add_outputs()

    def _add_outputs(self):
        """The outputs: layers, files and the numbers a model can pass on."""
        self.add(
            QgsProcessingParameterFolderDestination(self.LEVELS_FOLDER, self.tr("Folder for the level meshes")),
            self.tr("The level PLYs (and the TIN of a point cloud) are written here and loaded."),
        )
        self.add(
            QgsProcessingParameterFeatureSink(
                self.EDGES, self.tr("Edges of all levels"), Qgis.ProcessingSourceType.VectorLine
            ),
            self.tr(
                "3D lines of the detected edges of every level: level, angle, convexity, 3D length, and on "
                "level 1 the persistence."
            ),
        )
        self.add(
            QgsProcessingParameterFeatureSink(self.SUMMARY, self.tr("Level summary"), Qgis.ProcessingSourceType.Vector),
            self.tr(
                "One row per level (1…n): faces, vertices, interior edges, threshold, the edges above it that "
                "are kept and their percent, the match tolerance (the paper's Tab. 3 and 5), the edges above "
                "the threshold that the stability check left out (unstable_edges), the folded faces (facing "
                "down: where the decimation folded the surface over itself), the percent of level-1 edges that "
                "persist to the level, the percent expected by chance, and detected ÷ each baseline: "
                "ratio_chance (uniform chance), ratio_tin_edges (random level-1 TIN edges), ratio_bent (level-1 "
                "edges bent between half the threshold and the threshold). A baseline of which none persists "
                "counts as one persisting, so its ratio is a lower bound."
            ),
        )
        self.add(
            QgsProcessingParameterFileDestination(
                self.REPORT, self.tr("Histogram report"), self.tr("HTML files (*.html)"), optional=True
            ),
            self.tr("The angle histograms and CDFs of every level, with the thresholds (HTML)."),
        )
        self.add_number_outputs(
            (
                ("LEVEL_COUNT", self.tr("Levels")),
                ("FINEST_EDGES", self.tr("Edges detected at level 1")),
                ("PERSISTENT_EDGES", self.tr("Level-1 edges that persist to the coarsest level")),
                ("PERSISTENT_PERCENT", self.tr("Percent of level-1 edges that persist to the coarsest level")),
                ("CHANCE_PERCENT", self.tr("Percent expected by chance at the coarsest level")),
            )
        )

    def check_settings(self, parameters, context):
        levels_of(self, parameters, context)

    def input_given(self, parameters):
        return any(parameters.get(name) not in (None, "") for name in (self.INPUT, self.POINT_CLOUD))

    def input_paths(self):
        return [self._mesh.path, self._cloud_path]

    def prepareAlgorithm(self, parameters, context, feedback):
        cloud = parameters.get(self.POINT_CLOUD)
        self._cloud_path = cloud if isinstance(cloud, str) and os.path.isfile(cloud) else ""
        return super().prepareAlgorithm(parameters, context, feedback)

    def process(self, parameters, context, feedback, outputs):
        cleaning, settings = cleaning_options(self, parameters, context), self._settings(parameters, context)
        decimation = LevelDecimation(
            levels_of(self, parameters, context),
            requested=DECIMATION_METHODS[self.parameterAsEnum(parameters, self.DECIMATION, context)],
        )
        run_decimation = decimator(feedback, decimation)
        folder = outputs.folder(self.parameterAsFileOutput(parameters, self.LEVELS_FOLDER, context))
        report_path = self.parameterAsFileOutput(parameters, self.REPORT, context)
        steps = QgsProcessingMultiStepFeedback(3, feedback)
        feedback.pushInfo(self.tr(LEVEL_NUMBERING))
        mesh = self._input_mesh(parameters, context, steps, outputs, folder, cleaning)
        tin = read_tin(  # cleaned and peeled once, before the decimation: the levels are not peeled again
            steps,
            mesh.path,
            cleaning,
            shown=outputs.user_path(mesh.path),
            bytes_per_face=max(decimation.bytes_per_face(), BYTES_PER_FACE_DETECT),  # the peel's, as detection's
        )
        vertices, faces = tin.vertices, tin.faces
        del tin
        require_crs(self, mesh.crs, MESH_CRS)  # once the mesh is read, as detection after reading

        steps.setCurrentStep(1)
        level_paths = []  # staged as soon as they are made, published when the run completes
        found = run_core(
            steps,
            hierarchy_workflow,
            vertices,
            faces,
            lambda v, f, progress, is_canceled: run_decimation(v, f, progress=progress, is_canceled=is_canceled).meshes,
            settings,
            clean_levels=True,
            on_level=lambda level: feedback.pushInfo(self._level_line(level)),
            log=lambda line: feedback.pushInfo(localise(line)),
            label=lambda number: tr_format("Level {}", number),
            on_decimated=lambda levels: level_paths.extend(
                write_levels(outputs, folder, mesh, levels, steps.isCanceled)
            ),
            redecimate=redecimator(decimation),
        )
        del vertices, faces
        for line in found.lines():
            feedback.pushInfo(localise(line))
        load_levels(context, mesh, level_paths, [len(f) for _, f in found.meshes])
        steps.setCurrentStep(2)
        edges_id = self._write_edges(outputs, context, found, mesh.crs, output_crs(context, mesh.crs, feedback), steps)
        results = {
            self.LEVELS_FOLDER: folder,
            self.EDGES: edges_id,
            self.SUMMARY: outputs.table(self.SUMMARY, SUMMARY_FIELDS, self._summary_rows(found)),
        }
        if report_path:
            write_html(
                outputs.file(report_path),
                [level.analysis for level in found.levels],
                settings.method,
                self._report_settings(settings.threshold, settings.method, settings.convexity),
                method_help(),
                show=localise,
                language=language(),
            )
            results[self.REPORT] = report_path
        count = len(found.levels)
        LevelStyle.attach(context, edges_id, {n: level_colour(n, count) for n in range(1, count + 1)})
        results.update(
            LEVEL_COUNT=count,
            FINEST_EDGES=len(found.levels[0].angle),
            PERSISTENT_EDGES=found.persistent(),
            PERSISTENT_PERCENT=100.0 * float(found.persistence.detected[-1]),
            CHANCE_PERCENT=100.0 * float(found.persistence.chance[-1]),
        )
        return results

    def _settings(self, parameters, context):
        """How each level's edges are selected and matched (the threshold None: each level's suggestion)."""
        suggested = self.parameterAsEnum(parameters, self.THRESHOLD_MODE, context) == 1
        threshold = None if suggested else self.parameterAsDouble(parameters, self.THRESHOLD, context)
        return HierarchySettings(
            threshold=threshold,
            method=chosen_method(self, parameters, self.METHOD, context),
            convexity=CONVEXITIES[self.parameterAsEnum(parameters, self.EDGE_TYPE, context)],
            low=self._low_threshold(parameters, context, threshold),
            tolerance=self.parameterAsDouble(parameters, self.TOLERANCE, context),
            stability=stability_of(self, parameters, context),
        )

    @staticmethod
    def _level_line(level):
        """A level in the log, as it is measured."""
        return tr_format(
            "Level {}: {:,} faces, {:,} of {:,} interior edges above {:.2f}°",
            level.number,
            level.faces,
            len(level.angle),
            level.interior_edges,
            level.threshold,
        )

    def _low_threshold(self, parameters, context, threshold):
        """Detection's low threshold (empty: half the threshold); with suggested thresholds it is worked out
        per level from each suggestion, so only whether hysteresis is on (above 0) matters here."""
        return low_threshold_of(self, parameters, self.LOW_THRESHOLD, context, threshold or DEFAULT_THRESHOLD)

    def _input_mesh(self, parameters, context, feedback, outputs, folder, cleaning):
        """The mesh to decimate: the input, or the ground TIN of the point cloud, triangulated first with
        the run's cleaning (the same peel as every other route) into a staging folder of this run's own,
        published into `folder` at the end."""
        if not parameters.get(self.POINT_CLOUD) or self._mesh.path:
            return check_mesh_input(self, self._mesh, feedback)
        feedback.pushInfo(self.tr("Triangulating the ground points of the point cloud"))
        staged = run_step(
            "tinedges:triangulateground",
            {
                "INPUT": parameters[self.POINT_CLOUD],
                "PEEL_HULL": cleaning.peel_hull,
                "CRS": parameters.get(MESH_CRS),
                "OUTPUT": os.path.join(outputs.staging_folder(folder), GROUND_TIN),
            },
            context,
            feedback,
        )["OUTPUT"]
        path = os.path.join(folder, GROUND_TIN)
        outputs.adopt(staged, path)
        mesh = check_mesh_input(self, resolve_mesh_input(self, {self.INPUT: staged}, self.INPUT, context))
        MeshLayerStyle.load(context, path, tin_layer_name(parameters[self.POINT_CLOUD], context.project()), mesh.crs)
        return mesh

    def _write_edges(self, outputs, context, found, mesh_crs, target_crs, feedback):
        fields = make_fields(EDGE_FIELDS)
        sink, edges_id = outputs.sink(self.EDGES, fields, Qgis.WkbType.LineStringZ, target_crs)
        count = len(found.levels)
        for level in found.levels:
            start = transform_xyz(level.start, mesh_crs, target_crs, context)
            end = transform_xyz(level.end, mesh_crs, target_crs, context)
            lengths = np.round(np.linalg.norm(level.end - level.start, axis=1), 4).tolist()
            persistence = found.persistence.levels.tolist() if level.number == 1 else [None] * len(lengths)
            attributes = [
                list(row)
                for row in zip(
                    [level.number] * len(lengths),
                    np.round(level.angle, 6).tolist(),
                    convexity_names(level.convexity).tolist(),
                    lengths,
                    persistence,
                )
            ]
            band = (100.0 * (level.number - 1) / count, 100.0 * level.number / count)
            write_features(sink, fields, segments_wkb(start, end), attributes, feedback, band)
        return edges_id

    @staticmethod
    def _summary_rows(found):
        shares = found.persistence
        ratios = [shares.ratio(name) for name in BASELINES]
        return [
            [
                level.number,
                level.faces,
                level.vertices,
                level.interior_edges,
                round(level.threshold, 6),
                len(level.angle),
                100.0 * len(level.angle) / max(level.interior_edges, 1),
                round(level.tolerance, 4),
                level.unstable,
                level.folded,
                round(100.0 * float(shares.detected[k]), 4),
                round(100.0 * float(shares.chance[k]), 4),
                *(round(float(r[k]), 4) if k else None for r in ratios),
            ]
            for k, level in enumerate(found.levels)
        ]

    def _report_settings(self, threshold, method, convexity):
        if threshold is None:
            chosen = tr_format("suggested per level ({})", method_label(method))
        else:
            chosen = tr_format("{:g}° at every level", threshold)
        edge_type = self.parameterDefinition(self.EDGE_TYPE).options()[CONVEXITIES.index(convexity)]
        return [(self.tr("Threshold"), chosen), (self.tr("Edges"), edge_type)]  # the choice as the dialog says it
