"""The embedded synthetic library, retargeted: the extreme set is harder than the standard set."""

import numpy as np
import pytest

from omx_lib.motion.bvh import human_from_clip
from omx_lib.motion.difficulty import SCORE_AXES, score_motion
from omx_lib.motion.retarget import RetargetConfig, retarget_human
from omx_lib.motion.synthetic import EXTREME, STANDARD, generate


@pytest.fixture(scope="module")
def scores():
    cfg = RetargetConfig(progress=False)
    out = {}
    for name in STANDARD + EXTREME:
        motion, quality = retarget_human(human_from_clip(generate(name, seed=0), name), cfg)
        assert quality.max_penetration_m <= 0.01, name
        out[name] = score_motion(motion)["scores"]
    return out


def test_extreme_set_scores_higher_on_at_least_four_axes(scores):
    standard = np.mean([[scores[n][k] for k in SCORE_AXES] for n in STANDARD], axis=0)
    extreme = np.mean([[scores[n][k] for k in SCORE_AXES] for n in EXTREME], axis=0)
    higher = [k for k, s, e in zip(SCORE_AXES, standard, extreme, strict=True) if e > s]
    assert len(higher) >= 4, dict(zip(SCORE_AXES, zip(standard.round(3), extreme.round(3), strict=True), strict=True))


def test_jumps_are_airborne_after_retargeting(scores):
    assert scores["jump"]["air"] > 0.05
    assert scores["walk"]["air"] < scores["jump"]["air"]
