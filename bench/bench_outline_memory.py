"""What the outline rule (core/decimate.py) adds to MeshLab's memory in the child: the peak of
decimate_levels on a noisy grid, with the rule and without, per face above the input
(core/resources.py's BYTES_PER_FACE_OUTLINE_RULE)."""

from .common import row, run_measured

SIDE = 1001  # vertices a side: 2,000,000 faces

CODE = """
import numpy as np
from tin_edge_detection.core.decimate import QecdOptions, decimate_levels
from tin_edge_detection.core.levels import parse_levels
x, y = np.meshgrid(np.arange({side}, dtype=float), np.arange({side}, dtype=float))
z = 0.05 * np.random.default_rng(0).standard_normal(x.shape) + 3 * np.sin(x / 40) + 2 * (y > {side} / 2)
vertices = np.column_stack([x.ravel(), y.ravel(), z.ravel()]) + [500000, 5000000, 0]
cell = (np.arange({side} - 1)[:, None] * {side} + np.arange({side} - 1)[None, :]).ravel()
faces = np.concatenate([np.column_stack([cell, cell + 1, cell + {side}]),
                        np.column_stack([cell + 1, cell + {side} + 1, cell + {side}])])
del x, y, z, cell
before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
for _ in decimate_levels(vertices, faces, parse_levels(f"{{len(faces) // 4}}, 0.2"), QecdOptions(outline_rule={rule})):
    pass
RESULT = dict(faces=len(faces), before_mib=before)
"""


def main():
    row("outline rule", "faces", "peak MiB", "B/face > input", "seconds")
    for rule in (False, True):
        seconds, peak, result = run_measured(CODE.format(side=SIDE, rule=rule))
        above = (peak - result["before_mib"]) * 2**20 / result["faces"]
        row("on" if rule else "off", f"{result['faces']:,}", f"{peak:,.0f}", f"{above:.0f}", f"{seconds:.0f}")
