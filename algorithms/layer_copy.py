"""A layer added to a GeoPackage the user already has, without a moment when the file is half written.

The user's file is never written in place: a complete copy of it (SQLite's backup, so a WAL's pages
come along) gets the new layer, is checked, and is renamed over it. A kill at any moment leaves the
user's file byte for byte as it was, and a temporary copy that the next run removes (core.files).
While the copy is made and renamed, a write lock on the user's file keeps other writers out; a second
run adding its own layer waits for it, a bounded time, and then copies the file that holds both.

GDAL and SQLite only (no qgis), so that a kill test can run it in a plain child process.
"""

import errno
import os
import sqlite3
import time

from ..core.errors import MeshError
from ..core.files import remove_quietly, temporary_name
from ..core.i18n import Message

LOCK_TIMEOUT = 60.0  # seconds a run waits for another program writing the same GeoPackage


def openable_geopackage(path):
    """Why a layer cannot be added to the existing file `path` (a Message), or None when it can."""
    from osgeo import gdal

    data = _quietly(gdal.OpenEx, path, gdal.OF_VECTOR | gdal.OF_UPDATE, allowed_drivers=["GPKG", "SQLite"])
    if data is None:
        return Message("{} is not a GeoPackage, so no layer can be added to it: choose another file", path)
    return None


def write_lock(path, timeout=LOCK_TIMEOUT):
    """An SQLite connection holding the write lock of the GeoPackage `path` (BEGIN IMMEDIATE): readers go
    on, writers wait. Taken again when the file was replaced meanwhile (another run's rename)."""
    deadline = time.monotonic() + timeout
    while True:
        before = os.stat(path).st_ino
        connection = sqlite3.connect(path, timeout=max(deadline - time.monotonic(), 0.0), isolation_level=None)
        try:
            connection.execute("BEGIN IMMEDIATE")
        except sqlite3.OperationalError as exc:
            connection.close()
            raise MeshError(
                Message("{} is being written by another program; run this again once it has finished", path)
            ) from exc
        except sqlite3.DatabaseError as exc:
            connection.close()
            raise MeshError(openable_geopackage(path) or Message("{} cannot be read: {}", path, str(exc))) from exc
        if os.stat(path).st_ino == before:
            return connection
        connection.close()


def with_layer(source, layer, destination):
    """A temporary copy of the GeoPackage `destination` (whose write lock the caller holds) with the layer
    `layer` of the file `source` in it, replacing one of that name; checked, to be renamed over it."""
    copy = temporary_name(destination)
    try:
        reader, target = sqlite3.connect(destination), sqlite3.connect(copy)  # the lock's own connection
        try:  # cannot back up while it holds a write transaction, but readers go on beside it
            reader.backup(target)
        finally:
            reader.close()
            target.close()
        add_layer(source, layer, copy, destination)
    except BaseException:
        remove_quietly(copy)
        remove_quietly(copy + "-journal")
        raise
    return copy


def add_layer(source, layer, into, shown):
    """Add the layer `layer` of `source` to the run's own file `into` in one transaction, and check it is
    all there; `shown` is the user's path, for the message."""
    from osgeo import gdal

    options = ["-update", "-overwrite", "-gt", "unlimited", "-nln", layer, layer]
    copied = _quietly(gdal.VectorTranslate, into, source, options=options)
    if copied is None:
        raise MeshError(Message("Could not add the layer {} to {}: {}", layer, shown, last_error()))
    copied = None
    check_layer(into, layer, feature_count(source, layer), shown)


def feature_count(path, layer=""):
    """The features of a layer of a file (its first without a name); -1 when there is no such layer."""
    from osgeo import gdal

    data = _quietly(gdal.OpenEx, path, gdal.OF_VECTOR)
    found = None if data is None else _quietly(data.GetLayerByName, layer) if layer else _quietly(data.GetLayer, 0)
    return -1 if found is None else found.GetFeatureCount()


def check_layer(path, layer, expected, shown):
    """Refuse a written file that lacks the layer or some of its features (a full disk); `shown` is the
    path the user gave."""
    found = feature_count(path, layer)
    if found < expected:
        reason = failure_reason(path, last_error())
        raise MeshError(
            Message(
                "{} could not be written completely ({} of {} features): {}", shown, max(found, 0), expected, reason
            )
        )


def failure_reason(path, detail, margin=1 << 20):
    """Why writing `path` failed: "No space left on device" where its file system has less than `margin`
    bytes left (the drivers word it in many ways), else the writer's `detail`."""
    try:
        info = os.statvfs(os.path.dirname(os.path.abspath(path)))
    except OSError:
        return detail
    return os.strerror(errno.ENOSPC) if info.f_bavail * info.f_frsize < margin else detail


def last_error():
    from osgeo import gdal

    return gdal.GetLastErrorMsg()


def _quietly(call, *args, **kwargs):
    """A GDAL call, None where it fails (whether this process has GDAL raise or not), printing nothing:
    its message is left for last_error()."""
    from osgeo import gdal

    gdal.PushErrorHandler("CPLQuietErrorHandler")
    try:
        return call(*args, **kwargs)
    except RuntimeError:
        return None
    finally:
        gdal.PopErrorHandler()
