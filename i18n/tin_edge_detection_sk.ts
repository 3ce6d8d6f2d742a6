<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="sk_SK" sourcelanguage="en">
  <context>
    <name>TinEdgeDetection</name>
    <message>
      <location filename="../algorithms/base.py" />
      <source>TIN creation and decimation</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/base.py" />
      <source>Edge detection</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/base.py" />
      <source>A TIN as a mesh layer, or a mesh file (PLY, OBJ, STL or OFF), such as the output of the triangulation or decimation algorithms.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/base.py" />
      <source>No input mesh was given.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/base.py" />
      <source>Mesh file not found: {}</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/base.py" />
      <source>Unsupported mesh format: {}. Use PLY, OBJ, STL or OFF.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/base.py" />
      <source>Cannot read {}: {}</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/base.py" />
      <source>Not enough memory for this mesh.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Detect edges (dihedral angle)</source>
      <translation>Detekcia hrán (uhol normál)</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Finds terrain edges (breaklines such as terrace rims, quarry walls, road cuts and embankments) in a TIN. For every interior edge shared by two triangles it measures the angle between their normals (0° = coplanar) and keeps the edges above the threshold, as in 'Edge detection using triangular network decimation'.&lt;br&gt;&lt;br&gt;The mesh is cleaned first (duplicate vertices merged, duplicate and zero-area faces dropped), and every face of a 2.5D terrain is turned to face up, so that wrongly wound faces do not show as false 180° edges. Boundary edges are never candidates; edges shared by more than two faces (non-manifold) are counted in the log.&lt;br&gt;&lt;br&gt;Convex edges are crests and rims, concave edges valleys and toes of slopes. Results are written in the project CRS.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Input TIN mesh</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Threshold angle (degrees)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Edges whose dihedral angle is larger than this are selected. The paper used 30° for vineyard terraces and 35° for a quarry; the angle histogram algorithm helps to choose.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Edges to keep</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>All</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Convex only (crests, rims)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Concave only (valleys, toes)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Convex edges bend down (a terrace rim), concave edges bend up (the foot of a wall).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Merge segments into breaklines</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Join connected selected edges of the same convexity into polylines, broken where three or more meet. Each line carries its length and its mean and largest angle. Off: one line per triangle edge.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Minimum breakline length (map units)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>With merging on, drop breaklines shorter than this (isolated noise).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Mesh CRS (override)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>The CRS of the mesh coordinates. Empty: the mesh layer's CRS, else the CRS stored in a PLY written by this plugin, else the project CRS.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Edges</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>3D lines of the selected edges, with angle, convexity, faces and 3D length.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Faces at the edges</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>3D triangles that touch a selected edge, with the largest selected angle at each.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Faces at the edges as OBJ</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Wavefront OBJ (*.obj)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>The same triangles as a Wavefront OBJ mesh, as the paper's script exported.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Edges as DXF</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>DXF (*.dxf)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>The selected edges as 3D DXF lines, for CAD.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Interior edges</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Selected edges</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Selected edges (%)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Features written</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>The threshold angle must lie between 0 and 180 degrees.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Reading {}</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>{:,} of {:,} interior edges are above {:g}° ({:.2f} %)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Neither the mesh nor the project has a CRS; the outputs have none.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>{:,} interior edges, {:,} boundary edges, {:,} non-manifold edges</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>2.5D terrain: {:,} faces turned to face up</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Not a 2.5D terrain (overhangs or vertical faces): orientation propagated across neighbours, {:,} faces flipped</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>{:,} edges are shared by more than two faces (non-manifold); they are not measured.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>{:,} edges join faces that cannot be oriented alike (a non-orientable mesh).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Cannot write DXF: {}</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../processing_provider/provider.py" />
      <source>TIN edge detection</source>
      <translation type="unfinished" />
    </message>
  </context>
</TS>
