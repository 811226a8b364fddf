"""The ablation runner (benchmarks/ablation.py) on a smoke budget: a variant's hyperparameters reach its run,
the record scores it beside the study's reference, pilot seeds only, and the report tables it."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

pytest.importorskip("stable_baselines3")

from benchmarks import ablation  # noqa: E402
from tasks.catalogue.configs import load_hyperparams  # noqa: E402
from tasks.catalogue.recipes import RECIPES  # noqa: E402
from tasks.errors import UsageError  # noqa: E402
from tasks.training.run_folder import RunFolder  # noqa: E402

SMOKE = {"learning_starts": 10, "batch_size": 8}


def _smoke(study: ablation.Study, variant: str, extra: dict) -> ablation.Study:
    return dataclasses.replace(study, steps=40, eval_freq=20, eval_episodes=1,
                               variants={variant: {**study.variants[variant], **SMOKE, **extra}})


@pytest.fixture(autouse=True)
def _few_episodes(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(ablation, "PILOT_EPISODES", 1)


def test_a_finetune_variant_sets_the_entropy_start_and_is_tabled(tmp_path: Path,
                                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    study = _smoke(ablation.STUDIES["finetune-collapse"], "ent-0.001", {"actor_warmup": 10})
    monkeypatch.setitem(ablation.STUDIES, study.name, study)
    record = ablation.run_variant(study, "ent-0.001", 2000, tmp_path / "logs", tmp_path / "records")
    run = RunFolder.find(tmp_path / "logs" / study.name / "ent-0.001-2000", "sac", study.task)[-1]
    assert run.read_timing()["num_timesteps"] >= 40
    assert 0.0 < record["final_ent_coef"] < 0.005  # from 0.001, not the agent's 0.0506
    assert record["reference"] == "unchanged transfer" and len(record["curve"]["mean_score"]) == 2
    again = ablation.run_variant(study, "ent-0.001", 2000, tmp_path / "logs", tmp_path / "records")
    assert again == record  # recorded: skipped
    table = ablation.report(tmp_path / "records")
    assert "| ent-0.001 | ent_coef=auto_0.001" in table and f"| {record['score']:.3f} |" in table
    assert "## residual-parts" in table and "No variant run yet." in table


def test_the_residual_parts_variants_are_the_recipe_plus_one_part() -> None:
    study = ablation.STUDIES["residual-parts"]
    hyper = load_hyperparams(study.algo, f"MagManTask/{study.task}-v0", RECIPES[study.recipe].conf_file(study.algo))
    base_kwargs = hyper["policy_kwargs"]
    norm = study.variants["layer-norm"]["policy_kwargs"]
    assert norm == f"dict(net_arch={base_kwargs['net_arch']}, teacher_pull={base_kwargs['teacher_pull']}, " \
                   "critic_layer_norm=True)"
    assert study.variants["pull-decay"]["callback"][0] == hyper["callback"][0]  # the recipe's warm-up kept
    assert set(study.variants["all-three"]) == {"replay_buffer_class", "replay_buffer_kwargs", "policy_kwargs",
                                                "callback"}


def test_a_residual_parts_variant_trains(tmp_path: Path) -> None:
    study = _smoke(ablation.STUDIES["residual-parts"], "all-three", {
        "replay_buffer_kwargs": "dict(demo_transitions=20, demo_fraction=0.25)",
        "callback": [{"tasks.training.callbacks.ActorWarmup": {"steps": 10}},
                     {"tasks.training.callbacks.TeacherPullDecay": {"start": 10, "steps": 20}}]})
    record = ablation.run_variant(study, "all-three", 2001, tmp_path / "logs", tmp_path / "records")
    assert record["reference"] == "teacher arrangement" and record["final_ent_coef"] is None


def test_declared_and_held_out_seeds_and_unknown_variants_are_refused() -> None:
    study = ablation.STUDIES["finetune-collapse"]
    for seed in (0, 1000):
        with pytest.raises(UsageError, match="pilot seeds"):
            ablation.run_variant(study, "recipe", seed)
    with pytest.raises(UsageError, match="no variant 'nosuch'"):
        ablation.run_variant(study, "nosuch", 2000)


def test_a_residual_reach_variant_changes_only_the_wrappers_scale_and_cost(tmp_path: Path) -> None:
    """residual-reach's variants are the recipe's own ResidualAction with another scale or cost, and the run
    trains with them (its saved config holds the wrapper as given)."""
    study = ablation.STUDIES["residual-reach"]
    hyper = load_hyperparams(study.algo, f"MagManTask/{study.task}-v0", RECIPES[study.recipe].conf_file(study.algo))
    recipe_wrapper = hyper["env_wrapper"][0]["magman_env.residual.ResidualAction"]
    changes = {"cost-0": {"residual_cost": 0.0}, "scale-0.3": {"scale": 0.3},
               "cost-0-scale-0.3": {"scale": 0.3, "residual_cost": 0.0}}
    assert set(study.variants) == {"recipe", "free", *changes}
    assert study.variants["free"]["env_wrapper"] == study.variants["cost-0-scale-0.3"]["env_wrapper"]
    base = hyper["policy_kwargs"]
    assert set(base) == {"net_arch", "teacher_pull"} and base["teacher_pull"] > 0
    assert study.variants["free"]["policy_kwargs"] == f"dict(net_arch={base['net_arch']}, teacher_pull=0.0)"
    for name, change in changes.items():
        (wrapper,) = study.variants[name]["env_wrapper"]
        assert wrapper == {"magman_env.residual.ResidualAction": {**recipe_wrapper, **change}}, name
    smoke = _smoke(study, "cost-0-scale-0.3", {})
    ablation.run_variant(smoke, "cost-0-scale-0.3", 2000, tmp_path / "logs", tmp_path / "records")
    run = RunFolder.find(tmp_path / "logs" / study.name / "cost-0-scale-0.3-2000", "ddpg", study.task)[-1]
    assert "residual_cost: 0.0" in run.config_file.read_text()
