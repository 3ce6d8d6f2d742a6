"""tinedges:tiledworkflow — many LAS/LAZ tiles, one seamless edges layer, on local cores or a Dask cluster."""

import os
import re

import numpy as np
from qgis.core import (
    Qgis,
    QgsProcessingOutputNumber,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFolderDestination,
    QgsProcessingParameterNumber,
    QgsProcessingParameterString,
    QgsProcessingUtils,
    QgsProviderRegistry,
)
from qgis.PyQt.QtCore import QMetaType

from ..core.dihedral import CONVEXITIES, convexity_names
from ..core.errors import MeshError
from ..core.hierarchy import level_colour
from ..core.hysteresis import DEFAULT_THRESHOLD
from ..core.levels import parse_levels
from ..core.region.job import DEFAULT_HALO, NO_PERSISTENCE, TileParams, read_result
from ..core.region.layout import read_layout, region_crs
from ..core.region.run import LocalPool, local_workers, run_region
from ..core.wkb import segments_wkb
from ..core.workers.interpreter import find_interpreter
from .base import TinEdgesAlgorithm, tr_noop
from .cleaning import add_cleaning_inputs, cleaning_options
from .i18n import number_list, tr_format
from .inputs import CRS, crs_from_text, data_or_project_crs, mesh_entries, require_crs
from .parameters import (
    TileListInput,
    add_edge_type_input,
    add_low_threshold_input,
    add_points_crs_input,
    add_stability_inputs,
    low_threshold_of,
    stability_of,
)
from .settings import configured_interpreter
from .sinks import make_fields, output_crs, projected_project_crs, transform_xyz, write_features
from .styles import LevelStyle

EDGE_FIELDS = (
    ("tile", QMetaType.Type.QString),
    ("level", QMetaType.Type.Int),
    ("angle_deg", QMetaType.Type.Double),
    ("convexity", QMetaType.Type.QString),
    ("face_a", QMetaType.Type.LongLong),
    ("face_b", QMetaType.Type.LongLong),
    ("length_3d", QMetaType.Type.Double),
    ("persistence", QMetaType.Type.Int),
)
SUMMARY_FIELDS = (
    ("tile", QMetaType.Type.QString),
    ("points", QMetaType.Type.LongLong),
    ("halo_points", QMetaType.Type.LongLong),
    ("vertices", QMetaType.Type.LongLong),
    ("faces", QMetaType.Type.LongLong),
    ("interior_edges", QMetaType.Type.LongLong),
    ("edges", QMetaType.Type.LongLong),
    ("edges_all_levels", QMetaType.Type.LongLong),
    ("unverified_faces", QMetaType.Type.LongLong),
    ("seconds", QMetaType.Type.Double),
    ("reused", QMetaType.Type.Bool),
)
SCHEDULER_PATTERN = re.compile(r"^(tcp|tls|ucx|inproc)://\S+$")
RUN_SHARE = 80.0  # percent of the progress for the tiles; the merge takes the rest


