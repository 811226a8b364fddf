"""Many worlds in one call (issue 30): the batched engine and vector env against single envs, Gymnasium's vector
conventions, SB3's VecEnv contract through EnvFactory, and bad input."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pymunk
import pytest
from gymnasium.vector import AutoresetMode, SyncVectorEnv
from tolerance import assert_same

import magman_env  # noqa: F401  (registers the ids)
from magman_env.engines import rigid
from magman_env.engines.batched import BatchedRigidEngine
from magman_env.vector import MagManVectorEnv, NotBatched

POSITION = "MagMan/Position-v0"
TOLERANCE = 1e-9  # worst difference allowed between a world and its single env (m, m/s, reward)


def _difference(a: Any, b: Any, where: str) -> float:
    """Worst absolute difference of two (nested) vector results; keys, shapes and booleans must agree."""
    if isinstance(a, dict):
        assert set(a) == set(b), (where, sorted(set(a) ^ set(b)))
        return max([_difference(a[k], b[k], f"{where}/{k}") for k in a] or [0.0])
    a, b = np.asarray(a), np.asarray(b)
    assert a.shape == b.shape, (where, a.shape, b.shape)
    if a.dtype == object:  # final_obs: the ended worlds' arrays, None elsewhere
        for x, y in zip(a, b, strict=True):
            assert (x is None) == (y is None), where
        return max([_difference(x, y, where) for x, y in zip(a, b, strict=True) if x is not None] or [0.0])
    if a.dtype == bool or b.dtype == bool:
        assert np.array_equal(a, b), where
        return 0.0
    return float(np.abs(a.astype(np.float64) - b.astype(np.float64)).max()) if a.size else 0.0


#: importing rl_zoo3 (other tests do) replaces Gymnasium's TimeLimit with one that adds ``TimeLimit.truncated`` to
#: a truncated step's info (rl_zoo3/gym_patches.py), so gym.make's envs then carry the key; MagManVectorEnv keeps
#: Gymnasium's own behaviour, and the reference drops the patch's key
ZOO_PATCH_KEYS = ("TimeLimit.truncated", "_TimeLimit.truncated")


def _unpatched(info: Any) -> Any:
    """``info`` (a vector info dict, nested ``final_info`` too) without rl_zoo3's TimeLimit keys, when the patch is
    active (otherwise as it is, so a key the batched env adds by mistake still differs)."""
    if not isinstance(info, dict) or gym.wrappers.TimeLimit.__name__ != "PatchedTimeLimit":
        return info
    return {k: _unpatched(v) for k, v in info.items() if k not in ZOO_PATCH_KEYS}


def _compare(kwargs: dict[str, Any], steps: int, mode: AutoresetMode = AutoresetMode.NEXT_STEP, count: int = 3,
             seed: int = 11, options: dict[str, Any] | None = None, action_scale: float = 1.2) -> tuple[float, int]:
    """Worst difference of MagManVectorEnv against Gymnasium's SyncVectorEnv of ``gym.make`` envs over ``steps``
    random actions (some out of range, so saturation is compared too), and the number of episode ends."""
    ref = SyncVectorEnv([lambda: gym.make(POSITION, **kwargs) for _ in range(count)], autoreset_mode=mode)
    vec = MagManVectorEnv(POSITION, count, autoreset_mode=mode, **kwargs)
    worst = max(_difference(x, y, "reset") for x, y in zip(ref.reset(seed=seed, options=options),
                                                            vec.reset(seed=seed, options=options), strict=True))
    rng = np.random.default_rng(seed)
    space = ref.single_action_space
    ends = 0
    for t in range(steps):
        if t % 20 == 0:  # actions held for a while, so balls travel and touch
            actions = (action_scale * rng.uniform(space.low, space.high, size=(count, *space.shape))).astype(np.float32)
        expected, got = ref.step(actions), vec.step(actions)
        expected = (*expected[:4], _unpatched(expected[4]))
        for name, x, y in zip(("obs", "reward", "terminated", "truncated", "info"), expected, got, strict=True):
            worst = max(worst, _difference(x, y, f"{name}@{t}"))
        ends += int((expected[2] | expected[3]).sum())
    ref.close()
    vec.close()
    return worst, ends


@pytest.mark.parametrize("kwargs", [
    {"simulation_mode": "coils", "n_objects": 6, "max_episode_steps": 90},
    {"n_objects": 2, "max_episode_steps": 70, "delay": 2, "position_error_std": 0.0007,
     "reward_weights": {"distance": -10.0}},
    {"simulation_mode": "coils", "objects": ["ball15", "ball15", "triangle"], "share_velocity": False,
     "physics_substeps": 4, "max_episode_steps": 90},
], ids=["coils-6-balls", "forces-delay-noise", "coils-polygon-4-substeps"])
def test_worlds_follow_their_single_envs(kwargs: dict[str, Any]) -> None:
    """World k with seed s + k gives what gym.make(id, **kwargs) reset with s + k gives under the same actions:
    observations, rewards, terminations, truncations and info, across autoresets (NEXT_STEP)."""
    worst, ends = _compare(kwargs, 200)
    assert ends >= 3  # episodes ended (truncation) and the worlds were reset within the run
    assert worst <= TOLERANCE


def test_same_step_autoreset_matches_gymnasium() -> None:
    """SAME_STEP: the ending step's observation and info in final_obs / final_info, the reset's in obs and info."""
    worst, ends = _compare({"simulation_mode": "coils", "n_objects": 3, "max_episode_steps": 25, "delay": 1}, 60,
                           AutoresetMode.SAME_STEP)
    assert ends >= 3
    assert worst <= TOLERANCE


def test_termination_resets_the_world() -> None:
    """A ball resting on its goal ends the episode with the done bonuses at the first step; the world then
    restarts from its own generator, as the single env does."""
    start = np.array([[0.05, 0.07]])
    options = {"starting_positions": start, "goals": start}
    worst, ends = _compare({"n_objects": 1}, 6, options=options, action_scale=0.0)
    assert ends >= 3
    assert worst <= TOLERANCE
    vec = MagManVectorEnv(POSITION, 2)
    vec.reset(seed=0, options=options)
    _, reward, terminated, truncated, info = vec.step(np.zeros((2, 2), dtype=np.float32))
    assert terminated.all() and not truncated.any() and info["is_success"].all()
    assert (reward > 10.0).all()  # + 1 per done ball + 10 all done, less a distance of zero
    obs, reward, terminated, _, _ = vec.step(np.zeros((2, 2), dtype=np.float32))
    assert not terminated.any() and (reward == 0.0).all()  # NEXT_STEP: this step was the reset


def test_worlds_with_different_substep_counts() -> None:
    """A world whose ball starts fast splits its control step further (the travel bound) while the others do
    not: each world takes its own sub-step count within the one call, and each is still its single env's."""
    kwargs = {"n_objects": 1}
    vec = MagManVectorEnv(POSITION, 3, autoreset_mode=AutoresetMode.DISABLED, **kwargs)
    singles = [gym.make(POSITION, **kwargs) for _ in range(3)]
    vec.reset(seed=3)
    fast = {"starting_positions": np.array([[0.1, 0.1]]), "starting_velocities": np.array([[0.9, 0.0]])}
    vec.reset(seed=[None, 7, None], options={**fast, "reset_mask": np.array([False, True, False])})
    for k, env in enumerate(singles):
        env.reset(seed=7 if k == 1 else 3 + k, options=fast if k == 1 else None)
    action = np.full((3, 2), 0.05, dtype=np.float32)
    for t in range(8):
        obs, reward, *_ = vec.step(action)
        if t == 0:
            counts = vec.engine.substeps.copy()
            assert counts[1] > counts[0] == counts[2]
        for k, env in enumerate(singles):
            expected, expected_reward, *_ = env.step(action[k])
            assert np.abs(expected - obs[k]).max() <= TOLERANCE
            assert abs(expected_reward - reward[k]) <= TOLERANCE


