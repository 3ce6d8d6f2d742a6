"""Timing and memory helpers shared by the benchmarks."""

import json
import os
import subprocess
import sys
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BENCH_DIR = os.path.join(ROOT, "build", "bench")  # the benchmarks' made inputs and their outputs
PLUGIN_PATH = os.path.join(ROOT, "build", "qgis-plugins")
# the real samples: ../shared/data beside the repository, or where TINEDGES_SHARED_DATA says
SHARED_DATA = os.environ.get("TINEDGES_SHARED_DATA") or os.path.join(os.path.dirname(ROOT), "shared", "data")


def timed(function, *args, **kwargs):
    start = time.perf_counter()
    result = function(*args, **kwargs)
    return time.perf_counter() - start, result


def _wrapped(code):
    """The code with the plugin on the path, printing its seconds, peak RSS and RESULT as JSON last."""
    return (
        "import json, resource, sys, time\n"
        f"sys.path.insert(0, {PLUGIN_PATH!r})\n"
        f"sys.path.append({ROOT!r})\n"  # for synthetic
        "_t = time.perf_counter()\n"
        f"{code}\n"
        "print(json.dumps({'seconds': time.perf_counter() - _t, "
        "'rss_mib': resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 'result': RESULT}))\n"
    )


def _result(returncode, stdout, stderr):
    if returncode != 0:
        raise RuntimeError(stderr[-4000:])
    return json.loads(stdout.strip().splitlines()[-1])


def run_measured(code, env=None):
    """Run Python code in a fresh interpreter; returns (seconds, peak RSS MiB, JSON it printed last).

    A fresh process gives an honest peak RSS (ru_maxrss of the child alone).
    """
    proc = subprocess.run(
        [sys.executable, "-c", _wrapped(code)], capture_output=True, text=True, env={**os.environ, **(env or {})}
    )
    data = _result(proc.returncode, proc.stdout, proc.stderr)
    return data["seconds"], data["rss_mib"], data["result"]


def tree_rss(pid):
    """Bytes resident in the process pid and all its descendants now (0 once it has gone)."""
    import psutil

    try:
        root = psutil.Process(pid)
        processes = [root, *root.children(recursive=True)]
    except psutil.NoSuchProcess:
        return 0
    total = 0
    for process in processes:
        try:
            total += process.memory_info().rss
        except psutil.NoSuchProcess:
            pass
    return total


def run_measured_tree(code, period=0.2):
    """run_measured, but the peak is of the process and all its children together (sampled every `period`
    seconds): (seconds, peak RSS MiB of the whole tree, JSON it printed last)."""
    proc = subprocess.Popen([sys.executable, "-c", _wrapped(code)], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    peak, output = [0], {}

    def sample():
        while proc.poll() is None:
            peak[0] = max(peak[0], tree_rss(proc.pid))
            time.sleep(period)

    def drain(name, stream):
        output[name] = stream.read().decode("utf-8", "replace")

    threads = [threading.Thread(target=sample)] + [
        threading.Thread(target=drain, args=(name, stream))
        for name, stream in (("out", proc.stdout), ("err", proc.stderr))
    ]
    for thread in threads:
        thread.start()
    proc.wait()
    for thread in threads:
        thread.join()
    data = _result(proc.returncode, output["out"], output["err"])
    return data["seconds"], max(peak[0] / 2**20, data["rss_mib"]), data["result"]


# Python code that starts QGIS with Processing and the plugin's provider, for run_measured children
QGIS_PRELUDE = """
import os
from qgis.core import QgsApplication, QgsVectorLayer
app = QgsApplication([], False)
app.initQgis()
sys.path.append(os.path.join(QgsApplication.pkgDataPath(), "python", "plugins"))
import processing
from processing.core.Processing import Processing
Processing.initialize()
from tin_edge_detection.processing_provider.provider import TinEdgesProvider
provider = TinEdgesProvider()  # without a Python reference its algorithms lose their Python side
QgsApplication.processingRegistry().addProvider(provider)
"""


def row(label, *values):
    print(f"  {label:<48}" + "".join(f"{v:>16}" for v in values), flush=True)


def available_samples(names):
    """(name, path) of each real sample in SHARED_DATA, in order; one that is not there is said and left out."""
    for name in names:
        path = os.path.join(SHARED_DATA, name)
        if os.path.isfile(path):
            yield name, path
        else:
            print(f"  {name}: not in {SHARED_DATA}, skipped")


def chosen_samples(names):
    """available_samples of BENCH_LEVELS_SAMPLES (names separated by commas) if set, else of names."""
    chosen = os.environ.get("BENCH_LEVELS_SAMPLES")
    return available_samples(chosen.split(",") if chosen else names)
