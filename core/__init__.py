"""Pure-Python core of TIN Edge Detection.

Nothing here imports qgis: the decimation worker imports this package beside
pymeshlab, which cannot share a process with QGIS. Functions take plain arrays
and paths, a ``progress(fraction)`` callback and an ``is_canceled()`` check.
"""
