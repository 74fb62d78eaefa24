"""Learning progress read from a training curve (curve.csv rows and their wall-clock times)."""

from __future__ import annotations


def steps_to_success(curve: list[dict], row_wall_s: list[float], share: float, sustained: int = 3) -> dict | None:
    """First logged iteration from which the training success stays at `share` or above for
    `sustained` logged rows (one row alone can be a few episodes started near the clip's end).

    Returns its iteration, env steps and wall time (s since training began), or None if never reached."""
    success = [float(row["success"]) for row in curve]
    for i, row in enumerate(curve[: len(curve) - sustained + 1]):
        if all(s >= share for s in success[i : i + sustained]):
            return {"iteration": int(row["iteration"]), "env_steps": int(row["env_steps"]), "wall_s": row_wall_s[i]}
    return None
