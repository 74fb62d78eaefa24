"""The paper's three test sets (Sec. "Scalable high-fidelity tracking"), from the motion list.

- `full`: every training motion (those with an expert), the paper's LaFAN1 + XtremeMotion library;
- `extreme`: the training motions labelled `set: extreme`, the paper's XtremeMotion subset;
- `unseen`: the motions labelled `set: unseen`, held out of every training step (experts, DAgger,
  post-training, the from-scratch baseline): the paper's sample of AMASS clips.

An extreme motion without an expert is in no test set: the paper evaluates its extreme set on
motions it trained on.
"""

from __future__ import annotations

TEST_SETS = ("full", "extreme", "unseen")
HELD_OUT_SET = "unseen"


def evaluation_sets(motion_sets: dict[str, str], trained: list[str]) -> dict[str, list[str]]:
    """Test set -> motion names, from each motion's `set` label and the training motions."""
    held_out = [m for m in trained if motion_sets[m] == HELD_OUT_SET]
    if held_out:
        raise ValueError(f"{held_out} belong to the held-out '{HELD_OUT_SET}' set and cannot be training motions")
    return {
        "full": list(trained),
        "extreme": [m for m in trained if motion_sets[m] == "extreme"],
        "unseen": [m for m, s in motion_sets.items() if s == HELD_OUT_SET],
    }
