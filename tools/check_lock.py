"""Compare the installed packages with requirements.lock: exit 1 and list every difference.

python tools/check_lock.py [requirements-ray.lock ...]   # uses `pip freeze` of this interpreter

Every package of requirements.lock and of the given extra locks must be installed at its version;
an extra's packages that are installed without being asked for must match their extra lock.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

LOCK = Path(__file__).resolve().parent.parent / "requirements.lock"


def pins(lines: list[str]) -> dict[str, str]:
    """name -> version of `name==version` lines (comments and blanks skipped; names normalized)."""
    out = {}
    for line in lines:
        line = line.split("#")[0].strip()
        if "==" in line:
            name, version = line.split("==", 1)
            out[name.lower().replace("_", "-")] = version
    return out


def differences(locked: dict[str, str], installed: dict[str, str], optional: dict[str, str] | None = None) -> list[str]:
    """What differs between the installed packages and the `locked` ones; `optional` packages (other
    extras) may be absent, but where installed they must match."""
    optional = optional or {}
    diff = [
        f"{n}: locked {v}, installed {installed.get(n, 'nothing')}" for n, v in sorted(locked.items()) if installed.get(n) != v
    ]
    for name, version in sorted(installed.items()):
        if name in optional and optional[name] != version:
            diff.append(f"{name}: locked {optional[name]} (an extra), installed {version}")
        elif name not in locked and name not in optional:
            diff.append(f"{name}: installed {version}, not in the lock")
    return diff


def main() -> None:
    cmd = [sys.executable, "-m", "pip", "freeze", "--exclude-editable"]
    freeze = subprocess.run(cmd, capture_output=True, text=True, check=True)
    locked = pins(LOCK.read_text().splitlines())
    asked = {Path(a).name for a in sys.argv[1:]}
    optional = {}
    for extra in sorted(LOCK.parent.glob("requirements-*.lock")):
        (locked if extra.name in asked else optional).update(pins(extra.read_text().splitlines()))
    diff = differences(locked, pins(freeze.stdout.splitlines()), optional)
    for line in diff:
        print(f"error: {LOCK.name}: {line}", file=sys.stderr)
    sys.exit(1 if diff else 0)


if __name__ == "__main__":
    main()
