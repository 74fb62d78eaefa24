"""Measured-log MCAP files: Foxglove schemas, round trip, truncation, bad input; the bench-log generator."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest
from foxglove_schemas_protobuf.JointStates_pb2 import JointStates
from mcap.reader import make_reader
from mcap.writer import CompressionType, IndexType, Writer
from mcap_protobuf.schema import build_file_descriptor_set

from omx_lib.errors import InputError
from omx_lib.robot import g1
from omx_lib.sysid.benchlog import BenchConfig, generate_bench_log
from omx_lib.sysid.mcap_decode import McapBatches, decode_joint_states
from omx_lib.sysid.mcap_log import _joint_states, _stamp, read_log, write_log
from omx_lib.sysid.plant import Effects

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


def _rewritten(log, tmp_path, name="bad.mcap", **changes):
    path = tmp_path / name
    write_log(path, replace(log, **changes))
    return path


def test_log_without_joint_commands_is_refused(nominal_log, tmp_path):
    path = tmp_path / "states_only.mcap"
    with open(path, "wb") as f:
        w = Writer(f)
        w.start()
        fds = build_file_descriptor_set(JointStates).SerializeToString()
        schema = w.register_schema(name="foxglove.JointStates", encoding="protobuf", data=fds)
        states = w.register_channel("/joint_states", "protobuf", schema)
        meta = {"robot": "g1", "base_mode": "fixed", "control_rate_hz": "500", "joint_names": json.dumps(g1.JOINT_NAMES)}
        w.add_metadata("omx", meta)
        for k in range(3):
            ns, ts = _stamp(k / 500)
            w.add_message(states, ns, _joint_states(ts, list(g1.JOINT_NAMES), nominal_log.position[k]), ns)
        w.finish()
    with pytest.raises(InputError, match=r"states_only\.mcap.*no /joint_commands channel"):
        read_log(path)


def _write_raw(path, names, states, commands, **writer_options):
    """A joint log written straight with mcap's Writer (layouts other than write_log's); states (T, 3, J)."""
    with open(path, "wb") as f:
        w = Writer(f, **writer_options)
        w.start()
        fds = build_file_descriptor_set(JointStates).SerializeToString()
        schema = w.register_schema(name="foxglove.JointStates", encoding="protobuf", data=fds)
        gains = {"kp": json.dumps(g1.KP.tolist()), "kd": json.dumps(g1.KD.tolist())}
        state_ch = w.register_channel("/joint_states", "protobuf", schema)
        command_ch = w.register_channel("/joint_commands", "protobuf", schema, metadata=gains)
        meta = {"robot": "g1", "base_mode": "fixed", "control_rate_hz": "500", "joint_names": json.dumps(names)}
        w.add_metadata("omx", meta)
        for k in range(states.shape[0]):
            ns, ts = _stamp(k / 500)
            w.add_message(command_ch, ns, _joint_states(ts, names, commands[k]), ns)
            w.add_message(state_ch, ns, _joint_states(ts, names, *states[k]), ns)
        w.finish()


def _protobuf_rows(path, topic):
    """(T, 3 J) float64 [position, velocity, effort] of every message on `topic`, by the protobuf library."""
    rows = []
    with open(path, "rb") as f:
        for _, _, message in make_reader(f).iter_messages(topics=[topic]):
            msg = JointStates()
            msg.ParseFromString(message.data)
            rows.append([getattr(js, a) for a in ("position", "velocity", "effort") for js in msg.joints])
    return np.array(rows)


@pytest.mark.parametrize(
    "writer_options",
    [
        {"compression": CompressionType.ZSTD, "chunk_size": 1 << 14},  # many small chunks, indexed
        {"compression": CompressionType.LZ4, "index_types": IndexType.NONE},  # chunks walked record by record
        {"use_chunking": False},  # loose messages
    ],
    ids=["zstd-indexed", "lz4-unindexed", "unchunked"],
)
def test_batch_decoding_matches_the_protobuf_library_bit_for_bit(tmp_path, writer_options):
    """The fast path (template layout) and the fallback (messages where proto3 left out an exact 0.0)
    both give the protobuf library's float64 values, in every file layout."""
    rng = np.random.default_rng(3)
    names = list(g1.JOINT_NAMES)
    states = rng.standard_normal((300, 3, 29)) * np.logspace(-30, 30, 29)
    states[rng.random(states.shape) < 0.002] = 0.0  # omitted by proto3: those messages take the fallback
    states[7, 1, 4] = -0.0
    commands = rng.standard_normal((300, 29))
    commands[::50, 0] = 0.0
    path = tmp_path / "layout.mcap"
    _write_raw(path, names, states, commands, **writer_options)
    for topic in ("/joint_states", "/joint_commands"):
        expect = _protobuf_rows(path, topic)
        got = []
        with open(path, "rb") as f:
            walk = McapBatches(f, batch_bytes=1 << 16)
            for batch in walk:
                (channel_id,) = [c.id for c in walk.channels.values() if c.topic == topic]
                offsets, lengths, _ = batch.channel(channel_id)
                got.append(decode_joint_states(batch.data, offsets, lengths, names, pytest.fail))
        got = np.concatenate(got)
        assert got.shape == expect.shape
        assert np.array_equal(got.view(np.uint64), expect.view(np.uint64)), topic
    back = read_log(path)
    assert np.array_equal(back.velocity, states[:, 1].astype(np.float32))


