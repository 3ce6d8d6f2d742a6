"""Run every bench/bench_*.py module's main(), or only those named: python -m bench detect."""

import importlib
import os
import pkgutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "build", "qgis-plugins"))


def main(names):
    here = os.path.dirname(__file__)
    modules = sorted(m.name for m in pkgutil.iter_modules([here]) if m.name.startswith("bench_"))
    if names:
        modules = [m for m in modules if m[len("bench_") :] in names]
    for name in modules:
        print(f"\n=== {name} ===", flush=True)
        importlib.import_module(f"bench.{name}").main()


if __name__ == "__main__":
    main(sys.argv[1:])
