"""core.tin_cleaning: one pipeline and one set of defaults for a TIN triangulated here and a mesh read back."""

from synthetic import sliver_fan
from tin_edge_detection.core.mesh_io import write_ply
from tin_edge_detection.core.tin_cleaning import DEFAULT_CLEANING, CleaningOptions, read_clean_tin
from tin_edge_detection.core.triangulate import triangulate


def test_a_mesh_made_elsewhere_loses_its_hull_slivers_and_a_triangulated_one_nothing_more(tmp_path):
    """The sliver fan's 18 hull slivers are flat, so the read route's rule takes them as the triangulation's
    does; a TIN written by the triangulation (peeled already) is read back unchanged."""
    raw = triangulate(sliver_fan(), peel_hull_faces=False)
    write_ply(str(tmp_path / "raw.ply"), raw.vertices, raw.faces)
    tin = read_clean_tin(str(tmp_path / "raw.ply"))
    assert (tin.peeled, len(tin.faces)) == (18, len(raw.faces) - 18)
    assert any("Peeled 18 slivers" in str(line) for line in tin.lines())
    assert read_clean_tin(str(tmp_path / "raw.ply"), CleaningOptions(peel_hull=False)).peeled == 0

    peeled = triangulate(sliver_fan())
    write_ply(str(tmp_path / "tin.ply"), peeled.vertices, peeled.faces)
    again = read_clean_tin(str(tmp_path / "tin.ply"))
    assert again.peeled == 0 and len(again.faces) == len(peeled.faces) == len(raw.faces) - 18


def test_the_defaults_live_in_one_place_and_reach_the_triangulation_and_the_tiles():
    from tin_edge_detection.core.region.job import TileParams

    assert CleaningOptions(peel_hull=True, max_edge_length=0.0) == DEFAULT_CLEANING
    params = TileParams()
    assert (params.peel_hull, params.max_edge_length) == (DEFAULT_CLEANING.peel_hull, DEFAULT_CLEANING.max_edge_length)
