#!/usr/bin/env bash
# make demo: runs scripts/demo.py with the test venv's interpreter (QGIS's python3 plus ext-libs).
set -euo pipefail
cd "$(dirname "$0")/.."
exec .venv/bin/python scripts/demo.py "$@"
