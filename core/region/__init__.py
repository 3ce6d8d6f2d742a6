"""A region run: the LAS/LAZ tiles of a survey, each processed with a halo and clipped to its core.

`layout.py` reads the tiles and cuts their cores, `job.py` is one tile's work
(in a worker), `manifest.py` records what is done for resume, `run.py`
schedules the tiles on local workers and `cluster.py` on a Dask cluster.
A tile here is always one file of the region; a cell of one mesh that is
decimated on its own is a patch (core/patch_decimate.py).
"""
