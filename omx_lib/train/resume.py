"""What a checkpoint must match to be resumed: one digest of the config that shaped it and of the
input files it was trained on (stages train_expert, distill, posttrain)."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path


def config_fingerprint(keyed: dict, files: list[Path]) -> str:
    h = hashlib.sha256(json.dumps(keyed, sort_keys=True, default=str).encode())
    for f in files:
        h.update(f.read_bytes())
    return h.hexdigest()[:16]
