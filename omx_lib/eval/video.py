"""Rollout videos: a policy tracking one clip, rendered offscreen by MuJoCo with the reference drawn
as a translucent ghost, written as an animated GIF.

Rendering needs an OpenGL context without a display: EGL (Mesa's software renderer on a CPU
machine, the driver's on a GPU one), else OSMesa. `MUJOCO_GL` must be set before mujoco is first
imported; `pipeline/videos.py` sets it.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import mujoco
import numpy as np
import torch

from omx_lib.eval.rollout import Policy
from omx_lib.io import write_atomic
from omx_lib.motion.canonical import Motion
from omx_lib.motion.clips import segment_clips
from omx_lib.robot.model import g1_spec
from omx_lib.sim.config import EnvConfig
from omx_lib.sim.env import TrackingEnv

GHOST_RGBA = (0.2, 0.8, 0.3, 0.35)


@torch.inference_mode()
def record_rollout(
    motion: Motion,
    policy: Policy,
    env_cfg: EnvConfig,
    make_env: Callable[[EnvConfig, list[Motion]], TrackingEnv] = TrackingEnv,
    seconds: float = 4.0,
    seed: int = 0,
) -> tuple[np.ndarray, np.ndarray, bool]:
    """One episode from the first frame of the motion's first clip, at most `seconds` long:
    the robot's and the reference's qpos per control step ((T, 36) each: root position (m), root
    quaternion (w, x, y, z), joints (rad)) and whether it ran to the end without terminating."""
    cfg = replace(env_cfg, num_envs=1, adaptive_sampling=False, seed=seed)
    env = make_env(cfg, [motion])
    clip = segment_clips(motion.num_frames, motion.fps)[0]
    stop = min(clip.stop_frame, clip.start_frame + round(seconds / cfg.control_dt_s) + 1)
    zero = torch.zeros(1, dtype=torch.long, device=env.device)
    with torch.random.fork_rng():
        torch.manual_seed(seed)
        obs = env.start_episodes(torch.arange(1, device=env.device), zero, zero + clip.start_frame, zero + stop - 1)
        robot, ref, completed = [], [], False
        for _ in range(stop - clip.start_frame - 1):
            obs, _, terminated, time_out, _ = env.step(policy(obs))
            state, reference = env.last_step_state
            robot.append(state.qpos[0].cpu().numpy())
            root = (reference.body_pos_w[0, 0], reference.body_quat_w[0, 0], reference.joint_pos[0])
            ref.append(torch.cat(root).cpu().numpy())
            if bool(terminated[0]) or bool(time_out[0]):
                completed = bool(time_out[0]) and not bool(terminated[0])
                break
    return np.stack(robot), np.stack(ref), completed


def render_frames(robot_qpos: np.ndarray, ref_qpos: np.ndarray, width: int, height: int, every: int = 1) -> list[np.ndarray]:
    """RGB frames (height, width, 3) of every `every`-th step: the robot, its reference as a ghost,
    a camera following the robot's root from the front-left."""
    spec = g1_spec(floor=True, actuators=False)
    spec.visual.headlight.ambient = [0.45, 0.45, 0.45]
    spec.visual.headlight.diffuse = [0.6, 0.6, 0.6]
    spec.add_texture(name="grid", type=mujoco.mjtTexture.mjTEXTURE_2D, builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER,
                     rgb1=[0.25, 0.3, 0.35], rgb2=[0.35, 0.4, 0.45], width=256, height=256)  # fmt: skip
    spec.add_material(name="grid", texrepeat=[8, 8], textures=["", "grid"])
    spec.geom("floor").material = "grid"
    spec.geom("floor").size = [10.0, 10.0, 0.05]
    model = spec.compile()
    robot, ghost = mujoco.MjData(model), mujoco.MjData(model)
    camera = mujoco.MjvCamera()
    camera.distance, camera.azimuth, camera.elevation = 3.0, 135.0, -15.0
    option = mujoco.MjvOption()
    frames = []
    with mujoco.Renderer(model, height, width) as renderer:
        for t in range(0, len(robot_qpos), every):
            robot.qpos[:], ghost.qpos[:] = robot_qpos[t], ref_qpos[t]
            mujoco.mj_kinematics(model, robot)
            mujoco.mj_kinematics(model, ghost)
            camera.lookat[:] = [robot.qpos[0], robot.qpos[1], 0.7]
            renderer.update_scene(robot, camera)
            scene = renderer.scene
            # Shadows and reflections triple the software renderer's time per frame.
            scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = 0
            first = scene.ngeom
            mujoco.mjv_addGeoms(model, ghost, option, mujoco.MjvPerturb(), mujoco.mjtCatBit.mjCAT_DYNAMIC, scene)
            for g in range(first, scene.ngeom):
                scene.geoms[g].rgba[:] = GHOST_RGBA
            frames.append(renderer.render().copy())
    return frames


def write_gif(path: Path, frames: list[np.ndarray], fps: float) -> None:
    from PIL import Image

    images = [Image.fromarray(f).quantize(colors=128, dither=Image.Dither.NONE) for f in frames]
    duration_ms = round(1000.0 / fps)
    write_atomic(
        path, lambda p: images[0].save(p, format="GIF", save_all=True, append_images=images[1:], duration=duration_ms, loop=0)
    )
