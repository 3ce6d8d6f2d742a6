"""The level-of-detail sequence of a decimation, as the user writes it: "1000000, 0.2, 0.2".

A whole number of 1 or more is a target face count; a number below 1 (or a
percentage such as "20 %") is a share of the previous level's faces, which is
how the paper simplified its TINs in MeshLab.
"""

import math
import re
from dataclasses import dataclass
from typing import List, Sequence, Tuple

from .errors import MeshError
from .i18n import Message

MAX_FACES = 2**31 - 1  # MeshLab (and the worker's pybind11 calls) count faces in 32-bit integers


@dataclass(frozen=True)
class DecimationStep:
    """One decimation step, which makes level k from level k - 1 (the original is level 0): a target face
    count, or a share (0..1) of the previous level."""

    faces: int = 0
    share: float = 0.0

    @property
    def text(self) -> str:
        """The step as the user writes it."""
        return str(self.faces) if self.faces else f"{self.share:g}"

    def target(self, previous_faces: int) -> int:
        """The face count the step aims at; MeshLab truncates a share of the face count."""
        return self.faces if self.faces else int(previous_faces * self.share)


def parse_levels(text: str) -> Tuple[DecimationStep, ...]:
    """Levels from a list separated by commas, semicolons or spaces; MeshError says what is wrong."""
    tokens = [t for t in re.split(r"[,;\s]+", re.sub(r"\s+%", "%", (text or "").strip())) if t]
    if not tokens:
        raise MeshError(
            Message(
                "The level sequence is empty: give target face counts and/or shares of the previous level, "
                "such as '1000000, 0.2, 0.2'"
            )
        )
    return tuple(_parse_level(token, position) for position, token in enumerate(tokens, 1))


def _parse_level(token, position):
    percent = token.endswith("%")
    try:
        value = float(token[:-1] if percent else token)
    except ValueError:
        raise MeshError(Message("Level {} ('{}') is not a number", position, token)) from None
    if percent:
        if not 0 < value < 100:
            raise MeshError(Message("Level {} ('{}'): a percentage must lie between 0 and 100", position, token))
        return DecimationStep(share=value / 100.0)
    if not math.isfinite(value) or value <= 0:
        raise MeshError(
            Message("Level {} ('{}') must be a face count of 1 or more or a share between 0 and 1", position, token)
        )
    if value < 1:
        return DecimationStep(share=value)
    if not value.is_integer():
        raise MeshError(
            Message(
                "Level {} ('{}') is neither a face count (a whole number of 1 or more) nor a share of the "
                "previous level (a number below 1)",
                position,
                token,
            )
        )
    if value > MAX_FACES:
        raise MeshError(
            Message(
                "Level {} ('{}') asks for more faces than MeshLab can count: a face count is at most {:,}",
                position,
                token,
                MAX_FACES,
            )
        )
    return DecimationStep(faces=int(value))


def expected_faces(levels: Sequence[DecimationStep], input_faces: int) -> List[int]:
    """The face count each level aims at, from the input's; decimation never adds faces."""
    counts = []
    previous = input_faces
    for level in levels:
        previous = min(level.target(previous), previous)
        counts.append(previous)
    return counts
