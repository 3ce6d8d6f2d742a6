"""The angle accumulated across a narrow strip: rims rounded over two or three triangles.

A rounded rim turns the surface by, say, 30° over three triangle widths: no
single edge has a steep dihedral angle, so a threshold of 25° finds nothing.
Along a cross-profile the turning adds up, and the sum of the turns equals the
angle between the first and the last face the profile crosses. So each edge
gets the angle between the normals of the faces under the points STRIP_HALF_WIDTH
median edge lengths to either side of its middle, across it in plan. An edge
is selected when that angle is over the threshold and its own angle is the
largest of its two faces' edges, so a rounded rim gives one line, not a band.
Works on 2.5D terrain (one face above each plan position).
"""

import numpy as np

from .dihedral import EdgeTable
from .errors import MeshError
from .geometry import face_cross, local_frame, plan_edge_lengths
from .i18n import Message

# half the profile, in median edge lengths: 1.5 reaches from before a rim spread over three triangle
# widths to after it when the profile crosses its middle edge
STRIP_HALF_WIDTH = 1.5


def _faces_under(table: EdgeTable, points: np.ndarray, fallback: np.ndarray) -> np.ndarray:
    """(p,) the face under each plan point; the fallback face where the point is off the mesh."""
    from matplotlib.tri import Triangulation

    origin = table.vertices[:, :2].min(axis=0)
    local_xy = table.vertices[:, :2] - origin
    finder = Triangulation(local_xy[:, 0], local_xy[:, 1], table.faces).get_trifinder()
    found = finder(points[:, 0] - origin[0], points[:, 1] - origin[1])
    return np.where(found >= 0, found, fallback)


def strip_angles(table: EdgeTable, half_width: float) -> np.ndarray:
    """(k,) degrees between the faces half_width to either side of each interior edge's middle, in plan."""
    if not table.is_25d:
        raise MeshError(Message("The angle across a strip needs a 2.5D terrain (one face above each position)"))
    ends = table.vertices[table.edge_vertices][:, :, :2]
    middle = ends.mean(axis=1)
    along = ends[:, 1] - ends[:, 0]
    across = np.column_stack([-along[:, 1], along[:, 0]]) / np.linalg.norm(along, axis=1)[:, None]
    # edge_vertices run in face_a's counter-clockwise winding, so face_a lies to the left (+across)
    left = _faces_under(table, middle + half_width * across, table.face_a)
    right = _faces_under(table, middle - half_width * across, table.face_b)
    normals = face_cross(local_frame(table.vertices)[1], table.faces)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    cosine = (normals[left] * normals[right]).sum(axis=1)
    return np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0)))


def sharpest_of_their_faces(table: EdgeTable) -> np.ndarray:
    """(k,) bool: the edges whose angle is the largest among the edges of both their faces."""
    best = np.zeros(len(table.faces))
    np.maximum.at(best, table.face_a, table.angle_deg)
    np.maximum.at(best, table.face_b, table.angle_deg)
    return (table.angle_deg >= best[table.face_a]) & (table.angle_deg >= best[table.face_b])


def select_across_strip(table: EdgeTable, threshold_deg: float, convexity: str = "all") -> np.ndarray:
    """(k,) bool: like EdgeTable.select, with the angle accumulated across a strip of STRIP_HALF_WIDTH."""
    spacing = float(np.median(plan_edge_lengths(table.vertices, table.faces)))
    accumulated = strip_angles(table, STRIP_HALF_WIDTH * spacing)
    if not 0 <= threshold_deg <= 180:
        raise MeshError(Message("The threshold angle must lie between 0 and 180 degrees, not {}", threshold_deg))
    return (accumulated > threshold_deg) & sharpest_of_their_faces(table) & table.select(0.0, convexity)
