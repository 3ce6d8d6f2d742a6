"""Merging connected edge segments into polylines (breaklines), vectorised."""

from dataclasses import dataclass

import numpy as np


@dataclass
class Polylines:
    vertex_ids: list  # one int array per line, in order; a closed line repeats its first vertex
    segments: np.ndarray  # (s,) line number of each input segment
    count: int


def merge_segments(segments, n_vertices):
    """Chain segments (s, 2) into polylines that break at vertices of degree other than 2.

    Every segment end is a node; the two ends meeting at a degree-2 vertex are
    one node, so each connected part of the node graph is one path or loop.
    One depth-first pass from a virtual root joined to one end of every part
    lists each part's nodes contiguously and in order.
    """
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components, depth_first_order

    s = len(segments)
    if s == 0:
        return Polylines([], np.empty(0, np.int64), 0)
    degree = np.bincount(segments.ravel(), minlength=n_vertices)
    ends = segments.ravel()  # node 2i is segment i's start, 2i+1 its end
    # ends at a degree-2 vertex share the node of the vertex; others stay on their own
    shared = degree[ends] == 2
    node = np.where(shared, 2 * s + ends, np.arange(2 * s))
    node_ids, node = np.unique(node, return_inverse=True)
    n_nodes = len(node_ids)
    start_node, end_node = node[0::2], node[1::2]
    graph = coo_matrix((np.ones(s), (start_node, end_node)), shape=(n_nodes, n_nodes)).tocsr()
    n_parts, part = connected_components(graph, directed=False)
    seg_part = part[start_node]

    node_degree = np.bincount(np.r_[start_node, end_node], minlength=n_nodes)
    # each part starts at its smallest degree-1 node (a path) or else its smallest node (a loop)
    key = np.where(node_degree == 1, 0, 1) * n_nodes + np.arange(n_nodes)
    order = np.lexsort((key, part))
    first_of_part = order[np.r_[True, part[order][1:] != part[order][:-1]]]
    is_loop = node_degree[first_of_part] != 1
    # a loop is cut at its first node: drop one of the two segments there
    keep = np.ones(s, dtype=bool)
    loop_start = np.zeros(n_nodes, dtype=bool)
    loop_start[first_of_part[is_loop]] = True
    at_start = np.flatnonzero(loop_start[start_node] | loop_start[end_node])
    cut_part = seg_part[at_start]
    _, first_cut = np.unique(cut_part, return_index=True)
    keep[at_start[first_cut]] = False

    root = n_nodes
    rows = np.r_[start_node[keep], np.full(n_parts, root)]
    cols = np.r_[end_node[keep], first_of_part]
    forest = coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(n_nodes + 1, n_nodes + 1)).tocsr()
    visit = depth_first_order(forest, root, directed=False, return_predecessors=False)[1:]

    # a node's vertex: the shared vertex, or the vertex at that segment end
    node_vertex = np.where(node_ids >= 2 * s, node_ids - 2 * s, ends[np.minimum(node_ids, 2 * s - 1)])
    visit_part = part[visit]
    bounds = np.flatnonzero(np.r_[True, visit_part[1:] != visit_part[:-1], True])
    lines = []
    line_of_part = np.empty(n_parts, dtype=np.int64)
    for line, (lo, hi) in enumerate(zip(bounds[:-1], bounds[1:])):
        ids = node_vertex[visit[lo:hi]]
        p = visit_part[lo]
        line_of_part[p] = line
        lines.append(np.r_[ids, ids[0]] if is_loop[p] else ids)
    return Polylines(lines, line_of_part[seg_part], n_parts)
