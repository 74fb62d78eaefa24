"""Synthetic motion library: extreme set: ground acrobatics."""

from __future__ import annotations

import numpy as np

from omx_lib.motion.synthetic.body import Key
from omx_lib.motion.synthetic.curves import _both, _pose_track, _sides, _times
from omx_lib.motion.synthetic.design import _Design
from omx_lib.motion.synthetic.standard import _Variation


def _keyed_design(duration_s: float, keys: list[Key], takeoff: tuple[float, float] | None = None) -> _Design:
    """A contact-resolved design from keyframe poses ("root" is the root's rotation channels) that
    may leave the ground within the `takeoff` window (s)."""
    t = _times(duration_s)
    track = _pose_track(t, keys)
    window = np.zeros(len(t), dtype=bool) if takeoff is None else (t > takeoff[0]) & (t < takeoff[1])
    return _Design(np.zeros((len(t), 3)), track.pop("root"), track, window, resolve_contacts=True)


def _spine(zyx: tuple[float, float, float]) -> dict[str, tuple[float, float, float]]:
    """The same bend at both upper spine joints (z > 0: toward the right side, x > 0: forward)."""
    return {"Spine1": zyx, "Spine2": zyx}


def _cartwheel(_: _Variation) -> _Design:
    """Two side cartwheels to the right (foot, hand, hand, foot, foot), each 360 deg about the forward axis."""
    apart = _both("UpLeg", (8, 0, 0))
    arms_up = _both("Arm", (165, 0, 0))
    lunge = {**arms_up, **_sides("UpLeg", (25, 0, 0), (30, 0, -35)), "RightLeg": (0, 0, 60), "RightFoot": (0, 0, -15)}
    # The right hand goes down first, reaching across; the left follows over the top.
    reach = {
        **_sides("Arm", (150, 0, 0), (115, 0, 0)),
        **_sides("UpLeg", (60, 0, 0), (40, 0, -40)),
        "RightLeg": (0, 0, 60),
    }
    land = {
        **_sides("Arm", (115, 0, 0), (150, 0, 0)),
        **_sides("UpLeg", (40, 0, -40), (60, 0, 0)),
        "LeftLeg": (0, 0, 60),
    }
    rise = {**arms_up, **_sides("UpLeg", (20, 0, -20), (35, 0, 0)), "LeftLeg": (0, 0, 30)}
    keys: list[Key] = [(0.0, {"root": (0, 0, 0), **apart})]
    for k, s in enumerate((0.4, 4.0)):
        a = 360.0 * k
        keys += [
            (s, {"root": (a, 0, 0), **apart}),
            (s + 0.7, {"root": (a, 0, 0), **apart, **arms_up}),
            (s + 1.2, {"root": (a + 20, 0, 0), **lunge, **_spine((15, 0, 0))}),
            (s + 1.5, {"root": (a + 65, 0, 0), **reach, **_spine((20, 0, 0))}),
            (s + 1.85, {"root": (a + 180, 0, 0), **arms_up, **_both("UpLeg", (55, 0, 0))}),
            (s + 2.2, {"root": (a + 295, 0, 0), **land, **_spine((-20, 0, 0))}),
            (s + 2.55, {"root": (a + 340, 0, 0), **rise, **_spine((-8, 0, 0))}),
            (s + 2.9, {"root": (a + 360, 0, 0), **apart, **arms_up}),
            (s + 3.4, {"root": (a + 360, 0, 0), **apart}),
        ]
    return _keyed_design(8.0, keys)


