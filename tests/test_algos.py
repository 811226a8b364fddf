"""sb3-contrib's TQC and CrossQ beside SAC and DDPG (issue 31): their zoo entries validate, a tiny run trains
through ``make train``'s code, resumes from its checkpoint and is scored by the harness, a sweep grid and
``rl_zoo3.train`` take them, and a bad key or a policy built for SAC / DDPG only is one line."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

pytest.importorskip("sb3_contrib")

from tasks.catalogue.configs import (  # noqa: E402
    ALGOS,
    CONFIG_DIR,
    algo_class,
    algo_name,
    load_hyperparams,
    read_zoo_file,
    task_hyperparams,
    validate_hyperparams,
)
from tasks.training.run_folder import RunFolder  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
CONTRIB = ("tqc", "crossq")
#: tiny budgets and networks: a smoke run, not a result
SMOKE = {"tqc": {"learning_starts": 20, "batch_size": 16, "buffer_size": 500,
                 "policy_kwargs": "dict(net_arch=[16, 16], n_quantiles=5)", "top_quantiles_to_drop_per_net": 1},
         "crossq": {"learning_starts": 20, "batch_size": 16, "buffer_size": 500,
                    "policy_kwargs": "dict(net_arch=dict(pi=[16], qf=[32]), renorm_warmup_steps=10)"}}
#: the catalogue tasks each of their zoo files must have (issue 31)
REQUIRED = ("position", "position-precise", "coil-arena", "shaping-nodyn")


def test_the_algorithms_are_known() -> None:
    import sb3_contrib

    assert set(CONTRIB) <= set(ALGOS)
    assert algo_class("tqc") is sb3_contrib.TQC and algo_class("crossq") is sb3_contrib.CrossQ
    assert [algo_name(a) for a in ALGOS] == ["SAC", "DDPG", "TQC", "CrossQ"]


@pytest.mark.parametrize("algo", CONTRIB)
def test_every_zoo_entry_validates(algo: str) -> None:
    path = CONFIG_DIR / f"{algo}.yml"
    entries = read_zoo_file(path)
    sac = read_zoo_file(CONFIG_DIR / "sac.yml")
    assert set(entries) <= set(sac)  # every entry is one sac.yml has (a base env or a catalogue task)
    for key in entries:
        load_hyperparams(algo, key, path)
    for task in REQUIRED:
        assert f"MagManTask/{task}-v0" in entries
    assert task_hyperparams(algo, "coil-arena")["gamma"] == 0.0  # the task's overrides as SAC's entry
    position = task_hyperparams(algo, "position")
    assert position["normalize"] and position["n_timesteps"] == 1e5
    if algo == "crossq":  # the published defaults: no target network, lr 1e-3, UTD 1, actor every 3rd step
        assert "tau" not in position and position["learning_rate"] == 1e-3 and position["policy_delay"] == 3
        assert position["train_freq"] == position["gradient_steps"] == 1
        assert position["policy_kwargs"]["net_arch"] == {"pi": [256, 256], "qf": [256, 256]}  # this machine's width
        precise = task_hyperparams(algo, "position-precise")["policy_kwargs"]["net_arch"]
        assert precise == {"pi": [256, 256], "qf": [1024, 1024]}  # the published width elsewhere
    else:
        assert position["policy_kwargs"] == {"net_arch": [256, 256], "n_critics": 2, "n_quantiles": 25}
        assert position["top_quantiles_to_drop_per_net"] == 2


@pytest.mark.parametrize(("algo", "params", "match"), [
    ("tqc", {"policy": "SetPolicy"}, "policy 'SetPolicy' .* is built for sac, ddpg only, not tqc"),
    ("crossq", {"policy": "SetPolicy"}, "policy 'SetPolicy' .* is built for sac, ddpg only, not crossq"),
    ("tqc", {"policy": "NoSuch"}, "unknown policy 'NoSuch' for tqc"),
    ("crossq", {"tau": 0.005}, r"unknown hyperparameter\(s\) \['tau'\] for crossq"),
    ("crossq", {"top_quantiles_to_drop_per_net": 2}, r"unknown hyperparameter\(s\) \['top_quantiles_to_drop"),
    ("tqc", {"policy_delay": 2}, r"unknown hyperparameter\(s\) \['policy_delay'\] for tqc"),
    ("tqc", {"top_quantiles_to_drop_per_net": -1}, "top_quantiles_to_drop_per_net .* an integer >= 0"),
    ("tqc", {"top_quantiles_to_drop_per_net": 25}, "must be below n_quantiles \\(25\\)"),
    ("tqc", {"policy_kwargs": "dict(n_quantiles=2.5)"}, "policy_kwargs n_quantiles .* an integer >= 1"),
    ("tqc", {"policy_kwargs": "dict(batch_norm=True)"}, r"unknown policy_kwargs key\(s\) \['batch_norm'\] for tqc"),
    ("crossq", {"policy_kwargs": "dict(n_quantiles=5)"}, r"unknown policy_kwargs key\(s\) \['n_quantiles'\]"),
    ("crossq", {"policy_kwargs": "dict(batch_norm_momentum=0)"}, "batch_norm_momentum .* a number in \\(0, 1\\]"),
    ("crossq", {"policy_delay": 0}, "policy_delay .* an integer >= 1"),
    ("crossq", {"ent_coef": "sometimes"}, "ent_coef .* 'auto'"),
    ("crossq", {"demonstrations": "dict(expert='pid')"}, "demonstrations .* are for sac, ddpg and tqc"),
])
def test_a_bad_key_is_one_line(algo: str, params: dict, match: str, tmp_path: Path) -> None:
    from tasks.training.train import train

    with pytest.raises(ValueError, match=match) as info:
        validate_hyperparams(algo, params)
    assert "\n" not in str(info.value)
    with pytest.raises(ValueError, match=match):  # through make train's code: no run folder left behind
        train("position", algo, steps=20, log_dir=tmp_path, progress_bar=False, rerun=False, hyper_overrides=params,
              recipe="scratch")
    assert not any(tmp_path.rglob("*.zip"))


@pytest.mark.parametrize("algo", CONTRIB)
def test_train_resume_and_evaluate(algo: str, tmp_path: Path) -> None:
    from tasks.training.agent import Agent, evaluate_agent
    from tasks.training.train import train

    run = train("position", algo, seed=0, steps=60, log_dir=tmp_path, eval_freq=40, eval_episodes=1,
                progress_bar=False, rerun=False, checkpoint_freq=30, threads=1, hyper_overrides=SMOKE[algo],
                recipe="scratch")
    name = RunFolder.name_for("position")
    assert run == tmp_path / algo / f"{name}_1"
    for f in (f"{name}.zip", "replay_buffer.pkl", "evaluations.npz", f"{name}/vecnormalize.pkl", f"{name}/config.yml",
              "checkpoints/0000000030/model.zip"):
        assert (run / f).exists(), f
    cls = algo_class(algo)
    assert cls.load(run / f"{name}.zip").num_timesteps == 60
    assert yaml.safe_load((run / name / "args.yml").read_text())["algo"] == algo
    again = train(None, steps=80, resume=str(run), log_dir=tmp_path, eval_freq=1000, progress_bar=False,
                  rerun=False, threads=1)
    assert again == run
    resumed = cls.load(run / f"{name}.zip")
    assert resumed.num_timesteps == 80
    resumed.load_replay_buffer(run / "replay_buffer.pkl")
    assert resumed.replay_buffer.size() == 80  # nothing of the first session's experience was lost
    assert isinstance(Agent.open(run).load_model(), cls)
    summary = evaluate_agent(run, episodes=1, first_seed=2000)
    assert summary["episodes"] == 1 and 0.0 <= summary["success_rate"] <= 1.0


def test_a_sweep_grid_takes_them(tmp_path: Path) -> None:
    pytest.importorskip("optuna")
    from optuna.trial import TrialState

    from tasks.sweeps.sweep import arch_label, launch, validate_spec

    spec = {"study": "contrib", "task": "position", "n_timesteps": 40, "seeds": [0], "eval_episodes": 1,
            "hyperparams": {"learning_starts": 20, "batch_size": 8, "buffer_size": 500},
            "grid": {"algo": ["tqc", "crossq"], "net_arch": [[8]]}}
    with pytest.raises(ValueError, match=r"unknown hyperparameter\(s\) \['tau'\] for crossq in the trial"):
        validate_spec({**spec, "hyperparams": {**spec["hyperparams"], "tau": 0.01}})
    path = tmp_path / "contrib.yml"
    path.write_text(yaml.safe_dump(spec))
    study = launch(str(path), 1, None, tmp_path)
    done = study.get_trials(states=(TrialState.COMPLETE,))
    assert sorted(t.user_attrs["label"] for t in done) == ["CrossQ (1x8)", "TQC (1x8)"]
    assert arch_label("crossq", {"pi": [256, 256], "qf": [1024, 1024]}) == "CrossQ (pi 2x256, qf 2x1024)"


def test_the_learning_benchmark_takes_them() -> None:
    from tasks.learning.cli import parse
    from tasks.learning.matrix import Cell
    from tasks.learning.runner import policy_label

    args, rows, _ = parse(["--settings", "position", "--recipes", "scratch", "--algos", "sac", "tqc", "crossq"])
    assert args.algos == ["sac", "tqc", "crossq"] and [r.name for r in rows] == ["position"]
    assert policy_label(Cell("position", "scratch", "crossq", 0), None) == "CrossQ (pi 2x256, qf 2x256)"
    assert policy_label(Cell("position-precise", "scratch", "crossq", 0), None) == "CrossQ (pi 2x256, qf 2x1024)"
    assert policy_label(Cell("position", "scratch", "tqc", 0), None) == "TQC (2x256)"
    with pytest.raises(SystemExit):
        parse(["--algos", "td3"])


@pytest.mark.parametrize("algo", CONTRIB)
def test_rl_zoo_trains_them(algo: str, tmp_path: Path) -> None:
    pytest.importorskip("rl_zoo3")
    conf = tmp_path / f"{algo}.yml"
    entry = {"policy": "MlpPolicy", "n_timesteps": 60, **SMOKE[algo],
             "normalize": "dict(norm_obs=True, norm_reward=False)"}
    conf.write_text(yaml.safe_dump({"MagManTask/position-v0": entry}))
    cmd = [sys.executable, "-m", "rl_zoo3.train", "--algo", algo, "--env", "MagManTask/position-v0",
           "--gym-packages", "tasks.catalogue.tasks", "--conf-file", str(conf), "-f", str(tmp_path),
           "--eval-freq", "-1"]
    done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300,
                          env={"OMP_NUM_THREADS": "1", "PATH": "/usr/bin:/bin"})
    assert done.returncode == 0, done.stderr[-2000:]
    saved = next(tmp_path.glob(f"{algo}/MagManTask-position-v0_1/*.zip"))
    assert algo_class(algo).load(saved, device="cpu").num_timesteps == 60


@pytest.mark.parametrize("algo", CONTRIB)
def test_a_recipe_with_no_entry_is_not_trained_from_the_scratch_entry(algo: str, tmp_path: Path) -> None:
    """The set-policy / DAgger / fine-tuning recipes have no TQC or CrossQ entry: one line naming the recipes
    that have one, not the scratch MLP; nor does an old method-task name reach the scratch entry."""
    from tasks.catalogue.recipes import RECIPES, SCRATCH
    from tasks.errors import UsageError
    from tasks.training.train import train

    with pytest.raises(UsageError, match=f"recipe 'set' has no {algo} entry for task 'shaping-nodyn'") as info:
        train("shaping-nodyn", algo, steps=20, log_dir=tmp_path, progress_bar=False, rerun=False, recipe="set")
    assert "\n" not in str(info.value) and not any(tmp_path.iterdir())
    with pytest.raises(UsageError, match="recipe 'set' has no"):
        train("shaping-nodyn-set", algo, steps=20, log_dir=tmp_path, progress_bar=False, rerun=False)
    assert RECIPES[SCRATCH].has("shaping", algo) and not RECIPES["finetune"].has("shaping-hier-mean", algo)


def test_policy_cost_counts_the_flops_of_an_update() -> None:
    """benchmarks/policy_cost.py: an update's FLOPs grow with the networks, and the matmul rate is measured."""
    from stable_baselines3.common.vec_env import DummyVecEnv

    from benchmarks import policy_cost
    from tasks.catalogue.tasks import get_task
    from tasks.training.train import build_model
    assert policy_cost.matmul_rate(sizes=(64,), seconds=0.01) > 1e7
    flops = []
    for width in (16, 64):
        hyper = {**task_hyperparams("crossq", "position"), **SMOKE["crossq"], "normalize": False,
                 "policy_kwargs": {"net_arch": {"pi": [16], "qf": [width]}}}
        env = DummyVecEnv([lambda: get_task("position").make()])
        model = build_model("crossq", validate_hyperparams("crossq", hyper), env, seed=0, tb_dir=None)
        model.learn(40)
        flops.append(policy_cost.update_flops(model, 16, steps=3))
    assert 0 < flops[0] < flops[1]


def test_policy_cost_splits_an_update_time() -> None:
    """benchmarks/policy_cost.py's breakdown: the products' and the optimisers' time per update, each a part of a
    smoke SAC update."""
    from stable_baselines3.common.vec_env import DummyVecEnv

    from benchmarks import policy_cost
    from tasks.catalogue.tasks import get_task
    from tasks.training.train import build_model

    hyper = {**task_hyperparams("sac", "position"), "learning_starts": 20, "batch_size": 16, "buffer_size": 500,
             "normalize": False, "policy_kwargs": {"net_arch": [64, 64]}}
    model = build_model("sac", validate_hyperparams("sac", hyper), DummyVecEnv([lambda: get_task("position").make()]),
                        seed=0, tb_dir=None)
    model.learn(40)
    import time

    start = time.perf_counter()
    model.train(gradient_steps=3, batch_size=16)
    wall = (time.perf_counter() - start) / 3
    shares = policy_cost.time_shares(model, 16, steps=3)
    assert 0 < shares["matmul_s"] and 0 < shares["optimizer_s"]
    assert shares["matmul_s"] + shares["optimizer_s"] < 3 * wall  # parts of an update, not several
