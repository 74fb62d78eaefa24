"""Measured-log MCAP files: Foxglove schemas, round trip, truncation, bad input; the bench-log generator."""

from __future__ import annotations

import json

import numpy as np
import pytest
from mcap.reader import make_reader

from omx_lib.errors import InputError
from omx_lib.robot import g1
from omx_lib.sysid.benchlog import BenchConfig, Effects, generate_bench_log
from omx_lib.sysid.mcap_log import read_log, write_log

SHORT = BenchConfig(duration_s=1.0)


@pytest.fixture(scope="module")
def nominal_log():
    return generate_bench_log(SHORT, Effects())


def test_log_round_trips_with_foxglove_schemas_and_zstd_chunks(nominal_log, tmp_path):
    path = tmp_path / "bench_synthetic.mcap"
    write_log(path, nominal_log)
    back = read_log(path)
    for name in ("position", "velocity", "effort", "command_position", "kp", "kd"):
        assert np.array_equal(getattr(back, name), getattr(nominal_log, name)), name
    assert np.allclose(back.t_s, nominal_log.t_s) and back.joint_names == list(g1.JOINT_NAMES)
    assert back.base_mode == "fixed" and back.control_rate_hz == 500.0 and not back.truncated
    assert back.metadata["synthetic"] == "true"
    with open(path, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        schemas = {s.name: s.encoding for s in summary.schemas.values()}
        topics = {c.topic: c for c in summary.channels.values()}
        assert {ci.compression for ci in summary.chunk_indexes} == {"zstd"}
    assert schemas["foxglove.JointStates"] == "protobuf" and schemas["sensor_msgs/Imu"] == "jsonschema"
    assert json.loads(topics["/joint_commands"].metadata["kp"]) == pytest.approx(list(g1.KP), rel=1e-6)


def test_truncated_log_keeps_the_samples_before_the_cut(nominal_log, tmp_path, capsys):
    path = tmp_path / "bench_synthetic.mcap"
    write_log(path, nominal_log)
    data = path.read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[: int(len(data) * 0.6)])
    back = read_log(cut)
    assert back.truncated and 10 < back.num_samples < nominal_log.num_samples
    assert np.array_equal(back.position, nominal_log.position[: back.num_samples])
    assert "cut.mcap" in capsys.readouterr().out


def test_bad_logs_are_refused_with_the_file_named(tmp_path):
    junk = tmp_path / "junk.mcap"
    junk.write_bytes(b"not an mcap file at all")
    with pytest.raises(InputError, match=r"junk\.mcap"):
        read_log(junk)


def test_injected_effects_show_in_the_generated_log(nominal_log):
    knee = g1.JOINT_NAMES.index("left_knee_joint")
    biased = generate_bench_log(SHORT, Effects(encoder_bias_rad={"left_knee_joint": 0.02}))
    # Same seed, same noise: the bias is the only difference in the measured knee angle.
    assert np.allclose(biased.position[:, knee] - nominal_log.position[:, knee], 0.02, atol=1e-5)
    delayed = generate_bench_log(SHORT, Effects(delay_samples=5))
    assert np.abs(delayed.effort[:, knee] - nominal_log.effort[:, knee]).max() > 0.5
    assert json.loads(delayed.metadata["injected_effects"])["delay_samples"] == 5
    # The excitation moves the group's joints and leaves the others at the default pose.
    assert np.ptp(nominal_log.command_position[:, knee]) > 0.5
    elbow = g1.JOINT_NAMES.index("left_elbow_joint")
    assert np.ptp(nominal_log.command_position[:, elbow]) == 0.0


@pytest.mark.parametrize(
    "effects",
    [
        Effects(torque_gain={"left_knee_joint": 0.2}),
        Effects(delay_samples=4),
        Effects(coulomb_nm={"left_knee_joint": 2.0}),
        Effects(encoder_bias_rad={"left_hip_pitch_joint": 0.03}),
    ],
)
def test_replay_residuals_sit_at_the_noise_floor_only_with_the_true_model(nominal_log, effects):
    from omx_lib.sim.actuator import ActuatorParams
    from omx_lib.sysid.replay import noise_floor, replay_fixed_base

    params = ActuatorParams.g1_nominal()
    nominal = replay_fixed_base(nominal_log, params).rmse()["position_rad"]
    floor = noise_floor(nominal_log.position)
    group = [g1.JOINT_NAMES.index(j) for j in ("left_hip_pitch_joint", "left_knee_joint", "left_ankle_pitch_joint")]
    # A nominal log replayed through the nominal model: residual = measurement noise (2e-4 rad).
    assert np.all(nominal[group] < 1.5 * floor[group]) and np.all(floor[group] < 3e-4)
    log = generate_bench_log(SHORT, effects)
    wrong = replay_fixed_base(log, params).rmse()["position_rad"]
    right = replay_fixed_base(log, params, effects).rmse()["position_rad"]
    assert wrong[group].max() > 10 * floor[group].max()
    assert np.all(right[group] < 1.5 * floor[group])
