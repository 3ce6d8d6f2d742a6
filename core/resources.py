"""Memory checks made before the work starts, so a mesh too large for the machine is refused
with a message instead of ending in an out-of-memory kill halfway through."""

import os
from typing import Optional

from .errors import MeshError
from .i18n import Message, Text

# peak bytes of working memory per unit, measured with bench/bench_scale.py (see bench/RESULTS.md)
BYTES_PER_FACE_DETECT = 175  # 4.0 GiB (134 bytes a face) peak at 32M faces end to end in QGIS, with a margin
# the outline rule (core/decimate.py) keeps the mesh a level starts from for its retries while MeshLab decimates it:
# 24 bytes a face more in the child (2M faces: 449 above the input with it, 425 without; bench_outline_memory);
# counted also with the outline locked, where it does not run (5 % over)
BYTES_PER_FACE_OUTLINE_RULE = 24
BYTES_PER_FACE_MESHLAB = 500 + BYTES_PER_FACE_OUTLINE_RULE  # MeshLab in the child, measured at 32M faces, and the rule
BYTES_PER_FACE_FAST = 300  # fast-simplification in a patch's worker: 217 above the input at 2M faces, with a margin
BYTES_PER_FACE_DECIMATE = 660 + BYTES_PER_FACE_OUTLINE_RULE  # MeshLab and the rule in the child, the parent's mesh
# decimation in patches (core/patch_decimate.py): the parent reading, cleaning and holding the mesh and the patches'
# bookkeeping; the patches' workers are sized to the memory left. Measured: 88 bytes a face for all processes
# together at 49.5M faces with the paper's levels (bench/RESULTS.md), with a margin. The outline rule's outline of
# the input (27 bytes a face: its edge keys and their mask) is freed before the patches start, below that peak
BYTES_PER_FACE_DECIMATE_PATCHES = 120
BYTES_PER_POINT_TRIANGULATE = 400  # per point of the file: 7.0 GB for 20M points (16M ground), both processes


def available_memory() -> Optional[int]:
    """Bytes the system can still give (MemAvailable), or None where that is not known."""
    try:
        with open("/proc/meminfo", encoding="ascii") as handle:
            for line in handle:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return None


def check_memory(units: int, bytes_per_unit: int, what: Text, available: Optional[int] = None) -> None:
    """Raise MeshError when `units` of work need more memory than is available."""
    available = available_memory() if available is None else available
    needed = units * bytes_per_unit
    if available is not None and needed > available:
        raise MeshError(
            Message(
                "{} needs about {:.1f} GiB of memory, but only {:.1f} GiB is available. Decimate the mesh "
                "first, clip it to a smaller extent, or close other programs.",
                what,
                needed / 2**30,
                available / 2**30,
            )
        )