def test_vector_env_contract() -> None:
    """Gymnasium's conventions: batched spaces, observations inside them, float rewards and bool flags of
    shape (B,), the autoreset mode in the metadata, info masks; DISABLED mode resets by reset_mask only."""
    vec = MagManVectorEnv(POSITION, 4, autoreset_mode="Disabled", simulation_mode="coils", n_objects=2,
                          max_episode_steps=3)
    assert vec.metadata["autoreset_mode"] is AutoresetMode.DISABLED
    assert vec.observation_space.shape == (4, *vec.single_observation_space.shape)
    assert vec.action_space.shape == (4, *vec.single_action_space.shape)
    with pytest.raises(RuntimeError, match="reset"):
        vec.step(vec.action_space.sample())
    obs, info = vec.reset(seed=0)
    assert obs.dtype == np.float32 and vec.observation_space.contains(obs)
    assert info["_true_positions"].all() and info["true_positions"].shape == (4, 2, 2)
    for _ in range(3):
        obs, reward, terminated, truncated, info = vec.step(vec.action_space.sample())
        assert vec.observation_space.contains(obs)
        assert reward.shape == (4,) and reward.dtype == np.float64
        assert terminated.dtype == truncated.dtype == np.bool_
    assert truncated.all()
    with pytest.raises(RuntimeError, match="ended"):
        vec.step(vec.action_space.sample())
    mask = np.array([True, False, True, True])
    vec.reset(options={"reset_mask": mask})
    with pytest.raises(RuntimeError, match=r"\[1\]"):
        vec.step(vec.action_space.sample())
    vec.reset(options={"reset_mask": ~mask})
    vec.step(vec.action_space.sample())
    vec.close()


