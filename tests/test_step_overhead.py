"""The cheap paths of a control step (issue 30) against the straightforward computations they replace.

Each fast path (small sums in Python, the running median, the disc tests
and scalar draws of the random placement, the float32 observation cast in one copy) must give what the plain
numpy code gives: equal where the arithmetic is the same, within rounding where only the order of additions
differs.
"""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest
import shapely

import magman_env  # noqa: F401  (registers the ids)
from magman_env.bodies import Ball
from magman_env.core import PLACEMENT_TRIES, ball_outline, outlines_clash
from magman_env.palette import rotate
from magman_env.physics import kernels
from magman_env.sensing import DelayLine
from rewards import squared_sum, total, weighted_sum
from rewards.position import PositionReward, balls_done, goal_distances

ROUNDING = 1e-13  # relative: what a different order of additions may change in a sum of a few hundred terms


@pytest.mark.parametrize("n", [0, 1, 7, 20, 64, 65, 1000])
def test_sums_match_numpy_within_rounding(n: int) -> None:
    rng = np.random.default_rng(n)
    x = rng.normal(size=n)
    assert abs(total(x) - float(x.sum())) <= ROUNDING * max(float(np.abs(x).sum()), 1e-300)
    a = rng.normal(size=(n, 3))
    assert abs(squared_sum(a) - float((a * a).sum())) <= ROUNDING * max(float((a * a).sum()), 1e-300)
    assert squared_sum(np.arange(n)) == float((np.arange(n) ** 2).sum())  # an integer array: numpy's own sum
    assert isinstance(total(x), float) and isinstance(squared_sum(a), float)


def test_weighted_sum_adds_as_sum_over_a_generator_did() -> None:
    rng = np.random.default_rng(1)
    for _ in range(200):
        terms = {f"t{k}": float(v) for k, v in enumerate(rng.normal(size=6) * 10.0 ** rng.integers(-8, 8, 6))}
        weights = {k: float(w) for k, w in zip(list(terms)[:4], rng.normal(size=4), strict=True)}
        assert weighted_sum(terms, weights) == float(sum(w * terms[k] for k, w in weights.items()))


def reference_position_terms(pos: np.ndarray, vel: np.ndarray, goals: np.ndarray, act: np.ndarray,
                             tolerance: float = 0.005, speed_tolerance: float = 0.01) -> dict[str, float]:
    """PositionReward's terms computed the plain way (hypot of the columns, numpy sums)."""
    delta = pos - goals
    dist = np.hypot(delta[:, 0], delta[:, 1])
    done = (dist < tolerance) & (np.hypot(vel[:, 0], vel[:, 1]) < speed_tolerance)
    n = len(pos)
    distance = float(dist.sum() / n)
    return {"distance": distance, "action": float((act * act).sum() / n), "ball_done": float(done.sum()),
            "all_done": float(done.all()),
            "finish_closeness": float(done.all()) * max(0.0, 1.0 - distance / tolerance)}


def test_position_terms_equal_the_plain_computation_on_random_states() -> None:
    rng = np.random.default_rng(2)
    reward = PositionReward()
    for trial in range(300):
        n = int(rng.integers(1, 25))
        goals = rng.uniform(0.0, 0.2, (n, 2))
        near = trial % 3 == 0  # a third of the states have every ball close to done
        pos = goals + rng.normal(0.0, 0.003 if near else 0.05, (n, 2))
        vel = rng.normal(0.0, 0.005 if near else 0.1, (n, 2))
        act = rng.normal(size=(n, int(rng.integers(1, 65))))
        want = reference_position_terms(pos, vel, goals, act)
        plain = reward.terms({"positions": pos, "velocities": vel, "goals": goals, "action_per_object": act})
        dist = goal_distances(pos, goals)
        done = balls_done(pos, vel, goals, distances=dist)
        given = reward.terms({"positions": pos, "velocities": vel, "goals": goals, "action_per_object": act,
                              "goal_distances": dist, "balls_done": done})
        counted = reward.terms({"positions": pos, "velocities": vel, "goals": goals, "action_per_object": act,
                                "goal_distances": dist, "balls_done": done, "goal_distance_total": total(dist),
                                "balls_done_count": int(np.count_nonzero(done))})
        for got in (plain, given, counted):
            assert list(got) == list(PositionReward.TERMS)
            for k, v in want.items():
                assert abs(got[k] - v) <= ROUNDING * max(abs(v), 1.0), (k, got[k], v)
        assert plain == given == counted


def plain_step_values(env: gym.Env, action: np.ndarray) -> tuple[np.ndarray, dict[str, float]]:
    """The frame (no noise, no delay) and the PositionReward terms of the env's present state, computed as the
    env did before issue 30: concatenated columns, fancy-indexed and repeated per-object actions."""
    u = env.unwrapped
    pos = np.clip(u.engine.positions, 0.0, [u.width, u.height])
    frame = np.full((u.n_total, u.observation_layout.per_object), -1.0)
    cols = [pos, u.engine.velocities] if u.config["share_velocity"] else [pos]
    frame[u.active_idx] = np.concatenate([*cols, u.goals], axis=1)
    n = len(u.active_idx)
    per_object = ((action / math.sqrt(n))[None, :].repeat(n, axis=0) if u.coils_mode
                  else action.reshape(u.n_total, 2)[u.active_idx])
    return frame.reshape(-1), reference_position_terms(u.engine.positions, u.engine.velocities, u.goals, per_object)


