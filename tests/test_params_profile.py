"""The params profiles (profiles/*.yaml) and tools/params_profile.py, which applies one to params.yaml."""

from __future__ import annotations

import importlib.util
import subprocess
import sys

import pytest
import yaml

from omx_lib.eval.policies import EvaluateStageConfig
from omx_lib.eval.test_sets import evaluation_sets
from omx_lib.policy.loaders import flow_config
from omx_lib.train.expert import ExpertStageConfig, ScratchStageConfig
from pipeline.common import PARAMS_FILE, motion_set_labels, section, training_motions, typed_config
from pipeline.distill import distill_config
from pipeline.experiment import experiment_budget, point_setup
from pipeline.posttrain import PosttrainStageConfig
from tests.conftest import FIXTURES, REPO, fixture_file

TOOL = REPO / "tools" / "params_profile.py"
_spec = importlib.util.spec_from_file_location("params_profile", TOOL)
params_profile = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(params_profile)


def _applied(profile: str, variant: str | None = None) -> dict:
    params = yaml.safe_load((REPO / "params.yaml").read_text())
    profile_values = yaml.safe_load((REPO / "profiles" / profile).read_text())
    params_profile.apply_profile(params, params_profile.profile_overrides(profile_values, variant))
    return params


def test_gpu_chain_profile_is_read_by_every_stage_and_holds_the_unseen_set_out():
    """Every section the profile touches parses with its stage's own config (a misspelt key in the
    profile fails here, not after the experts' GPU hours), its real clips exist, and the unseen
    motions are no training motion."""
    params = _applied("gpu_chain.yaml")
    expert = typed_config(ExpertStageConfig, section(params, "expert"), "expert")
    assert (expert.backend, expert.device, expert.source) == ("warp", "cuda:0", "shipped")
    distill = distill_config(section(params, "dagger"))
    assert (distill.backend, distill.matmul_precision) == ("warp", "high")
    assert typed_config(ScratchStageConfig, section(params, "scratch"), "scratch").env_steps == 0
    assert typed_config(PosttrainStageConfig, section(params, "posttrain"), "posttrain").max_train_minutes > 0
    assert typed_config(EvaluateStageConfig, section(params, "evaluate"), "evaluate").device == "cuda:0"
    budget = experiment_budget(params)  # experiments.dagger over the dagger section: the GPU backend stays
    assert (budget.distill.backend, budget.distill.num_envs, budget.distill.dagger.rounds) == ("warp", 4096, 5)
    flow = flow_config(section(params, "flow"), PARAMS_FILE)
    trained = training_motions(params)
    sizes = {}
    for size in section(params, "capacity")["sizes"]:
        sizes[size] = flow_config(point_setup(params, "capacity", size, trained)[2], PARAMS_FILE)
    assert sizes["paper"] == flow and sizes["small"] != flow  # the sizes do not all inherit the paper preset
    for size in section(params, "scalability")["library_sizes"]:
        point_setup(params, "scalability", str(size), trained)
    sets = evaluation_sets(motion_set_labels(params), trained)
    assert len(sets["unseen"]) == 4 and not set(sets["unseen"]) & set(trained)
    assert {"jump", "kip_up"} <= set(sets["extreme"])
    real = {m: v for m, v in params["motions"].items() if v["set"] == "real"}
    assert len(real) == 5 and set(real) <= set(trained)
    for entry in real.values():
        source = REPO / entry["source"]
        assert source.resolve().parent == FIXTURES.resolve()
        fixture_file(source.name)


def test_profile_tool_rewrites_params_keeping_comments_and_refuses_an_unknown_section(tmp_path):
    params = tmp_path / "params.yaml"
    params.write_text((REPO / "params.yaml").read_text())
    ok = subprocess.run([sys.executable, str(TOOL), str(REPO / "profiles" / "gpu.yaml"), "--variant", "prior_on",
                         "--params", str(params)], capture_output=True, text=True)  # fmt: skip
    assert ok.returncode == 0, ok.stderr
    text = params.read_text()
    assert "# Every knob the pipeline reads." in text  # the round trip keeps params.yaml's comments
    values = yaml.safe_load(text)
    assert values["expert"]["action_prior"] is True and values["expert"]["num_envs"] == 4096
    assert values["dagger"] == yaml.safe_load((REPO / "params.yaml").read_text())["dagger"]

    bad = tmp_path / "bad.yaml"
    bad.write_text("overrides:\n  expert.num_envs: 8\n  exprt.device: cuda:0\n")
    before = params.read_bytes()
    proc = subprocess.run([sys.executable, str(TOOL), str(bad), "--params", str(params)], capture_output=True, text=True)
    assert proc.returncode == 1 and proc.stderr.count("\n") == 1
    assert str(bad) in proc.stderr and "['exprt.device']" in proc.stderr
    assert params.read_bytes() == before  # nothing half-applied
    with pytest.raises(params_profile.ProfileError, match="unknown variant"):
        params_profile.profile_overrides({"overrides": {}}, "nope")


