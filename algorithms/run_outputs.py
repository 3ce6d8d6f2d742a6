"""What one run writes, all or nothing.

Every file output is written under a temporary name beside its destination
(core.files) and published when the run completes; a failed, canceled or killed
run leaves what was there before. Publishing has two steps: every staged output
is checked (its features all there) and every layer for an existing GeoPackage
is added to a complete copy of it (algorithms/layer_copy.py); only then is
anything renamed, so a run publishes all its outputs or none. A file is
published, and reported, under the name its writer gave it (a GeoJSON's
.geojson, a shapefile's sidecars, a table's .dbf).
Outputs that would replace an input, or each other, are refused before any work.
"""

import os
import re
from dataclasses import dataclass

from qgis.core import (
    Qgis,
    QgsCoordinateReferenceSystem,
    QgsDataSourceUri,
    QgsMapLayer,
    QgsProcessing,
    QgsProcessingContext,
    QgsProcessingFeatureSourceDefinition,
    QgsProcessingOutputLayerDefinition,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFolderDestination,
    QgsProcessingUtils,
    QgsProperty,
    QgsProviderRegistry,
    QgsVectorFileWriter,
)
from qgis.PyQt import sip

from ..core.errors import MeshError
from ..core.files import (
    NAME_MAX,
    SIDE_FILE,
    TEMPORARY_PREFIX,
    check_replaceable,
    publish,
    real_target,
    remove_quietly,
    remove_stale_temporaries,
    temporary_name,
)
from ..core.i18n import Message
from ..core.workers.job_folder import note_staging_folder, remove_stale_folders
from .i18n import error_text, tr_format
from .layer_copy import add_layer, check_layer, failure_reason, openable_geopackage, with_layer, write_lock
from .sinks import make_fields, table_features

_PROVIDER = re.compile(r"^([A-Za-z_]{2,}):(.*)$", re.DOTALL)  # 'ogr:…', 'memory:…', 'postgres:…'; not 'C:\…'
_JOURNALS = ("-journal", "-wal", "-shm")
MULTI_LAYER_EXTENSIONS = (".gpkg", ".sqlite")  # formats whose layers have names of their own
# the parameter types (QgsProcessingParameterDefinition.type()) whose values are files a run reads
_INPUT_TYPES = ("source", "vector", "layer", "raster", "mesh", "pointcloud", "file", "multilayer")


@dataclass(frozen=True)
class Destination:
    """The file of an output ("" when it has none: memory, a database) and its layer ("" for the whole file)."""

    path: str
    layer: str = ""


def parse_destination(text):
    """The file and layer of a sink's destination: a path, 'path|layername=x' or "ogr:dbname='path' table=…"."""
    if not text or text == QgsProcessing.TEMPORARY_OUTPUT:
        return Destination("")
    match = _PROVIDER.match(text)
    if match:
        if match.group(1) != "ogr":
            return Destination("")
        uri = QgsDataSourceUri(match.group(2))
        if uri.database():
            return Destination(uri.database(), uri.table())
        text = match.group(2)
    path, _, rest = text.partition("|")
    layer = re.search(r"layername=([^|]+)", rest)
    if not _driver(path):
        path += ".gpkg"  # as QGIS does for a path without a vector format's extension
    return Destination(path, layer.group(1) if layer else "")


def _driver(path):
    return QgsVectorFileWriter.driverForExtension(os.path.splitext(path)[1].lstrip("."))


def input_files(algorithm, parameters, context):
    """(path, layer) of every file the parameters give a run to read ("" for the whole file)."""
    found = []
    for definition in algorithm.parameterDefinitions():
        if definition.isDestination() or definition.type() not in _INPUT_TYPES:
            continue
        value = parameters.get(definition.name())
        for item in value if isinstance(value, (list, tuple)) else [value]:
            found += _files_of(item, context)
    return found


