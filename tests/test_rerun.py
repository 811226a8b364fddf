"""Rerun recordings read back with ``rerun.chunk.RrdReader``: the entities, the counts, the values."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from conftest import make

pytest.importorskip("rerun")

from magman_env.rerun_view import read_recording, record_episode  # noqa: E402


def scalars(rows: list[dict]) -> list[float]:
    return [r["Scalars:scalars"][0] for r in rows if "Scalars:scalars" in r]


def test_episode_recording_matches_the_episode(tmp_path: Path) -> None:
    env = make("MagMan/Position-v0", n_objects=3)
    path = tmp_path / "ep.rrd"
    infos, rewards = [], []

    class Policy:
        def __call__(self, obs: np.ndarray) -> np.ndarray:
            return env.action_space.sample()

    # run the same episode twice: once recorded, once to collect what it returned
    env.action_space.seed(0)
    recorded = record_episode(env, Policy(), path, seed=4)
    env.action_space.seed(0)
    obs, _ = env.reset(seed=4)
    while True:
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        infos.append(info)
        rewards.append(reward)
        if terminated or truncated:
            break
    assert recorded == rewards
    rows = read_recording(path)
    for entity in ("/arena/walls", "/arena/coils", "/arena/balls", "/arena/goals", "/arena/forces/exerted",
                   "/arena/forces/requested", "/reward/total", "/reward/distance", "/reward/action"):
        assert entity in rows, entity
    balls = [r for r in rows["/arena/balls"] if "Points2D:positions" in r]
    assert len(balls) == len(rewards)  # one frame per step
    assert all(len(r["Points2D:positions"]) == 3 for r in balls)  # one point per object
    logged = np.array([r["Points2D:positions"] for r in balls])
    np.testing.assert_allclose(logged, np.array([i["true_positions"] for i in infos]), rtol=1e-6, atol=1e-7)
    np.testing.assert_allclose(balls[0]["Points2D:radii"], [0.0075] * 3, rtol=1e-6)
    np.testing.assert_allclose(scalars(rows["/reward/total"]), rewards, rtol=1e-12)
    np.testing.assert_allclose(scalars(rows["/reward/distance"]), [i["reward_terms"]["distance"] for i in infos])
    steps = [r["step"] for r in balls]
    assert steps == list(range(len(rewards)))
    sim = [r["sim_time"] for r in balls]
    np.testing.assert_allclose(np.array(sim) / 1e9, [i["time"] for i in infos], rtol=1e-9)


def test_shaping_recording_has_density_beside_target(tmp_path: Path) -> None:
    env = make("MagMan/Shaping-v0", simulate_dynamics=False)
    record_episode(env, None, tmp_path / "s.rrd", seed=0)
    rows = read_recording(tmp_path / "s.rrd")
    assert "/density/target" in rows and len(rows["/density/current"]) == 200 // 10
    assert len(rows["/arena/balls"][0]["Points2D:positions"]) == 10


def test_coil_force_recording_has_currents_and_forces(tmp_path: Path) -> None:
    env = make("MagMan/CoilForce-v0", objects=["ball15", "triangle"])
    record_episode(env, None, tmp_path / "c.rrd", seed=0)
    rows = read_recording(tmp_path / "c.rrd")
    for entity in ("/arena/forces/desired", "/arena/forces/exerted", "/coil_currents", "/arena/polygons/0",
                   "/arena/polygon_balls"):
        assert entity in rows, entity
    coils = [r for r in rows["/arena/coils"] if "Boxes2D:colors" in r and "step" in r]
    assert len(coils) == 100 and len(coils[0]["Boxes2D:colors"]) == 64
    assert len(rows["/arena/polygon_balls"][0]["Points2D:positions"]) == 3


def test_render_mode_rerun_streams_every_step(tmp_path: Path) -> None:
    path = tmp_path / "live.rrd"
    env = make("MagMan/Mixing-v0", render_mode="rerun", rerun_save=str(path), simulate_dynamics=False)
    env.reset(seed=0)
    rewards = [env.step(env.action_space.sample())[1] for _ in range(7)]
    env.close()
    rows = read_recording(path)
    np.testing.assert_allclose(scalars(rows["/reward/total"]), rewards)
    colours = set(rows["/arena/balls"][0]["Points2D:colors"])  # packed RGBA
    assert len(colours) == 2  # red and blue groups


def test_training_writes_one_recording_per_run(tmp_path: Path) -> None:
    pytest.importorskip("stable_baselines3")
    from tasks.training.train import train

    run = train("shaping-nodyn", "sac", seed=0, steps=450, log_dir=tmp_path, eval_freq=200, eval_episodes=1,
                progress_bar=False, hyper_overrides={"learning_starts": 300, "batch_size": 16, "buffer_size": 1000,
                                                     "policy_kwargs": {"net_arch": [16]}}, recipe="scratch")
    rows = read_recording(run / "recording.rrd")
    evals = [r for r in rows["/eval/arena/balls"] if "Points2D:positions" in r]
    assert len(evals) == 3 * 200  # evaluations at 200 and 400 steps and at the end, 200 steps each
    assert sorted({r["train_step"] for r in evals}) == [200, 400, 450]
    rewards = scalars(rows["/train/episode_reward"])
    assert len(rewards) == 2  # two finished training episodes
    monitor = np.genfromtxt(run / "0.monitor.csv", delimiter=",", skip_header=2, usecols=0)
    np.testing.assert_allclose(sorted(rewards), sorted(np.atleast_1d(monitor)), rtol=1e-5)
    assert "/train/actor_loss" in rows


def test_density_images_are_y_up_and_the_reward_kernels(tmp_path: Path) -> None:
    """Balls in the lower-left corner are hot in the image's lower-left (row 0 is y = height), and the image
    is the shaping reward's kernel density (rewards.kernels) on the pixel grid."""
    from magman_env.rerun_view import EpisodeRecorder, new_stream
    from rewards.kernels import GaussianSet

    env = make("MagMan/Shaping-v0", simulate_dynamics=False)
    env.reset(seed=0)
    recorder = EpisodeRecorder(env, new_stream(tmp_path / "d.rrd", env=env))
    recorder.begin()
    corner = np.array([[0.02 + 0.016 * (k % 5), 0.02 + 0.016 * (k // 5)] for k in range(10)])
    image = recorder.density_image(corner)
    n = image.shape[0]
    row, col = np.unravel_index(np.argmax(image), image.shape)
    assert row > 3 * n // 4 and col < n // 2
    x = (np.arange(n) + 0.5) * 0.2 / n
    np.testing.assert_allclose(image[::-1], GaussianSet.balls(corner, 0.04).evaluate(x, x))
    recorder.stream.disconnect()
