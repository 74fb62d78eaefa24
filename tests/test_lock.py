"""requirements.lock pins what setup installs; the check names every package that differs."""

from __future__ import annotations

import sys

from tests.conftest import REPO

sys.path.insert(0, str(REPO / "tools"))
import check_lock


def test_the_lock_pins_the_direct_dependencies_at_pyprojects_versions():
    import tomllib

    locked = check_lock.pins((REPO / "requirements.lock").read_text().splitlines())
    direct = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]["dependencies"]
    for requirement in direct:
        name, version = requirement.split("==")
        assert locked[name.lower().replace("_", "-")].split("+")[0] == version, requirement


def test_a_different_missing_or_extra_package_is_reported():
    locked = check_lock.pins(["# comment", "numpy==2.4.6", "torch==2.13.0+cpu", "Foo_Bar==1.0"])
    assert locked == {"numpy": "2.4.6", "torch": "2.13.0+cpu", "foo-bar": "1.0"}
    installed = {"numpy": "2.4.5", "foo-bar": "1.0", "extra": "0.1"}
    assert check_lock.differences(locked, installed) == [
        "numpy: locked 2.4.6, installed 2.4.5",
        "torch: locked 2.13.0+cpu, installed nothing",
        "extra: installed 0.1, not in the lock",
    ]
    assert check_lock.differences(locked, dict(locked)) == []


def test_an_extra_not_asked_for_may_be_absent_but_must_match_where_installed():
    locked, optional = {"numpy": "2.4.6"}, {"ray": "2.61.0", "msgpack": "1.2.4"}
    assert check_lock.differences(locked, {"numpy": "2.4.6"}, optional) == []
    assert check_lock.differences(locked, {"numpy": "2.4.6", "ray": "2.61.0"}, optional) == []
    assert check_lock.differences(locked, {"numpy": "2.4.6", "ray": "2.60.0"}, optional) == [
        "ray: locked 2.61.0 (an extra), installed 2.60.0"
    ]


def test_the_ray_extra_pins_what_pyproject_asks_for():
    import tomllib

    extra = check_lock.pins((REPO / "requirements-ray.lock").read_text().splitlines())
    wanted = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]["optional-dependencies"]["ray"]
    for requirement in wanted:
        name, version = requirement.split("==")
        assert extra[name.lower()] == version
    assert not set(extra) & set(check_lock.pins((REPO / "requirements.lock").read_text().splitlines()))


def test_reproduction_check_lists_changed_missing_and_extra_outputs_but_not_timing():
    import check_reproduction

    def lock(**outs: str) -> dict:
        return {"stages": {"s": {"outs": [{"path": p.replace("__", "/"), "md5": m} for p, m in outs.items()]}}}

    committed = lock(a__x="1", a__timing_json="2", b="3", gone="4")
    current = lock(a__x="1", a__timing_json="9", b="5", new="6")
    for d in (committed, current):
        for o in d["stages"]["s"]["outs"]:
            o["path"] = o["path"].replace("timing_json", "timing.json")
    diff, skipped = check_reproduction.compare(committed, current)
    assert skipped == ["a/timing.json"]
    assert diff == ["b: md5 5 here, 3 committed", "gone: committed but not produced", "new: produced but not committed"]
