"""Synthetic motion library: catalogue."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from omx_lib.motion.bvh import BvhClip
from omx_lib.motion.synthetic.acrobatics import _cartwheel, _forward_roll, _kip_up
from omx_lib.motion.synthetic.body import _UNSEEN, EXTREME, STANDARD
from omx_lib.motion.synthetic.design import _Design, _finish
from omx_lib.motion.synthetic.jumps import _jump, _kick, _spin_jump
from omx_lib.motion.synthetic.standard import _arm_dance, _jog, _side_step, _squat, _turn_in_place, _Variation, _walk

_BUILDERS: dict[str, Callable[[_Variation], _Design]] = {
    "walk": _walk,
    "jog": _jog,
    "turn_in_place": _turn_in_place,
    "squat": _squat,
    "side_step": _side_step,
    "arm_dance": _arm_dance,
    "jump": _jump,
    "spin_jump": _spin_jump,
    "kick": _kick,
    "cartwheel": _cartwheel,
    "forward_roll": _forward_roll,
    "kip_up": _kip_up,
}


def library(num_unseen: int) -> dict[str, str]:
    """Every motion name -> its set ("standard", "extreme" or "unseen"), standard first, then extreme, unseen_00...

    `num_unseen` (>= 0) is how many seeded variants `unseen_00` .. `unseen_{n-1}` to list.
    """
    if num_unseen < 0:
        raise ValueError(f"num_unseen must be >= 0, got {num_unseen}")
    names = {n: "standard" for n in STANDARD} | {n: "extreme" for n in EXTREME}
    return names | {f"{_UNSEEN}{i:02d}": "unseen" for i in range(num_unseen)}


def _unseen(index: int, seed: int) -> tuple[str, _Variation]:
    """The standard motion an unseen variant is built on (cycling through STANDARD) and its random changes."""
    rng = np.random.default_rng([seed, index])
    variation = _Variation(
        speed=float(rng.uniform(0.85, 1.15)),
        amplitude=float(rng.uniform(0.75, 1.2)),
        duration_s=float(rng.uniform(5.0, 9.0)),
        heading_deg=float(rng.uniform(-180.0, 180.0)),
        turn_dps=float(rng.uniform(-20.0, 20.0)),
    )
    return STANDARD[index % len(STANDARD)], variation


def _parse_unseen(name: str) -> int | None:
    digits = name[len(_UNSEEN) :]
    if not name.startswith(_UNSEEN) or not digits.isdigit() or name != f"{_UNSEEN}{int(digits):02d}":
        return None
    return int(digits)


def generate(name: str, seed: int = 0) -> BvhClip:
    """The synthetic clip `name` (a catalogue or `unseen_NN` name): LAFAN1 skeleton, cm, degrees, 30 f/s.

    Root position in cm (Y up, starting at the origin facing +Z), rotations in degrees, frame time 1/30 s;
    clips last 4-10 s. `unseen_NN` is a variant of STANDARD[NN % 6] whose speed (x0.85-1.15), range of
    motion (x0.75-1.2), duration (5-9 s), initial heading and turning rate (+-20 deg/s) are drawn from
    `seed` (>= 0): the same name and seed give identical frames, another seed another clip. The standard
    and extreme motions do not depend on the seed. Raises ValueError for an unknown name or a negative seed.
    """
    if seed < 0:
        raise ValueError(f"seed must be >= 0, got {seed}")
    if name in _BUILDERS:
        return _finish(_BUILDERS[name](_Variation()))
    index = _parse_unseen(name)
    if index is None:
        raise ValueError(f"unknown synthetic motion {name!r}; known: {', '.join(_BUILDERS)}, {_UNSEEN}NN")
    base, variation = _unseen(index, seed)
    return _finish(_BUILDERS[base](variation))