def test_batched_engine_rejects_what_it_does_not_run() -> None:
    """Error control, no dynamics and unequal worlds raise one-line errors instead of running differently."""
    env = gym.make(POSITION, simulation_mode="coils", substep_tolerance=1e-8)
    env.reset(seed=0)
    base = env.unwrapped
    with pytest.raises(ValueError, match="substep_tolerance"):
        BatchedRigidEngine(base.engine, base.actuation, 2, 0.02)
    good = gym.make(POSITION, simulation_mode="coils", n_objects=2)
    good.reset(seed=0)
    other = gym.make(POSITION, simulation_mode="coils", n_objects=3)
    other.reset(seed=0)
    engine = BatchedRigidEngine(good.unwrapped.engine, good.unwrapped.actuation, 2, 0.02)
    with pytest.raises(ValueError, match="same"):
        engine.attach(0, other.unwrapped.engine)
    with pytest.raises(RuntimeError, match="attach"):
        engine.step(np.zeros((2, 64)))


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"n_objcts": 2}, "unknown parameter"),
    ({"n_objects": 0}, "n_objects"),
    ({"simulate_dynamics": False}, "no dynamics"),
    ({"simulation_mode": "coils", "substep_tolerance": 1e-8}, "substep_tolerance"),
    ({"render_mode": "rgb_array"}, "render"),
    ({"reward": "rewards.coil_force:CoilForceReward"}, "reward"),
])
def test_bad_configurations(kwargs: dict[str, Any], message: str) -> None:
    """A bad parameter raises the env's own one-line ValueError; a configuration that is not batched raises
    NotBatched (a ValueError) saying why."""
    with pytest.raises(ValueError, match=message) as caught:
        MagManVectorEnv(POSITION, 2, **kwargs)
    assert "\n" not in str(caught.value)


def test_bad_calls() -> None:
    """Other tasks, counts, modes, actions and reset options: one-line errors naming the problem."""
    with pytest.raises(NotBatched, match="ShapingEnv"):
        MagManVectorEnv("MagMan/Shaping-v0", 2)
    with pytest.raises(ValueError, match="num_envs"):
        MagManVectorEnv(POSITION, 0)
    with pytest.raises(ValueError, match="autoreset_mode"):
        MagManVectorEnv(POSITION, 2, autoreset_mode="sometimes")
    vec = MagManVectorEnv(POSITION, 2, n_objects=2)
    vec.reset(seed=0)
    with pytest.raises(ValueError, match=r"shape \(2, 4\)"):
        vec.step(np.zeros((3, 4)))
    bad = np.zeros((2, 4))
    bad[1, 2] = np.nan
    with pytest.raises(ValueError, match="world 1: action element 2 is nan"):
        vec.step(bad)
    with pytest.raises(ValueError, match="world 0: action must be real"):
        vec.step(np.zeros((2, 4), dtype=complex))
    with pytest.raises(ValueError, match="min_objects"):
        vec.reset(options={"min_objects": 1})
    with pytest.raises(ValueError, match="goals"):
        vec.reset(options={"goals": np.zeros((2, 2))})  # a goal in the wall: the env's own check
    with pytest.raises(ValueError, match="seed"):
        vec.reset(seed=[1, 2, 3])
    with pytest.raises(ValueError, match="one seed and one options entry per world"):
        vec.reset_worlds([1, 2], [None])
    with pytest.raises(ValueError, match="world 1's options hold 'reset_mask'"):
        vec.reset_worlds([1, 2], [None, {"reset_mask": np.ones(2, dtype=bool)}])
    with pytest.raises(ValueError, match="reset_worlds: option 'max_objects'"):
        vec.reset_worlds([1, 2], [{"max_objects": 1}, None])


