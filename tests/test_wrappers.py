"""Wrappers: their spaces match what they emit, and they do what they say."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from conftest import make
from gymnasium.utils.env_checker import check_env

from magman_env.wrappers import (
    CoilPatch,
    HistoryStack,
    MeasurementNoise,
    ReplayStarts,
    StartCurriculum,
    VariableObjects,
)


def stacks(env_id: str) -> list[gym.Env]:
    many = {} if "Mixing" in env_id else {"n_objects": 4}  # mixing has 5 + 5 balls already
    return [
        VariableObjects(make(env_id, **many), 2),
        HistoryStack(make(env_id, share_velocity=False), k=2),
        MeasurementNoise(make(env_id), std=0.0007),
        StartCurriculum(make(env_id), sigma=0.03),
        ReplayStarts(make(env_id), seeds=[7, 11], share=0.5),
        HistoryStack(MeasurementNoise(VariableObjects(make(env_id, share_velocity=False, **many), 1, 3)), k=3),
    ]


def test_wrapper_stacks_pass_the_env_checker(env_id: str) -> None:
    for env in stacks(env_id):
        check_env(env)
        obs, _ = env.reset(seed=0)
        assert env.observation_space.contains(obs)
        for _ in range(3):
            obs, *_ = env.step(env.action_space.sample())
            assert env.observation_space.contains(obs) and obs.dtype == np.float32


def test_history_stack_interleaves_observations_and_actions() -> None:
    env = HistoryStack(make(share_velocity=False, simulate_dynamics=False), k=2)
    raw = []
    obs, _ = env.reset(seed=0)
    raw.append(obs[-4:].copy())
    actions = [np.array([0.1, 0.0], np.float32), np.array([0.0, -0.1], np.float32), np.array([0.2, 0.2], np.float32)]
    for a in actions:
        obs, *_ = env.step(a)
        raw.append(obs[-4:].copy())
    np.testing.assert_allclose(obs[0:4], raw[-3])
    np.testing.assert_allclose(obs[4:6], actions[-2])
    np.testing.assert_allclose(obs[6:10], raw[-2])
    np.testing.assert_allclose(obs[10:12], actions[-1])


def test_measurement_noise_changes_only_present_positions() -> None:
    env = MeasurementNoise(VariableObjects(make(n_objects=3, simulate_dynamics=False), 1, 2), std=0.001)
    obs, info = env.reset(seed=1)
    frame = obs.reshape(3, 6)
    active = info["active"]
    assert np.all(frame[~active] == -1.0)
    err = frame[active, :2] - info["true_positions"][active]
    assert np.all(np.abs(err) > 0) and np.all(np.abs(err) < 0.006)
    np.testing.assert_allclose(frame[active, 2:4], 0.0)


def test_curriculum_widens_on_success_and_on_request() -> None:
    env = StartCurriculum(make(simulate_dynamics=False), sigma=0.002, growth=2.0, successes_to_widen=1)
    starts = []
    for seed in range(20):
        _, info = env.reset(seed=seed)
        starts.append(info["true_positions"][0])
    assert np.abs(np.array(starts) - 0.1).max() < 0.012
    env.reset(seed=0, options={"goals": [[0.1, 0.1]], "starting_positions": [[0.1, 0.1]]})
    _, _, terminated, _, info = env.step(np.zeros(2))
    assert terminated and info["is_success"] and env.sigma == pytest.approx(0.004)
    env.set_sigma(0.05)
    assert env.unwrapped.start_std == 0.05 and env.unwrapped.config["start_std"] is None  # set by method
    env.set_sigma(10.0)
    assert env.sigma == pytest.approx(0.1)  # capped at sigma_max


def test_replay_starts_replays_its_seeds_and_passes_given_ones_on() -> None:
    plain = make(n_objects=3)
    start = {s: plain.reset(seed=s)[0] for s in (5, 7, 11)}
    always = ReplayStarts(make(n_objects=3), seeds=[7, 11], share=1.0)
    obs, info = always.reset(seed=5)  # a given seed: the task's own episode
    np.testing.assert_array_equal(obs, start[5])
    replayed = []
    for _ in range(6):
        obs, info = always.reset()
        replayed.append(info["replayed_seed"])
        np.testing.assert_array_equal(obs, start[info["replayed_seed"]])
    assert set(replayed) == {7, 11}
    never = ReplayStarts(make(n_objects=3), seeds=[7], share=0.0)
    never.reset(seed=5)
    fresh = [never.reset() for _ in range(3)]
    assert all(info["replayed_seed"] is None for _, info in fresh)
    assert not np.array_equal(fresh[0][0], fresh[1][0])
    again = ReplayStarts(make(n_objects=3), seeds=[7], share=0.0)
    again.reset(seed=5)  # the same given seed: the same fresh episodes after it
    np.testing.assert_array_equal(again.reset()[0], fresh[0][0])


@pytest.mark.parametrize("kwargs", [{"seeds": []}, {"seeds": [1, -2]}, {"seeds": [1], "share": 1.5}])
def test_replay_starts_rejects_bad_arguments(kwargs: dict) -> None:
    with pytest.raises(ValueError, match="ReplayStarts"):
        ReplayStarts(make(n_objects=1), **kwargs)


def test_variable_objects_rejects_bad_bounds() -> None:
    with pytest.raises(ValueError, match="min_objects"):
        VariableObjects(make(n_objects=2), 3)


def test_variable_mixing_keeps_half_of_each_group() -> None:
    """Mixing with a random count draws half red and half blue (4-20 of 10 + 10), each group uniformly."""
    env = gym.make("MagMan/Mixing-v0", simulate_dynamics=False, n_red=10, n_blue=10)
    env = VariableObjects(env, min_objects=4)
    seen_counts, seen_red = set(), set()
    for seed in range(40):
        env.reset(seed=seed)
        groups = env.unwrapped.groups
        n = len(groups)
        assert 4 <= n <= 20 and int((groups == 0).sum()) == n // 2 and int((groups == 1).sum()) == n - n // 2
        seen_counts.add(n)
        seen_red.update(int(i) for i in env.unwrapped.active_idx[groups == 0])
    assert len(seen_counts) > 8 and seen_red == set(range(10))  # counts vary; every red ball takes part
    uneven = gym.make("MagMan/Mixing-v0", simulate_dynamics=False, n_red=2, n_blue=8).unwrapped
    uneven.reset(seed=0, options={"min_objects": 9, "max_objects": 9})
    assert sorted(uneven.groups.tolist()) == [0, 0, 1, 1, 1, 1, 1, 1, 1]  # red has only 2: blue takes the rest


def _coil_arena(size: int = 2) -> tuple[gym.Env, np.ndarray]:
    env = CoilPatch(make("MagMan/CoilForce-v0", resample_every_step=True), size=size)
    return env, env.unwrapped.arrays[0].positions


@pytest.mark.parametrize("size", [1, 2, 3, 4])
def test_coil_patch_follows_the_ball_and_drives_only_its_coils(size: int) -> None:
    env, coils = _coil_arena(size)
    check_env(env)
    obs, _ = env.reset(seed=3)
    base = env.unwrapped
    for _ in range(40):
        ball = base.engine.positions[0].copy()
        patch = coils[env.patch]
        # the patch is the size x size block of coils nearest the ball, shifted inwards at the edges
        assert len(np.unique(patch[:, 0])) == size and len(np.unique(patch[:, 1])) == size
        for axis in (0, 1):
            centres = np.unique(coils[:, axis])
            picked = np.unique(patch[:, axis])
            best = min((centres[k:k + size] for k in range(len(centres) - size + 1)),
                       key=lambda w: (np.abs(w - ball[axis]).max(), w[0]))
            assert np.abs(picked - ball[axis]).max() <= np.abs(best - ball[axis]).max() + 1e-12
        np.testing.assert_allclose(obs[:2], ball - patch.mean(axis=0), atol=1e-6)
        np.testing.assert_allclose(obs[2:], base.desired[0], rtol=1e-6)
        action = env.action_space.sample()
        obs, _, _, _, info = env.step(action)
        currents = base.actuation.current_vector
        np.testing.assert_allclose(currents[info["coil_patch"]], action, rtol=1e-6)
        assert np.all(np.delete(currents, info["coil_patch"]) == 0.0)


def test_the_allocator_answers_through_the_patch_and_the_question_is_the_same_in_every_cell() -> None:
    from magman_env.control.allocation import CoilForceAllocator, CurrentAllocator
    from magman_env.physics.coil_model import field_gain

    env, coils = _coil_arena(2)
    policy = CoilForceAllocator()
    obs, _ = env.reset(seed=5)
    policy.reset(env)
    errors = []
    for _ in range(60):
        obs, _, _, _, info = env.step(policy(obs))
        errors.append(info["reward_terms"]["relative_force_error"])
    assert np.median(errors) < 0.01
    # the same offset in two inner cells: the same currents exert the same force (the full grid's force law)
    base = env.unwrapped
    full = CurrentAllocator(base.arrays)
    offset, currents = np.array([0.004, -0.007]), np.array([0.1, 0.3, 0.0, 0.44])
    forces = []
    for cell in ((2, 3), (5, 1)):
        patch = np.array([(cell[1] + r) * 8 + cell[0] + c for r in (0, 1) for c in (0, 1)])
        ball = coils[patch].mean(axis=0) + offset
        u = np.zeros(len(coils))
        u[patch] = field_gain(currents) ** 2
        forces.append(full.force_matrix(ball[None], base.world.c, base.world.d) @ u)
    np.testing.assert_allclose(forces[0], forces[1], rtol=1e-9)


def test_coil_patch_refuses_what_it_cannot_drive() -> None:
    with pytest.raises(ValueError, match="coils mode"):
        CoilPatch(make("MagMan/Position-v0"))
    with pytest.raises(ValueError, match="one ball"):
        CoilPatch(make("MagMan/CoilForce-v0", n_objects=2))
    with pytest.raises(ValueError, match="no delay"):
        CoilPatch(make("MagMan/CoilForce-v0", delay=2))
    with pytest.raises(ValueError, match="size must be"):
        CoilPatch(make("MagMan/CoilForce-v0"), size=9)
    env, _ = _coil_arena(2)
    env.reset(seed=0)
    with pytest.raises(ValueError, match="shape"):
        env.step(np.zeros(64, dtype=np.float32))
