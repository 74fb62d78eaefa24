"""On-ground (floating-base) logs: generated from a policy tracking a motion, windowed replays from
the measured state, identification on the actuator residual, the identified model replayed."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from omx_lib.motion.bvh import human_from_clip
from omx_lib.motion.retarget import RetargetConfig, retarget_human
from omx_lib.motion.synthetic import generate
from omx_lib.robot import g1
from omx_lib.sim.actuator import ActuatorParams
from omx_lib.sim.config import EnvConfig
from omx_lib.sysid.benchlog import TrackingLogConfig, generate_tracking_log
from omx_lib.sysid.identify import Fit, effects_from_fits, identify
from omx_lib.sysid.plant import JOINT_GROUPS, Effects
from omx_lib.sysid.replay import replay_windows

P = ActuatorParams.g1_nominal()
KNEE = "left_knee_joint"
GAIN = Effects(torque_gain={KNEE: 0.3}, delay_samples=2, armature_kg_m2={KNEE: 0.01})


@pytest.fixture(scope="module")
def walk():
    motion, _ = retarget_human(human_from_clip(generate("walk"), "walk"), RetargetConfig(progress=False))
    return motion


def _reference_policy(obs: dict[str, torch.Tensor]) -> torch.Tensor:
    """With the action prior, action 0 holds the reference pose: a plausible stand-in for an expert."""
    return torch.zeros(obs["actor"].shape[0], 29)


@pytest.fixture(scope="module")
def tracking_log(walk):
    cfg = TrackingLogConfig(duration_s=3.0)
    return generate_tracking_log(_reference_policy, walk, EnvConfig(action_prior=True), cfg, GAIN)


def test_tracking_log_is_one_continuous_floating_base_episode(tracking_log):
    log = tracking_log
    assert log.base_mode == "floating" and log.metadata["synthetic"] == "true"
    assert log.num_samples == 150  # 3 s at 50 Hz, falls included (terminations off)
    assert np.allclose(np.diff(log.t_s), 0.02)
    step_m = np.linalg.norm(np.diff(log.base_pose[:, :3], axis=0), axis=1)
    assert step_m.max() < 0.2  # falls reach ~3 m/s; no teleport back to the reference after one
    assert log.imu_angular_velocity.shape == (150, 3)
    # What was not injected on the ground is not declared as injected.
    assert '"delay_samples": 0' in log.metadata["injected_effects"] and "0.01" not in log.metadata["injected_effects"]


def test_windowed_replay_reproduces_the_log_only_with_the_true_plant(tracking_log):
    k = g1.JOINT_NAMES.index(KNEE)
    nominal = replay_windows(tracking_log, P, window_s=0.2).rmse()
    true = replay_windows(tracking_log, P, Effects(torque_gain={KNEE: 0.3}), window_s=0.2).rmse()
    assert true["position_rad"][k] < 0.5 * nominal["position_rad"][k]
    others = [i for i in range(29) if i != k]
    # The other joints: a few mrad, from sensor noise, the base estimate and contact timing, whatever
    # the plant (measured, median: 5.1 mrad with the true plant and 5.2 with the nominal on this walk
    # reference; 4.4 and 4.1 on session 9's, whose soles stood ~1 cm higher).
    assert np.median(true["position_rad"][others]) < 6e-3
    assert np.median(true["position_rad"][others]) < 1.1 * np.median(nominal["position_rad"][others])


def test_floating_log_identification_finds_the_gain_on_the_actuator_residual(tracking_log):
    res = identify(tracking_log, list(JOINT_GROUPS["left_leg"]), P)
    assert [(f.effect, f.joint) for f in res.accepted] == [("torque_gain", KNEE)]
    assert res.accepted[0].params["g"] == pytest.approx(0.3, rel=0.10)
    assert set(res.unexplained) == {"actuator"}  # no dynamics residual without measured contacts


def test_accepted_fits_become_plant_effects():
    def fit(effect: str, joint: str | None, **params: float) -> Fit:
        return Fit(effect, joint, params, {}, 1.0, 0.1, (0.5, 0.9), 0.0, -1.0, True)

    effects = effects_from_fits(
        [
            fit("torque_gain", KNEE, g=0.2),
            fit("friction", KNEE, Fc_nm=1.0, Fv_nm_s_rad=0.3),
            fit("delay", None, d_samples=3.0),
            fit("armature", "left_ankle_pitch_joint", dI_kg_m2=0.004),
        ]
    )
    assert effects.torque_gain == {KNEE: 0.2} and effects.coulomb_nm == {KNEE: 1.0}
    assert effects.viscous_nm_s_rad == {KNEE: 0.3} and effects.delay_samples == 3
    assert effects.armature_kg_m2 == {"left_ankle_pitch_joint": 0.004}
