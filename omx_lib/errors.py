"""One error type for bad user input, so every stage can print one clear line and exit non-zero."""

from __future__ import annotations

from pathlib import Path


class InputError(Exception):
    """A user-supplied file or parameter is unusable; the message names it and the problem."""

    def __init__(self, source: str | Path, problem: str) -> None:
        self.source = str(source)
        self.problem = problem
        super().__init__(f"{self.source}: {problem}")
