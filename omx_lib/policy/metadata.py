"""What a robot-side controller needs to run an exported policy, stored in the ONNX file itself.

Each entry is one `metadata_props` key whose value is JSON: joint names in action order, default
pose q0 (rad), action scale alpha (rad per unit action), PD gains kp (N m/rad) and kd (N m s/rad),
control rate (Hz) and physics step (s), whether the PD target is q_ref + alpha a (`action_prior`)
or q0 + alpha a, the inputs with their observation terms (name, size) in order, and, for replaying
the evaluation, the anchor, tracked and end-effector bodies and the termination thresholds; then
the producing code (a digest of each project source file the stage imported) and the stage's params.
"""

from __future__ import annotations

import json
from dataclasses import asdict
from pathlib import Path

from omx_lib.io import loaded_code
from omx_lib.robot import g1
from omx_lib.sim.config import END_EFFECTORS, TRACKED_BODIES, EnvConfig
from omx_lib.sim.obs_layout import ACTOR_TERMS, COMMAND_TERMS, HISTORY_STEPS, PROPRIO_TERMS

_SIZES = dict(ACTOR_TERMS)
# The inputs of each exported graph, as (input name, terms); "history" is HISTORY_STEPS x proprio.
EXPERT_INPUTS = [("obs", [t for t, _ in ACTOR_TERMS])]
STUDENT_INPUTS = [("proprio", list(PROPRIO_TERMS)), ("command", list(COMMAND_TERMS)), ("history", list(PROPRIO_TERMS))]
# base_proprio: the proprio terms with the previous *base* action as last_action; proprio: with the previous total.
RESIDUAL_INPUTS = [("base_proprio", list(PROPRIO_TERMS)), *STUDENT_INPUTS, ("noise", [])]


def policy_metadata(kind: str, env: EnvConfig, inputs: list[tuple[str, list[str]]], params: dict) -> dict[str, str]:
    entries = {
        "policy_kind": kind,
        "joint_names": list(g1.JOINT_NAMES),
        "default_joint_pos": g1.DEFAULT_JOINT_POS.tolist(),
        "action_scale": g1.ACTION_SCALE.tolist(),
        "kp": g1.KP.tolist(),
        "kd": g1.KD.tolist(),
        "control_rate_hz": 1.0 / env.control_dt_s,
        "sim_dt_s": env.sim_dt_s,
        "action_prior": env.action_prior,
        "inputs": [{"name": n, "terms": [[t, _SIZES[t]] for t in terms]} for n, terms in inputs],
        "history_steps": HISTORY_STEPS,
        "anchor_body": env.anchor_body,
        "tracked_bodies": list(TRACKED_BODIES),
        "end_effector_bodies": list(END_EFFECTORS),
        "terminations": asdict(env.terminations),
        "code": loaded_code(),
        "params": params,
    }
    return {k: json.dumps(v) for k, v in entries.items()}


def embed(path: Path, metadata: dict[str, str]) -> None:
    """Write `metadata` into the ONNX file at `path` (in place, atomically). The exporter's per-node
    debugging records go: they name the source files by absolute path, so the same policy exported
    from two checkouts would differ byte for byte."""
    import onnx

    from omx_lib.io import write_atomic

    model = onnx.load(str(path))
    for node in model.graph.node:
        del node.metadata_props[:]
    del model.metadata_props[:]
    for key, value in metadata.items():
        model.metadata_props.add(key=key, value=value)
    write_atomic(path, lambda p: onnx.save_model(model, str(p)))