def _files_of(value, context):
    """[(path, layer)] of one input value: a path, 'path|layername=x', a layer, its id, a source definition."""
    if isinstance(value, QgsProcessingFeatureSourceDefinition):
        value = value.source
    if isinstance(value, QgsProperty):
        value = value.staticValue()
    layer = value if isinstance(value, QgsMapLayer) else None
    if layer is None and isinstance(value, str) and value:
        layer = QgsProcessingUtils.mapLayerFromString(value, context, False)
    if layer is None and not isinstance(value, str):
        return []
    provider, uri = (layer.providerType(), layer.source()) if layer is not None else ("ogr", value)
    parts = QgsProviderRegistry.instance().decodeUri(provider, uri)
    path = parts.get("path") or ""
    return [(path, parts.get("layerName") or "")] if path and os.path.isfile(path) else []


def _same_layer(one, other):
    """Whether two layers of one file are the same: a whole file ("") is every layer of it."""
    return not (one and other and one.lower() != other.lower())


def outputs_refusal(algorithm, parameters, context):
    """Why the outputs cannot be written (over an input, two on one file, a folder that cannot be made),
    in words; None when they can. For a model, whose steps each check only their own."""
    try:
        RunOutputs(algorithm, parameters, context).claim_parameters()
    except MeshError as exc:
        return error_text(exc)
    return None


def _identity(path):
    """What makes two paths the same file: its inode when it exists (hard links too), else its real path."""
    try:
        info = os.stat(real_target(path))
        return info.st_dev, info.st_ino
    except OSError:
        return os.path.normcase(real_target(path))


