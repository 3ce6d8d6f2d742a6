"""The paper's whole workflow at Rača scale through qgis_process, as a user runs it (BENCH_PAPER_WORKFLOW=1).

16M ground points (LAZ, plus a quarter as much vegetation; bench_scale's survey) -> tinedges:triangulateground ->
tinedges:edgehierarchy with the levels `1000000, 0.2, 0.2, 0.2, 0.2` at 30 degrees, with its report, every
choice left on its default (Decimation: Automatic). Each step is one qgis_process run, timed, with the peak of
its process and all its workers together (sampled every 0.2 s). Targets on an idle 2-core machine: the whole
workflow <= 3 minutes and <= 6 GB.
"""

import os
import shutil
import subprocess
import threading
import time

from .bench_scale import MAKE_SURVEY, SURVEY, made
from .common import BENCH_DIR, row, tree_rss

LEVELS = "1000000, 0.2, 0.2, 0.2, 0.2"
THRESHOLD = 30.0
MAX_SECONDS, MAX_PEAK_MIB = 180.0, 6e9 / 2**20


def run_step(algorithm, params):
    """(seconds, peak MiB of the process tree) of one `qgis_process run`; raises with its error on failure."""
    from tests.helpers import enable_plugin

    args = ["qgis_process", "--json", "run", algorithm, "--", *(f"{k}={v}" for k, v in params.items())]
    start = time.perf_counter()
    proc = subprocess.Popen(args, env=enable_plugin(), stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    peak = [0]

    def sample():
        while proc.poll() is None:
            peak[0] = max(peak[0], tree_rss(proc.pid))
            time.sleep(0.2)

    sampler = threading.Thread(target=sample)
    sampler.start()
    _, stderr = proc.communicate()
    sampler.join()
    seconds = time.perf_counter() - start
    if proc.returncode != 0:
        raise RuntimeError(f"{algorithm} failed: {stderr.decode('utf-8', 'replace')[-3000:]}")
    return seconds, peak[0] / 2**20


def main():
    if not os.environ.get("BENCH_PAPER_WORKFLOW"):
        print("  (the paper's whole workflow at Rača scale: set BENCH_PAPER_WORKFLOW=1, several minutes, 6 GB)")
        return
    survey = made(os.path.join(BENCH_DIR, "scale_16m_ground.laz"), MAKE_SURVEY, size=SURVEY[0], spacing=SURVEY[1])
    folder = os.path.join(BENCH_DIR, "paper_workflow")
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    tin = os.path.join(folder, "tin.ply")
    steps = [
        ("triangulateground", {"INPUT": survey, "OUTPUT": tin}),
        (
            "edgehierarchy",
            {
                "INPUT": tin,
                "LEVELS": LEVELS,
                "THRESHOLD": THRESHOLD,
                "LEVELS_FOLDER": os.path.join(folder, "levels"),
                "EDGES": os.path.join(folder, "edges.gpkg"),
                "SUMMARY": os.path.join(folder, "summary.csv"),
                "REPORT": os.path.join(folder, "report.html"),
            },
        ),
    ]
    row("step (qgis_process)", "seconds", "peak MiB, all", "")
    total, peak = 0.0, 0.0
    for algorithm, params in steps:
        seconds, step_peak = run_step(f"tinedges:{algorithm}", params)
        total, peak = total + seconds, max(peak, step_peak)
        row(algorithm, f"{seconds:.1f}", f"{step_peak:.0f}", "")
    row("whole workflow", f"{total:.1f}", f"{peak:.0f}", "")
    row("targets", f"<= {MAX_SECONDS:.0f} s", f"<= {MAX_PEAK_MIB:.0f} MiB", "")
    row("", "PASS" if total <= MAX_SECONDS else "FAIL", "PASS" if peak <= MAX_PEAK_MIB else "FAIL", "")
    print(f"  report: {params['REPORT']} ({os.path.getsize(params['REPORT']):,} bytes)")
