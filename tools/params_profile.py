"""Apply a params profile to params.yaml in place, so that `dvc repro` (or `dvc exp run`) runs under it.

A profile (profiles/*.yaml) holds `overrides`, dotted params keys and their values (null removes
the key), and optional `variants`, named sets of more overrides. Each key's top-level section must exist in params.yaml (a
misspelt section is refused here; a misspelt key inside a section is refused by the stage reading it).

    python tools/params_profile.py profiles/gpu_chain.yaml && dvc repro   # git checkout params.yaml undoes it
    python tools/params_profile.py profiles/gpu.yaml --variant prior_on --params /tmp/params.yaml
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent


class ProfileError(ValueError):
    pass


def set_dotted(params: dict, key: str, value: object) -> None:
    """params['a']['b'] = value for key 'a.b'; a value of None removes the key (e.g. a motion)."""
    *parents, leaf = key.split(".")
    node = params
    for p in parents:
        node = node.setdefault(p, {})
    if value is None:
        node.pop(leaf, None)
    else:
        node[leaf] = value


def profile_overrides(profile: dict, variant: str | None = None) -> dict:
    """The profile's overrides, with those of `variant` on top."""
    overrides = dict(profile.get("overrides") or {})
    if variant:
        variants = profile.get("variants") or {}
        if variant not in variants:
            raise ProfileError(f"unknown variant {variant!r}: the profile has {sorted(variants)}")
        overrides |= variants[variant]
    return overrides


def apply_profile(params: dict, overrides: dict) -> None:
    """Set every override in params; nothing is set if a key's section is not in params."""
    unknown = sorted({k for k in overrides if k.split(".")[0] not in params})
    if unknown:
        raise ProfileError(f"keys of no params section: {unknown} (sections: {sorted(params)})")
    for key, value in overrides.items():
        set_dotted(params, key, value)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("profile", type=Path)
    ap.add_argument("--variant")
    ap.add_argument("--params", type=Path, default=ROOT / "params.yaml", help="the params file to rewrite")
    ap.add_argument("--variants", action="store_true", help="print the profile's variant names, one per line")
    ap.add_argument("--dvc-set", action="store_true", help="print the overrides as `key=value` lines for `dvc exp "
                    "run -S` (checked against the params file, which is left as it is)")
    args = ap.parse_args()
    # Here only: tools/gpu_experts.py imports this module on the GPU machine, which has no ruamel.
    from ruamel.yaml import YAML
    from ruamel.yaml.error import YAMLError

    round_trip = YAML()  # params.yaml keeps its comments
    round_trip.width = 120
    try:
        profile = yaml.safe_load(args.profile.read_text())
        if not isinstance(profile, dict):
            raise ProfileError("not a mapping with `overrides`")
        if args.variants:
            print("\n".join(profile.get("variants") or {}))
            return
        overrides = profile_overrides(profile, args.variant)
        params = round_trip.load(args.params)
        apply_profile(params, overrides)
    except (OSError, yaml.YAMLError, YAMLError, ProfileError) as e:
        sys.exit(f"error: {args.profile}: {str(e).splitlines()[0]}")
    if args.dvc_set:
        for key, value in overrides.items():
            print(f"{key}={yaml.safe_dump(value, default_flow_style=True).splitlines()[0]}")
        return
    tmp = args.params.with_suffix(".yaml.tmp")
    round_trip.dump(params, tmp)
    tmp.replace(args.params)
    print(f"{args.params}: {len(overrides)} keys set from {args.profile}")


if __name__ == "__main__":
    main()
