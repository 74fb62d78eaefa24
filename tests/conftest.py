"""Shared test helpers: the real motion fixtures beside the repo (never copied into it)."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

# MuJoCo picks its OpenGL platform when first imported: offscreen EGL for the video tests, set
# before any test module imports mujoco.
os.environ.setdefault("MUJOCO_GL", "egl")

REPO = Path(__file__).resolve().parents[1]
FIXTURES = REPO.parent / "shared" / "fixtures" / "motions"


def fixture_file(name: str) -> Path:
    """Path of a real motion fixture; missing files fail in CI (CI=true) and skip elsewhere."""
    path = FIXTURES / name
    if not path.is_file():
        message = f"motion fixture {path} is missing"
        if os.environ.get("CI") == "true":
            pytest.fail(message)
        pytest.skip(message)
    return path
