"""The periodic evaluations keep each episode's final metric (``final_losses``), a target on the median final
error is timed from it (issue 31: time to "95 % success and median final error <= 2 mm"), and a run can stop at
its target (``StopAtTarget``) and count as complete."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from stable_baselines3 import SAC
from stable_baselines3.common.logger import configure
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import DummyVecEnv

from tasks.catalogue.tasks import get_task
from tasks.learning.matrix import Cell, Row
from tasks.learning.runner import cell_dir, run_budget, run_total, status_of, stopped_at_target, time_to_target
from tasks.training.callbacks import RunEvalCallback, StopAtTarget
from tasks.training.run_folder import RunFolder
from tasks.training.train import train

EPISODES = 2
STEPS = 60  # a short episode: the distance at the cut is the final error


def _env() -> DummyVecEnv:
    env = DummyVecEnv([lambda: Monitor(get_task("position").make(max_episode_steps=STEPS))])
    env.seed(7)
    return env


def test_each_evaluation_keeps_its_episodes_final_distance(tmp_path: Path) -> None:
    model = SAC("MlpPolicy", _env(), policy_kwargs={"net_arch": [8]}, seed=0, device="cpu")
    callback = RunEvalCallback(_env(), tmp_path / "evaluations.npz", tmp_path / "best.zip", eval_freq=1,
                               n_eval_episodes=EPISODES, metric="distance")
    model.set_logger(configure(None, []))
    callback.init_callback(model)
    for _ in range(2):
        callback.on_step()
    with np.load(tmp_path / "evaluations.npz") as data:
        finals = np.array(data["final_losses"])
    assert finals.shape == (2, EPISODES)
    # the same deterministic policy on an env seeded alike, reset at each evaluation's start as SB3's
    # evaluate_policy does: the distance (m) at each episode's last step
    env, expected = _env(), []
    for evaluation in range(2):
        obs = env.reset()
        while len(expected) < (evaluation + 1) * EPISODES:
            obs, _, done, infos = env.step(model.predict(obs, deterministic=True)[0])
            if done[0]:
                expected.append(infos[0]["reward_terms"]["distance"])
    np.testing.assert_allclose(finals.reshape(-1), expected, rtol=1e-12)
    assert (finals > 0.0).all()


def test_a_median_error_target_is_timed_where_both_conditions_first_hold(tmp_path: Path) -> None:
    evaluations = tmp_path / "evaluations.npz"
    np.savez(evaluations, timesteps=np.array([1000, 2000, 3000]), results=np.zeros((3, 4)),
             ep_lengths=np.ones((3, 4)), successes=np.array([[1, 1, 1, 1], [1, 1, 1, 1], [1, 1, 1, 0]]),
             final_losses=np.array([[0.003, 0.003, 0.001, 0.003], [0.001, 0.002, 0.003, 0.001],
                                    [0.001, 0.001, 0.001, 0.001]]))
    run = SimpleNamespace(evaluations=evaluations,
                          read_timing=lambda: {"segments": [{"start_step": 0, "end_step": 3000, "wall_s": 300.0}]})
    row = Row("p", "position", "scratch", "label", "success", 0.95, max_median_error=0.002)
    # 1000: all succeed, median 3 mm; 2000: all succeed, median 1.5 mm; 3000: 75 % succeed
    assert time_to_target(run, row) == 200.0
    assert time_to_target(run, Row("p", "position", "scratch", "label", "success", 0.95)) == 100.0
    assert time_to_target(run, Row("p", "position", "scratch", "label", "success", 0.95,
                                   max_median_error=0.0005)) is None
    np.savez(evaluations, timesteps=np.array([1000]), results=np.zeros((1, 4)), ep_lengths=np.ones((1, 4)),
             successes=np.ones((1, 4)))  # a run from before the final errors were kept: not timed
    assert time_to_target(run, row) is None


#: no more gradient steps than a smoke test needs
TINY = {"learning_starts": 50, "batch_size": 16, "buffer_size": 2000, "policy_kwargs": {"net_arch": [8]}}


CELL = Cell("position", "scratch", "sac", 0)


def _train(log_dir: Path, stop: dict[str, object], steps: int = 600) -> RunFolder:
    """A run of CELL laid out as the learning benchmark lays it out under ``log_dir``."""
    hyper = {**TINY, "n_timesteps": steps, "callback": [{"tasks.training.callbacks.StopAtTarget": stop}]}
    path = train("position", "sac", seed=0, log_dir=cell_dir(log_dir, CELL), hyper_overrides=hyper, recipe="scratch",
                 progress_bar=False, rerun=False, env_overrides={"max_episode_steps": 40})
    return RunFolder.open(path)


def test_a_run_stops_at_the_first_evaluation_that_meets_its_target_and_is_complete(tmp_path: Path) -> None:
    run = _train(tmp_path / "met", {"success": 0.0, "eval_freq": 200, "eval_episodes": 2})
    args = run.read_args()
    assert args["stopped_at_target"] == {"steps": 200, "budget": 600} and args["steps"] == 200
    assert args["eval_episodes"] == 2  # the recipe's evaluations, not the caller's default
    assert run.latest_checkpoint().steps == 200 and run.read_timing()["num_timesteps"] == 200
    with np.load(run.evaluations) as data:  # the recipe's schedule: one evaluation of 2 episodes, at 200 steps
        assert data["timesteps"].tolist() == [200] and data["final_losses"].shape == (1, 2)
    assert stopped_at_target(run) and run_total(run, 600) == 200 and run_budget(run, 600) == 600
    # the learning benchmark: complete at the budget of 600 (not resumed), off budget against another
    assert status_of(tmp_path / "met", CELL, 600)[0] == "complete"
    assert status_of(tmp_path / "met", CELL, 800)[0] == "off budget"
    # a target no evaluation meets: the run trains to its budget, evaluated every 200 steps
    run = _train(tmp_path / "missed", {"success": 1.0, "median_error": 1e-9, "eval_freq": 200, "eval_episodes": 2})
    assert "stopped_at_target" not in run.read_args() and run.latest_checkpoint().steps == 600
    assert not stopped_at_target(run) and run_budget(run, 600) == 600
    with np.load(run.evaluations) as data:
        assert data["timesteps"].tolist() == [200, 400, 600]


def test_the_stop_rule_reads_success_and_the_median_final_error() -> None:
    rule = StopAtTarget(success=1.0, median_error=0.0015)
    assert rule.met([1.0, 1.0, 1.0], [0.001, 0.002, 0.0012])  # median 1.2 mm
    assert not rule.met([1.0, 1.0, 1.0], [0.001, 0.002, 0.0016])  # median 1.6 mm
    assert not rule.met([1.0, 1.0, 0.0], [0.001, 0.001, 0.001])  # 67 % success
    assert not rule.met([1.0], [])  # no final errors kept: not judged met
    assert StopAtTarget(success=0.95).met([1.0] * 19 + [0.0], [])
    for kwargs, needle in (({"success": 1.5}, "success must be a number in"),
                           ({"success": 1.0, "median_error": 0.0}, "median_error must be a positive"),
                           ({"success": 1.0, "eval_freq": 0}, "eval_freq must be an integer")):
        with pytest.raises(ValueError, match=needle):
            StopAtTarget(**kwargs)


def test_the_gate_skips_evaluations_while_the_training_episodes_mostly_fail(tmp_path: Path) -> None:
    from collections import deque

    gated = StopAtTarget(success=1.0, gate=0.5)
    assert not gated.worth_evaluating(SimpleNamespace(ep_success_buffer=deque([1.0] * 19)))  # under 20 episodes
    assert not gated.worth_evaluating(SimpleNamespace(ep_success_buffer=deque([0.0] * 11 + [1.0] * 9)))
    assert gated.worth_evaluating(SimpleNamespace(ep_success_buffer=deque([0.0] * 30 + [1.0] * 10 + [0.0] * 10)))
    assert StopAtTarget(success=1.0).worth_evaluating(SimpleNamespace(ep_success_buffer=deque()))
    with pytest.raises(ValueError, match="gate must be a number in"):
        StopAtTarget(success=1.0, gate=2.0)
    # a gate the untrained policy never opens: no evaluation falls, so none stops the run, which trains to its
    # budget (the same target without the gate stops it at the first evaluation)
    run = _train(tmp_path / "gated", {"success": 0.0, "eval_freq": 200, "eval_episodes": 2, "gate": 1.0})
    assert "stopped_at_target" not in run.read_args() and run.latest_checkpoint().steps == 600
    assert not run.evaluations.exists()
