"""Rough terrain of the paper's aggressive randomization: surface noise and random vertical steps.

The paper's "Terrain Surface / Step (m)" row ([0, 0.01] / 0.01): every cell's height is drawn
uniformly in [0, surface_noise_m] and rectangular patches are raised by step_height_m, so walking
over the field means stepping onto and off 1 cm edges. The field is one MuJoCo height field shared
by all worlds (MuJoCo Warp batches no height-field data); worlds differ by where the motion
crosses it, since each world starts its episode at another frame and place.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch


@dataclass(frozen=True)
class TerrainConfig:
    surface_noise_m: float = 0.0
    step_height_m: float = 0.0
    size_m: float = 16.0  # square side, centred on the origin where the motions start
    cell_m: float = 0.1  # one height sample per cell (the common rough-terrain scale, as mjlab and Isaac Lab)
    num_steps: int = 60  # raised rectangular patches
    step_side_m: tuple[float, float] = (0.3, 1.5)  # range of each patch's side lengths

    @property
    def flat(self) -> bool:
        return self.surface_noise_m <= 0.0 and self.step_height_m <= 0.0


def terrain_heights_m(cfg: TerrainConfig, seed: int) -> np.ndarray:
    """(rows, cols) ground height in metres (>= 0) on a regular grid of `cfg.cell_m` cells; row i is
    y = -size/2 + i cell, column j is x = -size/2 + j cell (MuJoCo's height-field order)."""
    rng = np.random.default_rng(seed)
    n = round(cfg.size_m / cfg.cell_m) + 1
    noise = rng.uniform(0.0, cfg.surface_noise_m, size=(n, n)) if cfg.surface_noise_m > 0 else np.zeros((n, n))
    raised = np.zeros((n, n), dtype=bool)  # overlapping patches make one step, not a taller one
    if cfg.step_height_m > 0:
        lo, hi = (round(s / cfg.cell_m) for s in cfg.step_side_m)
        for _ in range(cfg.num_steps):
            rows, cols = rng.integers(lo, hi + 1, size=2)
            i, j = rng.integers(0, n - rows), rng.integers(0, n - cols)
            raised[i : i + rows, j : j + cols] = True
    return noise + cfg.step_height_m * raised


class TerrainHeights:
    """The terrain's height under positions, for placing a robot on it: the highest point within one
    cell of each position (a capsule resting across a cell edge meets the higher cell)."""

    def __init__(self, cfg: TerrainConfig, heights_m: np.ndarray, device: torch.device | str) -> None:
        self.cell_m = cfg.cell_m
        self.half_m = (heights_m.shape[0] - 1) * cfg.cell_m / 2.0
        grid = torch.tensor(heights_m, dtype=torch.float32, device=device)[None, None]
        self.highest_near_m = torch.nn.functional.max_pool2d(grid, 3, stride=1, padding=1)[0, 0]

    def under(self, xy_m: torch.Tensor) -> torch.Tensor:
        """(...) highest terrain height (m) within one cell of each (..., 2) position; 0 off the field."""
        n = self.highest_near_m.shape[0]
        col = torch.round((xy_m[..., 0] + self.half_m) / self.cell_m).long()
        row = torch.round((xy_m[..., 1] + self.half_m) / self.cell_m).long()
        inside = (row >= 0) & (row < n) & (col >= 0) & (col < n)
        height = self.highest_near_m[row.clamp(0, n - 1), col.clamp(0, n - 1)]
        return torch.where(inside, height, torch.zeros_like(height))
