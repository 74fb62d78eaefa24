"""Observation layout of the tracking env and the student's view of it (paper Sec. "Problem
Formulation": o = {p, c, h}).

The actor group is the expert's observation (table in `omx_lib.sim.env`). The student sees three
parts of it: proprioception p (joint positions and velocities, base angular velocity, previous
action), command c (6D torso orientation difference, reference joint positions and velocities),
and history h, the env's "history" group: p of the previous `HISTORY_STEPS` steps, oldest first,
filled with the episode's first p before the episode began.
"""

from __future__ import annotations

import torch

from omx_lib.sim import terms

ACTOR_TERMS: tuple[tuple[str, int], ...] = terms.layout(terms.ACTOR)
ACTOR_DIM = sum(size for _, size in ACTOR_TERMS)
PROPRIO_TERMS = ("joint_pos_rel", "joint_vel", "base_ang_vel_b", "last_action")
COMMAND_TERMS = ("anchor_ori_b", "ref_joint_pos", "ref_joint_vel")
HISTORY_STEPS = 15


def term_columns(names: tuple[str, ...]) -> list[int]:
    """Actor-observation column indices of the named terms, in the given order."""
    starts, offset = {}, 0
    for name, dim in ACTOR_TERMS:
        starts[name] = range(offset, offset + dim)
        offset += dim
    return [i for name in names for i in starts[name]]


PROPRIO_COLUMNS = term_columns(PROPRIO_TERMS)
COMMAND_COLUMNS = term_columns(COMMAND_TERMS)
PROPRIO_DIM = len(PROPRIO_COLUMNS)
COMMAND_DIM = len(COMMAND_COLUMNS)


_INDEX: dict[tuple[str, torch.device], torch.Tensor] = {}


def _index(name: str, columns: list[int], device: torch.device) -> torch.Tensor:
    """Column index tensors cached per device: a fresh one would be a host-to-GPU copy every call."""
    key = (name, device)
    if key not in _INDEX:
        _INDEX[key] = torch.tensor(columns, device=device)
    return _INDEX[key]


def proprio(actor: torch.Tensor) -> torch.Tensor:
    return actor.index_select(-1, _index("proprio", PROPRIO_COLUMNS, actor.device))


def command(actor: torch.Tensor) -> torch.Tensor:
    return actor.index_select(-1, _index("command", COMMAND_COLUMNS, actor.device))


def student_inputs(obs: dict[str, torch.Tensor]) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """(proprio (N, P), command (N, C), history (N, HISTORY_STEPS, P)) from the env's observation groups."""
    return proprio(obs["actor"]), command(obs["actor"]), obs["history"]


class History:
    """The previous `steps` proprioception vectors of every world, oldest first."""

    def __init__(self, num_envs: int, steps: int, device: torch.device | str) -> None:
        self.buffer = torch.zeros(num_envs, steps, PROPRIO_DIM, device=device)

    def advance(self, current: torch.Tensor, fresh: torch.Tensor) -> torch.Tensor:
        """The history before this step (worlds whose episode starts now (`fresh`) get their
        `current` proprioception for all of it); then `current` joins the buffer."""
        past = torch.where(fresh[:, None, None], current[:, None].expand_as(self.buffer), self.buffer)
        self.buffer = torch.cat([past[:, 1:], current[:, None]], dim=1)
        return past
