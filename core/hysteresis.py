"""Hysteresis thresholding on a TIN's edge graph, as Canny does on images.

Edges above a high threshold are kept, and so are edges above a low one that
connect to them through a chain of edges above the low threshold, of the same
convexity, sharing vertices: a rim is followed through its weaker stretches,
while weak edges on their own (noise) stay out.
"""

import numpy as np

from .dihedral import EdgeTable

LOW_RATIO = 0.5  # the low threshold as a share of the high one, when only the high one is given (Canny: 1/2..1/3)
# The detection's defaults, chosen by F1 (bench/RESULTS.md, issue 23): 35° with hysteresis down to 17.5°. Against
# the synthetic truth of bench/bench_breaklines.py it has the best F1 of all at the paper's level 3 (0.866) and for
# the edges that persist to it; against WhiteboxTools' lines on the real samples 0.860 and 0.644, where 30° alone
# (the previous default) has 0.803 and 0.527; it gives up 0.05 at level 2 and 0.02 at level 4
DEFAULT_THRESHOLD = 35.0
HYSTERESIS_BY_DEFAULT = True


def low_threshold(high: float, ratio: float = LOW_RATIO) -> float:
    """The low threshold a suggestion proposes beside its high one."""
    return ratio * float(high)


def default_low_threshold(high: float) -> float:
    """The low threshold where none is given: half the high one with hysteresis on by default, else 0 (off)."""
    return low_threshold(high) if HYSTERESIS_BY_DEFAULT else 0.0


def hysteresis_mask(
    edge_vertices: np.ndarray,
    strong: np.ndarray,
    weak: np.ndarray,
    convexity: np.ndarray,
) -> np.ndarray:
    """(k,) bool: the weak edges (a superset of the strong ones) in a connected group with a strong edge.

    edge_vertices (k, 2) int; strong, weak (k,) bool; convexity (k,) int. Two edges are joined when
    they share a vertex and have the same convexity: a graph of the weak edges and (vertex,
    convexity) nodes, whose connected components scipy finds.
    """
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    candidates = np.flatnonzero(weak | strong)
    if len(candidates) == 0:
        return np.zeros(len(weak), dtype=bool)
    kind = convexity[candidates].astype(np.int64) + 1
    ends = edge_vertices[candidates].astype(np.int64) * 3 + kind[:, None]
    nodes, node = np.unique(ends.ravel(), return_inverse=True)
    count = len(candidates)
    size = count + len(nodes)
    rows = np.repeat(np.arange(count), 2)
    graph = coo_matrix((np.ones(len(rows)), (rows, count + node.ravel())), shape=(size, size))
    _, label = connected_components(graph, directed=False)
    seeded = np.zeros(label.max() + 1, dtype=bool)
    seeded[label[:count][strong[candidates]]] = True
    mask = np.zeros(len(weak), dtype=bool)
    mask[candidates[seeded[label[:count]]]] = True
    return mask


def select_hysteresis(table: EdgeTable, high: float, low: float, convexity: str = "all") -> np.ndarray:
    """Mask of a dihedral.EdgeTable's edges by hysteresis between `low` and `high` (degrees)."""
    return hysteresis_mask(
        table.edge_vertices, table.select(high, convexity), table.select(min(low, high), convexity), table.convexity
    )