@pytest.mark.parametrize("kwargs", [{"simulate_dynamics": False, "n_objects": 20},
                                    {"simulate_dynamics": False, "n_objects": 20, "share_velocity": False},
                                    {"simulation_mode": "coils", "n_objects": 6},
                                    {"simulation_mode": "forces", "n_objects": 6}])
@pytest.mark.parametrize("subset", [False, True])
@pytest.mark.parametrize("path", ["numba", "numpy"])
def test_position_step_equals_the_plain_computation(kwargs: dict[str, object], subset: bool, path: str) -> None:
    with kernels.backend(path):  # the env's kernels (the progress test's sums among them), as built and reset
        env = gym.make("MagMan/Position-v0", **kwargs)
        assert (env.unwrapped._progress_kernel is not None) == (path == "numba")
        env.reset(seed=4, options={"min_objects": 2, "max_objects": 4} if subset else None)
        env.action_space.seed(4)
        previous = None
        for _ in range(25):
            action = env.action_space.sample()
            obs, reward, _, _, info = env.step(action)
            a = np.clip(action.astype(np.float64), env.action_space.low, env.action_space.high)
            frame, terms = plain_step_values(env, a)
            np.testing.assert_array_equal(obs, frame.astype(np.float32))
            assert set(info["reward_terms"]) == set(PositionReward.TERMS)
            for k, v in terms.items():
                assert abs(info["reward_terms"][k] - v) <= ROUNDING * max(abs(v), 1.0), (k, info["reward_terms"][k], v)
            want = sum(w * terms[k] for k, w in env.unwrapped.reward_weights.items())
            assert abs(reward - want) <= ROUNDING * max(abs(want), 1.0)
            assert obs.dtype == np.float32 and (previous is None or not np.shares_memory(obs, previous))
            for key in ("true_positions", "true_velocities", "coil_forces"):  # copies, not the env's own arrays
                assert not np.shares_memory(info[key], env.unwrapped.engine.positions)
                assert not np.shares_memory(info[key], env.unwrapped.engine.velocities)
            previous = obs
        env.close()


@pytest.mark.parametrize("delay", [0, 1, 3])
def test_delay_line_observation_is_the_stack_cast_to_float32(delay: int) -> None:
    rng = np.random.default_rng(delay)
    line = DelayLine(delay)
    line.reset(rng.normal(size=12), rng.normal(size=4))
    seen = []
    for _ in range(6):
        line.push(rng.normal(size=12), rng.normal(size=4))
        obs = line.observation()
        np.testing.assert_array_equal(obs, line.stack().astype(np.float32))
        assert obs.dtype == np.float32 and not any(np.shares_memory(obs, f) for f in line.frames)
        assert all(not np.shares_memory(obs, s) for s in seen)
        seen.append(obs)


def test_the_disc_tests_decide_as_shapely_does() -> None:
    rng = np.random.default_rng(5)
    decided = {True: 0, False: 0}
    for _ in range(3000):
        r1, r2 = rng.uniform(0.004, 0.016, 2)
        reach = r1 + r2
        d = reach * rng.uniform(0.98, 1.01)  # around the band between the inscribed and the outer discs
        t = rng.uniform(-np.pi, np.pi)
        a = rng.uniform(0.0, 0.2, 2)
        b = a + d * np.array([math.cos(t), math.sin(t)])
        hit = outlines_clash(math.hypot(*(b - a)), reach, True)
        if hit is not None:
            assert hit == ball_outline(a, r1).intersects(ball_outline(b, r2))
            decided[hit] += 1
    assert decided[True] > 100 and decided[False] > 100  # both answers were exercised
    triangle = gym.make("MagMan/Position-v0", objects=["triangle"]).unwrapped.objects[0]
    radius = triangle.bounding_radius
    for _ in range(500):  # a polygon and a ball: only "apart" is decided without shapely
        angle = rng.uniform(-np.pi, np.pi)
        centre = rng.uniform(0.05, 0.15, 2)
        outline = shapely.Polygon(rotate(triangle.local_vertices, angle, centre))
        t = rng.uniform(-np.pi, np.pi)
        ball = centre + (radius + 0.0075) * rng.uniform(0.9, 1.1) * np.array([math.cos(t), math.sin(t)])
        hit = outlines_clash(math.hypot(*(ball - centre)), radius + 0.0075, False)
        assert hit in (None, False)
        if hit is False:
            assert not outline.intersects(ball_outline(ball, 0.0075))


