"""The observation layout, the scene, and a new task added without touching the viewers."""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from conftest import make

from magman_env.layout import ABSENT, ObservationLayout, observation_layout
from magman_env.palette import GOAL, rotate
from magman_env.wrappers import HistoryStack, MeasurementNoise, VariableObjects


def test_frame_layout_names_the_columns() -> None:
    env = make("MagMan/Position-v0", n_objects=2)
    layout = observation_layout(env)
    assert layout.columns == ("x", "y", "vx", "vy", "goal_x", "goal_y")
    assert (layout.frame_size, layout.size, layout.n_frames) == (12, 12, 1)
    assert layout.column("goal_y") == 5
    with pytest.raises(KeyError, match="goal_x"):
        observation_layout(make("MagMan/Shaping-v0")).column("goal_x")


@pytest.mark.parametrize("history", [0, 2])
def test_per_object_split_of_a_delayed_stack_matches_the_true_positions(history: int) -> None:
    """delay 2 (and a HistoryStack of 2 around it): every frame of the stack, split per object, holds the
    true positions of the step it measured, the absent objects read ABSENT, and the actions sit between."""
    k = 2
    env: gym.Env = VariableObjects(make(n_objects=3, delay=k, simulate_dynamics=False), 2, 2)
    if history:
        env = HistoryStack(env, k=history)
    layout = observation_layout(env)
    assert layout.size == env.observation_space.shape[0]
    assert layout.n_frames == (k + 1) * (history + 1)
    obs, info = env.reset(seed=1)
    truth, actions = [info["true_positions"]] * (k + history + 1), []
    rng = np.random.default_rng(0)
    for _ in range(6):
        a = rng.uniform(-0.1, 0.1, 6).astype(np.float32)
        obs, _, _, _, info = env.step(a)
        truth.append(info["true_positions"])
        actions.append(a)
    present = info["active"]
    np.testing.assert_array_equal(layout.present(obs), present)
    frames = layout.frames(obs)
    # frame j of the inner delay stack of history entry h measured step n - k - (k - j) - (history - h)
    n = len(truth) - 1
    for h in range(history + 1):
        for j in range(k + 1):
            step = n - k - (k - j) - (history - h)
            got = frames[h * (k + 1) + j]
            np.testing.assert_allclose(got[present, :2], truth[step][present], atol=1e-7)
            assert np.all(got[~present] == ABSENT)
    np.testing.assert_allclose(layout.positions(obs)[present], truth[n - k][present], atol=1e-7)
    np.testing.assert_allclose(layout.actions(obs)[-1], actions[-1] if history else actions[-1], atol=1e-7)


def test_stacked_layout_and_interleave_agree() -> None:
    inner = ObservationLayout.frame(2, ("x", "y")).stacked(1, 3)
    outer = inner.stacked(1, 5)
    frames = [np.full(4, 10.0 * i) for i in range(4)]
    inner_obs = [ObservationLayout.interleave(frames[2 * i:2 * i + 2], [np.full(3, -1.0 - i)]) for i in range(2)]
    obs = ObservationLayout.interleave(inner_obs, [np.full(5, 7.0)])
    assert obs.size == outer.size == 2 * (4 + 3 + 4) + 5
    np.testing.assert_array_equal(outer.frames(obs)[:, 0, 0], [0.0, 10.0, 20.0, 30.0])
    assert [a[0] for a in outer.actions(obs)] == [-1.0, 7.0, -2.0]
    mask = outer.position_mask()
    assert mask.sum() == 16 and np.all(obs[mask] >= 0)


def test_measurement_noise_and_pid_read_the_published_layout() -> None:
    with pytest.raises(ValueError, match="without delay"):
        MeasurementNoise(make(delay=1))
    from magman_env.control import PIDController

    env = HistoryStack(make(n_objects=2, simulate_dynamics=False), k=2)
    obs, _ = env.reset(seed=0, options={"goals": [[0.1, 0.1], [0.05, 0.15]]})
    pid = PIDController()
    pid.reset(env)
    z, present, goals = pid._latest(obs)
    np.testing.assert_allclose(goals, [[0.1, 0.1], [0.05, 0.15]], atol=1e-7)
    assert present.all()


def test_scene_is_a_snapshot_of_the_step() -> None:
    env = make("MagMan/CoilForce-v0", objects=["ball15", "triangle"]).unwrapped
    env.reset(seed=0)
    first = env.scene
    env.step(env.action_space.sample())
    assert env.scene is not first and env.scene.step == 1 and first.step == 0
    np.testing.assert_array_equal(env.scene.positions, env.engine.positions)
    np.testing.assert_array_equal(env.scene.desired_forces, env.desired)
    assert env.scene.coils_mode and env.scene.goals is None and env.scene.requested_forces is None
    tri = env.world.bodies[1]
    np.testing.assert_allclose(env.scene.outlines()[0], rotate(tri.local_vertices, env.engine.angles[1],
                                                               env.engine.positions[1]))
    with pytest.raises(AttributeError):
        env.scene.step = 5  # frozen


def test_a_new_task_needs_no_viewer_edit(tmp_path: Path) -> None:
    pytest.importorskip("rerun")
    from magman_env.control import PIDController
    from magman_env.rerun_view import read_recording, record_episode

    if "MagManExample/Gather-v0" not in gym.registry:
        gym.register("MagManExample/Gather-v0", entry_point="example_task:GatherEnv", max_episode_steps=200)
    env = gym.make("MagManExample/Gather-v0", n_objects=3, render_mode="rgb_array")
    pid = PIDController()
    rewards = record_episode(env, None, tmp_path / "g.rrd", seed=0)
    rows = read_recording(tmp_path / "g.rrd")
    assert "/arena/goals" in rows and len(rewards) == 200
    obs, info = env.reset(seed=0)
    frame = env.render()
    goal_px = (np.abs(frame.astype(int) - np.array(GOAL)).max(axis=2) <= 2).sum()
    assert goal_px > 10  # the goal marker, drawn by the unchanged renderer
    pid.reset(env)
    start = info["reward_terms"]["distance"]
    for _ in range(150):
        obs, _, _, _, info = env.step(pid(obs))
    assert info["reward_terms"]["distance"] < 0.5 * start