def test_a_message_with_other_joint_names_is_refused_wherever_it_is(tmp_path):
    names = list(g1.JOINT_NAMES)
    rng = np.random.default_rng(0)
    states, commands = rng.standard_normal((400, 3, 29)), rng.standard_normal((400, 29))
    path = tmp_path / "renamed.mcap"
    with open(path, "wb") as f:
        w = Writer(f, chunk_size=1 << 14)
        w.start()
        fds = build_file_descriptor_set(JointStates).SerializeToString()
        schema = w.register_schema(name="foxglove.JointStates", encoding="protobuf", data=fds)
        state_ch = w.register_channel("/joint_states", "protobuf", schema)
        command_ch = w.register_channel("/joint_commands", "protobuf", schema)
        w.add_metadata("omx", {"robot": "g1", "base_mode": "fixed", "control_rate_hz": "500", "joint_names": json.dumps(names)})
        # Two names of the same length swapped: the message keeps its size, only its bytes differ.
        i, j = next((i, j) for i in range(29) for j in range(i + 1, 29) if len(names[i]) == len(names[j]))
        swapped = list(names)
        swapped[i], swapped[j] = names[j], names[i]
        for k in range(400):
            ns, ts = _stamp(k / 500)
            w.add_message(command_ch, ns, _joint_states(ts, names, commands[k]), ns)
            w.add_message(state_ch, ns, _joint_states(ts, swapped if k == 333 else names, *states[k]), ns)
        w.finish()
    with pytest.raises(InputError, match=r"renamed\.mcap: /joint_states: joints .* do not match the metadata's joint_names"):
        read_log(path)


def test_non_monotonic_timestamps_are_refused(nominal_log, tmp_path):
    t_s = nominal_log.t_s.copy()
    t_s[5] = t_s[3]
    with pytest.raises(InputError, match=r"bad\.mcap.*not increasing at sample 5"):
        read_log(_rewritten(nominal_log, tmp_path, t_s=t_s))


def test_joint_names_that_are_not_the_robots_are_refused(nominal_log, tmp_path):
    names = list(nominal_log.joint_names)
    names[3] = "left_knee"
    with pytest.raises(InputError, match=r"bad\.mcap.*do not match the G1's: unknown \['left_knee'\]"):
        read_log(_rewritten(nominal_log, tmp_path, joint_names=names))


def test_joints_in_another_order_come_back_in_the_models_order(nominal_log, tmp_path):
    order = list(range(29))[::-1]
    shuffled = {k: getattr(nominal_log, k)[:, order] for k in ("position", "velocity", "effort", "command_position")}
    names = [nominal_log.joint_names[i] for i in order]
    path = _rewritten(nominal_log, tmp_path, joint_names=names, kp=nominal_log.kp[order], kd=nominal_log.kd[order], **shuffled)
    back = read_log(path)
    assert back.joint_names == list(g1.JOINT_NAMES)
    assert np.array_equal(back.position, nominal_log.position) and np.array_equal(back.kp, nominal_log.kp)


def test_isolated_nan_samples_are_dropped_and_reported(nominal_log, tmp_path, capsys):
    position = nominal_log.position.copy()
    position[[10, 200], 3] = np.nan
    back = read_log(_rewritten(nominal_log, tmp_path, position=position))
    assert back.dropped_samples == 2 and back.num_samples == nominal_log.num_samples - 2
    assert np.isfinite(back.position).all() and 10 / 500 not in back.t_s
    assert "dropped 2 isolated samples" in capsys.readouterr().out


def test_runs_of_nan_samples_are_refused(nominal_log, tmp_path):
    effort = nominal_log.effort.copy()
    effort[100:110, 0] = np.nan
    with pytest.raises(InputError, match=r"bad\.mcap.*10 samples with NaN/inf from sample 100"):
        read_log(_rewritten(nominal_log, tmp_path, effort=effort))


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


def test_a_rate_in_the_metadata_that_the_timestamps_contradict_is_refused(nominal_log, tmp_path):
    path = tmp_path / "bench_synthetic.mcap"
    write_log(path, replace(nominal_log, control_rate_hz=50.0))  # the 50 Hz target rate, samples at 500 Hz
    with pytest.raises(InputError, match=r"control_rate_hz is 50 in the 'omx' metadata, but the timestamps say 500.0 Hz"):
        read_log(path)


