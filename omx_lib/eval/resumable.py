"""Evaluations that survive their stage being stopped: a GPU call ends at its deadline, and a stage
rerun after it should not evaluate again what it had finished. Each result is written as it is done
to a `.partial.json` file beside the stage's outputs, under a key of everything the results depend on
(the caller's inputs and every source file of the library and the pipeline); a rerun with the same key
takes them back, one with another key starts over. The stage deletes the file once its outputs are
written, so a completed stage leaves none."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path

from omx_lib.io import digest, write_json

ROOT = Path(__file__).resolve().parent.parent.parent
SOURCE_FOLDERS = ("omx_lib", "pipeline")  # an edit to any of them may change a result: it starts over


def source_files() -> list[Path]:
    return [path for folder in SOURCE_FOLDERS for path in sorted((ROOT / folder).rglob("*.py"))]


def _read(path: Path) -> dict:
    """The record of a stopped run; none if there is no such file or it is not one (written atomically,
    so only a foreign file is unreadable: evaluating again is always right)."""
    try:
        earlier = json.loads(path.read_text())
    except (OSError, ValueError):
        return {}
    return earlier if isinstance(earlier, dict) and isinstance(earlier.get("results"), dict) else {}


class ResumableResults:
    """Named results kept in `path` under a key: a digest of `inputs` and of the `source_files`."""

    def __init__(self, path: Path, inputs: dict) -> None:
        sources = source_files()
        self.path = path
        self.key = digest(inputs | {"sources": [str(p.relative_to(ROOT)) for p in sources]}, sources)
        earlier = _read(path)
        self.results: dict[str, dict] = earlier.get("results", {}) if earlier.get("key") == self.key else {}
        if self.results:
            print(f"{path}: {len(self.results)} results of a stopped run taken back", flush=True)

    def get(self, name: str, run: Callable[[], dict]) -> dict:
        """The result `name`: from the stopped run if it finished it, else `run()`, written at once."""
        if name not in self.results:
            self.results[name] = run()
            write_json(self.path, {"key": self.key, "results": self.results})
        return self.results[name]

    def close(self) -> None:
        """The stage's outputs are written: no run will resume these."""
        self.path.unlink(missing_ok=True)
