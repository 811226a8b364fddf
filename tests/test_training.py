"""Training smoke tests: tiny budgets, every task with SAC and DDPG, save, reload, evaluate, resume."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

pytest.importorskip("stable_baselines3")

from tasks.catalogue import TASKS, get_task  # noqa: E402
from tasks.configs import load_hyperparams, parse_python_literal  # noqa: E402
from tasks.train import env_folder_name, train  # noqa: E402

TINY = {"learning_starts": 40, "batch_size": 16, "buffer_size": 2000, "policy_kwargs": {"net_arch": [16, 16]}}
ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.parametrize("algo", ["sac", "ddpg"])
@pytest.mark.parametrize("task", ["position", "coil", "shaping-nodyn", "mixing-nodyn", "brownian"])
def test_every_task_trains_saves_reloads_evaluates_and_resumes(task: str, algo: str, tmp_path: Path) -> None:
    from stable_baselines3.common.evaluation import evaluate_policy

    from tasks.configs import algo_class

    run = train(task, algo, seed=1, steps=100, log_dir=tmp_path, eval_freq=80, eval_episodes=1,
                progress_bar=False, hyper_overrides=TINY)
    env_id = get_task(task).env_id
    name = env_folder_name(env_id)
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
    run2 = train(task, algo, seed=1, steps=30, resume=str(run), log_dir=tmp_path, eval_freq=1000, eval_episodes=1,
                 progress_bar=False)
    assert run2 == run
    resumed = algo_class(algo).load(run / f"{name}.zip")
    assert resumed.num_timesteps == 130
    resumed.load_replay_buffer(run / "replay_buffer.pkl")
    assert resumed.replay_buffer.size() == size + 30  # nothing of the first run's experience was lost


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
        for spec in TASKS.values():
            params = load_hyperparams(algo, spec.env_id)
            assert isinstance(params["policy_kwargs"], dict) and params["n_timesteps"] > 0


def test_rl_zoo_command_runs_unmodified(tmp_path: Path) -> None:
    pytest.importorskip("rl_zoo3")
    cmd = [sys.executable, "-m", "rl_zoo3.train", "--algo", "sac", "--env", "MagMan/Position-v0", "--gym-packages",
           "magman_env", "--conf-file", str(ROOT / "zoo_configs" / "sac.yml"), "-n", "100", "-f", str(tmp_path),
           "--eval-freq", "-1"]
    done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    assert list(tmp_path.glob("sac/MagMan-Position-v0_1/MagMan-Position-v0.zip"))


def test_cli_rejects_an_unknown_task() -> None:
    done = subprocess.run([sys.executable, "-m", "tasks.cli", "train", "--task", "nope"], cwd=ROOT,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode != 0 and "valid tasks" in done.stderr


def test_zoo_normalize_env_wrapper_and_frame_stack(tmp_path: Path) -> None:
    hyper = {**TINY, "normalize": "dict(norm_obs=True, norm_reward=False)", "frame_stack": 2,
             "env_wrapper": [{"magman_env.wrappers.MeasurementNoise": {"std": 0.0007}}]}
    run = train("shaping-nodyn", "sac", seed=0, steps=60, log_dir=tmp_path, eval_freq=1000, eval_episodes=1,
                progress_bar=False, hyper_overrides=hyper, rerun=False)
    name = env_folder_name("MagMan/Shaping-v0")
    assert (run / name / "vecnormalize.pkl").exists()
    from stable_baselines3 import SAC

    model = SAC.load(run / f"{name}.zip")
    assert model.observation_space.shape == (2, 40)  # 2 stacked frames of 10 balls x (x, y, vx, vy)
    with pytest.raises(ValueError, match="only classes from"):
        train("shaping-nodyn", "sac", steps=10, log_dir=tmp_path, progress_bar=False, rerun=False,
              hyper_overrides={**TINY, "env_wrapper": "os.system"})


def test_ctrl_c_saves_the_model_and_the_replay_buffer(tmp_path: Path) -> None:
    import signal
    import time

    cmd = [sys.executable, "-m", "tasks.cli", "train", "--task", "shaping-nodyn", "--steps", "100000",
           "--log-dir", str(tmp_path), "--no-rerun"]
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    deadline = time.time() + 120
    monitor = tmp_path / "sac" / "MagMan-Shaping-v0_1" / "0.monitor.csv"
    while time.time() < deadline and not (monitor.exists() and len(monitor.read_text().splitlines()) > 3):
        time.sleep(0.5)  # two finished episodes: 400 steps in
    proc.send_signal(signal.SIGINT)
    out, _ = proc.communicate(timeout=120)
    assert proc.returncode == 0, out[-2000:]
    run = tmp_path / "sac" / "MagMan-Shaping-v0_1"
    assert "interrupted after" in out
    assert (run / "MagMan-Shaping-v0.zip").exists() and (run / "replay_buffer.pkl").exists()
    steps = yaml.safe_load((run / "timing.yml").read_text())["num_timesteps"]
    assert 400 <= steps < 100000
