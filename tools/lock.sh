#!/usr/bin/env bash
# Regenerate requirements.lock from pyproject.toml: resolve in a throw-away venv, then freeze.
set -euo pipefail
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
python3.11 -m venv "$tmp/venv"
"$tmp/venv/bin/python" -m pip install -q --disable-pip-version-check -e '.[dev]'
"$tmp/venv/bin/python" -m pip install -q --disable-pip-version-check --no-deps mjlab==1.6.0
{ head -3 requirements.lock; "$tmp/venv/bin/python" -m pip freeze --exclude-editable; } > requirements.lock.new
mv requirements.lock.new requirements.lock
# The Ray extra: what installing it adds.
"$tmp/venv/bin/python" -m pip install -q --disable-pip-version-check -e '.[ray]'
{ head -2 requirements-ray.lock; "$tmp/venv/bin/python" -m pip freeze --exclude-editable | grep -vxFf requirements.lock; } > requirements-ray.lock.new
mv requirements-ray.lock.new requirements-ray.lock
rm -rf "$tmp"
