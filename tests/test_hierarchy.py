"""The planner hierarchy (magman_env.control.hierarchy): target tracking, the no-dynamics <-> dynamics action
mapping, composition with delay, noise and variable object counts, the env checker, the catalogue tasks and
the transfer of a planner trained without dynamics."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
import yaml
from gymnasium.utils.env_checker import check_env

import magman_env  # noqa: F401
from magman_env.control.allocation import ForceToCurrent
from magman_env.control.hierarchy import GradientFlowPlanner, HierarchicalAction
from magman_env.layout import ABSENT, observation_layout
from magman_env.physics.constants import KINEMATIC_GAIN
from magman_env.wrappers import HistoryStack, MeasurementNoise, VariableObjects
from tasks.catalogue.tasks import HIER_DECISIONS, HIER_HOLD, get_task


def _nodyn(n: int = 10, **kw: object) -> gym.Env:
    return gym.make("MagMan/Shaping-v0", simulate_dynamics=False, n_objects=n, **kw)


def _hier(mode: str = "coils", n: int = 10, hold: int = 10, **kw: object) -> HierarchicalAction:
    return HierarchicalAction(gym.make("MagMan/Shaping-v0", simulation_mode=mode, n_objects=n, **kw), hold=hold)


def test_action_space_is_the_no_dynamics_envs() -> None:
    nodyn, hier = _nodyn(), _hier()
    assert hier.action_space == nodyn.action_space
    assert hier.observation_space.shape == nodyn.observation_space.shape
    assert observation_layout(hier).columns == observation_layout(nodyn).columns
    assert isinstance(hier.env, ForceToCurrent)  # coils mode: through the allocator
    assert hier.gain == KINEMATIC_GAIN == 0.025


@pytest.mark.parametrize("mode", ["forces", "coils"])
def test_planner_action_moves_balls_where_the_no_dynamics_env_would(mode: str) -> None:
    """Same start, the same planner actions: after each hold the balls stand within a few mm of where the
    no-dynamics env puts them (each decision compared from the dynamics env's own positions)."""
    nodyn, hier = _nodyn(), _hier(mode)
    obs_n, _ = nodyn.reset(seed=3)
    obs_h, _ = hier.reset(seed=3)
    np.testing.assert_allclose(obs_h[:2], obs_n[:2])
    planner = GradientFlowPlanner()
    planner.reset(hier)
    errors = []
    for _ in range(8):
        action = planner(obs_h)
        assert np.abs(action).max() > 0.1  # real moves, near the 5 mm reach
        nodyn.unwrapped.engine.positions[:] = hier.unwrapped.engine.positions  # the same state before
        obs_n, *_ = nodyn.step(action)
        obs_h, *_ = hier.step(action)
        gap = observation_layout(hier).positions(obs_h) - observation_layout(nodyn).positions(obs_n)
        errors.append(np.hypot(gap[:, 0], gap[:, 1]))
    errors_mm = np.array(errors) * 1e3
    assert np.median(errors_mm) < 1.5 and errors_mm.max() < 4.0, errors_mm.max()


def test_target_tracking_of_a_single_ball() -> None:
    """A held target displacement of (+5, -3) mm is reached within 1 mm and the targets are reported."""
    env = _hier("forces", n=1, hold=25)
    obs, info = env.reset(seed=0)
    start = env.unwrapped.engine.positions[0].copy()
    np.testing.assert_allclose(info["targets"][0], start)
    action = np.array([0.2, -0.12], dtype=np.float32)  # 0.025 m/N x a = (5, -3) mm
    obs, reward, _, _, info = env.step(action)
    want = start + KINEMATIC_GAIN * action
    np.testing.assert_allclose(info["targets"][0], want, atol=1e-9)
    assert info["hold_steps"] == 25
    assert np.hypot(*(env.unwrapped.engine.positions[0] - want)) < 1e-3
    # kinematic velocities: displacement since the previous decision / 20 ms, like the no-dynamics env
    np.testing.assert_allclose(obs[2:4], np.clip((obs[:2] - start) / 0.02, -0.25, 0.25), atol=1e-5)
    # the action is clipped to the no-dynamics reach
    obs, *_ = env.step(np.array([5.0, 0.0], dtype=np.float32))
    assert env.targets[0, 0] - env.pid.predicted[0, 0] <= 0.005 + 1e-3


class _RecordRewards(gym.Wrapper):
    def step(self, action):  # type: ignore[no-untyped-def]
        out = self.env.step(action)
        self.rewards.append(out[1])
        return out


def test_reward_is_the_sum_over_the_hold() -> None:
    inner = _RecordRewards(gym.make("MagMan/Shaping-v0"))
    inner.rewards = []
    env = HierarchicalAction(inner, hold=4)
    env.reset(seed=1)
    _, reward, _, _, info = env.step(np.full(20, 0.1, dtype=np.float32))
    assert len(inner.rewards) == info["hold_steps"] == 4
    assert reward == pytest.approx(sum(inner.rewards))
    assert info["reward_terms"] == inner.env.unwrapped._reward_terms() or "density" in info["reward_terms"]
    inner.rewards = []
    mean = HierarchicalAction(inner, hold=4, reward="mean")
    mean.reset(seed=1)
    _, reward, _, _, info = mean.step(np.full(20, 0.1, dtype=np.float32))
    assert len(inner.rewards) == 4 and reward == pytest.approx(sum(inner.rewards) / 4)  # the same held steps


def test_hold_stops_at_the_episode_end() -> None:
    env = HierarchicalAction(gym.make("MagMan/Shaping-v0", max_episode_steps=25), hold=10)
    env.reset(seed=0)
    steps = []
    for _ in range(3):
        *_, truncated, info = env.step(env.action_space.sample())
        steps.append(info["hold_steps"])
    assert steps == [10, 10, 5] and truncated


@pytest.mark.parametrize("noise", ["env", "wrapper"])
def test_composes_with_delay_noise_and_variable_objects(noise: str) -> None:
    if noise == "env":  # 40 ms delay and 0.7 mm camera noise inside the env
        base = gym.make("MagMan/Shaping-v0", simulation_mode="coils", n_objects=10, delay=2,
                        position_error_std=0.0007)
    else:  # the noise wrapper (no delay)
        base = MeasurementNoise(gym.make("MagMan/Shaping-v0", simulation_mode="coils", n_objects=10), std=0.0007)
    env = HierarchicalAction(VariableObjects(base, 4, 8), hold=10)
    nodyn = _nodyn()
    assert env.observation_space.shape == nodyn.observation_space.shape  # the delay stack is the PID's
    obs, info = env.reset(seed=5)
    present = observation_layout(env).present(obs)
    assert 4 <= present.sum() <= 8
    assert np.all(info["targets"][~present] == ABSENT)
    planner = GradientFlowPlanner()
    planner.reset(env)
    first = env.unwrapped.scene.positions.copy()
    loss0 = info["reward_terms"]["density"]
    for _ in range(6):
        obs, reward, _, _, info = env.step(planner(obs))
        assert env.observation_space.contains(obs)
        assert np.all(obs.reshape(10, 4)[~present] == ABSENT)
    assert info["reward_terms"]["density"] < loss0
    assert np.abs(env.unwrapped.scene.positions - first).max() > 0.01  # the present balls moved
    # a history stack on top sees the planner's actions
    stacked = HistoryStack(HierarchicalAction(gym.make("MagMan/Shaping-v0"), hold=2), k=2)
    obs, _ = stacked.reset(seed=0)
    assert obs.shape == (3 * 40 + 2 * 20,)


def test_show_targets_publishes_the_layout() -> None:
    env = HierarchicalAction(VariableObjects(gym.make("MagMan/Shaping-v0", n_objects=6), 3, 5), hold=3,
                             show_targets=True)
    layout = observation_layout(env)
    assert layout.columns == ("x", "y", "vx", "vy", "target_x", "target_y")
    obs, _ = env.reset(seed=2)
    obs, *_ = env.step(np.full(12, 0.2, dtype=np.float32))
    rows = layout.latest_frame(obs)
    present = layout.present(obs)
    np.testing.assert_allclose(rows[present][:, 4:6], env.targets[present], atol=1e-6)
    assert np.all(rows[~present] == ABSENT)


@pytest.mark.parametrize("kwargs", [{"show_targets": True}, {"velocities": "measured"}, {}])
def test_env_checker(kwargs: dict[str, object]) -> None:
    env = HierarchicalAction(gym.make("MagMan/Shaping-v0", simulation_mode="coils", n_objects=3).unwrapped,
                             hold=2, **kwargs)
    check_env(env, skip_render_check=True)


def test_bad_arguments() -> None:
    with pytest.raises(ValueError, match="hold"):
        HierarchicalAction(gym.make("MagMan/Shaping-v0"), hold=0)
    with pytest.raises(ValueError, match="velocities"):
        HierarchicalAction(gym.make("MagMan/Shaping-v0"), velocities="fast")
    with pytest.raises(ValueError, match="reward must be one of sum, mean"):
        HierarchicalAction(gym.make("MagMan/Shaping-v0"), reward="max")


def test_catalogue_tasks() -> None:
    for name in ("shaping-hier", "shaping-hier-real", "mixing-hier"):
        spec = get_task(name)
        env = spec.make()
        assert isinstance(env, HierarchicalAction) and env.unwrapped.coils_mode
        assert env.unwrapped.config["simulate_dynamics"]
        nodyn = get_task(name.replace("-real", "").replace("hier", "nodyn")).make()
        assert env.observation_space.shape == nodyn.observation_space.shape
        assert env.action_space == nodyn.action_space
        assert env.hold == HIER_HOLD
        assert env.env.get_wrapper_attr("_max_episode_steps") == HIER_HOLD * HIER_DECISIONS
    with open("zoo_configs/sac.yml") as fh:
        assert "MagManTask/shaping-hier-v0" in yaml.safe_load(fh)


def test_gradient_planner_through_the_hierarchy_is_scored() -> None:
    """The harness scores the gradient-flow planner on shaping-hier (coils mode, dynamics): one short episode."""
    from tasks.evaluation.evaluate import evaluate

    s = evaluate("shaping-hier", seeds=range(1000, 1001), max_episode_steps=150)
    assert s["policy"] == "GradientFlowPlanner" or s["policy"] == "planner"
    assert s["normalised_score"] > 0.3


def test_transfer_of_a_smoke_trained_planner(tmp_path) -> None:  # type: ignore[no-untyped-def]
    """A SAC planner trained a few hundred steps on shaping-nodyn is scored, unchanged, on shaping-hier through
    the agent path (``python -m tasks.cli evaluate --agent FOLDER --task shaping-hier``)."""
    import torch
    from stable_baselines3 import SAC

    from tasks.training.agent import evaluate_agent

    torch.set_num_threads(1)
    env = get_task("shaping-nodyn").make()
    model = SAC("MlpPolicy", env, learning_starts=100, buffer_size=1000, batch_size=32, seed=0,
                policy_kwargs={"net_arch": [32, 32]}, device="cpu")
    model.learn(200)
    model.save(tmp_path / "model.zip")
    (tmp_path / "config.yml").write_text(yaml.safe_dump({"MagManTask/shaping-nodyn-v0": {"policy": "MlpPolicy"}}))
    (tmp_path / "args.yml").write_text(yaml.safe_dump({"task": "shaping-nodyn", "algo": "sac", "seed": 0}))
    s = evaluate_agent(tmp_path, "shaping-hier", episodes=1, params={"max_episode_steps": 50})
    assert s["task"] == "shaping-hier" and s["episodes"] == 1
    assert np.isfinite(s["normalised_score"])
    assert s["episodes_detail"][0]["steps"] == 5  # 50 control steps = 5 decisions


def test_transfer_scores_a_variable_count_planner_at_the_hierarchical_tasks_count() -> None:
    """``benchmarks/transfer.py`` scores a planner taught over a range of counts (a ``VariableObjects`` task) on
    its own task at the hierarchical task's count (10 balls; mixing 5 + 5), and any other at its own."""
    from benchmarks import transfer

    assert transfer.variable_count("shaping-5to20-nodyn/dagger", "shaping-hier") == 10
    assert transfer.variable_count("mixing-4to20-nodyn/dagger-pairs", "mixing-hier") == 10
    assert transfer.variable_count("shaping-nodyn/dagger", "shaping-hier") is None
    assert {(s, t) for s, t, _ in transfer.TRANSFERS} >= {("shaping-5to20-nodyn/dagger", "shaping-hier"),
                                                         ("mixing-4to20-nodyn/dagger-pairs", "mixing-hier")}
    assert all(transfer.agent_dir(*s.split("/"), "sac").is_dir() for s, _, _ in transfer.TRANSFERS)