def test_gains_of_the_log_are_the_ones_modelled(tmp_path):
    """A robot run with 1.4x the built-in gains: the nominal actuator on the measured state explains the
    logged torque with the log's gains (to the effort noise), and not with the built-in ones."""
    from omx_lib.sim.actuator import ActuatorParams
    from omx_lib.sysid.identify import nominal_torque, signals
    from omx_lib.sysid.plant import JOINT_GROUPS

    path = tmp_path / "bench_synthetic.mcap"
    write_log(path, generate_bench_log(replace(SHORT, gain_scale=1.4), Effects()))
    log = read_log(path)
    assert log.kp == pytest.approx(1.4 * g1.KP, rel=1e-6)
    joints = list(JOINT_GROUPS[SHORT.group])

    def residual_rms_nm(log) -> float:
        s = signals(log, joints)
        return float(np.sqrt(np.mean((s.effort - nominal_torque(s, ActuatorParams.g1_nominal())[0]) ** 2)))

    # The floor: effort noise plus the gains times the position and velocity noise, on the studied joints.
    k = [g1.JOINT_NAMES.index(j) for j in joints]
    floor = np.sqrt(
        SHORT.effort_noise_nm**2
        + np.mean((log.kp[k] * SHORT.position_noise_rad) ** 2 + (log.kd[k] * SHORT.velocity_noise_rad_s) ** 2)
    )
    assert residual_rms_nm(log) < 1.5 * floor  # measured: 0.20 N m against a floor of 0.17
    built_in = replace(log, kp=g1.KP.astype(np.float32), kd=g1.KD.astype(np.float32))
    assert residual_rms_nm(built_in) > 10 * floor  # measured: 3.1 N m
    with pytest.raises(ValueError, match="no kp/kd"):
        replace(log, kp=np.zeros(0, np.float32)).gains()


def test_gains_that_change_during_the_log_are_modelled_from_their_time_on(tmp_path):
    """A robot whose gains go from the built-in ones to 1.4x half-way (a /joint_gains message): read back,
    each sample gets the gains in force at its time, and the nominal actuator explains the logged torque
    with them; with the first gains kept throughout, the second half is off by the gain difference."""
    from omx_lib.sim.actuator import ActuatorParams
    from omx_lib.sysid.identify import nominal_torque, signals
    from omx_lib.sysid.plant import JOINT_GROUPS

    path = tmp_path / "bench_synthetic.mcap"
    write_log(path, generate_bench_log(replace(SHORT, gain_change_s=0.5, gain_change_scale=1.4), Effects()))
    log = read_log(path)
    assert log.gain_change_t_s == pytest.approx([0.5]) and log.gain_change_kp[0] == pytest.approx(1.4 * g1.KP, rel=1e-6)
    kp, kd = log.gains()
    switch = int(np.searchsorted(log.t_s, 0.5))
    assert kp[:switch] == pytest.approx(np.tile(g1.KP, (switch, 1)), rel=1e-6)
    assert kd[switch:] == pytest.approx(np.tile(1.4 * g1.KD, (log.num_samples - switch, 1)), rel=1e-6)
    joints = list(JOINT_GROUPS[SHORT.group])

    def late_residual_rms_nm(log) -> float:
        s = signals(log, joints)
        r = s.effort - nominal_torque(s, ActuatorParams.g1_nominal())[0]
        return float(np.sqrt(np.mean(r[switch:] ** 2)))

    assert late_residual_rms_nm(log) < 0.3  # measured 0.18 N m (effort noise 0.1)
    first_only = replace(log, gain_change_t_s=np.zeros(0), gain_change_kp=np.zeros((0, 29)), gain_change_kd=np.zeros((0, 29)))
    assert late_residual_rms_nm(first_only) > 1.0  # measured 4.4 N m


def test_a_bad_gain_change_message_is_refused_naming_it(nominal_log, tmp_path):
    path = tmp_path / "bench_synthetic.mcap"
    bad = replace(nominal_log, gain_change_t_s=np.array([0.2, 0.4]), gain_change_kp=np.tile(g1.KP, (2, 1)),
                  gain_change_kd=np.tile(g1.KD, (2, 1)))  # fmt: skip
    bad.gain_change_kd[1, 3] = np.nan
    write_log(path, bad)
    with pytest.raises(InputError, match=r"/joint_gains message 1: kd must be 29 finite values >= 0"):
        read_log(path)


def test_gains_that_are_not_one_per_joint_are_refused(nominal_log, tmp_path):
    path = tmp_path / "bench_synthetic.mcap"
    write_log(path, replace(nominal_log, kp=nominal_log.kp[:28]))
    with pytest.raises(InputError, match=r"kp must be 29 finite values >= 0, one per joint \(got 28\)"):
        read_log(path)
