"""Decimation scored by the edges the user keeps, against true breaklines: the single pass and both patch modes in
one run (issue 22).

The survey is bench/edge_truth.py's (terraces, a road cut, a quarry; 3 cm noise) as a grid TIN at national-grid
coordinates. Each method runs in a fresh plain Python holding the mesh, as tinedges:decimatemesh does, with the
decimation in worker processes: the single pass (decimate_in_worker), in patches, and in patches with the fast
first reduction (decimate_in_patches), all with the levels `target, 0.2, 0.2, 0.2`. Every level is scored: the
edges above 10, 20 and 35 degrees, and completeness / correctness of the edges above 30 and 35 degrees within 1 m
of the breaklines. Targets at level 1 against the single pass of the same run: completeness and correctness
within 0.02 at 30 and 35 degrees, at most 1.2 times its edges above 10 degrees; and the time of each run and
its peak for all processes together.
Cases: 2.88M -> 100k faces (the issue's); BENCH_LARGE=1 adds 8M -> 250k; BENCH_SCALE=1 adds 32M -> 1M.
"""

import os

import numpy as np

from .common import BENCH_DIR, row, run_measured_tree
from .edge_truth import ANGLES, SCORED, truth_mesh

CASES = [(600.0, 0.5, 100_000)]  # size (m), spacing (m), first level's target: 2 * (size / spacing)² faces
LARGE_CASES = [(1000.0, 0.5, 250_000)]
SCALE_CASES = [(2000.0, 0.5, 1_000_000)]
LEVELS = (0.2, 0.2, 0.2)  # after the first
METHODS = ("single", "patches", "patches_fast")
MAX_SCORE_GAP, MAX_EDGES_RATIO = 0.02, 1.2

RUN_CODE = """
import numpy as np
from tin_edge_detection.core.decimate import decimate_in_worker
from tin_edge_detection.core.workers.interpreter import find_interpreter
from tin_edge_detection.core.levels import DecimationStep
from tin_edge_detection.core.patch_decimate import decimate_in_patches
with np.load({path!r}) as data:
    vertices, faces = data["vertices"], data["faces"]
levels = [DecimationStep(faces={target})] + [DecimationStep(share=s) for s in {shares!r}]
interpreter, logs = find_interpreter(), []
start = time.perf_counter()
if {method!r} == "single":
    decimated = decimate_in_worker(interpreter, vertices, faces, levels)
else:
    decimated = decimate_in_patches(interpreter, vertices, faces, levels, log=lambda m: logs.append(str(m)),
                                    fast={method!r} == "patches_fast")
seconds = time.perf_counter() - start
np.savez({output!r}, **{{f"v{{k}}": v for k, (v, f) in enumerate(decimated)}},
         **{{f"f{{k}}": f for k, (v, f) in enumerate(decimated)}})
RESULT = {{"seconds": seconds, "log": logs}}
"""


def mesh_file(size, spacing):
    """The survey's TIN as .npz (made once) and its breaklines."""
    vertices, faces, lines = truth_mesh(size, spacing)
    path = os.path.join(BENCH_DIR, f"edge_truth_{size:g}_{spacing:g}.npz")
    if not os.path.isfile(path):
        os.makedirs(BENCH_DIR, exist_ok=True)
        np.savez(path, vertices=vertices, faces=faces)
    return path, len(faces), lines


def result_file(method):
    return os.path.join(BENCH_DIR, f"edge_truth_result_{method}.npz")


def saved_levels(method):
    """The levels [(vertices, faces), …] of the method's last run, as its child saved them."""
    with np.load(result_file(method)) as data:
        return [(data[f"v{k}"], data[f"f{k}"]) for k in range(len(LEVELS) + 1)]


def run_method(path, method, target):
    code = RUN_CODE.format(path=path, method=method, target=target, shares=LEVELS, output=result_file(method))
    _, peak, result = run_measured_tree(code)
    return result["seconds"], peak, result["log"], saved_levels(method)


def score_names():
    return [f"above {a:g}" for a in ANGLES] + [f"{w} {a:g}" for a in SCORED for w in ("completeness", "correctness")]


def run_case(size, spacing, target):
    path, faces, lines = mesh_file(size, spacing)
    print(f"\n{faces:,} faces -> {target:,}, then {', '.join(map(str, LEVELS))}", flush=True)
    runs = {method: run_method(path, method, target) for method in METHODS}
    row("run", "seconds", "/ single", "peak MiB, all", "level 1 faces")
    for method, (seconds, peak, _, levels) in runs.items():
        ratio = seconds / runs["single"][0]
        row(method, f"{seconds:.1f}", f"{ratio:.3f}", f"{peak:.0f}", f"{len(levels[0][1]):,}")
    for method in METHODS[1:]:
        for line in runs[method][2]:
            print(f"  {method}: {line}")
    show_scores({method: run[3] for method, run in runs.items()}, lines)


def show_scores(levels, lines):
    """Every level of each method {method: [(vertices, faces), …]} scored against the breaklines, and the targets.

    The last run's levels score again without decimating: show_scores({m: saved_levels(m) for m in METHODS},
    edge_truth.truth_lines(size)).
    """
    from .edge_truth import edge_scores

    scores = {m: [edge_scores(v, f, lines) for v, f in method_levels] for m, method_levels in levels.items()}
    for level in range(len(LEVELS) + 1):
        row(f"level {level + 1}", *METHODS)
        for name in score_names():
            values = [scores[m][level][name] for m in METHODS]
            row(f"  {name}", *(f"{v:,}" if isinstance(v, int) else f"{v:.3f}" for v in values))
    checks(scores)


def checks(scores):
    """The issue's targets at level 1, each patch mode against the single pass."""
    single = scores["single"][0]
    row("level 1 targets", "measured", "wanted", "")
    for method in METHODS[1:]:
        patched = scores[method][0]
        ratio = patched["above 10"] / single["above 10"]
        row(
            f"{method}: edges above 10 / single",
            f"{ratio:.3f}",
            f"<= {MAX_EDGES_RATIO}",
            _verdict(ratio, MAX_EDGES_RATIO),
        )
        for name in score_names()[len(ANGLES) :]:
            gap = abs(patched[name] - single[name])
            row(f"{method}: |{name} - single|", f"{gap:.3f}", f"<= {MAX_SCORE_GAP}", _verdict(gap, MAX_SCORE_GAP))


def _verdict(value, limit):
    return "PASS" if value <= limit else "FAIL"


def main():
    cases = CASES + (LARGE_CASES if os.environ.get("BENCH_LARGE") else [])
    for size, spacing, target in cases + (SCALE_CASES if os.environ.get("BENCH_SCALE") else []):
        run_case(size, spacing, target)
