"""The periodic evaluations keep each episode's final metric (``final_losses``), and a target on the median final
error is timed from it (issue 31: time to "95 % success and median final error <= 2 mm")."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import numpy as np
from stable_baselines3 import SAC
from stable_baselines3.common.logger import configure
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import DummyVecEnv

from tasks.catalogue.tasks import get_task
from tasks.learning.matrix import Row
from tasks.learning.runner import time_to_target
from tasks.training.callbacks import RunEvalCallback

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
