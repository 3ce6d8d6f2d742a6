<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="sk_SK" sourcelanguage="en">
  <context>
    <name>TinEdgeDetection</name>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Angle histograms and threshold suggestion</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Rosin's unimodal method (Rosin 2001): a straight line from the histogram's peak to its last non-empty bin; the bin lying furthest below that line is the corner where the mass of near-coplanar edges (smooth ground and noise) gives way to the tail of breaks. The threshold is that bin's end. No parameter; the same for any scale of the axes.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Otsu's method (Otsu 1979): the bin end that splits the angles into the two classes with the largest between-class variance. It assumes two populations; a terrain histogram usually has one peak and a tail, so it may land anywhere in the tail.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Median + k·1.4826·MAD: k robust standard deviations above the median angle (MAD = median absolute deviation from the median; 1.4826·MAD estimates the standard deviation of normal noise). It treats the near-flat edges as Gaussian noise and needs k (default 3).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Top p %: the angle that the steepest p % of the edges exceed (default 5 %, about the share the paper's thresholds kept: 3.85 % above 30° in Rača, 6.4 % above 35° in the quarry). It fixes the share of edges in advance instead of reading a break from the data.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Counts are exact over all interior edges, at any mesh size. The paper's level-1 totals (1,048,575 edges in every dataset) are the row limit of a spreadsheet (2²⁰ − 1 rows), not the real count: a TIN of 1,000,000 faces has about 1,500,000 interior edges (three edges a face, nearly all shared by two faces), so its totals and percentages differ from the paper's Tab. 5.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Histograms of the dihedral angles of one or more TINs — for example the levels of a decimation — to choose the threshold of &lt;i&gt;Detect edges&lt;/i&gt;, as the paper's Fig. 7–9 and Tab. 5 do. For each level the HTML report shows the relative frequency of the angles (bars), their cumulative distribution (line, second axis), the threshold as a black dashed line and every suggested threshold; a last plot overlays the CDFs of all levels. Tables give the bins and, per level, the faces, interior edges, edges above the threshold, mean, median, 90th/95th/99th percentiles and the suggestions.&lt;br&gt;&lt;br&gt;The meshes are read, cleaned and measured exactly as &lt;i&gt;Detect edges&lt;/i&gt; does, so the counts and the percentage above a threshold equal its output for the same mesh. Bins are closed on the right, [0, w], (w, 2w], …, so the CDF at a bin end is the share of edges at or below that angle.&lt;br&gt;&lt;br&gt;{}&lt;br&gt;&lt;br&gt;Threshold suggestions, side by side because on real terrain they disagree:&lt;ul&gt;{}&lt;/ul&gt;The default suggestion is Rosin's: the angle histogram of a terrain is unimodal — a peak of near-coplanar edges near 0° and a long tail of breaks — which is the case the method is made for; it reads the break from the data, needs no parameter and changes little between fine bin widths. Otsu assumes two classes, the MAD rule Gaussian noise and a k, the top-p rule fixes the share in advance. Edges above Rosin's threshold are unlikely to be noise; raise the threshold to keep only the most prominent breaklines (the paper chose 30° and 35°, which kept 4–6 % of the edges). The output &lt;i&gt;Suggested threshold&lt;/i&gt; (first level, chosen method) can feed &lt;i&gt;Detect edges&lt;/i&gt; in a model.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Input TIN meshes (levels)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>One or more TINs, as mesh layers or PLY, OBJ, STL or OFF files, in level order, finest first: for example the input TIN and the decimation algorithm's levels (its Level files output, paths separated by ';', is accepted as it is). Each becomes one level of the report. (Flagged optional only so that QGIS lets OBJ, STL and OFF files through; at least one is needed.)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Bin width (degrees)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Width of the histogram bins; the paper's figures use 1°.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Threshold angle to mark and count (degrees)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Drawn as a black dashed line and counted on every level (edges above it, and their percentage). Empty: the first level's suggested threshold (by the method below) is used for all levels.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Suggestion to output</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Rosin (unimodal)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Otsu</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Median + k·1.4826·MAD</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Top p %</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Which suggestion becomes the output Suggested threshold (and the threshold, when none is given). All four are computed, tabulated and drawn.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>k of median + k·1.4826·MAD</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>How many robust standard deviations above the median angle (default 3).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>p of the top p % rule</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>The share of the steepest edges that the top-p rule keeps, in percent (default 5).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Report</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>HTML files (*.html)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>A stand-alone HTML page: the summary tables and the figures, embedded as SVG.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Figure as PNG or SVG</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>PNG image (*.png);;SVG image (*.svg)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>All levels' panels and the CDF overlay in one image, by the file's extension.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Histogram bins</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>A table without geometry: level, bin_start, bin_end, count, relative_frequency and cumulative (the share of the level's edges at or below bin_end).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Summary per level</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>A table without geometry, one row a level: mesh, faces, interior edges, threshold, edges above it and their percentage, mean, median, p90, p95, p99 and each suggested threshold (as the paper's Tab. 5).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Suggested threshold (first level, chosen method)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Threshold marked and counted</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Edges above the threshold, first level (%)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Suggested threshold, first level: {}</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>No input meshes were given: add one or more mesh layers or PLY, OBJ, STL or OFF files.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>No input meshes were given.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>The figure can be written as PNG or SVG: use a .png or .svg file, not {}</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Level {}: reading {}</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Level {} ({}): {}</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>No threshold given: the first level's {} suggestion, {:.4g}°, is marked and counted on every level.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <location filename="../algorithms/decimate_mesh.py" />
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Levels</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Bin width</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Threshold</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source> (the first level's {} suggestion)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Suggestion parameters</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Made by</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Cannot write the report: {}</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Level {}: {:,} faces, {:,} interior edges, {:,} above {:.4g}° ({:.2f} %); median {:.2f}°, p95 {:.2f}°; suggestions: {}</source>
      <translation type="unfinished" />
    </message>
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
      <source>{} is a folder, not a mesh file.</source>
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
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Decimate mesh into levels (QECD)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Simplifies a TIN into a sequence of levels of detail with MeshLab's Quadric Edge Collapse Decimation (Garland and Heckbert's quadric error metrics), run through pymeshlab, so that the results are MeshLab's own, as in 'Edge detection using triangular network decimation'.&lt;br&gt;&lt;br&gt;Each level is decimated from the one before. The paper's sequences were '1000000, 0.2, 0.2, 0.2, 0.2' (a target of 1,000,000 faces, then 20 % of the previous level four times) and '1000000, 0.1, 0.1, 0.1'.&lt;br&gt;&lt;br&gt;Every level is written as a binary PLY named after its face count, with the CRS in its header, and loaded as a mesh layer. The level table lists the vertices and faces of the input and of each level (the paper's Tab. 3 and 4). The mesh is moved to a local origin for the decimation, so the result does not depend on where the data lies on the national grid.&lt;br&gt;&lt;br&gt;pymeshlab runs in a separate Python process (it cannot be loaded beside QGIS). That Python is found beside QGIS's own; the QGIS setting {} can name another one.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <location filename="../algorithms/detect_edges.py" />
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Input TIN mesh</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Level sequence</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>The levels to make, separated by commas: a whole number of 1 or more is a target face count, a number below 1 (or a percentage such as 20 %) a share of the previous level's faces. One level is the common case; the paper used '1000000, 0.2, 0.2, 0.2, 0.2'.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Preserve boundary</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Keep the vertices on the mesh's outer and hole boundaries, so the footprint of the TIN does not shrink (on in the paper).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <location filename="../algorithms/detect_edges.py" />
      <source>Mesh CRS (override)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>The CRS of the mesh coordinates, written into every level. Empty: the mesh layer's CRS, else the CRS stored in a PLY written by this plugin, else the project CRS.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Output folder for the levels</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>One binary PLY per level is written here, named &lt;input&gt;_level&lt;n&gt;_&lt;faces&gt;faces.ply.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Level table</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>A table without geometry, one row for the input (level 0) and one per level: level, step as given, vertices and faces.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Level files (separated by ';')</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Last level</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Vertices of the last level</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Faces of the last level</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Quality threshold</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Penalises badly shaped faces, from 0 (accept any face) to 1; a face of quality below the threshold is penalised in proportion to its shape. MeshLab's default: 0.3.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Boundary preserving weight</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>The importance of the boundary: 1 is the same as the rest of the mesh, more keeps more boundary vertices. MeshLab's default: 1.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Planar simplification weight</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>With planar simplification on, how strongly triangles in flat regions are kept; lower simplifies flat areas more. MeshLab's default: 0.001.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Preserve normal</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Avoid collapses that flip faces, keeping the surface's orientation. MeshLab's default: off.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Preserve topology</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Avoid collapses that change the topology (closing holes, squeezing handles), so the genus stays the same. MeshLab's default: off.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Optimal position of simplified vertices</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Place each collapsed vertex where the quadric error is least; off: on one of the two original vertices, so the levels keep a subset of the input's vertices. MeshLab's default: on.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Planar simplification</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Add constraints that simplify flat parts better: more, better-shaped triangles stay in flat areas. MeshLab's default: off.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Weighted simplification</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Use the per-vertex quality as an error amplification weight. MeshLab's default: off.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Post-simplification cleaning</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Remove unreferenced vertices and bad faces after each level. MeshLab's default: on.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <location filename="../algorithms/detect_edges.py" />
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Reading {}</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Target face counts: {}</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Decimating with pymeshlab in {}</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Level {} ({}): {:,} faces, {:,} vertices</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Level {} asks for {:,} faces, but the mesh it starts from has {:,}: it is left as it is.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Level {} stopped at {:,} faces, above its target of {:,}: no edge is left that may collapse (the preserved boundary or topology keeps the rest).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>{} level {} ({:,} faces)</source>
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
      <location filename="../algorithms/edge_hierarchy.py" />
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
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Edges to keep</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>All</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Convex only (crests, rims)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Concave only (valleys, toes)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <location filename="../algorithms/edge_hierarchy.py" />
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
      <source>The CRS of the mesh coordinates. Empty: the mesh layer's CRS, else the CRS stored in a PLY written by this plugin, else the project CRS.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <location filename="../algorithms/edge_hierarchy.py" />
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
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Edge hierarchy across decimation levels</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>The paper's central idea as one run: decimate a TIN into levels of detail (MeshLab's QECD), detect the edges at every level and find which of them survive. Terrace rims and quarry walls stay prominent up to the coarsest level, while minor breaks vanish after the first.&lt;br&gt;&lt;br&gt;Each edge of the finest level gets a persistence: the coarsest level at which an edge of the same convexity was still detected within the tolerance (1 = found at the finest level only). All levels' edges go into one layer with a level field, coloured as in the paper (level 2 yellow, 3 orange, 4 red, 5 burgundy, finer levels light), and drawn in the 3D view as lines slightly above the surface. The summary table joins the paper's Tab. 3 and Tab. 5; the report shows the angle histograms of every level.&lt;br&gt;&lt;br&gt;Give a mesh, or a point cloud: its ground points are then triangulated first with the triangulation algorithm's defaults.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Or: point cloud to triangulate first</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>A LAS/LAZ point cloud used instead of a mesh: its ground points (class 2) are triangulated with the defaults of 'Triangulate ground points'.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>As in the decimation algorithm: a whole number is a target face count, a number below 1 a share of the previous level. A first target at or above the input's size is capped: the input itself is level 1. The default is the paper's sequence.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>One angle for every level</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Suggested per level (angle histogram)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>One angle for all levels, as in the paper, or each level's own suggestion from its angle histogram (coarser levels have larger angles).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>With one angle for every level: edges above it are detected (paper: 30–35°).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Suggestion method</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>With suggested thresholds: the histogram method (see 'Angle histograms').</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Match tolerance (map units, 0 = automatic)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>How far (in plan) an edge of a coarser level may lie from a finest-level edge and still count as the same edge. 0: half the edge length expected at that level (the finest level's median edge length times the square root of the face ratio), since a coarse edge stands for a strip of fine triangles about one coarse edge wide.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Folder for the level meshes</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>The level PLYs (and the TIN of a point cloud) are written here and loaded.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Edges of all levels</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>3D lines of the detected edges of every level: level, angle, convexity, 3D length, and on the finest level the persistence.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Level summary</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>One row per level: faces, vertices, interior edges, threshold, edges above it and their percent, and the match tolerance (the paper's Tab. 3 and 5).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Histogram report</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>The angle histograms and CDFs of every level, with the thresholds (HTML).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Edges detected at the finest level</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Finest-level edges that persist to the coarsest level</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Triangulating the ground points of the point cloud</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Level {}: {:,} faces, {:,} of {:,} interior edges above {:.2f}°</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>{:,} of {:,} finest-level edges persist to level {}</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>The input ({:,} faces) is level 1: the first target of {:,} faces is capped</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>{} level 1 ({:,} faces)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Level {}</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>suggested per level ({})</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>{:g}° at every level</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Triangulate ground points (2.5D Delaunay TIN)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Builds a 2.5D Delaunay triangulation (TIN) of terrain points, the first step of 'Edge detection using triangular network decimation': from a LiDAR point cloud (LAS, LAZ or COPC) only the points of the chosen classes are used, by default ASPRS class 2 (ground). A vector point layer (Z from the geometry or a field) or a DEM raster band (one vertex per cell centre, no-data cells skipped) can be triangulated instead; give exactly one of the three inputs.&lt;br&gt;&lt;br&gt;Points with the same X and Y are merged into one vertex (keeping the lowest, the highest or the first). An optional maximum edge length removes the long, thin triangles on the outer boundary and across data gaps. Coordinates stay in double precision.&lt;br&gt;&lt;br&gt;The result is a binary PLY mesh, loaded as a mesh layer with the input's CRS (also written in the PLY header), ready for the decimation and edge detection algorithms. The triangulation uses startinpy.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Point cloud (LAS, LAZ or COPC)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>A point cloud layer backed by a LAS, LAZ or COPC file, or the path of a LAS/LAZ file. It is read in chunks, so files of tens of millions of points fit in memory.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Vector points (instead of a point cloud)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>A point layer; each point (or part of a multipoint) becomes a vertex.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Height field of the vector points</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>The field holding each point's height. Empty: the Z of the geometry. Points with no height are skipped.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>DEM raster (instead of a point cloud)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>A terrain raster such as a national DTM; every cell centre with a value becomes a vertex.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>DEM band</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>The band holding the heights.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Point classes to keep</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>ASPRS classification codes of the point cloud points to triangulate; 2 is ground. Not used for vector or raster inputs.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Clip to extent</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Only points inside this rectangle are used (the paper cut 1 × 1 km study areas).</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Points with the same X and Y</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Keep the lowest</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Keep the highest</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Keep the first</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>A TIN has one height per position: of the points sharing X and Y, keep the lowest, the highest or the first in input order. The log reports how many were merged.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Maximum triangle edge length (0 = off)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Remove triangles with an edge longer than this, measured in plan view (X, Y) so that steep walls stay: the long, thin triangles along the outer boundary and across data gaps, as CloudCompare's maximum edge length or LAStools' concavity do. In map units; 0 keeps every triangle.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>TIN mesh</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>PLY mesh (*.ply)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>The TIN as a binary PLY file with double-precision vertices and the CRS in its header.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Points read</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Points kept (classes and extent)</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Duplicate XY points merged</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Faces removed by the maximum edge length</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Vertices</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Faces</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Give exactly one input: a point cloud, a vector point layer or a DEM raster.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>{:,} points read, {:,} kept</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>The input has no CRS; the project CRS {} is used.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Neither the input nor the project has a CRS; the TIN has none.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Ground TIN</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>The point cloud must be a LAS, LAZ or COPC file; {} is not one.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>The point layer has no Z values: choose the field that holds the heights.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>No point with a height was found in the vector layer{}.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source> inside the extent</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>The DEM has no band {}.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>The extent misses the cells of the DEM {}.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Band {} of {} does not hold numbers.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>All {:,} cells of band {} of {} are no-data{}: there is nothing to triangulate.</source>
      <translation type="unfinished" />
    </message>
    <message>
      <location filename="../processing_provider/provider.py" />
      <source>TIN edge detection</source>
      <translation type="unfinished" />
    </message>
  </context>
</TS>
