"""What one run writes, all or nothing.

Every file output is written under a temporary name beside its destination
(core.files) and published when the run completes; a failed, canceled or killed
run leaves what was there before. A layer for an existing GeoPackage is written
to a file of its own and copied in, in one transaction, only at the end.
Outputs that would replace an input, or each other, are refused before any work.
"""

import os
import re
from dataclasses import dataclass

from qgis.core import (
    Qgis,
    QgsCoordinateReferenceSystem,
    QgsDataSourceUri,
    QgsProcessing,
    QgsProcessingContext,
    QgsProcessingOutputLayerDefinition,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFolderDestination,
    QgsProcessingUtils,
    QgsProperty,
    QgsVectorFileWriter,
)
from qgis.PyQt import sip

from ..core.errors import MeshError
from ..core.files import (
    TEMPORARY_PREFIX,
    check_replaceable,
    publish,
    real_target,
    remove_quietly,
    remove_stale_temporaries,
    temporary_name,
)
from .i18n import tr_format
from .sinks import make_fields, table_features

_PROVIDER = re.compile(r"^([A-Za-z_]{2,}):(.*)$", re.DOTALL)  # 'ogr:…', 'memory:…', 'postgres:…'; not 'C:\…'
_JOURNALS = ("-journal", "-wal", "-shm")
MULTI_LAYER_EXTENSIONS = (".gpkg", ".sqlite")  # formats whose layers have names of their own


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
    if layer:
        return Destination(path, layer.group(1))
    if not QgsVectorFileWriter.driverForExtension(os.path.splitext(path)[1].lstrip(".")):
        path += ".gpkg"  # as QGIS does for a path without a vector format's extension
    return Destination(path)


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
        self._inputs = {}  # identity: path
        self._claims = {}  # identity: [(layer, label)]
        self._staged = []  # (temporary path, function that publishes it)
        self._sinks = []  # staged sinks, closed before publishing
        self._created_folders = []

    # -- before any work --------------------------------------------------------------------------------------
    def protect(self, paths):
        """Inputs: no output may be written over them."""
        for path in paths:
            if path:
                self._inputs[_identity(path)] = path

    def claim_parameters(self):
        """Refuse, before any work, an output that is an input or that another output also writes."""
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
        if key in self._inputs:
            raise MeshError(
                tr_format("{} would overwrite the input {}: choose another file.", label, self._inputs[key])
            )
        for layer, other in self._claims.get(key, []):
            if not (layer and target.layer and layer.lower() != target.layer.lower()):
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
        self._staged.append((tmp, lambda: self._publish_family(tmp, path)))
        return tmp

    def _check_target(self, path):
        """Every file a run publishes, declared or not (a level file): never an input, never a FIFO."""
        if _identity(path) in self._inputs:
            raise MeshError(tr_format("An output would overwrite the input {}.", path))
        check_replaceable(path)

    def staging_folder(self, folder):
        """A temporary folder inside `folder` for a child algorithm's files, adopted one by one."""
        tmp = temporary_name(os.path.join(self.folder(folder), "staging"))
        os.mkdir(tmp)
        self._staged.append((tmp, lambda: remove_quietly(tmp)))
        return tmp

    def adopt(self, staged, path):
        """A file a child algorithm wrote into a staging folder: it becomes `path` when the run completes."""
        self._check_target(path)
        self._staged.insert(0, (staged, lambda: publish(staged, path)))  # before its folder goes
        layers = self.context.layersToLoadOnCompletion()
        if staged in layers:  # the caller loads it under its own path
            del layers[staged]
            self.context.setLayersToLoadOnCompletion(layers)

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
        layer = target.layer or os.path.splitext(os.path.basename(target.path))[0]
        options = dict(layer_definition.createOptions) if layer_definition is not None else {}
        if target.layer or target.path.lower().endswith(MULTI_LAYER_EXTENSIONS):
            options["layerName"] = layer  # else the writer would name it after the temporary file
        tmp = self.file(target.path)
        self._staged[-1] = (tmp, lambda: self._publish_layer(tmp, target, layer))
        sink, staged_id = QgsProcessingUtils.createFeatureSink(tmp, self.context, fields, wkb_type, crs, options)
        if sink is None:
            return None, None
        self._sinks.append(sink)
        destination = target.path + staged_id[len(tmp) :]  # with the layer name the writer gives, if any
        project = layer_definition.destinationProject if layer_definition is not None else None
        if project is not None:
            label = layer_definition.destinationName or definition.description()
            self.context.addLayerToLoadOnCompletion(
                destination,
                QgsProcessingContext.LayerDetails(
                    label, project, definition.name(), QgsProcessingUtils.LayerHint.Vector
                ),
            )
        return sink, destination

    # -- at the end -------------------------------------------------------------------------------------------
    def _close_sinks(self):
        for sink in self._sinks:
            if not sip.isdeleted(sink):
                sip.delete(sink)  # flushes and closes the file before it is renamed or removed
        self._sinks = []

    def commit(self):
        """Publish every staged output; a staged file that is not there (never written) is skipped."""
        self._close_sinks()
        for tmp, publish_it in self._staged:
            if os.path.lexists(tmp):
                publish_it()
        self._staged = []

    def discard(self):
        """Remove what this run staged and the folders it created (if empty): the earlier state stays."""
        self._close_sinks()
        for tmp, _ in self._staged:
            self._remove_family(tmp)
        self._staged = []
        for folder in self._created_folders:
            try:
                os.rmdir(folder)
            except OSError:
                pass  # not empty: something else was put there meanwhile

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

    def _publish_family(self, tmp, path):
        stem = os.path.splitext(real_target(path))[0]
        extension = os.path.splitext(tmp)[1]
        for staged, suffix in self._family(tmp):
            if suffix.endswith(_JOURNALS):
                remove_quietly(staged)
            elif staged == tmp:
                publish(staged, path)
            elif suffix != extension:
                publish(staged, stem + suffix)

    def _publish_layer(self, tmp, target, layer):
        """A staged layer: the file itself when the output is a whole file or a new one, else copied into it."""
        if target.layer and os.path.isfile(real_target(target.path)):
            copy_layer(tmp, layer, real_target(target.path))
            self._remove_family(tmp)
        else:
            self._publish_family(tmp, target.path)


def copy_layer(source, layer, destination):
    """Copy one layer into an existing GeoPackage (replacing a layer of that name) in one transaction,
    so that its other layers never see a half layer, even if the process is killed."""
    from osgeo import gdal

    copied = gdal.VectorTranslate(
        destination, source, options=["-update", "-overwrite", "-gt", "unlimited", "-nln", layer, layer]
    )
    if copied is None:
        raise MeshError(tr_format("Could not add the layer {} to {}: {}", layer, destination, gdal.GetLastErrorMsg()))
    copied = None
