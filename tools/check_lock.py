"""Compare the installed packages with requirements.lock: exit 1 and list every difference.

python tools/check_lock.py            # uses `pip freeze` of this interpreter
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


def differences(locked: dict[str, str], installed: dict[str, str]) -> list[str]:
    diff = [
        f"{n}: locked {v}, installed {installed.get(n, 'nothing')}" for n, v in sorted(locked.items()) if installed.get(n) != v
    ]
    return diff + [f"{n}: installed {v}, not in the lock" for n, v in sorted(installed.items()) if n not in locked]


def main() -> None:
    cmd = [sys.executable, "-m", "pip", "freeze", "--exclude-editable"]
    freeze = subprocess.run(cmd, capture_output=True, text=True, check=True)
    diff = differences(pins(LOCK.read_text().splitlines()), pins(freeze.stdout.splitlines()))
    for line in diff:
        print(f"error: {LOCK.name}: {line}", file=sys.stderr)
    sys.exit(1 if diff else 0)


if __name__ == "__main__":
    main()
