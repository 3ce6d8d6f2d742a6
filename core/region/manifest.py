"""The manifest of a region run: which tiles are done, for which parameters and inputs.

One JSON file in the output folder, rewritten whole (atomically) after each
finished tile, so it is consistent whenever the run stops: a tile is listed
only once its result file is complete. Entries are grouped by the key of the
parameters, so a rerun with the same parameters skips the tiles already done,
and a run with other parameters neither uses nor loses them. A tile is done
again when its file or a neighbour it read changed (size or modification time).
"""

import hashlib
import json
import os
from typing import List, Sequence

MANIFEST = "manifest.json"
FORMAT = 1


def parameters_key(parameters: dict) -> str:
    """A short stable key of a JSON-able parameter dict."""
    return hashlib.sha256(json.dumps(parameters, sort_keys=True).encode("utf-8")).hexdigest()[:16]


def input_signature(paths: Sequence[str]) -> List[list]:
    """[path, size, mtime_ns] of each input file: a changed tile or neighbour is processed again."""
    signature = []
    for path in paths:
        stat = os.stat(path)
        signature.append([os.path.abspath(path), stat.st_size, stat.st_mtime_ns])
    return signature


class Manifest:
    def __init__(self, folder: str, parameters: dict):
        self.path = os.path.join(folder, MANIFEST)
        self.key = parameters_key(parameters)
        self.data = self._load()
        self.run = self.data["runs"].setdefault(self.key, {"parameters": parameters, "tiles": {}})

    def _load(self):
        """The manifest as saved; what is unreadable or not as this code writes it (an edited file, a
        foreign one) is left out, so that its tiles are done again."""
        fresh = {"format": FORMAT, "runs": {}}
        if not os.path.isfile(self.path):
            return fresh
        try:
            with open(self.path, encoding="utf-8") as handle:
                data = json.load(handle)
        except (OSError, ValueError):
            return fresh
        if not isinstance(data, dict) or data.get("format") != FORMAT or not isinstance(data.get("runs"), dict):
            return fresh
        runs = {key: run for key, run in data["runs"].items() if isinstance(run, dict)}
        for run in runs.values():
            tiles = run.get("tiles") if isinstance(run.get("tiles"), dict) else {}
            run["tiles"] = {name: entry for name, entry in tiles.items() if _well_formed(entry)}
        return {**data, "runs": runs}

    def result_path(self, name: str) -> str:
        return os.path.join(os.path.dirname(self.path), f"{name}-{self.key}.npz")

    def done(self, name: str, signature: List[list]) -> bool:
        """True when the tile has a complete result for these parameters and unchanged inputs: its result
        file opens and holds the figures the manifest lists."""
        entry = self.run["tiles"].get(name)
        return (
            bool(entry) and entry["inputs"] == signature and _result_figures(self.result_path(name)) == entry["figures"]
        )

    def figures(self, name: str) -> dict:
        return self.run["tiles"][name]["figures"]

    def record(self, name: str, signature: List[list], figures: dict) -> None:
        self.run["tiles"][name] = {
            "file": os.path.basename(self.result_path(name)),
            "inputs": signature,
            "figures": figures,
        }
        self.save()

    def save(self) -> None:
        from ..files import atomic_output

        with atomic_output(self.path, "w") as handle:
            json.dump(self.data, handle, indent=1)


def _well_formed(entry) -> bool:
    """A tile's entry as record() writes it: its inputs' signature and its figures."""
    return (
        isinstance(entry, dict)
        and isinstance(entry.get("inputs"), list)
        and isinstance(entry.get("figures"), dict)
        and bool(entry["figures"])
    )


def _result_figures(path: str):
    """The figures in a tile's result file; None when it does not open (missing, truncated, emptied)."""
    from .job import read_figures

    try:
        return read_figures(path)
    except Exception:  # numpy and zipfile raise many kinds on a broken file: the tile is done again
        return None