def test_gpu_chain_seed_variants_change_only_the_students_seed():
    """The seed variants repeat the one-session chain with another DAgger seed and nothing else, so
    their students differ from the first run's by the seed alone."""
    base = _applied("gpu_chain.yaml", "three_shipped")
    for seed in (1, 2):
        seeded = _applied("gpu_chain.yaml", f"three_shipped_seed{seed}")
        assert seeded["dagger"] == base["dagger"] | {"seed": seed} and base["dagger"]["seed"] != seed
        assert {k: v for k, v in seeded.items() if k != "dagger"} == {k: v for k, v in base.items() if k != "dagger"}


def test_gpu_chain_matched_scratch_variant_lifts_only_the_time_budget():
    """The matched from-scratch variant trains to the experts' summed env steps (`env_steps: 0`) with no
    time budget, and changes nothing else, so the chain's other stages stay done."""
    base = _applied("gpu_chain.yaml", "three_shipped")
    matched = _applied("gpu_chain.yaml", "three_shipped_scratch_matched")
    assert base["scratch"]["max_train_minutes"] > 0 and matched["scratch"]["max_train_minutes"] == 0
    assert matched["scratch"]["env_steps"] == 0  # 0: the sum of the experts' env steps
    assert matched["scratch"] | {"max_train_minutes": 0} == base["scratch"] | {"max_train_minutes": 0}
    assert {k: v for k, v in matched.items() if k != "scratch"} == {k: v for k, v in base.items() if k != "scratch"}


def test_gpu_chain_table4_variant_fixes_the_post_training_iterations_and_nothing_else():
    """Table 4's rows on one carried base train the same PPO iterations whatever their env's speed, and
    change nothing the base's stages read, so the carried experts and flow student stay done; each row's
    evaluation is 100 rollouts per clip and condition (30 episodes could not tell rows apart)."""
    base = _applied("gpu_chain.yaml", "three_shipped")
    table4 = _applied("gpu_chain.yaml", "three_shipped_table4")
    assert table4["posttrain"]["iterations"] == 100 and table4["posttrain"]["max_train_minutes"] == 0
    assert table4["posttrain"]["eval_rollouts"] == base["posttrain"]["eval_rollouts"] == 100
    budget = {"iterations": 0, "max_train_minutes": 0}
    assert table4["posttrain"] | budget == base["posttrain"] | budget
    assert {k: v for k, v in table4.items() if k != "posttrain"} == {k: v for k, v in base.items() if k != "posttrain"}
    cfg = typed_config(PosttrainStageConfig, section(table4, "posttrain"), "posttrain")
    assert cfg.iterations == 100 and cfg.eval_rollouts == 100


def test_table4_rows_add_one_term_each_and_print_as_dvc_set_flags(tmp_path):
    """profiles/ablation.yaml holds Table 4's rows once (tools/ablation.sh and the GPU chain read it): +MC,
    +MC+ADR, Full (+PS), Full with the identified actuator. --dvc-set prints a row as `dvc exp run -S`
    values and leaves the params file as it is; --variants names the rows in the table's order."""
    rows = {name: _applied("ablation.yaml", name)["posttrain"] for name in ("pt-mc", "pt-mc-adr", "pt-full", "pt-identified")}
    flags = {name: (r["mc"], r["adr"], r["ps"], r["actuator"]) for name, r in rows.items()}
    assert flags == {"pt-mc": (True, False, False, "nominal"), "pt-mc-adr": (True, True, False, "nominal"),
                     "pt-full": (True, True, True, "nominal"), "pt-identified": (True, True, True, "identified")}
    params = tmp_path / "params.yaml"
    params.write_bytes((REPO / "params.yaml").read_bytes())
    run = lambda *a: subprocess.run([sys.executable, str(TOOL), str(REPO / "profiles" / "ablation.yaml"), *a,  # noqa: E731
                                     "--params", str(params)], capture_output=True, text=True)
    printed = run("--variant", "pt-mc-adr", "--dvc-set")
    assert printed.returncode == 0 and printed.stdout.split() == [
        "posttrain.mc=true", "posttrain.adr=true", "posttrain.ps=false", "posttrain.actuator=nominal"]
    assert params.read_bytes() == (REPO / "params.yaml").read_bytes()
    assert run("--variants").stdout.split() == ["pt-mc", "pt-mc-adr", "pt-full", "pt-identified"]
    unknown = run("--variant", "pt-none", "--dvc-set")
    assert unknown.returncode != 0 and "unknown variant 'pt-none'" in unknown.stderr and not unknown.stdout
