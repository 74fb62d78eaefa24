"""Shared stage plumbing: read params.yaml, turn bad input into one line and a non-zero exit."""

from __future__ import annotations

import sys
from collections.abc import Callable
from dataclasses import fields
from pathlib import Path
from typing import Any

import yaml

from omx_lib.errors import InputError
from omx_lib.eval.test_sets import HELD_OUT_SET

PARAMS_FILE = Path("params.yaml")


def load_params(path: Path = PARAMS_FILE) -> dict[str, Any]:
    try:
        params = yaml.safe_load(path.read_text())
    except yaml.YAMLError as e:
        raise InputError(path, f"not valid YAML ({str(e).splitlines()[0]})") from None
    if not isinstance(params, dict):
        raise InputError(path, "must be a mapping of sections")
    return params


def section(params: dict[str, Any], name: str, path: Path = PARAMS_FILE) -> dict[str, Any]:
    value = params.get(name)
    if not isinstance(value, dict):
        raise InputError(path, f"section '{name}' is missing or not a mapping")
    return value


def experts_are_synthetic(params: dict[str, Any]) -> bool:
    """Whether any motion in `expert_motions` comes from the synthetic library (reports say so)."""
    motions = section(params, "motions")
    return any("synthetic" in str(motions[n]["source"]) for n in params.get("expert_motions") or [])


def training_motions(params: dict[str, Any]) -> list[str]:
    """`expert_motions`, the motions every training stage learns from (experts, DAgger, post-training);
    a motion of the held-out "unseen" set among them is refused: it would not be unseen."""
    motions = section(params, "motions")
    names = list(params.get("expert_motions") or [])
    unknown = [n for n in names if n not in motions]
    if unknown:
        raise InputError(PARAMS_FILE, f"expert_motions: {unknown} are not keys of 'motions'")
    held_out = [n for n in names if motions[n].get("set") == HELD_OUT_SET]
    if held_out:
        raise InputError(PARAMS_FILE, f"expert_motions: {held_out} belong to the held-out '{HELD_OUT_SET}' set")
    return names


def motion_set_labels(params: dict[str, Any]) -> dict[str, str]:
    """Motion name -> its `set` label ("" when it has none)."""
    return {m: str(spec.get("set", "")) for m, spec in section(params, "motions").items()}


def typed_config(cls: type, values: dict[str, Any], where: str, path: Path = PARAMS_FILE) -> Any:
    """Build dataclass `cls` from a params section; unknown keys are an error, not silently dropped."""
    known = {f.name for f in fields(cls)}
    unknown = sorted(set(values) - known)
    if unknown:
        raise InputError(path, f"{where}: unknown keys {unknown} (known: {sorted(known)})")
    return cls(**values)


def main_guard(main: Callable[[], None]) -> None:
    """Run a stage; an InputError (or a missing file) prints one line to stderr and exits 2."""
    try:
        main()
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(2)
    except FileNotFoundError as e:
        print(f"error: {e.filename or e}: file not found", file=sys.stderr)
        sys.exit(2)