class RunOutputs:
    """The outputs of one run: claimed up front, staged while it works, published or removed at its end."""

    def __init__(self, algorithm, parameters, context):
        self.algorithm, self.parameters, self.context = algorithm, parameters, context
        self._inputs = {}  # identity: [(layer, path)]
        self._claims = {}  # identity: [(layer, label)]
        self._staged = []  # (temporary path, prepare(planned): its checks, then [(temporary, path)] to rename)
        self._sinks = []  # staged sinks (_CountedSink), closed before publishing
        self._made = []  # temporaries made while publishing (a GeoPackage's copy), removed if it fails
        self._locks = []  # write locks of GeoPackages held until their copies are renamed
        self._shown = {}  # temporary path: the user's path, for messages
        self._created_folders = []
        remove_stale_folders()  # what killed runs left, wherever this run writes (core/workers/job_folder.py)

    # -- before any work --------------------------------------------------------------------------------------
    def protect(self, entries):
        """Inputs, as paths or (path, layer): no output may be written over them."""
        for entry in entries:
            path, layer = entry if isinstance(entry, tuple) else (entry, "")
            if path:
                self._inputs.setdefault(_identity(path), []).append((layer, path))

    def claim_parameters(self):
        """Refuse, before any work, an output that is an input or that another output also writes, and a
        layer for an existing file that is no GeoPackage."""
        self.protect(input_files(self.algorithm, self.parameters, self.context))
        for definition in self.algorithm.destinationParameterDefinitions():
            target = self._parameter_destination(definition)
            if not target.path:
                continue
            self.claim(target, definition.description())
            is_folder = isinstance(definition, QgsProcessingParameterFolderDestination)
            if is_folder and os.path.exists(target.path) and not os.path.isdir(target.path):
                raise MeshError(tr_format("{} is a file, not a folder: {}", definition.description(), target.path))
            if not is_folder:
                check_replaceable(target.path)
            name = os.path.basename(target.path)
            if name.lower().endswith(MULTI_LAYER_EXTENSIONS) and len(name.encode()) > NAME_MAX - SIDE_FILE:
                raise MeshError(
                    tr_format(
                        "{}: the file name {} is {} bytes long; a GeoPackage's may have {} at the most "
                        "(SQLite adds '-journal' to it, within the {} bytes a file name may have).",
                        definition.description(),
                        name,
                        len(name.encode()),
                        NAME_MAX - SIDE_FILE,
                        NAME_MAX,
                    )
                )
            if target.layer and os.path.isfile(real_target(target.path)):
                refusal = openable_geopackage(target.path)
                if refusal is not None:
                    raise MeshError(refusal)
            self._check_creatable(
                target.path if is_folder else os.path.dirname(real_target(target.path)), definition.description()
            )

    def _check_creatable(self, folder, label):
        """The folder an output goes to exists or can be made there, and can be written."""
        existing = os.path.abspath(folder)
        while not os.path.exists(existing):
            existing = os.path.dirname(existing)
        if not os.path.isdir(existing):
            raise MeshError(tr_format("{}: the folder {} cannot be created, {} is a file.", label, folder, existing))
        if not os.access(existing, os.W_OK | os.X_OK):
            raise MeshError(tr_format("{}: the folder {} cannot be written.", label, existing))

    def claim(self, target, label):
        """Refuse a destination that is an input or that an earlier claim writes too (two layers of one
        GeoPackage are two outputs)."""
        key = _identity(target.path)
        for layer, path in self._inputs.get(key, []):
            if _same_layer(layer, target.layer):
                raise MeshError(tr_format("{} would overwrite the input {}: choose another file.", label, path))
        for layer, other in self._claims.get(key, []):
            if _same_layer(layer, target.layer):
                raise MeshError(
                    tr_format(
                        "{} and {} would both be written to {}: choose two different files.", other, label, target.path
                    )
                )
        self._claims.setdefault(key, []).append((target.layer, label))

    def _parameter_destination(self, definition):
        value = self.parameters.get(definition.name())
        if isinstance(definition, QgsProcessingParameterFeatureSink):
            return parse_destination(self._sink_text(definition, value)[0])
        if value is None or value == "":
            return Destination("")
        path = self.algorithm.parameterAsFileOutput(self.parameters, definition.name(), self.context)
        return Destination(path if path and not _PROVIDER.match(path) else "")

    def _sink_text(self, definition, value):
        """(destination text, the output layer definition or None) of a sink parameter's value."""
        layer_definition = value if isinstance(value, QgsProcessingOutputLayerDefinition) else None
        if layer_definition is not None:
            value = layer_definition.sink
        if isinstance(value, QgsProperty):
            value = value.valueAsString(self.context.expressionContext(), definition.defaultValue() or "")[0]
        return ("" if value is None else str(value)), layer_definition

    # -- while the run works ----------------------------------------------------------------------------------
    def folder(self, path):
        """An output folder, created if missing (and removed again, if empty, when the run fails)."""
        path = os.path.abspath(path)
        missing = []
        head = path
        while head and not os.path.isdir(head):
            missing.append(head)
            head = os.path.dirname(head)
        os.makedirs(path, exist_ok=True)
        self._created_folders += missing
        remove_stale_temporaries(path)
        return path

    def file(self, path, suffix=""):
        """The temporary path to write the output file `path` to; published over `path` when the run completes."""
        self._check_target(path)
        self.folder(os.path.dirname(real_target(path)))
        tmp = temporary_name(path, suffix)
        self._staged.append((tmp, lambda planned: self._family_renames(tmp, path)))
        self._shown[tmp] = path
        return tmp

    def _check_target(self, path):
        """Every file a run publishes, declared or not (a level file): never an input, never a FIFO."""
        if _identity(path) in self._inputs:
            raise MeshError(tr_format("An output would overwrite the input {}.", path))
        check_replaceable(path)

    def staging_folder(self, folder):
        """A temporary folder inside `folder` for a child algorithm's files, adopted one by one."""
        tmp = temporary_name(os.path.join(self.folder(folder), "staging"))
        note = note_staging_folder(tmp)  # for the next run, should this process be killed before it removes tmp
        self._staged.append((note, lambda planned: []))
        os.mkdir(tmp)
        self._staged.append((tmp, lambda planned: []))  # nothing to rename: removed once its files are published
        return tmp

    def adopt(self, staged, path):
        """A file a child algorithm wrote into a staging folder: it becomes `path` when the run completes."""
        self._check_target(path)
        self._staged.insert(0, (staged, lambda planned: [(staged, path)]))
        self._shown[staged] = path
        layers = self.context.layersToLoadOnCompletion()
        if staged in layers:  # the caller loads it under its own path
            del layers[staged]
            self.context.setLayersToLoadOnCompletion(layers)

    def user_path(self, path):
        """The user's name for a file of this run (a temporary one, or a side file of one) in a message."""
        for tmp, shown in self._shown.items():
            if path and path.startswith(tmp):
                return shown + path[len(tmp) :]
        return path

    def staged_paths(self):
        """The user's paths of what this run writes, for a message that cannot tell which one failed."""
        return sorted(set(self._shown.values()))

    def sink(self, name, fields, wkb_type, crs):
        """parameterAsSink, with a file destination staged: (sink or None when optional and not asked, id)."""
        definition = self.algorithm.parameterDefinition(name)
        text, layer_definition = self._sink_text(definition, self.parameters.get(name))
        target = parse_destination(text)
        if not target.path or (layer_definition is not None and layer_definition.useRemapping()):
            sink, destination = self.algorithm.parameterAsSink(
                self.parameters, name, self.context, fields, wkb_type, crs
            )
        else:
            sink, destination = self._staged_sink(definition, target, layer_definition, fields, wkb_type, crs)
        if sink is None and text:
            raise MeshError(self.algorithm.invalidSinkError(self.parameters, name))
        return sink, destination

    def table(self, name, field_specs, rows):
        """A table without geometry from a few rows of values (a summary): its destination."""
        fields = make_fields(field_specs)
        sink, destination = self.sink(name, fields, Qgis.WkbType.NoGeometry, QgsCoordinateReferenceSystem())
        if sink is None:
            raise MeshError(self.algorithm.invalidSinkError(self.parameters, name))
        if not sink.addFeatures(table_features(fields, rows)):
            raise MeshError(tr_format("Could not write the table: {}", sink.lastError()))
        return destination

    def _staged_sink(self, definition, target, layer_definition, fields, wkb_type, crs):
        """A sink writing to a temporary file; the destination it reports is the file its writer makes under
        the user's name (the writer may add an extension: e.json becomes e.json.geojson)."""
        table_as_dbf = wkb_type == Qgis.WkbType.NoGeometry and _driver(target.path) == "ESRI Shapefile"
        if table_as_dbf:  # a shapefile without geometry is its .dbf alone
            target = Destination(os.path.splitext(target.path)[0] + ".dbf", target.layer)
        layer = target.layer or os.path.splitext(os.path.basename(target.path))[0]
        options = dict(layer_definition.createOptions) if layer_definition is not None else {}
        if target.layer or target.path.lower().endswith(MULTI_LAYER_EXTENSIONS):
            options["layerName"] = layer  # else the writer would name it after the temporary file
        tmp = self.file(target.path)
        sink_path = os.path.splitext(tmp)[0] + ".shp" if table_as_dbf else tmp
        sink, staged_id = QgsProcessingUtils.createFeatureSink(sink_path, self.context, fields, wkb_type, crs, options)
        if sink is None:
            return None, None
        written_id = staged_id.split("|")[0]
        written = tmp if table_as_dbf or not written_id.startswith(tmp) else written_id
        published = Destination(target.path + written[len(tmp) :], target.layer)
        counted = _CountedSink(sink, published.path)
        self._sinks.append(counted)
        self._staged[-1] = (written, lambda planned: self._layer_renames(written, counted, published, options, planned))
        self._shown[written] = published.path
        destination = published.path + staged_id[len(written_id) :]  # with the layer name the writer gives
        project = layer_definition.destinationProject if layer_definition is not None else None
        if project is not None:
            label = layer_definition.destinationName or definition.description()
            self.context.addLayerToLoadOnCompletion(
                destination,
                QgsProcessingContext.LayerDetails(
                    label, project, definition.name(), QgsProcessingUtils.LayerHint.Vector
                ),
            )
        return counted, destination

    # -- at the end -------------------------------------------------------------------------------------------
    def _close_sinks(self):
        for counted in self._sinks:
            if not sip.isdeleted(counted.sink):
                sip.delete(counted.sink)  # flushes and closes the file before it is renamed or removed
        self._sinks = []

    def commit(self):
        """Check every staged output and prepare every copy, then rename them all into place; a staged file
        that is not there (never written) is skipped."""
        self._close_sinks()
        planned = {}  # the real path of each file to publish: the temporary renamed over it
        for tmp, prepare in self._staged:
            if os.path.lexists(tmp):
                for staged, path in prepare(planned):
                    planned[real_target(path)] = staged
        for path, staged in planned.items():
            publish(staged, path)
        self._clean_up()

    def discard(self):
        """Remove what this run staged and the folders it created (if empty): the earlier state stays."""
        self._close_sinks()
        self._clean_up()
        for folder in self._created_folders:
            try:
                os.rmdir(folder)
            except OSError:
                pass  # not empty: something else was put there meanwhile

    def _clean_up(self):
        """Remove the run's temporaries that are still there, and release its locks."""
        for tmp in [tmp for tmp, _ in self._staged] + self._made:
            self._remove_family(tmp)
        for lock in self._locks:
            lock.close()
        self._staged, self._made, self._locks = [], [], []

    @staticmethod
    def _family(tmp):
        """A staged file and its side files (a shapefile's .dbf, a GeoPackage's journal): (path, suffix)."""
        folder, name = os.path.split(tmp)
        stem = os.path.splitext(name)[0]
        if not os.path.isdir(folder):
            return []
        return [
            (os.path.join(folder, other), other[len(stem) :])
            for other in os.listdir(folder)
            if other.startswith(stem) and other.startswith(TEMPORARY_PREFIX)
        ]

    def _remove_family(self, tmp):
        for path, _ in self._family(tmp) or [(tmp, "")]:
            remove_quietly(path)

    def _family_renames(self, tmp, path):
        """[(temporary, path)]: a staged file and its side files under the user's name (journals stay, to go)."""
        stem = os.path.splitext(real_target(path))[0]
        extension = os.path.splitext(tmp)[1]
        renames = []
        for staged, suffix in self._family(tmp):
            if staged == tmp:
                renames.append((staged, path))
            elif suffix != extension and not suffix.endswith(_JOURNALS):
                renames.append((staged, stem + suffix))
        return renames

    def _layer_renames(self, written, counted, target, options, planned):
        """A staged layer, checked: the file itself when the output is a whole file or a new one; added to
        the file another output of this run makes; else a copy of the existing GeoPackage with it added."""
        check_layer(written, options.get("layerName", ""), counted.count, target.path)
        destination = real_target(target.path)
        if target.layer and destination in planned:
            add_layer(written, options["layerName"], planned[destination], target.path)
            return []
        if not (target.layer and os.path.isfile(destination)):
            return self._family_renames(written, target.path)
        self._locks.append(write_lock(destination))
        self._made.append(with_layer(written, options["layerName"], destination))
        return [(self._made[-1], target.path)]


class _CountedSink:
    """A staged sink that counts what it was given (checked against the file before publishing) and names
    the user's file, not the temporary one, when a write fails (a full disk)."""

    def __init__(self, sink, shown):
        self.sink, self.shown, self.count = sink, shown, 0

    def addFeatures(self, features, *flags):
        features = list(features)
        if not self.sink.addFeatures(features, *flags):
            raise MeshError(Message("Could not write {}: {}", self.shown, failure_reason(self.shown, self.lastError())))
        self.count += len(features)
        return True

    def addFeature(self, feature, *flags):
        return self.addFeatures([feature], *flags)

    def lastError(self):
        return self.sink.lastError()