class TiledWorkflowAlgorithm(TinEdgesAlgorithm):
    NAME = "tiledworkflow"
    GROUP = "edges"
    NO_INPUT = tr_noop("No tiles were given: a folder of LAS/LAZ tiles, a .vpc file, or files separated by ';'.")
    INPUT, CLASSES, HALO, MAX_EDGE, LEVELS, THRESHOLD, EDGE_TYPE, TOLERANCE = (
        "INPUT",
        "CLASSES",
        "HALO",
        "MAX_EDGE_LENGTH",
        "LEVELS",
        "THRESHOLD",
        "EDGE_TYPE",
        "TOLERANCE",
    )
    LOW_THRESHOLD = "LOW_THRESHOLD"
    WORKERS, SCHEDULER, OUTPUT_FOLDER, MESHES, EDGES, SUMMARY = (
        "WORKERS",
        "SCHEDULER",
        "OUTPUT_FOLDER",
        "WRITE_MESHES",
        "EDGES",
        "SUMMARY",
    )

    def display_name(self):
        return self.tr("Tiled workflow over a region")

    def short_help(self):
        return self.tr(
            "Edge detection over many LAS/LAZ tiles (a national survey's 1 km² files) with one seamless result. "
            "Each tile is triangulated with a halo of its neighbours' points, optionally decimated into levels, "
            "its edges detected (and their persistence across the levels), and only the edges whose midpoint "
            "lies in the tile's own core are kept: an edge across a tile border is found, and kept exactly "
            "once.<br><br>The tiles run in worker processes, as many at once as cores and memory allow, or on "
            "a Dask cluster given its scheduler address. Per-tile results and a manifest go into the output "
            "folder: run again with the same parameters and the tiles already done are skipped. A tile that "
            "fails is named with its error; the others go on, and the run then ends with an error listing "
            "the failed tiles, without merging."
        )

    def input_given(self, parameters):
        return bool(mesh_entries(parameters.get(self.INPUT)))

    def prepareAlgorithm(self, parameters, context, feedback):
        """The tiles' paths, looked up on the thread that owns the layers (each run has its own instance)."""
        self._tile_inputs = [tile_input_path(entry, context) for entry in mesh_entries(parameters.get(self.INPUT))]
        return super().prepareAlgorithm(parameters, context, feedback)

    def initAlgorithm(self, config=None):
        self.add(
            TileListInput(self.INPUT, self.tr("Tiles")),
            self.tr(
                "The LAS/LAZ/COPC tiles: point cloud layers, tile files or virtual point clouds (.vpc, as QGIS "
                "makes); the picker's Add Directory… adds a folder's tile and .vpc files (a tile given twice "
                "counts once). From qgis_process or a script also a folder, or paths separated "
                "by ';'. The layout comes from the file headers (bounds), not from the names."
            ),
        )
        self.add(
            QgsProcessingParameterString(self.CLASSES, self.tr("Point classes"), "2"),
            self.tr("ASPRS classes of the points to triangulate, separated by commas (2 = ground)."),
        )
        self.add(
            self._number(self.HALO, self.tr("Halo width (m)"), DEFAULT_HALO),
            self.tr(
                "Each tile is triangulated with its neighbours' points up to this distance beyond its bounds, so "
                "that its triangles along the cuts are the region's own. 50 m is enough for IGN LiDAR HD ground "
                "points (the 2x2 test of a 1 km² sample gives the single run's edges exactly); raise it where "
                "gaps in the ground points (large buildings, water) are wider. The summary's unverified_faces "
                "counts the triangles over a core whose circumcircle reaches past the halo."
            ),
        )
        add_cleaning_inputs(self, triangulates=True)
        self.add(
            QgsProcessingParameterString(self.LEVELS, self.tr("Decimation levels after the TIN"), "", optional=True),
            self.tr(
                "Empty: detection on each tile's TIN only. Otherwise QECD levels as in the decimation algorithm "
                "(for example '0.2, 0.2, 0.2, 0.2': each 20 % of the previous). Levels are numbered as in the "
                "paper's Tab. 3: the TIN is level 0 and each step makes the next level 1…n; the TIN's edges get "
                "their persistence across them (0 = no match at level 1)."
            ),
        )
        self.add(
            self._number(self.THRESHOLD, self.tr("Threshold angle (degrees)"), DEFAULT_THRESHOLD, 180.0),
            self.tr("Edges whose dihedral angle is larger than this are selected, at every level."),
        )
        add_low_threshold_input(self, self.LOW_THRESHOLD)
        add_edge_type_input(self, self.EDGE_TYPE)
        self.add(
            self._number(self.TOLERANCE, self.tr("Persistence tolerance (m)"), 0.0),
            self.tr(
                "How near (in plan) a coarser level's edge must be to count as the same edge; 0 = half the "
                "expected edge length of each level, as in the edge hierarchy algorithm."
            ),
            advanced=True,
        )
        add_stability_inputs(self)
        add_points_crs_input(self, CRS)
        self._add_execution_options()
        self._add_outputs()

    def _add_execution_options(self):
        """Where the tiles run: local worker processes or a Dask cluster."""
        workers = QgsProcessingParameterNumber(
            self.WORKERS, self.tr("Local worker processes"), Qgis.ProcessingNumberParameterType.Integer, 0, False, 0
        )
        self.add(
            workers,
            self.tr(
                "How many tiles run at once on this machine; 0 = one per core, fewer when memory would not hold "
                "that many tiles."
            ),
            advanced=True,
        )
        self.add(
            QgsProcessingParameterString(self.SCHEDULER, self.tr("Dask scheduler address"), "", optional=True),
            self.tr(
                "Empty: local worker processes. Otherwise a dask.distributed scheduler such as tcp://host:8786; its "
                "workers need the plugin folder, the tiles and the output folder at the same paths as here "
                "(a shared file system), and the plugin's libraries (see the README)."
            ),
        )

    def _add_outputs(self):
        """The outputs: layers, files and the numbers a model can pass on."""
        self.add(
            QgsProcessingParameterFolderDestination(self.OUTPUT_FOLDER, self.tr("Folder for the per-tile results")),
            self.tr("One .npz per tile and the manifest.json that lets a rerun skip the tiles already done."),
        )
        self.add(
            QgsProcessingParameterBoolean(self.MESHES, self.tr("Write per-tile level meshes"), False),
            self.tr(
                "Also write each tile's TIN and levels (its core's faces) as PLY files into a 'meshes' "
                "folder inside the results folder."
            ),
        )
        edges = QgsProcessingParameterFeatureSink(
            self.EDGES, self.tr("Edges of the region"), Qgis.ProcessingSourceType.VectorLine
        )
        self.add(
            edges,
            self.tr(
                "3D lines: the fields of the edge detection and edge hierarchy algorithms plus the tile that holds "
                "each edge's midpoint. face_a and face_b number the faces of that tile's TIN or level."
            ),
        )
        summary = QgsProcessingParameterFeatureSink(
            self.SUMMARY, self.tr("Summary per tile"), Qgis.ProcessingSourceType.Vector
        )
        self.add(summary, self.tr("One row per tile: points, halo points, TIN size, edges, time."))
        for name, description in (("TILES", self.tr("Tiles")), ("EDGE_COUNT", self.tr("Edges"))):
            self.addOutput(QgsProcessingOutputNumber(name, description))

    def _number(self, name, description, default, maximum=None):
        return QgsProcessingParameterNumber(
            name,
            description,
            Qgis.ProcessingNumberParameterType.Double,
            default,
            False,
            0.0,
            maximum if maximum is not None else 1e9,
        )

    def check_settings(self, parameters, context):
        """Levels, classes and the scheduler address, checked before any tile runs (MeshError says why)."""
        levels = self.parameterAsString(parameters, self.LEVELS, context).strip()
        scheduler = self.parameterAsString(parameters, self.SCHEDULER, context).strip()
        if levels:
            parse_levels(levels)
        self._classes(parameters, context)
        if scheduler and not SCHEDULER_PATTERN.match(scheduler):
            raise MeshError(
                tr_format("The Dask scheduler address must look like tcp://host:8786, not '{}'.", scheduler)
            )

    def _classes(self, parameters, context):
        text = self.parameterAsString(parameters, self.CLASSES, context)
        try:
            classes = tuple(sorted({int(c) for c in re.split(r"[,;\s]+", text.strip()) if c}))
        except ValueError:
            raise MeshError(
                tr_format("Point classes must be whole numbers separated by commas, not '{}'", text)
            ) from None
        if not classes or classes[0] < 0 or classes[-1] > 255:
            raise MeshError(tr_format("Point classes must be codes from 0 to 255, not '{}'", text))
        return classes

    def _params(self, parameters, context):
        cleaning = cleaning_options(self, parameters, context)
        threshold = self.parameterAsDouble(parameters, self.THRESHOLD, context)
        check = stability_of(self, parameters, context)
        return TileParams(
            classes=self._classes(parameters, context),
            halo=self.parameterAsDouble(parameters, self.HALO, context),
            max_edge_length=cleaning.max_edge_length,
            peel_hull=cleaning.peel_hull,
            threshold=threshold,
            low_threshold=low_threshold_of(self, parameters, self.LOW_THRESHOLD, context, threshold),
            convexity=CONVEXITIES[self.parameterAsEnum(parameters, self.EDGE_TYPE, context)],
            levels=self.parameterAsString(parameters, self.LEVELS, context).strip(),
            tolerance=self.parameterAsDouble(parameters, self.TOLERANCE, context),
            write_meshes=self.parameterAsBoolean(parameters, self.MESHES, context),
            stability_runs=check.runs,
            stability_noise=check.noise,
        )

    def process(self, parameters, context, feedback, outputs):
        folder = outputs.folder(self.parameterAsFileOutput(parameters, self.OUTPUT_FOLDER, context))
        params = self._params(parameters, context)
        tiles = read_layout(self._tile_inputs)
        override = self.parameterAsCrs(parameters, CRS, context)
        source_crs = override if override.isValid() else crs_from_text(region_crs(tiles))
        source_crs = data_or_project_crs(self, source_crs, projected_project_crs(context), feedback)
        source_crs = require_crs(self, source_crs, CRS)
        crs = source_crs.toWkt(Qgis.CrsWktVariant.Preferred)
        feedback.pushInfo(tr_format("{} tiles, {:,} points in their headers", len(tiles), sum(t.points for t in tiles)))
        outcomes = self._run(parameters, context, feedback, tiles, params, folder, crs)
        target_crs = output_crs(context, source_crs, feedback)
        edges_id, count = self._merge(outputs, context, feedback, outcomes, source_crs, target_crs)
        summary_id = outputs.table(self.SUMMARY, SUMMARY_FIELDS, [self._summary_row(o) for o in outcomes])
        levels = 1 + (len(parse_levels(params.levels)) if params.levels else 0)  # the TIN is level 0
        LevelStyle.attach(context, edges_id, {n: level_colour(n + 1, levels) for n in range(levels)})
        return {
            self.EDGES: edges_id,
            self.SUMMARY: summary_id,
            self.OUTPUT_FOLDER: folder,
            "TILES": len(outcomes),
            "EDGE_COUNT": count,
        }

    def _pool(self, parameters, context, feedback, tiles, levels):
        scheduler = self.parameterAsString(parameters, self.SCHEDULER, context).strip()
        if scheduler:
            from ..core.region.cluster import DaskPool

            pool = DaskPool(scheduler)
            feedback.pushInfo(tr_format("On the Dask cluster at {} ({} workers)", scheduler, pool.workers))
            return pool
        workers = self.parameterAsInt(parameters, self.WORKERS, context) or local_workers(tiles, levels)
        feedback.pushInfo(tr_format("On {} local worker processes", workers))
        return LocalPool(find_interpreter(configured_interpreter()), workers)

    def _run(self, parameters, context, feedback, tiles, params, folder, crs):
        """The tiles' outcomes; a cancel (core's Canceled) ends the run in the base class."""
        meshes = os.path.join(folder, "meshes") if params.write_meshes else None
        pool = self._pool(parameters, context, feedback, tiles, bool(params.levels))
        return run_region(
            tiles,
            params,
            folder,
            pool,
            lambda f: feedback.setProgress(RUN_SHARE * f),
            feedback.isCanceled,
            lambda outcome: self._log(feedback, outcome),
            meshes,
            crs,
        )

    def _log(self, feedback, outcome):
        if outcome.error:
            feedback.reportError(tr_format("Tile {} failed: {}", outcome.name, outcome.error))
            return
        f = outcome.figures
        feedback.pushInfo(
            tr_format(
                "Tile {}{}: {:,} points + {:,} from the halo; TIN {:,} faces; edges per level {}; "
                "{} unverified faces over the core; {:.1f} s",
                outcome.name,
                self.tr(" (done before)") if outcome.skipped else "",
                f["points"],
                f["halo_points"],
                f["faces"][0],
                number_list(f["edges"]),
                f["unverified_faces"],
                f["seconds"],
            )
        )

    def _summary_row(self, outcome):
        f = outcome.figures
        return [
            outcome.name,
            f["points"],
            f["halo_points"],
            f["vertices"],
            f["faces"][0],
            f["interior_edges"][0],
            f["edges"][0],
            sum(f["edges"]),
            f["unverified_faces"],
            f["seconds"],
            outcome.skipped,
        ]

    def _merge(self, outputs, context, feedback, outcomes, source_crs, target_crs):
        """The region's edges layer, written tile by tile (one tile's edges in memory at a time)."""
        fields = make_fields(EDGE_FIELDS)
        sink, edges_id = outputs.sink(self.EDGES, fields, Qgis.WkbType.LineStringZ, target_crs)
        count = 0
        for number, outcome in enumerate(outcomes):
            _, edges = read_result(outcome.result)
            start = transform_xyz(edges["start"], source_crs, target_crs, context)
            end = transform_xyz(edges["end"], source_crs, target_crs, context)
            persistence = [None if p == NO_PERSISTENCE else p for p in edges["persistence"].tolist()]
            attributes = [
                list(row)
                for row in zip(
                    [outcome.name] * len(start),
                    edges["level"].tolist(),
                    np.round(edges["angle_deg"], 6).tolist(),
                    convexity_names(edges["convexity"]).tolist(),
                    edges["face_a"].tolist(),
                    edges["face_b"].tolist(),
                    np.round(np.linalg.norm(edges["end"] - edges["start"], axis=1), 4).tolist(),
                    persistence,
                )
            ]
            band = (
                RUN_SHARE + (100 - RUN_SHARE) * number / len(outcomes),
                RUN_SHARE + (100 - RUN_SHARE) * (number + 1) / len(outcomes),
            )
            write_features(sink, fields, segments_wkb(start, end), attributes, feedback, band)
            count += len(start)
        return edges_id, count


def tile_input_path(entry, context):
    """A path as given (a folder, a .vpc, a tile, or what core will say it cannot read); a point cloud layer,
    or a project layer's id, by its file, without loading anything."""
    layer = entry
    if isinstance(entry, str):
        if os.path.exists(entry):
            return entry
        layer = QgsProcessingUtils.mapLayerFromString(entry, context, False)
    if layer is None:
        return entry
    decoded = QgsProviderRegistry.instance().decodeUri(layer.providerType(), layer.source())
    return decoded.get("path") or layer.source()
