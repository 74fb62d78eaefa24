"""Stage videos: rollout GIFs under reports/videos/ for each Table 1 method on the first motion of
each test set: the robot, its reference as a translucent green ghost, a camera following it.

Params `videos` (how long, how many frames per second, the size) and `evaluate` (the conditions:
the same env as Table 1's evaluation). Rendering is offscreen (EGL, else OSMesa): it runs on a
machine without a display, CPU or GPU.
"""

from __future__ import annotations

import os

os.environ.setdefault("MUJOCO_GL", "egl")

from dataclasses import dataclass
from pathlib import Path

import torch

from omx_lib.errors import InputError
from omx_lib.eval.policies import EvaluateStageConfig, load_policy
from omx_lib.eval.test_sets import TEST_SETS, evaluation_sets
from omx_lib.eval.video import record_rollout, render_frames, write_gif
from omx_lib.io import atomic_dir
from omx_lib.layout import TABLE1_METHODS, VIDEOS_DIR
from omx_lib.motion.canonical import load_canonical
from pipeline.common import PARAMS_FILE, load_params, main_guard, motion_set_labels, section, training_motions, typed_config


@dataclass(frozen=True)
class VideosStageConfig:
    seconds: float = 4.0  # at most; an episode that terminates earlier ends its video there
    fps: float = 12.5  # a divisor of the 50 Hz control rate
    width: int = 240
    height: int = 180

    def problem(self) -> str | None:
        """What makes these values unusable (None: nothing)."""
        if self.seconds <= 0 or not 0 < self.fps <= 50:
            return f"videos: seconds must be > 0 and fps in (0, 50] (the control rate), not {self.seconds} and {self.fps}"
        if min(self.width, self.height) < 16:
            return f"videos: width and height must be at least 16 pixels, not {self.width} x {self.height}"
        return None


def main() -> None:
    params = load_params()
    cfg: VideosStageConfig = typed_config(VideosStageConfig, section(params, "videos"), "videos")
    conditions: EvaluateStageConfig = typed_config(EvaluateStageConfig, section(params, "evaluate"), "evaluate")
    for problem in (cfg.problem(), conditions.problem()):
        if problem:
            raise InputError(PARAMS_FILE, problem)
    torch.set_num_threads(conditions.torch_threads)
    motion_sets = motion_set_labels(params)
    sets = evaluation_sets(motion_sets, training_motions(params))
    shown = list(dict.fromkeys(sets[s][0] for s in TEST_SETS if sets[s]))
    # Rendered into a fresh folder that replaces the old one at the end: a failed run leaves the
    # previous videos, never a mix.
    with atomic_dir(VIDEOS_DIR) as staging:
        for name in TABLE1_METHODS:
            policy = load_policy(name, conditions.device)
            env_cfg = conditions.env_config(policy.action_prior)
            every = max(1, round(1.0 / (cfg.fps * env_cfg.control_dt_s)))
            for m in shown:
                motion = load_canonical(Path("data/retargeted") / f"{m}.npz")
                robot, ref, completed = record_rollout(
                    motion, policy.act, env_cfg, policy.make_env, cfg.seconds, conditions.seed + 1
                )
                frames = render_frames(robot, ref, cfg.width, cfg.height, every)
                write_gif(staging / f"{name}_{m}.gif", frames, 1.0 / (every * env_cfg.control_dt_s))
                outcome = "to the end" if completed else "terminated"
                print(f"{VIDEOS_DIR / f'{name}_{m}.gif'}: {len(robot) * env_cfg.control_dt_s:.2f} s, {outcome}")


if __name__ == "__main__":
    main_guard(main)
