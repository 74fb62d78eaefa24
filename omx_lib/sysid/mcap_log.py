"""Measured robot logs as MCAP (zstd chunks) that open in Foxglove.

| topic | schema | content |
|---|---|---|
| `/joint_states` | `foxglove.JointStates` (protobuf) | measured position (rad), velocity (rad/s), effort (N m) per joint |
| `/joint_commands` | `foxglove.JointStates` (protobuf) | position = PD target (rad); kp, kd in the channel metadata |
| `/joint_gains` | JSON schema (`kp`, `kd`: one per joint, `joint_names` order) | new PD gains from the message's log time on |
| `/imu` | JSON schema, ROS `sensor_msgs/Imu` field names | orientation (x, y, z, w), angular_velocity, linear_acceleration |
| `/base_pose` | JSON schema (`position`, `orientation`) | the base pose, when known (floating base) |

An MCAP metadata record `omx` holds `robot`, `base_mode` (`fixed` = hoisted, or `floating`),
`control_rate_hz`, `joint_names` (JSON list) and `synthetic` (`true` for generated logs, with the
injected effects as JSON). Reading streams the file record by record: memory grows with the
samples kept (float32), not the file; a truncated file yields the samples before the cut and says so.
"""

from __future__ import annotations

import json
import struct
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
import zstandard
from foxglove_schemas_protobuf.JointStates_pb2 import JointStates
from google.protobuf.timestamp_pb2 import Timestamp
from mcap.writer import CompressionType, Writer
from mcap_protobuf.schema import build_file_descriptor_set

from omx_lib.errors import InputError
from omx_lib.io import atomic_path
from omx_lib.robot import g1
from omx_lib.sysid.mcap_decode import McapBatches, Truncated, decode_joint_states, decode_json

MAX_NAN_SHARE = 0.01  # more samples with NaN than this (or two in a row) is a broken log, not a glitch
# The sample rate is the timestamps' (median interval); the metadata's control_rate_hz must agree this well.
RATE_TOLERANCE = 0.02

IMU_SCHEMA = {
    "type": "object",
    "title": "sensor_msgs/Imu",
    "properties": {
        "orientation": {"type": "object", "properties": {k: {"type": "number"} for k in "xyzw"}},
        "angular_velocity": {"type": "object", "properties": {k: {"type": "number"} for k in "xyz"}},
        "linear_acceleration": {"type": "object", "properties": {k: {"type": "number"} for k in "xyz"}},
    },
}
GAINS_SCHEMA = {
    "type": "object",
    "title": "omx/JointGains",
    "properties": {"kp": {"type": "array", "items": {"type": "number"}}, "kd": {"type": "array", "items": {"type": "number"}}},
}
POSE_SCHEMA = {
    "type": "object",
    "title": "omx/BasePose",
    "properties": {
        "position": {"type": "object", "properties": {k: {"type": "number"} for k in "xyz"}},
        "orientation": {"type": "object", "properties": {k: {"type": "number"} for k in "xyzw"}},
    },
}


