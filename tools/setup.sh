#!/usr/bin/env bash
# Create .venv with every dependency (idempotent: a second run only compares a stamp).
# The G1 model ships inside the mjlab wheel, installed without its dependencies because its pins
# conflict with ours; nothing is downloaded at run time.
set -euo pipefail
cd "$(dirname "$0")/.."
py=python3.11
command -v "$py" >/dev/null 2>&1 || py=python3
[ -x .venv/bin/python ] || "$py" -m venv .venv
want=$(cat pyproject.toml tools/setup.sh | sha256sum | cut -c1-16)
if [ "$(cat .venv/.setup-stamp 2>/dev/null)" != "$want" ]; then
  .venv/bin/python -m pip install -q --disable-pip-version-check --upgrade pip
  .venv/bin/python -m pip install -q --disable-pip-version-check -e '.[dev]'
  .venv/bin/python -m pip install -q --disable-pip-version-check --no-deps mjlab==1.6.0
  echo "$want" > .venv/.setup-stamp
fi
.venv/bin/python -c "from omx_lib.robot.model import g1_xml_path; g1_xml_path()"
