"""tinedges:decimatemesh — MeshLab's Quadric Edge Collapse Decimation into levels of detail.

pymeshlab cannot share a process with QGIS, so the decimation runs in a child
Python (core/workers/worker.py); this algorithm only reads the mesh, hands it
over through core.level_decimation (as edgehierarchy does) and writes the levels
and their table.
"""

from qgis.core import (
    Qgis,
    QgsProcessingMultiStepFeedback,
    QgsProcessingOutputFile,
    QgsProcessingOutputMultipleLayers,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFolderDestination,
    QgsProcessingParameterString,
)
from qgis.PyQt.QtCore import QMetaType

from ..core.decimate import QecdOptions, check_pymeshlab
from ..core.dihedral import folded_faces
from ..core.fast_simplify import ENGINE, engine_version
from ..core.level_decimation import LevelDecimation
from ..core.outline import outline_figures
from ..core.patch_decimate import DECIMATION_METHODS, PATCHES, PATCHES_FAST
from ..core.workers.interpreter import INTERPRETER_SETTING_LABEL, find_interpreter
from ..core.workers.launch import WorkerError
from .base import TinEdgesAlgorithm, run_core
from .decimation import add_decimation_parameter, decimator
from .i18n import error_text, tr_format
from .inputs import check_mesh_input, levels_of
from .level_files import load_levels, write_levels
from .parameters import add_mesh_crs_input, add_mesh_input, number_parameter
from .settings import configured_interpreter

TABLE_FIELDS = (
    ("level", QMetaType.Type.Int),
    ("step", QMetaType.Type.QString),
    ("decimation", QMetaType.Type.QString),
    ("vertices", QMetaType.Type.LongLong),
    ("faces", QMetaType.Type.LongLong),
    ("removed_faces", QMetaType.Type.LongLong),
    ("folded_faces", QMetaType.Type.LongLong),
    ("boundary_edges", QMetaType.Type.LongLong),
    ("outline_deviation", QMetaType.Type.Double),
)
_DEFAULTS = QecdOptions()


