"""The plugin's worker: a plain Python child process that runs what cannot run inside QGIS.

pymeshlab and QGIS cannot share a process, and startinpy holds the GIL, so the
decimation, the second half of a triangulation and a region's tiles run in a
worker (`worker.py`), started and spoken to by `launch.py`, with the Python
`interpreter.py` finds, the packages `packages.py` installs and the temporary
folder `job_folder.py` owns.
"""
