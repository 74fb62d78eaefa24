"""Results kept across a stopped stage: taken back under the same key only, removed when done."""

from __future__ import annotations

import json

from omx_lib.eval.resumable import ResumableResults


def test_finished_results_are_taken_back_under_the_same_inputs_only(tmp_path):
    path = tmp_path / "evaluations.partial.json"
    calls = []

    def run(value: float):
        return lambda: calls.append(value) or {"success_rate": value, "mpjpe_mm": float("nan")}

    stopped = ResumableResults(path, {"residual": "abc", "rollouts": 10})
    assert stopped.get("aggressive/base/walk", run(0.1))["success_rate"] == 0.1
    assert json.loads(path.read_text())["results"]["aggressive/base/walk"]["success_rate"] == 0.1  # written at once

    again = ResumableResults(path, {"residual": "abc", "rollouts": 10})
    assert again.get("aggressive/base/walk", run(0.9))["success_rate"] == 0.1  # not evaluated again
    assert again.get("aggressive/posttrained/walk", run(0.2))["success_rate"] == 0.2
    assert calls == [0.1, 0.2]

    other = ResumableResults(path, {"residual": "abd", "rollouts": 10})  # another trained residual
    assert other.get("aggressive/base/walk", run(0.3))["success_rate"] == 0.3 and calls == [0.1, 0.2, 0.3]
    other.close()
    assert not path.exists()


def test_an_unreadable_record_is_evaluated_again(tmp_path):
    path = tmp_path / "evaluations.partial.json"
    for text in ("{not json", "[1, 2]", '{"key": 1, "results": 3}'):
        path.write_text(text)
        assert ResumableResults(path, {"residual": "abc"}).get("a", lambda: {"success_rate": 0.5}) == {"success_rate": 0.5}
