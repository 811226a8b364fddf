"""Training smoke tests: tiny budgets, every task with SAC and DDPG, save, reload, evaluate, resume; per-task
hyperparameters and run folders; the zoo's normalize / frame_stack / env_wrapper with the recorder and the
harness."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

pytest.importorskip("stable_baselines3")

from tasks.catalogue.configs import load_hyperparams, parse_python_literal, task_hyperparams  # noqa: E402
from tasks.catalogue.tasks import TASKS, get_task  # noqa: E402
from tasks.training.run_folder import RunFolder  # noqa: E402
from tasks.training.train import train  # noqa: E402

TINY = {"learning_starts": 40, "batch_size": 16, "buffer_size": 2000, "policy_kwargs": {"net_arch": [16, 16]}}
ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.parametrize("algo", ["sac", "ddpg"])
@pytest.mark.parametrize("task", ["position", "coil", "shaping-nodyn", "mixing-nodyn", "brownian"])
def test_every_task_trains_saves_reloads_evaluates_and_resumes(task: str, algo: str, tmp_path: Path) -> None:
    from stable_baselines3.common.evaluation import evaluate_policy

    from tasks.catalogue.configs import algo_class

    run = train(task, algo, seed=1, steps=100, log_dir=tmp_path, eval_freq=80, eval_episodes=1,
                progress_bar=False, hyper_overrides=TINY, recipe="scratch")
    name = RunFolder.name_for(task)
    assert run.name == f"{name}_1" and name == f"MagManTask-{task}-v0"
    for f in (f"{name}.zip", "replay_buffer.pkl", "evaluations.npz", "0.monitor.csv", f"{name}/config.yml",
              f"{name}/args.yml"):
        assert (run / f).exists(), f
    assert any((run / "tb").rglob("events.out.tfevents*"))
    evals = np.load(run / "evaluations.npz")
    assert len(evals["timesteps"]) >= 1 and "successes" in evals
    model = algo_class(algo).load(run / f"{name}.zip")
    assert model.num_timesteps == 100
    env = get_task(task).make()
    mean, _ = evaluate_policy(model, env, n_eval_episodes=1)
    assert np.isfinite(mean)
    model.load_replay_buffer(run / "replay_buffer.pkl")
    size = model.replay_buffer.size()
    assert size == 100
    run2 = train(None, steps=130, resume=str(run), log_dir=tmp_path, eval_freq=1000, progress_bar=False)
    assert run2 == run  # STEPS is the run's total: 30 more
    resumed = algo_class(algo).load(run / f"{name}.zip")
    assert resumed.num_timesteps == 130
    resumed.load_replay_buffer(run / "replay_buffer.pkl")
    assert resumed.replay_buffer.size() == size + 30  # nothing of the first run's experience was lost
    timing = yaml.safe_load((run / "timing.yml").read_text())
    assert timing["num_timesteps"] == 130 and len(timing["segments"]) == 2


def test_tasks_on_one_env_have_their_own_runs_and_hyperparameters(tmp_path: Path) -> None:
    a = train("position", "sac", steps=20, log_dir=tmp_path, progress_bar=False, hyper_overrides=TINY, rerun=False,
              recipe="scratch")
    b = train("position-delay", "sac", steps=20, log_dir=tmp_path, progress_bar=False, hyper_overrides=TINY,
              rerun=False)
    assert (a.name, b.name) == ("MagManTask-position-v0_1", "MagManTask-position-delay-v0_1")
    assert [r.path for r in RunFolder.find(tmp_path, task="position-delay")] == [b]
    assert task_hyperparams("sac", "position-5")["learning_starts"] != task_hyperparams("sac", "position")[
        "learning_starts"]  # an entry of its own
    from tasks.evaluation.report import runs_from_folders

    groups = runs_from_folders([str(a), str(b)])
    assert sorted(groups) == ["position-delay: SAC (2x16)", "position: SAC (2x16)"]  # never one curve

def test_unknown_task_algo_and_hyperparameter_are_clear_errors(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="valid tasks: .*position"):
        get_task("positon")
    with pytest.raises(ValueError, match="valid: sac, ddpg"):
        load_hyperparams("ppo", "MagMan/Position-v0")
    bad = tmp_path / "sac.yml"
    bad.write_text(yaml.safe_dump({"MagMan/Position-v0": {"policy": "MlpPolicy", "learnin_rate": 1e-3}}))
    with pytest.raises(ValueError, match="learnin_rate"):
        load_hyperparams("sac", "MagMan/Position-v0", bad)


def test_policy_kwargs_strings_are_parsed_without_eval() -> None:
    assert parse_python_literal("dict(net_arch=[256, 256], activation_fn=nn.ReLU)") == {
        "net_arch": [256, 256], "activation_fn": "nn.ReLU"}
    with pytest.raises(ValueError, match="not allowed"):
        parse_python_literal("dict(x=__import__('os').system('true'))")


def test_zoo_configs_cover_every_task_and_load() -> None:
    for algo in ("sac", "ddpg"):
        data = yaml.safe_load((ROOT / "zoo_configs" / f"{algo}.yml").read_text())
        for name, spec in TASKS.items():
            assert spec.gym_id in data and spec.env_id in data  # rl_zoo3 finds both
            params = task_hyperparams(algo, name)
            assert isinstance(params["policy_kwargs"], dict) and params["n_timesteps"] > 0
            assert load_hyperparams(algo, spec.env_id)["policy"] == "MlpPolicy"


def test_rl_zoo_command_runs_unmodified(tmp_path: Path) -> None:
    pytest.importorskip("rl_zoo3")
    cmd = [sys.executable, "-m", "rl_zoo3.train", "--algo", "sac", "--env", "MagMan/Position-v0", "--gym-packages",
           "magman_env", "--conf-file", str(ROOT / "zoo_configs" / "sac.yml"), "-n", "100", "-f", str(tmp_path),
           "--eval-freq", "-1"]
    done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    assert list(tmp_path.glob("sac/MagMan-Position-v0_1/MagMan-Position-v0.zip"))
    # a catalogue task by its own id, from the same file: wrappers and parameters of the task
    cmd[cmd.index("--env") + 1] = "MagManTask/position-novel-v0"
    cmd[cmd.index("--gym-packages") + 1] = "tasks.catalogue.tasks"
    done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    from stable_baselines3 import SAC

    model = SAC.load(tmp_path / "sac" / "MagManTask-position-novel-v0_1" / "MagManTask-position-novel-v0.zip")
    assert model.observation_space.shape == get_task("position-novel").make().observation_space.shape


def test_cli_rejects_an_unknown_task() -> None:
    done = subprocess.run([sys.executable, "-m", "tasks.cli", "train", "--task", "nope"], cwd=ROOT,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and "valid tasks" in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1 and "Traceback" not in done.stderr


def test_zoo_normalize_env_wrapper_and_frame_stack(tmp_path: Path) -> None:
    """With frame_stack and normalize the recorder (on, evaluating mid-run) and the harness see the env the
    policy trained on, and feed it normalised observations."""
    from magman_env.rerun_view import read_recording
    from tasks.training.agent import evaluate_run
    from tasks.training.envs import EnvFactory, ModelPolicy, load_normalizer

    hyper = {**TINY, "normalize": "dict(norm_obs=True, norm_reward=False)", "frame_stack": 2,
             "env_wrapper": [{"magman_env.wrappers.MeasurementNoise": {"std": 0.0007}}]}
    run = train("shaping-nodyn", "sac", seed=0, steps=250, log_dir=tmp_path, eval_freq=200, eval_episodes=1,
                progress_bar=False, hyper_overrides=hyper, rerun=True, recipe="scratch")
    folder = RunFolder.open(run)
    assert folder.vecnormalize.exists()
    from stable_baselines3 import SAC

    model = SAC.load(folder.model)
    assert model.observation_space.shape == (2, 40)  # 2 stacked frames of 10 balls x (x, y, vx, vy)
    rows = read_recording(run / "recording.rrd")
    evals = [r for r in rows["/eval/arena/balls"] if "Points2D:positions" in r]
    assert sorted({r["train_step"] for r in evals}) == [200, 250]  # mid-run and final evaluations
    # the policy sees normalised observations: what ModelPolicy feeds is the statistics' transform
    factory = EnvFactory.from_run(folder)
    env = factory.make()
    obs, _ = env.reset(seed=0)
    normalizer = load_normalizer(folder.vecnormalize)
    seen = []
    model.predict = lambda o, deterministic=True: (seen.append(o) or env.action_space.sample(), None)
    ModelPolicy(model, normalizer)(obs)
    np.testing.assert_allclose(seen[0], normalizer.normalize_obs(obs))
    assert not np.allclose(seen[0], obs)
    summary = evaluate_run(run, range(1))
    assert summary is not None and summary["episodes"] == 1 and np.isfinite(summary["final_loss"])
    with pytest.raises(ValueError, match="only classes from"):
        train("shaping-nodyn", "sac", steps=10, log_dir=tmp_path, progress_bar=False, rerun=False,
              hyper_overrides={**TINY, "env_wrapper": "os.system"}, recipe="scratch")


def test_ctrl_c_saves_the_model_and_the_replay_buffer(tmp_path: Path) -> None:
    import signal
    import time

    cmd = [sys.executable, "-m", "tasks.cli", "train", "--task", "shaping-nodyn", "--recipe", "scratch",
           "--steps", "100000",
           "--log-dir", str(tmp_path), "--no-rerun"]
    # Ctrl-C as a terminal sends it: a shell without job control starts background jobs (`... &`, as CI may
    # be launched) with SIGINT ignored, children inherit that, and Python then installs no KeyboardInterrupt
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.time() + 120
    monitor = tmp_path / "sac" / "MagManTask-shaping-nodyn-v0_1" / "0.monitor.csv"
    while time.time() < deadline and not (monitor.exists() and len(monitor.read_text().splitlines()) > 4):
        time.sleep(0.5)  # three finished episodes: 600 steps in (the interrupt may land after the env step
        # that ended the third and before SB3 counts it, so the saved model is 599 steps in or more)
    proc.send_signal(signal.SIGINT)
    out, _ = proc.communicate(timeout=120)
    assert proc.returncode == 130, out[-2000:]  # 128 + SIGINT: stopped, not finished
    run = tmp_path / "sac" / "MagManTask-shaping-nodyn-v0_1"
    assert "interrupted after" in out
    assert (run / "MagManTask-shaping-nodyn-v0.zip").exists() and (run / "replay_buffer.pkl").exists()
    steps = yaml.safe_load((run / "timing.yml").read_text())["num_timesteps"]
    assert 400 <= steps < 100000


def test_fine_tuning_starts_from_the_agents_networks(tmp_path: Path) -> None:
    """A run with ``trained_agent`` (the zoo's --trained-agent) starts from that agent's weights, with the run's
    own hyperparameters and a fresh replay buffer; the no-dynamics planner fits the hierarchical task."""
    import torch as th

    from tasks.catalogue.configs import algo_class

    base = train("shaping-nodyn", "sac", seed=0, steps=60, log_dir=tmp_path / "a", eval_freq=1000,
                 eval_episodes=1, progress_bar=False, rerun=False, hyper_overrides=TINY, recipe="scratch")
    # learning_starts above the run's steps: no gradient step, so the weights must be the agent's exactly
    tuned = train("shaping-hier", "sac", seed=1, steps=20, log_dir=tmp_path / "b", eval_freq=1000,
                  eval_episodes=1, progress_bar=False, rerun=False,
                  hyper_overrides={"trained_agent": str(base), "learning_starts": 500, "buffer_size": 777},
                  recipe="scratch")
    src = algo_class("sac").load(base / "MagManTask-shaping-nodyn-v0.zip")
    dst = algo_class("sac").load(tuned / "MagManTask-shaping-hier-v0.zip")
    assert dst.num_timesteps == 20 and dst.buffer_size == 777 and dst.learning_starts == 500
    for (name, a), (_, b) in zip(src.policy.state_dict().items(), dst.policy.state_dict().items(), strict=True):
        assert th.equal(a, b), name
    dst.load_replay_buffer(tuned / "replay_buffer.pkl")
    assert dst.replay_buffer.size() == 20  # only the new env's transitions
    args = yaml.safe_load((tuned / "MagManTask-shaping-hier-v0" / "config.yml").read_text())
    assert str(base) in str(args)


@pytest.mark.parametrize("algo", ["sac", "ddpg"])
def test_actor_warmup_keeps_the_actor_while_the_critics_learn(tmp_path: Path, algo: str) -> None:
    """``actor_warmup``: inside it the actor is the trained agent's exactly while the critics change; after it
    the actor trains too."""
    import torch as th

    from tasks.catalogue.configs import algo_class

    base = train("shaping-nodyn", algo, seed=0, steps=60, log_dir=tmp_path / "a", eval_freq=1000,
                 eval_episodes=1, progress_bar=False, rerun=False, hyper_overrides=TINY, recipe="scratch")
    src = algo_class(algo).load(base / "MagManTask-shaping-nodyn-v0.zip")

    def tuned(warmup: int, name: str) -> Any:
        run = train("shaping-hier", algo, seed=1, steps=30, log_dir=tmp_path / name, eval_freq=1000,
                    eval_episodes=1, progress_bar=False, rerun=False,
                    hyper_overrides={"trained_agent": str(base), "learning_starts": 5, "actor_warmup": warmup,
                                     "batch_size": 8}, recipe="scratch")
        return algo_class(algo).load(run / "MagManTask-shaping-hier-v0.zip")

    def same(a: Any, b: Any) -> bool:
        return all(th.equal(x, y) for x, y in zip(a.state_dict().values(), b.state_dict().values(), strict=True))

    held = tuned(1000, "held")
    assert same(held.actor, src.actor) and not same(held.critic, src.critic)
    if algo == "ddpg":
        assert same(held.actor_target, src.actor_target)
    moved = tuned(10, "moved")
    assert not same(moved.actor, src.actor)
    with pytest.raises(ValueError, match="actor_warmup"):
        train("shaping-hier", algo, steps=10, log_dir=tmp_path / "bad", progress_bar=False, rerun=False,
              hyper_overrides={"actor_warmup": -1}, recipe="scratch")


def test_fine_tuning_refuses_an_agent_that_does_not_fit(tmp_path: Path) -> None:
    from tasks.errors import UsageError

    base = train("position", "sac", seed=0, steps=50, log_dir=tmp_path, eval_freq=1000, eval_episodes=1,
                 progress_bar=False, rerun=False, hyper_overrides={**TINY, "normalize": False}, recipe="scratch")
    with pytest.raises(UsageError, match="does not fit this task"):
        train("shaping-nodyn", "sac", steps=20, log_dir=tmp_path, progress_bar=False, rerun=False,
              hyper_overrides={"trained_agent": str(base)}, recipe="scratch")
    with pytest.raises(UsageError, match="is a SAC agent; this run is DDPG"):
        train("position", "ddpg", steps=20, log_dir=tmp_path, progress_bar=False, rerun=False,
              hyper_overrides={"trained_agent": str(base), "normalize": False})
    with pytest.raises(UsageError, match="does not normalise its observations"):
        train("position", "sac", steps=20, log_dir=tmp_path, progress_bar=False, rerun=False,
              hyper_overrides={"trained_agent": str(base)}, recipe="scratch")
    assert len(list((tmp_path / "sac").iterdir())) == 1  # the refused runs left no folder
