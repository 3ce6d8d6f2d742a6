"""core.levels: face counts MeshLab cannot hold are refused before any work."""

import pytest

from tin_edge_detection.core.errors import MeshError
from tin_edge_detection.core.levels import MAX_FACES, DecimationStep, parse_levels


def test_the_largest_face_count_a_32_bit_integer_holds_is_accepted():
    assert MAX_FACES == 2_147_483_647
    assert parse_levels("2147483647, 0.5") == (DecimationStep(faces=MAX_FACES), DecimationStep(share=0.5))


@pytest.mark.parametrize("text", ["2147483648", "1e12", "0.2, 1e300"])
def test_face_counts_past_32_bits_are_refused_with_the_limit(text):
    with pytest.raises(MeshError, match=r"at most 2,147,483,647"):
        parse_levels(text)


@pytest.mark.parametrize("text", ["inf", "-inf", "1e400"])
def test_infinite_levels_are_refused(text):
    with pytest.raises(MeshError, match=r"must be a face count"):
        parse_levels(text)