def reference_placement(env: gym.Env, region: object = None) -> tuple[np.ndarray, np.ndarray]:
    """The random placement as it was before issue 30: every outline built, every pair tested by shapely, one
    draw of the (2,) bounds per ball."""
    self = env.unwrapped
    w = self.world
    pos, angles = np.zeros((w.n, 2)), np.zeros(w.n)
    placed: list[shapely.Geometry] = []
    arena = shapely.box(0.0, 0.0, self.width, self.height)
    bounds = np.broadcast_to(np.array([[0.0, 0.0], self._upper]) if region is None
                             else np.asarray(region, dtype=np.float64), (w.n, 2, 2))
    for i in np.argsort(-w.radius):
        lo, hi = bounds[i]
        body, r = w.bodies[i], float(w.radius[i])
        for _ in range(PLACEMENT_TRIES):
            if isinstance(body, Ball) and self.start_std is not None:
                p = np.clip(self.np_random.normal(self.start_centre, self.start_std), [r, r],
                            [self.width - r, self.height - r])
                shape, a = shapely.Point(p).buffer(r, quad_segs=8), 0.0
            elif isinstance(body, Ball):
                p = self.np_random.uniform(lo + r, hi - r)
                shape, a = shapely.Point(p).buffer(r, quad_segs=8), 0.0
            else:
                p = self.np_random.uniform([0.0, 0.0], [self.width, self.height])
                a = float(self.np_random.uniform(-np.pi, np.pi))
                shape = shapely.Polygon(rotate(body.local_vertices, a, p))
                if not arena.contains(shape):
                    continue
            if not any(shape.intersects(q) for q in placed):
                break
        pos[i], angles[i] = p, a
        placed.append(shape)
    return pos, angles


@pytest.mark.parametrize(("kwargs", "region", "std"), [
    ({"n_objects": 20}, None, None),
    ({"n_objects": 12}, ((0.0, 0.0), (0.1, 0.1)), None),  # crowded: many redraws and near misses
    ({"objects": ["ball15"] * 8 + ["triangle"] * 3}, None, None),
    ({"objects": ["ball10"] * 6 + ["ball20"] * 4}, None, 0.03),
])
def test_random_placement_equals_the_shapely_reference(kwargs: dict[str, object], region: object,
                                                       std: float | None) -> None:
    env = gym.make("MagMan/Position-v0", **kwargs)
    env.unwrapped.set_start_distribution(None, std)
    for seed in range(4):
        env.reset(seed=seed)
        rng = env.unwrapped.np_random.bit_generator
        state = rng.state
        got = env.unwrapped.sample_placement(region)
        after = rng.state
        rng.state = state
        want = reference_placement(env, region)
        np.testing.assert_array_equal(got[0], want[0])
        np.testing.assert_array_equal(got[1], want[1])
        assert rng.state == after  # the same numbers drawn: the episode after it is the same too


def test_goal_separation_equals_the_plain_redraws() -> None:
    env = gym.make("MagMan/Position-v0", n_objects=20, goal_margin=0.05).unwrapped  # crowded goals: redraws
    redrawn = 0
    for seed in range(5):
        env.reset(seed=seed)
        rng = env.np_random.bit_generator
        m = env._goal_margins[env.active_idx][:, None]
        first = env.np_random.uniform(m, env._upper - m, size=(env.n_total, 2))
        state = rng.state
        env.goals = first.copy()
        env._separate_goals(m)
        got, after = env.goals.copy(), rng.state
        rng.state = state
        want = first.copy()
        for i in range(1, len(want)):  # the loop before issue 30: one draw of the (2,) bounds per redraw
            for _ in range(100):
                if np.all(np.hypot(*(want[:i] - want[i]).T) >= env.world.radius[:i] + env.world.radius[i]):
                    break
                want[i] = env.np_random.uniform(m[i], env._upper - m[i])
        np.testing.assert_array_equal(got, want)
        assert rng.state == after
        redrawn += int((got != first).any(axis=1).sum())
    assert redrawn > 0


@pytest.mark.parametrize("resample", [False, True])
def test_coil_force_running_median_is_numpys(resample: bool) -> None:
    env = gym.make("MagMan/CoilForce-v0", n_objects=3, resample_every_step=resample)
    env.reset(seed=6)
    env.action_space.seed(6)
    for _ in range(12):
        _, _, _, _, info = env.step(env.action_space.sample())
        errors = env.unwrapped._relative_errors
        assert info["reward_terms"]["median_relative_force_error"] == float(np.median(errors))
        assert env.unwrapped.median_relative_error() == float(np.median(errors))


def test_action_per_object_is_the_plain_spread() -> None:
    rng = np.random.default_rng(7)
    coils = gym.make("MagMan/Position-v0", simulation_mode="coils", n_objects=5).unwrapped
    forces = gym.make("MagMan/Position-v0", n_objects=5).unwrapped
    for env in (coils, forces):
        for options in (None, {"min_objects": 2, "max_objects": 3}):
            env.reset(seed=7, options=options)
            a = rng.uniform(env.action_space.low, env.action_space.high).astype(np.float64)
            n = len(env.active_idx)
            want = ((a / math.sqrt(n))[None, :].repeat(n, axis=0) if env.coils_mode
                    else a.reshape(env.n_total, 2)[env.active_idx])
            got = env.action_per_object(a)
            np.testing.assert_array_equal(got, want)
            assert not np.shares_memory(got, a)
            np.testing.assert_array_equal(env._reward_context(a)["action_per_object"], want)
