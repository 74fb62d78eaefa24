"""Move a file too big for one device call in parts: split it into numbered parts beside a manifest
(the file's size and sha256, and each part's), and join parts back into the file, every byte checked.

The device tool brings back files of at most 16 MiB, between 50.8 and 66.7 MiB a call in all
(2026-12-25: three 15.9 MiB parts and 3.1 MiB came back, a fourth part was left out), and carries at
most 64 MiB into one (the project tree included), so a distilled flow student's checkpoint (199 MiB)
travels over several calls: back from the machine that distilled it, and later to another machine that
post-trains on it.

    # on the GPU machine: parts of 15.9 MiB, then three a call into $OUT
    python3 tools/file_parts.py split /tmp/chain/models/flow/checkpoint.pt --part-mib 15.9 --out /tmp/parts
    # here: every call's files in one folder, joined and checked
    python tools/file_parts.py join .gpu_carry/back/checkpoint.pt.manifest.json --to .gpu_carry/flow/checkpoint.pt

`split` prints the parts, the manifest first. `join` refuses (one line naming the file, exit 2, the target
untouched) a missing part, a part of other bytes or a joined file whose digest is not the manifest's.
"""

from __future__ import annotations

import argparse
import hashlib
import json
from pathlib import Path

from omx_lib.digest import file_sha256
from omx_lib.errors import InputError
from omx_lib.io import atomic_path, write_json
from pipeline.common import main_guard

MANIFEST_SUFFIX = ".manifest.json"


def split(path: Path, part_bytes: int, out: Path) -> list[Path]:
    """Write `path` as `<name>.partNN` files of at most `part_bytes` and their manifest into `out`;
    the written files, the manifest first."""
    if part_bytes <= 0:
        raise InputError(path, f"a part must hold at least one byte, not {part_bytes}")
    out.mkdir(parents=True, exist_ok=True)
    parts, whole = [], hashlib.sha256()
    manifest = out / f"{path.name}{MANIFEST_SUFFIX}"
    try:
        with open(path, "rb") as f:
            while block := f.read(part_bytes):
                whole.update(block)
                part = out / f"{path.name}.part{len(parts):02d}"
                with atomic_path(part) as tmp:
                    tmp.write_bytes(block)
                parts.append({"file": part.name, "size": len(block), "sha256": hashlib.sha256(block).hexdigest()})
        write_json(manifest, {"name": path.name, "size": sum(p["size"] for p in parts), "sha256": whole.hexdigest(),
                              "parts": parts})  # fmt: skip
    except BaseException:  # no parts without their manifest
        for p in parts:
            (out / p["file"]).unlink(missing_ok=True)
        raise
    return [manifest, *(out / p["file"] for p in parts)]


def join(manifest: Path, to: Path) -> None:
    """Join the parts `manifest` names (in its folder) into `to`, each part and the whole checked."""
    try:
        record = json.loads(manifest.read_text())
        size, sha256 = int(record["size"]), str(record["sha256"])
        parts = [(manifest.parent / Path(str(p["file"])).name, int(p["size"]), str(p["sha256"])) for p in record["parts"]]
    except (json.JSONDecodeError, KeyError, TypeError, ValueError) as e:
        raise InputError(manifest, f"not a manifest written by tools/file_parts.py split ({type(e).__name__}: {e})") from None
    for i, (part, part_size, part_sha256) in enumerate(parts):
        if not part.is_file():
            raise InputError(part, f"missing: part {i + 1} of {len(parts)} that {manifest.name} names")
        if part.stat().st_size != part_size or file_sha256(part) != part_sha256:
            raise InputError(part, f"not the bytes {manifest.name} records for it (size or sha256)")
    with atomic_path(to) as tmp:
        with open(tmp, "wb") as f:
            for part, _, _ in parts:
                f.write(part.read_bytes())
        if tmp.stat().st_size != size or file_sha256(tmp) != sha256:
            raise InputError(manifest, "its parts join to other bytes than the whole file's size and sha256")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    s = sub.add_parser("split", help="a file into parts and a manifest")
    s.add_argument("file", type=Path)
    s.add_argument("--part-mib", type=float, required=True)
    s.add_argument("--out", type=Path, required=True)
    j = sub.add_parser("join", help="the parts a manifest names into the file, checked")
    j.add_argument("manifest", type=Path)
    j.add_argument("--to", type=Path, required=True)
    args = ap.parse_args()
    if args.command == "split":
        for written in split(args.file, int(args.part_mib * 2**20), args.out):
            print(f"{written}  {written.stat().st_size} bytes")
    else:
        join(args.manifest, args.to)
        print(f"joined {args.to} ({args.to.stat().st_size} bytes, sha256 as in {args.manifest.name})")


if __name__ == "__main__":
    main_guard(main)
