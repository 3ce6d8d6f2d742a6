"""Timing and memory helpers shared by the benchmarks."""

import json
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLUGIN_PATH = os.path.join(ROOT, "build", "qgis-plugins")
# the real samples: ../shared/data beside the repository, or where TINEDGES_SHARED_DATA says
SHARED_DATA = os.environ.get("TINEDGES_SHARED_DATA") or os.path.join(os.path.dirname(ROOT), "shared", "data")


def timed(function, *args, **kwargs):
    start = time.perf_counter()
    result = function(*args, **kwargs)
    return time.perf_counter() - start, result


def run_measured(code, env=None):
    """Run Python code in a fresh interpreter; returns (seconds, peak RSS MiB, JSON it printed last).

    A fresh process gives an honest peak RSS (ru_maxrss of the child alone).
    """
    wrapper = (
        "import json, resource, sys, time\n"
        f"sys.path.insert(0, {PLUGIN_PATH!r})\n"
        f"sys.path.append({ROOT!r})\n"  # for tests.synthetic
        "_t = time.perf_counter()\n"
        f"{code}\n"
        "print(json.dumps({'seconds': time.perf_counter() - _t, "
        "'rss_mib': resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 'result': RESULT}))\n"
    )
    proc = subprocess.run(
        [sys.executable, "-c", wrapper], capture_output=True, text=True, env={**os.environ, **(env or {})}
    )
    if proc.returncode != 0:
        raise RuntimeError(proc.stderr[-4000:])
    data = json.loads(proc.stdout.strip().splitlines()[-1])
    return data["seconds"], data["rss_mib"], data["result"]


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
