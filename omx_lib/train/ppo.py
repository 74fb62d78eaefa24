"""PPO tracking experts with rsl-rl-lib's OnPolicyRunner (paper's PPO table, BeyondMimic's setup)."""

from __future__ import annotations

import copy
from dataclasses import asdict, dataclass
from pathlib import Path

import torch
from rsl_rl.env import VecEnv
from rsl_rl.runners import OnPolicyRunner
from tensordict import TensorDict

from omx_lib.sim.env import TrackingEnv


@dataclass(frozen=True)
class PpoConfig:
    """The paper's "Motion tracking hyperparameters" table; learning rate, std and grad norm are BeyondMimic's."""

    hidden_dims: tuple[int, ...] = (512, 256, 128)
    activation: str = "elu"
    num_steps_per_env: int = 24
    clip_param: float = 0.2
    entropy_coef: float = 0.005
    value_loss_coef: float = 1.0
    gamma: float = 0.99
    lam: float = 0.95
    desired_kl: float = 0.01
    num_learning_epochs: int = 5
    num_mini_batches: int = 4
    learning_rate: float = 1e-3
    max_grad_norm: float = 1.0
    init_noise_std: float = 1.0

    def rsl_rl_cfg(self) -> dict:
        model = {"class_name": "MLPModel", "hidden_dims": list(self.hidden_dims), "activation": self.activation}
        actor = model | {
            "obs_normalization": True,
            "distribution_cfg": {"class_name": "GaussianDistribution", "init_std": self.init_noise_std},
        }
        return {
            "num_steps_per_env": self.num_steps_per_env,
            "save_interval": 10**9,
            "obs_groups": {"actor": ["actor"], "critic": ["critic"]},
            "multi_gpu": None,
            "algorithm": {
                "class_name": "PPO",
                "clip_param": self.clip_param,
                "entropy_coef": self.entropy_coef,
                "value_loss_coef": self.value_loss_coef,
                "gamma": self.gamma,
                "lam": self.lam,
                "desired_kl": self.desired_kl,
                "num_learning_epochs": self.num_learning_epochs,
                "num_mini_batches": self.num_mini_batches,
                "learning_rate": self.learning_rate,
                "max_grad_norm": self.max_grad_norm,
                "schedule": "adaptive",
                "use_clipped_value_loss": True,
            },
            "actor": actor,
            "critic": copy.deepcopy(model) | {"obs_normalization": True},
        }


class EpisodeStats:
    """Sums over the episodes that ended since the last `clear()`, kept on the env's device so that
    gathering them never waits for the GPU; `summary()` reads them once."""

    def __init__(self, device: torch.device) -> None:
        self._sums = torch.zeros(4, device=device)  # episodes, return, length (s), successes

    def add(self, done: torch.Tensor, returns: torch.Tensor, lengths_s: torch.Tensor, success: torch.Tensor) -> None:
        d = done.float()
        self._sums += torch.stack([d.sum(), (returns * d).sum(), (lengths_s * d).sum(), (success.float() * d).sum()])

    def clear(self) -> None:
        self._sums.zero_()

    def summary(self) -> dict[str, float]:
        episodes, ret, length_s, success = self._sums.tolist()
        if episodes == 0:
            return {"episodes": 0, "return": float("nan"), "length_s": float("nan"), "success": float("nan")}
        n = episodes
        return {"episodes": int(n), "return": ret / n, "length_s": length_s / n, "success": success / n}


class RslRlEnv(VecEnv):
    """rsl-rl's VecEnv over the tracking env: observation groups as a TensorDict, auto-reset."""

    def __init__(self, env: TrackingEnv) -> None:
        self.env = env
        self.num_envs = env.num_envs
        self.num_actions = 29
        self.max_episode_length = env.cfg.max_episode_steps
        self.device = env.device
        self.cfg = asdict(env.cfg)
        self._obs = env.reset()
        self._return = torch.zeros(env.num_envs, device=env.device)
        self.stats = EpisodeStats(env.device)

    @property
    def episode_length_buf(self) -> torch.Tensor:  # type: ignore[override]
        return self.env.episode_length_buf

    @episode_length_buf.setter
    def episode_length_buf(self, value: torch.Tensor) -> None:
        self.env.episode_length_buf[:] = value

    def _tensordict(self) -> TensorDict:
        return TensorDict(self._obs, batch_size=[self.num_envs])

    def get_observations(self) -> TensorDict:
        return self._tensordict()

    def step(self, actions: torch.Tensor) -> tuple[TensorDict, torch.Tensor, torch.Tensor, dict]:
        length_s = self.env.episode_length_buf.float() * self.env.cfg.control_dt_s + self.env.cfg.control_dt_s
        self._obs, reward, terminated, time_out, info = self.env.step(actions)
        done = terminated | time_out
        self._return += reward
        self.stats.add(done, self._return, length_s, time_out)
        self._return = torch.where(done, 0.0, self._return)
        extras = {"time_outs": time_out, "log": info["log"]}
        return self._tensordict(), reward, done, extras


def make_runner(env: TrackingEnv, cfg: PpoConfig) -> tuple[OnPolicyRunner, RslRlEnv]:
    vec = RslRlEnv(env)
    runner = OnPolicyRunner(vec, cfg.rsl_rl_cfg(), log_dir=None, device=str(env.device))
    return runner, vec


def save_checkpoint(runner: OnPolicyRunner, path: Path, extra: dict) -> None:
    from omx_lib.io import write_torch

    write_torch(path, runner.alg.save() | {"iter": runner.current_learning_iteration, "extra": extra})


def load_checkpoint(runner: OnPolicyRunner, path: Path) -> dict:
    from omx_lib.io import read_torch

    state = read_torch(path, runner.device)
    runner.alg.load(state, load_cfg=None, strict=True)
    runner.current_learning_iteration = state["iter"]
    return state["extra"]