def test_a_handler_that_changes_a_space_is_refused() -> None:
    """What RigidEngine refuses, the batch refuses too: a space with bookkeeping for Space.step pending before
    a step, and a collision handler that leaves some (here a post-step callback) during one."""
    vec = MagManVectorEnv(POSITION, 2, autoreset_mode=AutoresetMode.DISABLED, n_objects=1)
    radius = float(vec.envs[0].unwrapped.world.radius[0])
    # 1 cm from the left wall at 0.4 m/s: the ball reaches it in the second control step
    start = {"starting_positions": np.array([[radius + 0.01, 0.1]]), "starting_velocities": np.array([[-0.4, 0.0]])}
    idle = np.zeros((2, 2), dtype=np.float32)
    vec.reset(seed=0, options=start)
    space = vec.envs[1].unwrapped.engine.space
    calls = []

    def changes_the_space(arbiter: Any, space: Any, data: Any) -> None:
        calls.append(len(calls))
        space.add_post_step_callback(lambda s: None, "later")

    space.on_collision(rigid.BALL_TYPE, rigid.WALL_TYPE, pre_solve=changes_the_space)
    with pytest.raises(RuntimeError, match=r"a collision handler changed the space during a step \(world 1\)"):
        for _ in range(5):
            vec.step(idle)
    assert calls and not space._locked
    vec.reset(seed=0, options=start)
    vec.envs[0].unwrapped.engine.space.add(pymunk.Body(1.0, 1.0))
    with pytest.raises(RuntimeError, match="world 0's space has changes pending"):
        vec.step(idle)
    vec.close()


