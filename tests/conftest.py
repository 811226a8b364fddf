"""Shared helpers for the tests."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import magman_env


@pytest.fixture(params=magman_env.ENV_IDS)
def env_id(request: pytest.FixtureRequest) -> str:
    """Every registered id."""
    return request.param


def make(env_id: str = "MagMan/Position-v0", **kwargs: object) -> gym.Env:
    return gym.make(env_id, **kwargs)


def rollout(env: gym.Env, actions: np.ndarray, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Observations and true positions of a fixed action sequence."""
    obs, info = env.reset(seed=seed)
    observations, positions = [obs], [info["true_positions"]]
    for a in actions:
        obs, _, terminated, truncated, info = env.step(a)
        observations.append(obs)
        positions.append(info["true_positions"])
        if terminated or truncated:
            break
    return np.array(observations), np.array(positions)