def _forward_roll(_: _Variation) -> _Design:
    """Squat, hands down, tuck the head and roll 360 deg forward over the rounded back, back up to standing."""
    squat = {**_both("UpLeg", (8, 0, -130)), **_both("Leg", (0, 0, 130)), **_both("Foot", (0, 0, -40))}
    curled = {"Spine": (0, 0, 20), "Spine1": (0, 0, 20), "Spine2": (0, 0, 25), "Neck": (0, 0, 55), "Head": (0, 0, 30)}
    hugging = {**_both("Arm", (10, 0, -70)), **_both("ForeArm", (0, 0, -70))}
    tuck = {
        **_both("UpLeg", (8, 0, -135)),
        **_both("Leg", (0, 0, 140)),
        **_both("Foot", (0, 0, 20)),
        **curled,
        **hugging,
    }
    reach = {**_both("Arm", (10, 0, -80)), **_both("ForeArm", (0, 0, -10)), "Spine": (0, 0, 10), **_spine((0, 0, 10))}
    hands_down = {**_both("UpLeg", (8, 0, -125)), **_both("Leg", (0, 0, 115)), **_both("Foot", (0, 0, -10)), **curled}
    hands_down |= {**_both("Arm", (10, 0, -90)), **_both("ForeArm", (0, 0, -40))}
    keys: list[Key] = [
        (0.0, {"root": (0, 0, 0)}),
        (0.6, {"root": (0, 0, 0)}),
        (1.3, {"root": (0, 0, 40), **squat, **reach, "Neck": (0, 0, 10)}),
        (1.6, {"root": (0, 0, 65), **hands_down}),
        (1.9, {"root": (0, 0, 150), **tuck}),
        (2.25, {"root": (0, 0, 250), **tuck}),
        (2.6, {"root": (0, 0, 335), **squat, **reach, "Neck": (0, 0, 10)}),
        (2.95, {"root": (0, 0, 395), **squat, **reach, "Neck": (0, 0, 10)}),
        (4.0, {"root": (0, 0, 360)}),
        (5.0, {"root": (0, 0, 360)}),
    ]
    return _keyed_design(5.0, keys)


def _kip_up(_: _Variation) -> _Design:
    """From lying on the back: rock onto the shoulders, kick the legs up, spring off the hands, land in a squat."""
    hands = {**_both("Arm", (0, 0, -148)), **_both("ForeArm", (0, 0, -141))}  # palms on the floor by the ears
    curled = {"Spine": (0, 0, 10), "Spine1": (0, 0, 15), "Spine2": (0, 0, 15), "Neck": (0, 0, 30)}
    rocked = {**hands, **curled, **_both("UpLeg", (0, 0, -120)), **_both("Leg", (0, 0, 20))}
    loaded = {**hands, **curled, **_both("UpLeg", (0, 0, -130)), **_both("Leg", (0, 0, 30))}
    kick = {**_both("Arm", (0, 0, -150)), **_both("ForeArm", (0, 0, -120)), **_spine((0, 0, -5))}
    kick |= {**_both("UpLeg", (0, 0, -45)), **_both("Leg", (0, 0, 10))}
    arms_forward = {**_both("Arm", (10, 0, -60)), **_both("ForeArm", (0, 0, -20))}
    tucking = {**arms_forward, **_both("UpLeg", (8, 0, -75)), **_both("Leg", (0, 0, 80))}
    # The landing keeps folding hips and knees so the squat absorbs the fall.
    landing = {**arms_forward, **_both("UpLeg", (8, 0, -90)), **_both("Leg", (0, 0, 100)), **_both("Foot", (0, 0, -15))}
    squat = {**_both("UpLeg", (8, 0, -110)), **_both("Leg", (0, 0, 125)), **_both("Foot", (0, 0, -30))}
    deep = {**squat, **_both("UpLeg", (8, 0, -115)), **_both("Leg", (0, 0, 132)), **_both("Arm", (10, 0, -70))}
    keys: list[Key] = [
        (0.0, {"root": (0, 0, -90)}),
        (0.8, {"root": (0, 0, -90)}),
        (1.4, {"root": (0, 0, -140), **rocked}),
        (1.55, {"root": (0, 0, -145), **loaded}),
        (1.78, {"root": (0, 0, -125), **kick}),
        (2.0, {"root": (0, 0, -45), **tucking}),
        (2.2, {"root": (0, 0, -25), **landing, "Spine1": (0, 0, 10)}),
        (2.5, {"root": (0, 0, -15), **deep, **_both("ForeArm", (0, 0, -20)), "Spine1": (0, 0, 20)}),
        (2.85, {"root": (0, 0, 15), **squat, **_both("Arm", (10, 0, -70)), "Spine1": (0, 0, 10)}),
        (3.7, {"root": (0, 0, 0)}),
        (4.6, {"root": (0, 0, 0)}),
    ]
    return _keyed_design(4.6, keys, takeoff=(1.6, 2.0))