# --- SB3 through EnvFactory ----------------------------------------------------------------------------------
def _batched_and_dummy(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> tuple[Any, Any]:
    """EnvFactory.make_vec of 3 position envs (20-step episodes, seed 5) as the batched VecEnv and as the
    DummyVecEnv (MAGMAN_VEC_ENV=dummy), monitor files under ``tmp_path``."""
    from tasks.training.envs import VEC_ENV_VARIABLE, EnvFactory
    from tasks.training.vec_env import BatchedVecEnv

    factory = EnvFactory("position", {"n_envs": 3}, {"max_episode_steps": 20})
    monkeypatch.delenv(VEC_ENV_VARIABLE, raising=False)
    batched = factory.make_vec(5, tmp_path / "batched")
    monkeypatch.setenv(VEC_ENV_VARIABLE, "dummy")
    dummy = factory.make_vec(5, tmp_path / "dummy")
    monkeypatch.delenv(VEC_ENV_VARIABLE)
    assert isinstance(batched, BatchedVecEnv) and type(dummy).__name__ == "DummyVecEnv"
    return batched, dummy


def _same_steps(batched: Any, dummy: Any, steps: int, seed: int) -> None:
    """``steps`` random actions on both: the same observations and rewards (to rounding, tests/tolerance.py)
    and dones."""
    rng = np.random.default_rng(seed)
    for _ in range(steps):
        actions = rng.uniform(-1.0, 1.0, size=(3, *batched.action_space.shape)).astype(np.float32)
        got, expected = batched.step(actions), dummy.step(actions)
        for x, y, what in zip(got[:3], expected[:3], ("obs", "rewards", "dones"), strict=True):
            assert_same(x, y, what)


def test_make_vec_batched_equals_dummy(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """EnvFactory.make_vec with n_envs > 1 on a batched task gives the DummyVecEnv's episodes (observations,
    rewards, dones, terminal observations, episode stats) and its monitor files' rows."""
    batched, dummy = _batched_and_dummy(tmp_path, monkeypatch)
    assert_same(batched.reset(), dummy.reset(), "reset")
    rng = np.random.default_rng(0)
    episodes = 0
    for _ in range(45):
        actions = rng.uniform(-1.0, 1.0, size=(3, *batched.action_space.shape)).astype(np.float32)
        got, expected = batched.step(actions), dummy.step(actions)
        for x, y, what in zip(got[:3], expected[:3], ("obs", "rewards", "dones"), strict=True):
            assert_same(x, y, what)
        for a, b in zip(got[3], expected[3], strict=True):
            assert (a["is_success"], a["TimeLimit.truncated"]) == (b["is_success"], b["TimeLimit.truncated"])
            assert ("episode" in a) == ("episode" in b)
            if "episode" in b:
                episodes += 1
                assert a["episode"]["l"] == b["episode"]["l"]
                assert_same(a["episode"]["r"], b["episode"]["r"], "episode return")
                assert_same(a["terminal_observation"], b["terminal_observation"], "terminal observation")
    assert episodes == 6
    batched.close()
    dummy.close()
    for rank in range(3):
        ours = (tmp_path / "batched" / f"{rank}.monitor.csv").read_text().splitlines()
        theirs = (tmp_path / "dummy" / f"{rank}.monitor.csv").read_text().splitlines()
        assert ours[0].startswith('#{"t_start": ') and '"env_id": "MagMan/Position-v0"' in ours[0]
        assert ours[1] == theirs[1] == "r,l,t,is_success"
        mine, want = ([row.split(",") for row in rows[2:]] for rows in (ours, theirs))
        assert [row[1:2] + row[3:] for row in mine] == [row[1:2] + row[3:] for row in want]  # l, is_success
        # r: the monitor keeps 6 decimals, so rounding may move the last one
        np.testing.assert_allclose([float(row[0]) for row in mine], [float(row[0]) for row in want], rtol=0,
                                   atol=1.5e-6)


def test_set_options_then_reset_matches_dummy(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """SB3's ``venv.set_options(...); venv.reset()``: every world reset with its own options (a list) or the same
    ones (a dict), at the first reset and later, as the DummyVecEnv resets its envs; the options apply once."""
    batched, dummy = _batched_and_dummy(tmp_path, monkeypatch)
    start, goal = np.array([[0.05, 0.07]]), np.array([[0.15, 0.12]])
    per_world = [{"starting_positions": start}, {}, {"goals": goal, "starting_velocities": np.array([[0.2, 0.0]])}]
    for options in (per_world, {"starting_positions": start}, None):
        for venv in (batched, dummy):
            if options is not None:
                venv.set_options(options)
        assert_same(batched.reset(), dummy.reset(), "reset")
        positions = batched.last_info["true_positions"]
        if options is per_world:
            np.testing.assert_array_equal(positions[0], start)
            np.testing.assert_array_equal(batched.venv.task.goals[2], goal)
        elif options is not None:
            np.testing.assert_array_equal(positions, np.broadcast_to(start, positions.shape))
        else:  # set_options' options were for one reset only
            assert not np.isclose(positions, start).all(axis=-1).any()
        _same_steps(batched, dummy, 5, seed=len(options or ()))
    batched.close()
    dummy.close()


def test_env_method_and_set_attr_reach_the_worlds(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """``env_method`` calls the named worlds' envs (a start distribution set there applies from their next
    reset) and ``set_attr`` / ``get_attr`` reach the named worlds only, as in the DummyVecEnv."""
    batched, dummy = _batched_and_dummy(tmp_path, monkeypatch)
    centre, std = (0.05, 0.15), 0.002
    for venv in (batched, dummy):
        venv.reset()
        venv.env_method("set_start_distribution", centre, std, indices=[1])
        venv.set_attr("marker", 7.0, indices=[2])
    assert batched.get_attr("start_std") == dummy.get_attr("start_std") == [None, std, None]
    assert batched.get_attr("marker", indices=[2]) == dummy.get_attr("marker", indices=[2]) == [7.0]
    with pytest.raises(AttributeError):
        batched.get_attr("marker", indices=[0])
    assert_same(batched.reset(), dummy.reset(), "reset")
    positions = batched.last_info["true_positions"]
    assert np.abs(positions[1] - centre).max() < 5 * std
    assert np.abs(positions[[0, 2]] - centre).max() > 5 * std
    _same_steps(batched, dummy, 5, seed=1)
    batched.close()
    dummy.close()


def test_make_vec_appends_and_keeps_one_env(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """append=True continues the monitor files of the batched VecEnv; n_envs=1 and wrapped tasks stay
    DummyVecEnvs; t_start is set per world (a resumed run's clock)."""
    from tasks.training.envs import VEC_ENV_VARIABLE, EnvFactory
    from tasks.training.vec_env import BatchedVecEnv

    monkeypatch.delenv(VEC_ENV_VARIABLE, raising=False)
    factory = EnvFactory("position", {"n_envs": 2}, {"max_episode_steps": 5})
    venv = factory.make_vec(0, tmp_path)
    assert isinstance(venv, BatchedVecEnv)
    venv.reset()
    for _ in range(5):
        venv.step(np.zeros((2, *venv.action_space.shape), dtype=np.float32))
    venv.close()
    again = factory.make_vec(0, tmp_path, append=True)
    assert isinstance(again, BatchedVecEnv)
    again.set_attr("t_start", 123.0, indices=[1])
    assert again.get_attr("t_start")[1] == 123.0
    again.reset()
    for _ in range(5):
        again.step(np.zeros((2, *again.action_space.shape), dtype=np.float32))
    again.close()
    rows = (tmp_path / "1.monitor.csv").read_text().splitlines()
    assert len(rows) == 4 and rows[1] == "r,l,t,is_success"  # header, columns, two episodes
    assert type(factory.make_vec(0, None, n_envs=1)).__name__ == "DummyVecEnv"
    assert type(EnvFactory("position-novel", {"n_envs": 2}).make_vec(0)).__name__ == "DummyVecEnv"
    assert type(EnvFactory("shaping-nodyn", {"n_envs": 2}).make_vec(0)).__name__ == "DummyVecEnv"


def test_sb3_learns_on_batched_envs(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """SB3's VecEnv contract in use: 200 steps of SAC with n_envs=4 through EnvFactory, episodes logged."""
    from stable_baselines3 import SAC

    from tasks.training.envs import VEC_ENV_VARIABLE, EnvFactory
    from tasks.training.vec_env import BatchedVecEnv

    monkeypatch.delenv(VEC_ENV_VARIABLE, raising=False)
    venv = EnvFactory("position", {"n_envs": 4}, {"max_episode_steps": 25}).make_vec(1, tmp_path)
    assert isinstance(venv, BatchedVecEnv)
    model = SAC("MlpPolicy", venv, learning_starts=40, batch_size=32, buffer_size=1000, train_freq=1,
                policy_kwargs={"net_arch": [16]}, seed=0, device="cpu")
    model.learn(total_timesteps=200)
    assert model.num_timesteps == 200
    assert len(model.ep_info_buffer) == 8  # 4 worlds x 50 steps / 25 per episode
    venv.close()
    assert all(len((tmp_path / f"{k}.monitor.csv").read_text().splitlines()) == 4 for k in range(4))


def test_training_run_on_batched_envs_resumes(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """make train's path with n_envs=2 on the batched env: both monitor files written, cut back to the
    checkpoint on a resume (a kill before the second checkpoint) and continued, their clock going on."""
    import shutil

    from tasks.training.envs import VEC_ENV_VARIABLE, EnvFactory
    from tasks.training.train import train
    from tasks.training.vec_env import BatchedVecEnv

    monkeypatch.delenv(VEC_ENV_VARIABLE, raising=False)
    built: list[Any] = []  # the training envs (n_envs=2) each run built
    make_vec = EnvFactory.make_vec

    def recording(self: EnvFactory, *args: Any, **kwargs: Any) -> Any:
        venv = make_vec(self, *args, **kwargs)
        if venv.num_envs == 2:
            built.append(venv)
        return venv

    monkeypatch.setattr(EnvFactory, "make_vec", recording)

    fast = {"learning_starts": 100_000, "batch_size": 16, "buffer_size": 2000, "policy_kwargs": {"net_arch": [16]},
            "n_envs": 2}
    quiet = {"progress_bar": False, "rerun": False, "eval_freq": 100_000, "eval_episodes": 1}
    run = train("position", "sac", steps=200, log_dir=tmp_path, hyper_overrides=fast, recipe="scratch",
                env_overrides={"max_episode_steps": 25}, checkpoint_freq=100, **quiet)
    rows = [np.genfromtxt(run / f"{k}.monitor.csv", delimiter=",", skip_header=2, usecols=(0, 1, 2), ndmin=2)
            for k in range(2)]
    assert [r[:, 1].sum() for r in rows] == [100, 100]  # 200 env steps over 2 worlds, 25-step episodes
    assert len(built) == 1 and isinstance(built[0], BatchedVecEnv)
    shutil.rmtree(run / "checkpoints" / f"{200:010d}")  # a kill just before the last checkpoint
    train(None, steps=200, resume=run, checkpoint_freq=100, **quiet)
    assert len(built) == 2 and isinstance(built[1], BatchedVecEnv)
    for k in range(2):
        again = np.genfromtxt(run / f"{k}.monitor.csv", delimiter=",", skip_header=2, usecols=(0, 1, 2), ndmin=2)
        assert again[:, 1].sum() == 100  # the episodes after the checkpoint logged once, not twice
        np.testing.assert_array_equal(again[:2], rows[k][:2])
        assert np.all(np.diff(again[:, 2]) >= 0)
