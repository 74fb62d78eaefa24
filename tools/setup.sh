#!/usr/bin/env bash
# Create .venv with exactly the locked dependencies (idempotent: a second run only compares a stamp
# and the installed versions). requirements.lock pins every package, transitive ones included, so a
# fresh clone gets the versions the committed results were made with; other versions are refused
# unless OMX_ALLOW_UNLOCKED=1. The G1 model ships inside the mjlab wheel (locked, installed without
# its dependencies like every locked package); nothing is downloaded at run time.
# `bash tools/setup.sh ray` also installs the Ray extra (requirements-ray.lock; tools/fanout.py and its tests).
set -euo pipefail
cd "$(dirname "$0")/.."
extras=()
for extra in "$@"; do
  [ -f "requirements-$extra.lock" ] || { echo "error: tools/setup.sh: no extra '$extra' (no requirements-$extra.lock)" >&2; exit 1; }
  extras+=("requirements-$extra.lock")
done
py=python3.11
command -v "$py" >/dev/null 2>&1 || py=python3
[ -x .venv/bin/python ] || "$py" -m venv .venv
pip=(.venv/bin/python -m pip install -q --disable-pip-version-check)
want=$(cat pyproject.toml requirements.lock "${extras[@]}" tools/setup.sh | sha256sum | cut -c1-16)
if [ "$(cat .venv/.setup-stamp 2>/dev/null)" != "$want" ]; then
  "${pip[@]}" --no-deps -r requirements.lock
  for lock in "${extras[@]}"; do "${pip[@]}" --no-deps -r "$lock"; done
  "${pip[@]}" --no-deps -e .
  echo "$want" > .venv/.setup-stamp
fi
if ! .venv/bin/python tools/check_lock.py "${extras[@]}"; then
  if [ "${OMX_ALLOW_UNLOCKED:-0}" != 1 ]; then
    echo "error: .venv differs from requirements.lock (above); rerun after 'rm -r .venv', or set OMX_ALLOW_UNLOCKED=1" >&2
    exit 1
  fi
  echo "warning: running against versions other than requirements.lock (OMX_ALLOW_UNLOCKED=1)" >&2
fi
.venv/bin/python -c "from omx_lib.robot.model import g1_xml_path; g1_xml_path()"
# The videos stage renders offscreen through EGL (Mesa's software renderer where there is no GPU).
if ! ldconfig -p 2>/dev/null | grep -q "libEGL.so.1"; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    apt-get update -qq && apt-get install -y -qq libegl1 libegl-mesa0 libgl1-mesa-dri >/dev/null
  else
    echo "warning: no libEGL.so.1: the videos stage needs EGL (apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri) or OSMesa" >&2
  fi
fi