@dataclass
class JointLog:
    """A measured joint log on one clock: command k applies from t_s[k]; state k is measured at t_s[k]."""

    joint_names: list[str]
    t_s: np.ndarray  # (T,) seconds from the start
    position: np.ndarray  # (T, J) rad, measured
    velocity: np.ndarray  # (T, J) rad/s, measured
    effort: np.ndarray  # (T, J) N m, measured (motor current x torque constant on a real robot)
    command_position: np.ndarray  # (T, J) rad, PD target sent
    kp: np.ndarray  # (J,) N m / rad, from the log's start
    kd: np.ndarray  # (J,) N m s / rad
    control_rate_hz: float
    base_mode: str = "fixed"
    robot: str = "unitree_g1_29dof"
    imu_angular_velocity: np.ndarray | None = None  # (T, 3) rad/s, base frame
    base_pose: np.ndarray | None = None  # (T, 7) position xyz, quaternion w x y z
    metadata: dict[str, str] = field(default_factory=dict)  # e.g. synthetic, injected effects
    truncated: bool = False  # the file ended mid-record: these are the samples before the cut
    dropped_samples: int = 0  # isolated samples with NaN/inf that reading removed (t_s keeps the gap)
    # Gains changed during the log (/joint_gains): row c's kp, kd (C, J) replace the earlier ones from gain_change_t_s[c] on.
    gain_change_t_s: np.ndarray = field(default_factory=lambda: np.zeros(0))
    gain_change_kp: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    gain_change_kd: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))

    @property
    def num_samples(self) -> int:
        return self.t_s.shape[0]

    def excerpt(self, max_samples: int, window_samples: int) -> tuple[JointLog, np.ndarray]:
        """(this log, [0]) if it holds at most `max_samples`; else windows of `window_samples` spread
        evenly from its start to its end, back to back, at most `max_samples` in all, and the row at
        which each window starts (a segment: its first sample does not follow the previous one)."""
        n = self.num_samples
        if n <= max_samples:
            return self, np.array([0])
        count = max(1, max_samples // window_samples)
        starts = np.linspace(0, n - window_samples, count).astype(int)
        rows = (starts[:, None] + np.arange(window_samples)).ravel()
        per_sample = ("t_s", "position", "velocity", "effort", "command_position", "imu_angular_velocity", "base_pose")
        cut = {k: getattr(self, k)[rows] for k in per_sample if getattr(self, k) is not None}
        return replace(self, **cut), np.arange(count) * window_samples

    def gains(self) -> tuple[np.ndarray, np.ndarray]:
        """The PD gains the robot ran at each sample, (T, J) kp and kd as float64 (for a fit's excerpt:
        an hour-long log's would be ~0.4 GB each); a log without them has none to give."""
        if self.kp.size != len(self.joint_names) or self.kd.size != len(self.joint_names):
            raise ValueError("the log holds no kp/kd per joint (the /joint_commands channel metadata)")
        setting = np.searchsorted(self.gain_change_t_s, self.t_s, side="right")  # 0: the start's gains
        kp = np.vstack([self.kp[None], self.gain_change_kp.reshape(-1, self.kp.size)]).astype(np.float64)
        kd = np.vstack([self.kd[None], self.gain_change_kd.reshape(-1, self.kd.size)]).astype(np.float64)
        return kp[setting], kd[setting]


def _stamp(t_s: float) -> tuple[int, Timestamp]:
    ns = round(t_s * 1e9)
    ts = Timestamp()
    ts.seconds, ts.nanos = divmod(ns, 10**9)
    return ns, ts


def _joint_states(ts: Timestamp, names: list[str], position, velocity=None, effort=None) -> bytes:
    msg = JointStates()
    msg.timestamp.CopyFrom(ts)
    for j, name in enumerate(names):
        js = msg.joints.add()
        js.name = name
        js.position = float(position[j])
        if velocity is not None:
            js.velocity = float(velocity[j])
        if effort is not None:
            js.effort = float(effort[j])
    return msg.SerializeToString()


def write_log(path: Path, log: JointLog) -> None:
    """Write `log` as an MCAP file (zstd chunks), atomically."""
    names = log.joint_names
    with atomic_path(path) as tmp, open(tmp, "wb") as f:
        # 256 kB chunks (~100 samples of 29 joints with IMU): a cut file loses at most one of them, and the
        # reader (mcap_decode) pays its per-chunk cost once per ~100 samples.
        w = Writer(f, compression=CompressionType.ZSTD, chunk_size=1 << 18)
        w.start(profile="", library="omx")
        fds = build_file_descriptor_set(JointStates).SerializeToString()
        joint_schema = w.register_schema(name="foxglove.JointStates", encoding="protobuf", data=fds)
        imu_schema = w.register_schema(name="sensor_msgs/Imu", encoding="jsonschema", data=json.dumps(IMU_SCHEMA).encode())
        pose_schema = w.register_schema(name="omx/BasePose", encoding="jsonschema", data=json.dumps(POSE_SCHEMA).encode())
        states = w.register_channel("/joint_states", "protobuf", joint_schema)
        gains = {"kp": json.dumps(np.asarray(log.kp).tolist()), "kd": json.dumps(np.asarray(log.kd).tolist())}
        commands = w.register_channel(
            "/joint_commands", "protobuf", joint_schema, metadata=gains | {"feedforward": "none", "position": "pd_target"}
        )
        imu = w.register_channel("/imu", "json", imu_schema) if log.imu_angular_velocity is not None else None
        if log.gain_change_t_s.size:
            schema = w.register_schema(name="omx/JointGains", encoding="jsonschema", data=json.dumps(GAINS_SCHEMA).encode())
            new_gains = w.register_channel("/joint_gains", "json", schema)
            for c, t_s in enumerate(log.gain_change_t_s):
                ns, _ = _stamp(float(t_s))
                body = {k: np.asarray(getattr(log, f"gain_change_{k}")[c], float).tolist() for k in ("kp", "kd")}
                w.add_message(new_gains, ns, json.dumps(body).encode(), ns, sequence=c)
        pose = w.register_channel("/base_pose", "json", pose_schema) if log.base_pose is not None else None
        w.add_metadata(
            "omx",
            {
                "robot": log.robot,
                "base_mode": log.base_mode,
                "control_rate_hz": str(log.control_rate_hz),
                "joint_names": json.dumps(names),
            }
            | log.metadata,
        )
        for k in range(log.num_samples):
            ns, ts = _stamp(float(log.t_s[k]))
            w.add_message(commands, ns, _joint_states(ts, names, log.command_position[k]), ns, sequence=k)
            w.add_message(states, ns, _joint_states(ts, names, log.position[k], log.velocity[k], log.effort[k]), ns, sequence=k)
            if imu is not None:
                g = log.imu_angular_velocity[k]
                body = {"angular_velocity": {"x": float(g[0]), "y": float(g[1]), "z": float(g[2])}}
                w.add_message(imu, ns, json.dumps(body).encode(), ns, sequence=k)
            if pose is not None:
                p = log.base_pose[k]
                body = {
                    "position": dict(zip("xyz", map(float, p[:3]), strict=True)),
                    "orientation": dict(zip("wxyz", map(float, p[3:]), strict=True)),
                }
                w.add_message(pose, ns, json.dumps(body).encode(), ns, sequence=k)
        w.finish()


def read_log(path: Path) -> JointLog:
    """Read an MCAP log into a `JointLog`, a batch of chunks at a time (omx_lib.sysid.mcap_decode).
    Bad input raises InputError naming the file."""
    path = Path(path)
    parts: dict[str, list[np.ndarray]] = {topic: [] for topic in ("state", "command", "imu", "pose")}
    times: dict[str, list[np.ndarray]] = {"/joint_states": [], "/joint_commands": []}
    gain_changes: list[tuple[int, dict]] = []  # (log time ns, message) of /joint_gains
    truncated = False
    walk: McapBatches | None = None

    def names_from(walk: McapBatches) -> list[str]:
        if "omx" not in walk.metadata:
            raise InputError(path, "joint messages before the 'omx' metadata record (joint names)")
        return json.loads(walk.metadata["omx"]["joint_names"])

    with open(path, "rb") as f:
        walk = McapBatches(f)
        try:
            for batch in walk:
                by_topic = {c.topic: c.id for c in walk.channels.values()}
                for topic, key in (("/joint_states", "state"), ("/joint_commands", "command")):
                    offsets, lengths, log_times = batch.channel(by_topic.get(topic, -1))
                    if offsets.size:
                        names = names_from(walk)

                        def mismatch(got: list[str], topic: str = topic) -> None:
                            raise InputError(path, f"{topic}: joints {got[:3]}... do not match the metadata's joint_names")

                        rows = decode_joint_states(batch.data, offsets, lengths, names, mismatch)
                        parts[key].append((rows if key == "state" else rows[:, : len(names)]).astype(np.float32))
                        times[topic].append(log_times)
                offsets, lengths, _ = batch.channel(by_topic.get("/imu", -1))
                if offsets.size:
                    gyro = [m["angular_velocity"] for m in decode_json(batch.data, offsets, lengths)]
                    parts["imu"].append(np.array([[g["x"], g["y"], g["z"]] for g in gyro], np.float32))
                offsets, lengths, log_times = batch.channel(by_topic.get("/joint_gains", -1))
                if offsets.size:
                    gain_changes += zip(log_times.tolist(), decode_json(batch.data, offsets, lengths), strict=True)
                offsets, lengths, _ = batch.channel(by_topic.get("/base_pose", -1))
                if offsets.size:
                    rows = [
                        [b["position"][k] for k in "xyz"] + [b["orientation"][k] for k in "wxyz"]
                        for b in decode_json(batch.data, offsets, lengths)
                    ]
                    parts["pose"].append(np.array(rows, np.float32))
        except Truncated as e:
            if "omx" not in walk.metadata:
                raise InputError(path, f"not a readable MCAP log ({e})") from None
            truncated = True
            print(f"warning: {path}: file ends mid-record ({e}): keeping the samples before the cut")
        except (ValueError, KeyError, struct.error, zstandard.ZstdError) as e:
            raise InputError(path, f"not a readable MCAP log ({type(e).__name__}: {e})") from None
    meta = walk.metadata.get("omx")
    names = json.loads(meta["joint_names"]) if meta else None
    channels = {c.topic for c in walk.channels.values()}
    if meta is None or names is None:
        raise InputError(path, "no 'omx' metadata record (robot, base_mode, control_rate_hz, joint_names)")
    for topic in times:
        if topic not in channels:
            raise InputError(path, f"no {topic} channel: a joint log needs /joint_states and /joint_commands")
    if sorted(names) != sorted(g1.JOINT_NAMES):
        unknown = sorted(set(names) - set(g1.JOINT_NAMES))
        missing = sorted(set(g1.JOINT_NAMES) - set(names))
        raise InputError(path, f"joint names do not match the G1's: unknown {unknown[:3]}, missing {missing[:3]}")
    stamps = {topic: np.concatenate(t) if t else np.zeros(0, np.int64) for topic, t in times.items()}
    n = min(stamps["/joint_states"].size, stamps["/joint_commands"].size)
    if n < 2:
        raise InputError(path, f"only {n} joint samples")
    for topic, t in stamps.items():
        back = np.flatnonzero(np.diff(t[:n]) <= 0)
        if back.size:
            raise InputError(path, f"{topic}: timestamps not increasing at sample {back[0] + 1} (of {n})")
    rate_hz = float(meta["control_rate_hz"])
    measured_hz = 1e9 / float(np.median(np.diff(stamps["/joint_commands"][:n])))
    if abs(measured_hz / rate_hz - 1.0) > RATE_TOLERANCE:
        raise InputError(
            path, f"control_rate_hz is {rate_hz:g} in the 'omx' metadata, but the timestamps say {measured_hz:.1f} Hz"
        )
    t0 = stamps["/joint_commands"][0]
    state, command, imu, pose = (np.concatenate(parts[k])[:n] if parts[k] else None for k in ("state", "command", "imu", "pose"))
    parts.clear()
    j = len(names)
    keep = _finite_rows(path, state, command)
    # Columns in the robot model's joint order, whatever order the log used (copies only when needed:
    # a 10-minute log's arrays are ~35 MB each).
    order = [names.index(name) for name in g1.JOINT_NAMES]

    def by_model(x: np.ndarray) -> np.ndarray:
        x = x if keep.all() else x[keep]
        return x if order == list(range(j)) else x[:, order]

    gains = next((dict(c.metadata) for c in walk.channels.values() if c.topic == "/joint_commands"), {})
    kp, kd = (np.asarray(json.loads(gains.get(k, "[]")), np.float32) for k in ("kp", "kd"))
    for name, g in (("kp", kp), ("kd", kd)):
        if g.size not in (0, j) or not np.all(np.isfinite(g)) or np.any(g < 0):
            raise InputError(path, f"/joint_commands: {name} must be {j} finite values >= 0, one per joint (got {g.size})")
    change_t_s, change_kp, change_kd = _gain_changes(path, gain_changes, t0, j)
    extra = {k: v for k, v in meta.items() if k not in ("robot", "base_mode", "control_rate_hz", "joint_names")}
    return JointLog(
        joint_names=list(g1.JOINT_NAMES),
        t_s=((stamps["/joint_commands"][:n] - t0) / 1e9)[keep],
        position=by_model(state[:, :j]),
        velocity=by_model(state[:, j : 2 * j]),
        effort=by_model(state[:, 2 * j :]),
        command_position=by_model(command[:, :j]),
        kp=kp[order] if kp.size == j else kp,
        kd=kd[order] if kd.size == j else kd,
        control_rate_hz=rate_hz,
        base_mode=meta["base_mode"],
        robot=meta["robot"],
        imu_angular_velocity=imu[keep] if imu is not None else None,
        base_pose=pose[keep] if pose is not None else None,
        metadata=extra,
        truncated=truncated,
        dropped_samples=int((~keep).sum()),
        gain_change_t_s=change_t_s,
        gain_change_kp=change_kp[:, order],
        gain_change_kd=change_kd[:, order],
    )


def _gain_changes(path: Path, messages: list[tuple[int, dict]], t0_ns: int, j: int) -> tuple[np.ndarray, ...]:
    """/joint_gains as (C,) seconds on the log's clock and (C, J) kp, kd, in time order."""
    messages = sorted(messages, key=lambda m: m[0])
    kp, kd = np.zeros((len(messages), j), np.float32), np.zeros((len(messages), j), np.float32)
    for c, (_, body) in enumerate(messages):
        for name, out in (("kp", kp), ("kd", kd)):
            try:
                g = np.asarray(body.get(name, []) if isinstance(body, dict) else [], np.float64)
            except (TypeError, ValueError):
                g = np.zeros(0)
            if g.ndim != 1 or g.size != j or not np.all(np.isfinite(g)) or np.any(g < 0):
                what = f"{name} must be {j} finite values >= 0, one per joint (got {g.size})"
                raise InputError(path, f"/joint_gains message {c}: {what}")
            out[c] = g
    t_s = np.array([(t - t0_ns) / 1e9 for t, _ in messages])
    return t_s, kp, kd


def _finite_rows(path: Path, state: np.ndarray, command: np.ndarray) -> np.ndarray:
    """(T,) rows to keep: isolated samples with NaN/inf are dropped (and reported), more are an error."""
    bad = ~(np.isfinite(state).all(1) & np.isfinite(command).all(1))
    if not bad.any():
        return ~bad
    runs = bad[1:] & bad[:-1]
    if bad.mean() > MAX_NAN_SHARE or runs.any():
        first = int(np.flatnonzero(bad)[0])
        raise InputError(path, f"{int(bad.sum())} samples with NaN/inf from sample {first} (not isolated glitches)")
    print(f"warning: {path}: dropped {int(bad.sum())} isolated samples with NaN/inf")
    return ~bad
