#!/usr/bin/env bash
# The G1 model (MJCF and meshes of the installed mjlab package) as a stub `mjlab` package in the
# ignored folder .devwheels/mjlab/, for the GPU machine: mjlab is not among its wheels, and the
# project finds the model through `importlib.util.find_spec("mjlab")` (omx_lib/robot/model.py).
# Carry `.devwheels/mjlab` and put it on PYTHONPATH there (README, "Experts and the GPU profile").
set -euo pipefail
cd "$(dirname "$0")/.."
src=$(.venv/bin/python -c "import importlib.util; print(next(iter(importlib.util.find_spec('mjlab').submodule_search_locations)))")
rm -rf .devwheels/mjlab
mkdir -p .devwheels/mjlab/mjlab/asset_zoo/robots
touch .devwheels/mjlab/mjlab/__init__.py
cp -r "$src/asset_zoo/robots/unitree_g1" .devwheels/mjlab/mjlab/asset_zoo/robots/
du -sh .devwheels/mjlab