class DecimateMeshAlgorithm(TinEdgesAlgorithm):
    NAME = "decimatemesh"
    GROUP = "tin"
    MESH_INPUTS = ("INPUT",)
    INPUT, LEVELS, PRESERVE_BOUNDARY, MESH_CRS = "INPUT", "LEVELS", "PRESERVE_BOUNDARY", "MESH_CRS"
    DECIMATION = "DECIMATION"
    OUTPUT_FOLDER, TABLE = "OUTPUT_FOLDER", "TABLE"
    LEVEL_FILES, LAST_LEVEL, LEVEL_COUNT, LAST_VERTICES, LAST_FACES = (
        "LEVEL_FILES",
        "LAST_LEVEL",
        "LEVEL_COUNT",
        "LAST_VERTICES",
        "LAST_FACES",
    )

    def display_name(self):
        return self.tr("Decimate mesh into levels (QECD)")

    def short_help(self):
        return tr_format(
            "Simplifies a TIN into a sequence of levels of detail with MeshLab's Quadric Edge Collapse "
            "Decimation (Garland and Heckbert's quadric error metrics), run through pymeshlab, so that the "
            "results are MeshLab's own, as in 'Edge detection using triangular network decimation'.<br><br>"
            "Each level is decimated from the one before. The paper's sequences were "
            "'1000000, 0.2, 0.2, 0.2, 0.2' (a target of 1,000,000 faces, then 20 % of the previous level four "
            "times) and '1000000, 0.1, 0.1, 0.1'.<br><br>"
            "Every level is written as a binary PLY named after its face count, with the CRS in its header, "
            "and loaded as a mesh layer. The level table lists the vertices and faces of the input and of "
            "each level (the paper's Tab. 3 and 4). The mesh is moved to a local origin for the decimation, "
            "so the result does not depend on where the data lies on the national grid.<br><br>"
            "pymeshlab runs in a separate Python process (it cannot be loaded beside QGIS). That Python is "
            "found beside QGIS's own; {} can name another one.",
            INTERPRETER_SETTING_LABEL,
        )

    def initAlgorithm(self, config=None):
        add_mesh_input(self, self.INPUT, self.tr("Input TIN mesh"))
        self.add(
            QgsProcessingParameterString(self.LEVELS, self.tr("Level sequence"), "0.2"),
            self.tr(
                "The levels to make, separated by commas: a whole number of 1 or more is a target face count, "
                "a number below 1 (or a percentage such as 20 %) a share of the previous level's faces. "
                "One level is the common case; the paper used '1000000, 0.2, 0.2, 0.2, 0.2'."
            ),
        )
        self.add(
            QgsProcessingParameterBoolean(
                self.PRESERVE_BOUNDARY, self.tr("Preserve boundary"), _DEFAULTS.preserve_boundary
            ),
            self.tr(
                "Lock the vertices on the mesh's outer and hole boundaries, so the outline stays exactly the "
                "TIN's. Its cost at coarse levels: a level cannot have fewer faces than the outline has "
                "vertices, so on a TIN of a few hundred thousand faces or less the last levels of the paper's "
                "sequence stop far above their targets, in fans of long triangles from the outline whose "
                "steep-looking edges run across flat ground. Off (the default), the outline simplifies under "
                "the boundary preserving weight, as the outline of the paper's Tab. 3 did, and the level "
                "table gives how far it strays from the TIN's (outline_deviation)."
            ),
        )
        add_decimation_parameter(self, self.DECIMATION)
        for name, field, label, help_text, minimum, maximum in self._number_options():
            self.add(
                number_parameter(name, label, getattr(_DEFAULTS, field), minimum, maximum), help_text, advanced=True
            )
        for name, field, label, help_text in self._boolean_options():
            self.add(QgsProcessingParameterBoolean(name, label, getattr(_DEFAULTS, field)), help_text, advanced=True)
        add_mesh_crs_input(
            self,
            self.MESH_CRS,
            self.tr(
                "The CRS of the mesh coordinates, written into every level. Empty: the mesh layer's CRS, else the "
                "CRS stored in a PLY written by this plugin, else the project CRS."
            ),
        )
        self.add(
            QgsProcessingParameterFolderDestination(self.OUTPUT_FOLDER, self.tr("Output folder for the levels")),
            self.tr("One binary PLY per level is written here, named <input>_level<n>_<faces>faces.ply."),
        )
        self.add(
            QgsProcessingParameterFeatureSink(self.TABLE, self.tr("Level table"), Qgis.ProcessingSourceType.Vector),
            self.tr(
                "A table without geometry, one row for the original (level 0) and one per level (the paper's "
                "Tab. 3): level, step as given, vertices and faces as written, the faces removed after MeshLab "
                "(both sides of back-to-back flaps its collapses leave, and duplicates; on the original: the "
                "cleaning on reading), the folded faces (facing down against the rest: the surface folded "
                "over itself), the boundary edges and the outline deviation: the largest distance in plan "
                "between the level's outline and the original's (Hausdorff, in map units)."
            ),
        )
        # a list, not a ';'-joined string: a path may hold ';'
        self.addOutput(QgsProcessingOutputMultipleLayers(self.LEVEL_FILES, self.tr("Level files")))
        self.addOutput(QgsProcessingOutputFile(self.LAST_LEVEL, self.tr("Last level")))
        self.add_number_outputs(
            (
                (self.LEVEL_COUNT, self.tr("Levels")),
                (self.LAST_VERTICES, self.tr("Vertices of the last level")),
                (self.LAST_FACES, self.tr("Faces of the last level")),
            )
        )

    def _number_options(self):
        return (
            (
                "QUALITY_THRESHOLD",
                "quality_threshold",
                self.tr("Quality threshold"),
                self.tr(
                    "Penalises badly shaped faces, from 0 (accept any face) to 1; a face of quality below the "
                    "threshold is penalised in proportion to its shape. MeshLab's default: 0.3."
                ),
                0.0,
                1.0,
            ),
            (
                "BOUNDARY_WEIGHT",
                "boundary_weight",
                self.tr("Boundary preserving weight"),
                self.tr(
                    "With Preserve boundary off, the importance of the outline: 1 is the same as the rest of the "
                    "mesh, more keeps the outline nearer the TIN's but leaves fans of long triangles from it at "
                    "coarse levels. 10 here, raised by the outline rule where a level needs more. MeshLab's "
                    "default: 1."
                ),
                0.0,
                1e9,
            ),
            (
                "PLANAR_WEIGHT",
                "planar_weight",
                self.tr("Planar simplification weight"),
                self.tr(
                    "With planar simplification on, how strongly triangles in flat regions are kept; lower "
                    "simplifies flat areas more. MeshLab's default: 0.001."
                ),
                0.0,
                1e9,
            ),
        )

    def _boolean_options(self):
        return (
            (
                "PRESERVE_NORMAL",
                "preserve_normal",
                self.tr("Preserve normal"),
                self.tr(
                    "Avoid collapses that flip faces, keeping the surface's orientation. On here for terrain: over "
                    "four levels of a quarry and an IGN tile it leaves 9 and 8 folded (downward) faces instead of "
                    "27 and 52, at about the same vertical distance to the input. MeshLab's default: off."
                ),
            ),
            (
                "OUTLINE_RULE",
                "outline_rule",
                self.tr("Keep the outline within the match tolerance"),
                self.tr(
                    "With Preserve boundary off: a level whose outline strays farther from the TIN's than the "
                    "level's automatic match tolerance (as the edge hierarchy computes it) is decimated again "
                    "from the same mesh with a ten times heavier outline, at most twice. The lightest weight "
                    "that keeps the outline near the data leaves the fewest fans: on a dense IGN field, 97 % of "
                    "level 5's selected edge length lies within 3 m of a level-1 edge, against 34 % at a fixed "
                    "weight of 100."
                ),
            ),
            (
                "PRESERVE_TOPOLOGY",
                "preserve_topology",
                self.tr("Preserve topology"),
                self.tr(
                    "Avoid collapses that change the topology (closing holes, squeezing handles), so the genus "
                    "stays the same. MeshLab's default: off."
                ),
            ),
            (
                "OPTIMAL_PLACEMENT",
                "optimal_placement",
                self.tr("Optimal position of simplified vertices"),
                self.tr(
                    "Place each collapsed vertex where the quadric error is least; off: on one of the two original "
                    "vertices, so the levels keep a subset of the input's vertices. MeshLab's default: on."
                ),
            ),
            (
                "PLANAR_QUADRIC",
                "planar_quadric",
                self.tr("Planar simplification"),
                self.tr(
                    "Add constraints that simplify flat parts better: more, better-shaped triangles stay in flat "
                    "areas. MeshLab's default: off."
                ),
            ),
            (
                "QUALITY_WEIGHTING",
                "quality_weighting",
                self.tr("Weighted simplification"),
                self.tr("Use the per-vertex quality as an error amplification weight. MeshLab's default: off."),
            ),
            (
                "POST_CLEAN",
                "post_clean",
                self.tr("Post-simplification cleaning"),
                self.tr("Remove unreferenced vertices and bad faces after each level. MeshLab's default: on."),
            ),
        )

    def canExecute(self):
        ready = super().canExecute()
        if not ready[0]:
            return ready
        # pymeshlab is imported in the child interpreter, never in QGIS
        try:
            check_pymeshlab(find_interpreter(configured_interpreter()))
        except WorkerError as exc:
            return False, error_text(exc)
        return True, ""

    def check_settings(self, parameters, context):
        levels_of(self, parameters, context)

    def process(self, parameters, context, feedback, outputs):
        decimation = self._decimation(parameters, context)
        run_decimation = decimator(feedback, decimation)  # the worker's Python first: without it, nothing is read
        folder = outputs.folder(self.parameterAsFileOutput(parameters, self.OUTPUT_FOLDER, context))
        mesh = check_mesh_input(self, self._mesh)
        steps = QgsProcessingMultiStepFeedback(3, feedback)
        vertices, faces, report = self.read_mesh(steps, mesh.path, bytes_per_face=decimation.bytes_per_face())
        steps.setCurrentStep(1)
        decimated = run_core(steps, run_decimation, vertices, faces)
        cleaning = [(report.faces_in - report.faces_out, folded_faces(vertices, faces)), *decimated.cleaning]

        steps.setCurrentStep(2)
        paths = write_levels(
            outputs, folder, mesh, decimated.meshes, steps.isCanceled, lambda done: steps.setProgress(100.0 * done)
        )
        steps_given = ["original"] + [level.text for level in decimation.levels]
        meshes = [(vertices, faces), *decimated.meshes]
        engines = ["", self._first_engine(decimated.method)] + [self.tr("MeshLab QECD")] * (len(paths) - 1)
        outlines = run_core(steps, outline_figures, meshes)
        rows = [
            [k, step, engine, len(v), len(f), *counts, *figures]
            for k, (step, engine, (v, f), counts, figures) in enumerate(
                zip(steps_given, engines, meshes, cleaning, outlines)
            )
        ]
        table_id = outputs.table(self.TABLE, TABLE_FIELDS, rows)
        load_levels(context, mesh, paths, [len(f) for _, f in decimated.meshes])
        last_vertices, last_faces = decimated.meshes[-1]
        return {
            self.OUTPUT_FOLDER: folder,
            self.TABLE: table_id,
            self.LEVEL_FILES: paths,
            self.LAST_LEVEL: paths[-1],
            self.LEVEL_COUNT: len(paths),
            self.LAST_VERTICES: len(last_vertices),
            self.LAST_FACES: len(last_faces),
        }

    def _decimation(self, parameters, context):
        """The LevelDecimation the parameters ask for."""
        return LevelDecimation(
            levels_of(self, parameters, context),
            self._qecd_options(parameters, context),
            DECIMATION_METHODS[self.parameterAsEnum(parameters, self.DECIMATION, context)],
        )

    def _qecd_options(self, parameters, context):
        """MeshLab's QECD settings as the parameters give them."""
        return QecdOptions(
            preserve_boundary=self.parameterAsBoolean(parameters, self.PRESERVE_BOUNDARY, context),
            **{field: self.parameterAsDouble(parameters, name, context) for name, field, *_ in self._number_options()},
            **{
                field: self.parameterAsBoolean(parameters, name, context) for name, field, *_ in self._boolean_options()
            },
        )

    def _first_engine(self, method):
        """How the first level was made, for the level table."""
        if method == PATCHES_FAST:
            return tr_format("{} {} in patches, then MeshLab QECD", ENGINE, engine_version())
        return self.tr("MeshLab QECD in patches, then along the cuts") if method == PATCHES else self.tr("MeshLab QECD")
