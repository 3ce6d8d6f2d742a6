"""A decimation into levels as it runs from QGIS's process: the method chosen and checked, MeshLab in the
worker child, every level reported.

tinedges:decimatemesh and tinedges:edgehierarchy (through core/hierarchy_run.py) both call it, so that the
method, the memory check and the log of each level live once. A region's tile is already in a worker and
decimates in its own process (core/region/job.py).
"""

from dataclasses import dataclass, field
from typing import Callable, List, Optional, Sequence, Tuple

import numpy as np

from .decimate import QecdOptions, decimate_in_worker
from .errors import CancelCheck, Progress
from .i18n import Message, Text
from .levels import DecimationStep, expected_faces
from .patch_decimate import AUTOMATIC, PATCHES, PATCHES_FAST, SINGLE, choose_method, decimate_in_patches
from .resources import (
    BYTES_PER_FACE_DECIMATE,
    BYTES_PER_FACE_DECIMATE_PATCHES,
    BYTES_PER_FACE_MESHLAB,
    available_memory,
    check_memory,
)
from .segments import Segments

Log = Callable[[Text], None]


@dataclass
class DecimatedLevels:
    """Levels 1…n as decimated (vertices (n, 3), faces (m, 3) each), how, and what was cleaned after MeshLab."""

    meshes: List[Tuple[np.ndarray, np.ndarray]]
    method: str  # patch_decimate.SINGLE, PATCHES or PATCHES_FAST
    cleaning: List[Tuple[int, int]] = field(default_factory=list)  # per level: (faces removed, folded faces)


@dataclass(frozen=True)
class LevelDecimation:
    """What to decimate into: the steps, MeshLab's options and the method asked for (patch_decimate's)."""

    levels: Sequence[DecimationStep]
    options: QecdOptions = QecdOptions()  # noqa: RUF009 (a frozen dataclass)
    requested: str = AUTOMATIC

    def bytes_per_face(self) -> int:
        """The memory a face of the input needs while it is read and decimated by the method asked for."""
        return BYTES_PER_FACE_DECIMATE if self.requested == SINGLE else BYTES_PER_FACE_DECIMATE_PATCHES

    def method(self, face_count: int) -> Tuple[str, Message]:
        """(SINGLE, PATCHES or PATCHES_FAST, why); a choice that cannot be made is refused with the reason (a
        single pass that cannot fit in the memory, a fast first reduction without room)."""
        method, why = choose_method(face_count, self.levels, self.options, self.requested, available_memory())
        if method == SINGLE:
            check_memory(face_count, BYTES_PER_FACE_MESHLAB, Message("MeshLab's single pass ({:,} faces)", face_count))
        return method, why

    def run(
        self,
        interpreter: str,
        vertices: np.ndarray,
        faces: np.ndarray,
        log: Log,
        warn: Log,
        progress: Optional[Progress] = None,
        is_canceled: Optional[CancelCheck] = None,
        temp_dir: Optional[str] = None,
    ) -> DecimatedLevels:
        """Levels 1…n of the mesh (vertices (n, 3), faces (m, 3)) in the worker child; the targets, the method
        and each level go to `log`, a level that misses its target to `warn`."""
        targets = expected_faces(self.levels, len(faces))
        log(Message("Target face counts: {}", Message(", ".join(["{:,}"] * len(targets)), *targets)))
        method, why = self.method(len(faces))
        if method == SINGLE:
            log(Message("Decimating in a single pass: {}", why))
        else:
            log(Message("Decimating in patches: {}", why))
        log(Message("Decimating with pymeshlab in {}", interpreter))
        result = DecimatedLevels([], method)
        in_patches = {}
        if method in (PATCHES, PATCHES_FAST):
            in_patches = {"log": log, "fast": method == PATCHES_FAST}
        result.meshes = (decimate_in_patches if in_patches else decimate_in_worker)(
            interpreter,
            vertices,
            faces,
            self.levels,
            self.options,
            progress=progress,
            is_canceled=is_canceled,
            on_level=self._level_reporter(len(faces), result.cleaning, log, warn),
            temp_dir=temp_dir,
            **in_patches,
        )
        return result

    def again(
        self,
        interpreter: str,
        number: int,
        vertices: np.ndarray,
        faces: np.ndarray,
        reference: Segments,
        progress: Optional[Progress] = None,
        is_canceled: Optional[CancelCheck] = None,
        temp_dir: Optional[str] = None,
    ) -> List[Tuple[np.ndarray, np.ndarray]]:
        """Levels number+1…n once more from level `number` (vertices (n, 3), faces (m, 3)) in MeshLab's single
        pass in the worker child, the TIN's outline (Segments) held, as the patch route makes its levels 2…n:
        the stability check's runs (core/stability.py, hierarchy_run.stability_runs)."""
        return decimate_in_worker(
            interpreter,
            vertices,
            faces,
            self.levels[number:],
            self.options,
            progress=progress,
            is_canceled=is_canceled,
            temp_dir=temp_dir,
            reference=reference,
        )

    def _level_reporter(self, input_faces: int, cleaning: List[Tuple[int, int]], log: Log, warn: Log):
        """The worker's on_level callback: each level logged, what was cleaned after MeshLab appended to
        `cleaning`, and a warning where a level missed its target."""
        counts = [input_faces]

        def report_level(number, n_vertices, n_faces, removed, folded):
            step = self.levels[number - 1]
            log(
                Message(
                    "Level {} ({}): {:,} faces, {:,} vertices; {:,} faces removed after MeshLab (back-to-back "
                    "flaps, duplicates), {:,} folded faces (facing down)",
                    number,
                    step.text,
                    n_faces,
                    n_vertices,
                    removed,
                    folded,
                )
            )
            cleaning.append((removed, folded))
            missed = target_missed(number, step.target(counts[-1]), counts[-1], n_faces)
            if missed is not None:
                warn(missed)
            counts.append(n_faces)

        return report_level


def target_missed(number: int, target: int, start_faces: int, faces: int) -> Optional[Message]:
    """Why level `number` did not reach its target from a mesh of start_faces, or None where it did."""
    if target >= start_faces:
        return Message(
            "Level {} asks for {:,} faces, but the mesh it starts from has {:,}: it is left as it is.",
            number,
            target,
            start_faces,
        )
    if faces > 1.01 * target:  # MeshLab otherwise stops at its target or just below it
        return Message(
            "Level {} stopped at {:,} faces, above its target of {:,}: no edge is left that may collapse (the "
            "preserved boundary or topology keeps the rest; with Preserve boundary on, a level keeps at least "
            "the outline's vertices).",
            number,
            faces,
            target,
        )
    return None
