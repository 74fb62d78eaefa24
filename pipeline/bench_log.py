"""Stage bench_log: the default measured input, a **synthetic** hoisted bench log -> data/measured/.

The G1 model generates it (omx_lib/sysid/benchlog.py) with the effects in params `bench_log.effects`,
which the nominal model does not declare; the file name and its metadata say synthetic. Real logs
with the same MCAP schema drop into data/measured/ beside it.
"""

from __future__ import annotations

from dataclasses import fields
from pathlib import Path

from omx_lib.errors import InputError
from omx_lib.robot import g1
from omx_lib.sysid.benchlog import JOINT_GROUPS, BenchConfig, Effects, generate_bench_log
from omx_lib.sysid.mcap_log import write_log
from pipeline.common import PARAMS_FILE, load_params, main_guard, section, typed_config

OUT_DIR = Path("data/measured")


def effects_from_params(values: dict) -> Effects:
    known = {f.name for f in fields(Effects)}
    unknown = sorted(set(values) - known)
    if unknown:
        raise InputError(PARAMS_FILE, f"bench_log.effects: unknown effects {unknown} (known: {sorted(known)})")
    for name, per_joint in values.items():
        if name == "delay_samples":
            continue
        bad = sorted(set(per_joint or {}) - set(g1.JOINT_NAMES))
        if bad:
            raise InputError(PARAMS_FILE, f"bench_log.effects.{name}: unknown joints {bad}")
    return Effects(**{k: (v if k == "delay_samples" else dict(v or {})) for k, v in values.items()})


def main() -> None:
    values = dict(section(load_params(), "bench_log"))
    effects = effects_from_params(values.pop("effects", {}) or {})
    cfg: BenchConfig = typed_config(BenchConfig, values, "bench_log")
    if cfg.group not in JOINT_GROUPS:
        raise InputError(PARAMS_FILE, f"bench_log.group: '{cfg.group}' is not one of {sorted(JOINT_GROUPS)}")
    log = generate_bench_log(cfg, effects)
    path = OUT_DIR / f"bench_synthetic_{cfg.group}.mcap"
    write_log(path, log)
    print(f"wrote {path}: {log.num_samples} samples at {cfg.rate_hz:.0f} Hz (synthetic)")


if __name__ == "__main__":
    main_guard(main)
