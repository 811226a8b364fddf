"""The position tasks as goal envs (magman_env.goal.GoalPosition) and the ``her`` recipe: Gymnasium's checker,
``compute_reward`` against the env's own rewards (one transition and batches, with balls finishing), seeded
determinism, the refusals, and a smoke run of the recipe through make train's code and through rl_zoo3."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from gymnasium.utils.env_checker import check_env

from magman_env.control.registry import make_controller
from magman_env.goal import GoalPosition
from rewards.position import SPEED_TOLERANCE
from tasks.catalogue.tasks import get_task

ROOT = Path(__file__).resolve().parent.parent
HER_SAC = ROOT / "zoo_configs" / "recipes" / "her" / "sac.yml"
#: a smoke run, not a result: episodes of 50 steps, updates from step 60 (after the first episode has ended,
#: which HER needs to sample)
SMOKE = {"learning_starts": 60, "batch_size": 16, "policy_kwargs": "dict(net_arch=[16, 16])"}


def goal_env(task: str, **overrides: object) -> GoalPosition:
    return GoalPosition(get_task(task).make(**overrides))


def pid_rollout(env: GoalPosition, steps: int, seed: int) -> tuple[np.ndarray, np.ndarray, list[dict], np.ndarray]:
    """(achieved goals, desired goals, infos, rewards) of ``steps`` steps of the PID on ``env`` (it finishes
    episodes, so the done bonuses are in the rewards) after 30 random actions at the start of each episode."""
    pid = make_controller("pid")
    rng = np.random.default_rng(seed)
    obs, _ = env.reset(seed=seed)
    pid.reset(env.env)
    n = env.n_balls
    achieved, desired, infos, rewards = [], [], [], []
    t = 0
    for _ in range(steps):
        # the PID reads the flat observation: each ball's row with its goal columns back
        flat = np.hstack([obs["observation"].reshape(n, -1), obs["desired_goal"].reshape(n, 2)]).reshape(-1)
        action = pid(flat) if t >= 30 else rng.uniform(env.action_space.low, env.action_space.high)
        t += 1
        obs, reward, terminated, truncated, info = env.step(action)
        achieved.append(obs["achieved_goal"])
        desired.append(obs["desired_goal"])
        infos.append(info)
        rewards.append(reward)
        if terminated or truncated:
            obs, _ = env.reset()
            pid.reset(env.env)
            t = 0
    return np.array(achieved), np.array(desired), infos, np.array(rewards)


@pytest.mark.parametrize("task", ["position", "position-2", "position-novel"])
def test_goal_env_passes_gymnasiums_checker(task: str) -> None:
    env = goal_env(task, max_episode_steps=8)
    check_env(env, skip_render_check=True)
    obs, _ = env.reset(seed=0)
    assert set(obs) == {"observation", "achieved_goal", "desired_goal"}
    assert obs["achieved_goal"].shape == obs["desired_goal"].shape == (2 * env.n_balls,)


@pytest.mark.parametrize("task", ["position", "position-precise", "position-2"])
def test_compute_reward_is_the_envs_reward(task: str) -> None:
    env = goal_env(task)
    achieved, desired, infos, rewards = pid_rollout(env, 1500, seed=7)
    assert sum(i["is_success"] for i in infos) >= 2  # the finish bonus (and ball_done) are exercised
    for a, d, info, r in zip(achieved, desired, infos, rewards, strict=True):
        assert env.compute_reward(a, d, info) == pytest.approx(r, abs=1e-12)
    batched = env.compute_reward(achieved, desired, np.array(infos, dtype=object))  # as HerReplayBuffer gives
    assert batched.shape == rewards.shape
    np.testing.assert_allclose(batched, rewards, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(env.compute_terminated(achieved, desired, infos), [i["is_success"] for i in infos])


def test_relabelled_goal_pays_the_finish_bonus_when_the_ball_is_at_rest() -> None:
    """With the achieved goal as the desired one (what HER relabels with) the distance is 0: the reward is
    -action + bonuses, and a ball counts as done exactly when it is slower than 1 cm/s."""
    env = goal_env("position")
    achieved, _, infos, _ = pid_rollout(env, 600, seed=3)
    got = env.compute_reward(achieved, achieved, infos)
    w = env.reward_weights
    speed = np.array([np.hypot(*i["true_velocities"][0]) for i in infos])
    action = np.array([i["reward_terms"]["action"] for i in infos])
    expected = w["action"] * action + (w["ball_done"] + w["all_done"]) * (speed < SPEED_TOLERANCE)
    assert (speed < SPEED_TOLERANCE).any() and (speed >= SPEED_TOLERANCE).any()
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-12)


def test_observation_is_the_envs_without_the_goal() -> None:
    env = goal_env("position-2")
    obs, info = env.reset(seed=5)
    base = env.unwrapped
    flat = base._delay.stack()  # the env's own observation of this reset
    rows = base.observation_layout.objects(flat)
    np.testing.assert_array_equal(obs["observation"], rows[:, :4].reshape(-1).astype(np.float32))
    np.testing.assert_array_equal(obs["desired_goal"], base.goals.reshape(-1))
    np.testing.assert_array_equal(obs["achieved_goal"], info["true_positions"].reshape(-1))
    assert env.observation_layout.columns == ("x", "y", "vx", "vy")
    assert env.observation_layout.size == obs["observation"].size


def test_seeded_episodes_repeat() -> None:
    actions = np.random.default_rng(0).uniform(-1, 1, (30, 2))
    runs = []
    for seed in (11, 11, 12):
        env = goal_env("position")
        env.action_space.seed(0)
        obs, _ = env.reset(seed=seed)
        trace = [obs]
        for a in actions:
            trace.append(env.step(a * env.action_space.high)[0])
        runs.append(trace)
    for x, y in zip(runs[0], runs[1], strict=True):
        for key in x:
            np.testing.assert_array_equal(x[key], y[key])
    assert not np.array_equal(runs[0][0]["desired_goal"], runs[2][0]["desired_goal"])


@pytest.mark.parametrize("task", ["position-delay", "position-real"])
def test_hidden_state_is_refused(task: str) -> None:
    with pytest.raises(ValueError, match="needs an exact observation") as exc:
        goal_env(task)
    assert "\n" not in str(exc.value)


def test_bad_inputs_are_one_line() -> None:
    with pytest.raises(ValueError, match="wraps a Position env"):
        GoalPosition(get_task("shaping-nodyn").make())
    env = goal_env("position")
    obs, info = env.reset(seed=0)
    with pytest.raises(ValueError, match="copy_info_dict=True"):  # HerReplayBuffer's default passes {}
        env.compute_reward(obs["achieved_goal"][None], obs["desired_goal"][None], [{}])
    with pytest.raises(ValueError, match=r"shape \(2,\) or \(B, 2\)"):
        env.compute_reward(np.zeros(3), np.zeros(3), info)
    with pytest.raises(ValueError, match="one info per transition"):
        env.compute_reward(np.zeros((2, 2)), np.zeros((2, 2)), [info])


def test_model_params_take_the_replay_buffer_keys() -> None:
    from stable_baselines3 import HerReplayBuffer

    from tasks.catalogue.configs import load_hyperparams
    from tasks.training.train import model_params

    hyper = load_hyperparams("sac", "MagManTask/position-v0", HER_SAC)
    params = model_params("sac", hyper, goal_env("position"))
    assert params["replay_buffer_class"] is HerReplayBuffer
    assert params["replay_buffer_kwargs"] == {"n_sampled_goal": 4, "goal_selection_strategy": "future",
                                              "copy_info_dict": True}
    assert hyper["replay_buffer_class"] == "HerReplayBuffer"  # the zoo entry itself is left as written
    with pytest.raises(ValueError, match="replay_buffer_class 'Nope'; valid: ReplayBuffer"):
        model_params("sac", {**hyper, "replay_buffer_class": "Nope"}, goal_env("position"))


@pytest.mark.parametrize("algo", ["sac", "ddpg"])
def test_her_recipe_trains_saves_and_evaluates(algo: str, tmp_path: Path) -> None:
    from stable_baselines3 import HerReplayBuffer
    from stable_baselines3.common.save_util import load_from_pkl

    from tasks.catalogue.configs import algo_class
    from tasks.evaluation.evaluate import evaluate
    from tasks.training.envs import EnvFactory
    from tasks.training.run_folder import RunFolder
    from tasks.training.train import train

    run = train("position", algo, seed=2000, steps=150, log_dir=tmp_path, eval_freq=150, eval_episodes=1,
                progress_bar=False, rerun=False, checkpoint_freq=0, threads=1,
                conf_file=ROOT / "zoo_configs" / "recipes" / "her" / f"{algo}.yml", hyper_overrides=SMOKE,
                env_overrides={"max_episode_steps": 50})
    folder = RunFolder.open(run)
    buffer = load_from_pkl(folder.replay_buffer)
    assert isinstance(buffer, HerReplayBuffer) and buffer.size() == 150 and buffer.copy_info_dict
    assert buffer.infos[0, 0]["reward_terms"]  # the env's info is kept for compute_reward
    # the saved model scored by the harness on the run's own env (dict observations, its VecNormalize)
    model = algo_class(algo).load(folder.model, custom_objects={"replay_buffer_class": None,
                                                                "replay_buffer_kwargs": {}})
    from tasks.training.agent import Agent

    summary = evaluate("position", model=model, seeds=range(2000, 2002), policy=Agent.open(run).policy(model),
                       make_env=EnvFactory.from_run(folder).make)
    assert summary["episodes"] == 2 and 0.0 <= summary["success_rate"] <= 1.0


def test_evaluate_agent_scores_a_her_run_and_its_shipped_agent(tmp_path: Path) -> None:
    from tasks.training.agent import evaluate_agent
    from tasks.training.train import train

    run = train("position", "sac", seed=2000, steps=80, log_dir=tmp_path, eval_freq=80, eval_episodes=1,
                progress_bar=False, rerun=False, checkpoint_freq=0, threads=1, conf_file=HER_SAC,
                hyper_overrides=SMOKE, env_overrides={"max_episode_steps": 50})
    run_scores = evaluate_agent(run, episodes=2)
    assert run_scores["episodes"] == 2
    # shipped as an agent folder (the learning benchmark's seed 0): it loads without the env HER's buffer needs
    # and plays the same episodes alike
    from tasks.training.agent import ship

    agent = ship(run, tmp_path / "agents" / "position" / "her" / "sac")
    shipped = evaluate_agent(agent, episodes=2)
    assert [e["final_loss"] for e in shipped["episodes_detail"]] == [e["final_loss"] for e in
                                                                       run_scores["episodes_detail"]]


def test_a_her_run_resumes_with_its_her_buffer(tmp_path: Path) -> None:
    from stable_baselines3 import HerReplayBuffer

    from tasks.training.run_folder import RunFolder
    from tasks.training.train import _load_checkpoint, train

    run = train("position", "sac", seed=2000, steps=60, log_dir=tmp_path, eval_freq=60, eval_episodes=1,
                progress_bar=False, rerun=False, checkpoint_freq=0, threads=1, conf_file=HER_SAC,
                hyper_overrides=SMOKE, env_overrides={"max_episode_steps": 50})
    run = train(None, resume=run, steps=90, progress_bar=False, rerun=False, checkpoint_freq=0, threads=1)
    folder = RunFolder.open(run)
    model, _ = _load_checkpoint(folder, "sac", folder.checkpoints()[-1])
    assert model.num_timesteps == 90 and isinstance(model.replay_buffer, HerReplayBuffer)


def test_rl_zoo_trains_the_her_recipe(tmp_path: Path) -> None:
    pytest.importorskip("rl_zoo3")
    cmd = [sys.executable, "-m", "rl_zoo3.train", "--algo", "sac", "--env", "MagManTask/position-v0",
           "--gym-packages", "tasks.catalogue.tasks", "--conf-file", str(HER_SAC), "-f", str(tmp_path),
           "--eval-freq", "-1", "-n", "220", "--env-kwargs", "max_episode_steps:50", "--hyperparams",
           "learning_starts:60", "batch_size:16", "policy_kwargs:dict(net_arch=[16, 16])"]
    done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300,
                          env={"OMP_NUM_THREADS": "1", "PATH": "/usr/bin:/bin"})
    assert done.returncode == 0, done.stderr[-2000:]
    assert "n_updates" in done.stdout  # gradient steps on relabelled batches ran (logged after 4 episodes)
    assert next(tmp_path.glob("sac/MagManTask-position-v0_1/*.zip"))


def test_the_her_benchmark_checks_the_target_off_the_held_out_seeds(tmp_path: Path) -> None:
    """benchmarks/her.py checks the target on its check seeds (never training, callback or held-out ones) and
    writes a protocol-2 record that continues where it stopped."""
    from benchmarks import her
    from tasks.training.seeds import HELD_OUT_SEEDS

    assert not set(her.CHECK) & set(HELD_OUT_SEEDS)
    tiny = {"learning_starts": 50, "batch_size": 16, "policy_kwargs": "dict(net_arch=[16, 16])"}
    kwargs = {"eval_every": 60, "state_root": tmp_path / "state", "records": tmp_path / "records",
              "hyper_overrides": tiny, "env_overrides": {"max_episode_steps": 30}, "seeds": range(3000, 3002)}
    record = her.run("her", 2000, steps=60, **kwargs)
    assert record["protocol"] == 2 and [e["steps"] for e in record["evaluations"]] == [60]
    record = her.run("her", 2000, steps=120, **kwargs)
    assert [e["steps"] for e in record["evaluations"]] == [60, 120]
    assert "held_out" not in record or record["to_target"] is not None
    with pytest.raises(her.UsageError, match="checked every 60 steps"):  # the record's check interval is one
        her.run("her", 2000, steps=180, **{**kwargs, "eval_every": 30})


def test_an_arms_stopping_rule_counts_checks_in_a_row_and_its_own_check_target(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Arm.confirm = 2: a passing check after a failing one does not count, two in a row do (the second), and a
    continued run counts the passes already recorded."""
    from benchmarks import her

    checks = iter([0.96, 0.5, 0.96, 0.96, 0.96])  # success rates of the checks in turn (median error 1 mm)
    held = {"success_rate": 1.0, "median_error_m": 0.001}

    def fake(model: object, make_env: object, seeds: range = her.HELD_OUT) -> dict[str, float]:
        return held if seeds == her.HELD_OUT else {"success_rate": next(checks), "median_error_m": 0.001}

    monkeypatch.setattr(her, "held_out", fake)
    arms = {"twice": her.Arm(her.ARMS["her"].conf_file, overrides=dict(her.ARMS["her"].overrides), confirm=2)}
    tiny = {"learning_starts": 50, "batch_size": 16, "policy_kwargs": "dict(net_arch=[16, 16])"}
    kwargs = {"state_root": tmp_path / "state", "records": tmp_path / "records", "hyper_overrides": tiny,
              "env_overrides": {"max_episode_steps": 30}, "arms": arms, "full": True}
    record = her.run("twice", 2000, steps=60, eval_every=20, **kwargs)  # checks at 20 (pass), 40 (fail), 60 (pass)
    assert record["to_target"] is None and record["confirm"] == 2
    record = her.run("twice", 2000, steps=80, eval_every=20, **kwargs)  # resumed: 80 passes, the second in a row
    assert record["to_target"]["steps"] == 80 and record["held_out"] == held
    checks = iter([0.96, 1.0])  # an arm with a stricter check: 96 % does not count, 100 % at 1 mm does
    arms["strict"] = her.Arm(her.ARMS["her"].conf_file, overrides=dict(her.ARMS["her"].overrides),
                             check_target=(1.0, 0.0015))
    record = her.run("strict", 2000, steps=40, eval_every=20, **kwargs)
    assert record["to_target"]["steps"] == 40 and record["check_target"] == [1.0, 0.0015]


def test_the_her_benchmark_runs_only_declared_or_pilot_seeds() -> None:
    from benchmarks import her
    from tasks.errors import UsageError

    assert [her.check_seed(s) for s in (0, 1, 2, 2000)] == [0, 1, 2, 2000]
    for seed in (3, 1000, 1999):  # 1000-1019 are the held-out episodes' seeds
        with pytest.raises(UsageError, match="declared seeds are 0, 1, 2"):
            her.check_seed(seed)
    assert not set(her.VALIDATION) & (set(her.CHECK) | set(her.HELD_OUT))
    with pytest.raises(UsageError, match="validation scores are for pilot runs"):  # never on a declared seed
        her.run("her", 0, steps=10, validate=True)


def test_the_to_target_benchmark_trains_each_arms_algorithm(tmp_path: Path) -> None:
    """benchmarks/to_target.py (issue 31) runs benchmarks/her.py's protocol on arms of other algorithms and
    settings: a TQC arm, a CrossQ arm and a narrow, half-update HER-SAC arm each write a record, and the report lists
    them."""
    from benchmarks import to_target

    tiny = {"learning_starts": 40, "batch_size": 16}
    kwargs = {"state_root": tmp_path / "state", "records": tmp_path / "records", "hyper_overrides": tiny,
              "env_overrides": {"max_episode_steps": 20}, "seeds": range(3000, 3002)}
    for arm in ("tqc", "crossq-qf256", "her-sac-w64-utd0.5"):
        record = to_target.run(arm, 2000, steps=60, eval_every=60, **kwargs)
        assert record["algo"] == to_target.ARMS[arm].algo and [e["steps"] for e in record["evaluations"]] == [60]
    assert record["hyper_overrides"]["train_freq"] == 2 and "64, 64" in record["hyper_overrides"]["policy_kwargs"]
    text = to_target.report(tmp_path / "records", tmp_path / "table.md")
    assert "| TQC (2x256) | 60 | 2000 |" in text and "| HER-SAC, 2x64, 1 update per 2 steps | 60 | 2000 |" in text
    assert "| SAC (2x256, 1 update per step) | - | - | not run |" in text


def test_the_to_target_table_counts_a_seed_within_the_time_only_when_held_out_meets_the_target(
        tmp_path: Path) -> None:
    """A seed that met the target on the check episodes in time but scores below it held out is not "within"."""
    from benchmarks import to_target

    def write(held: dict[str, float]) -> str:
        for seed in (0, 1, 2):
            record = {"arm": "sac", "seed": seed, "eval_every": 1250, "steps": 5000, "steps_per_s": 90.0,
                      "to_target": {"steps": 5000, "wall_s": 60.0}, "held_out": held if seed == 1 else
                      {"success_rate": 1.0, "median_error_m": 0.001},
                      "evaluations": [{"steps": 5000, "success_rate": 1.0, "median_error_m": 0.001,
                                       "load_avg_1min": 1.0}]}
            path = tmp_path / "records" / "sac" / f"seed_{seed}.yml"
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(yaml.safe_dump(record))
        row = [line for line in to_target.report(tmp_path / "records", tmp_path / "t.md").splitlines()
               if line.startswith("| SAC (2x256, 1 update per step) | 1,250 |")]
        assert len(row) == 4  # the summary, then each run
        return row[0].split(" | ")[6]

    assert write({"success_rate": 1.0, "median_error_m": 0.0015}) == "yes"
    assert write({"success_rate": 0.9, "median_error_m": 0.0015}) == "no (held out below the target)"


def test_the_to_target_benchmark_refuses_an_unknown_arm(tmp_path: Path) -> None:
    from benchmarks import to_target
    from tasks.errors import UsageError

    with pytest.raises(UsageError, match="unknown arm 'sacc'"):
        to_target.run("sacc", 2000, steps=10, state_root=tmp_path, records=tmp_path)


def test_the_slim_her_buffer_keeps_only_what_compute_reward_reads_and_learns_the_same(tmp_path: Path) -> None:
    """tasks.policies.her_buffer.SlimHerReplayBuffer stores of each info only magman_env.goal.INFO_KEYS, so
    its relabelled rewards are SB3's HerReplayBuffer's: the same seeded run gives the same weights."""
    import torch

    from magman_env.goal import INFO_KEYS
    from tasks.policies.her_buffer import SlimHerReplayBuffer
    from tasks.training.run_folder import RunFolder
    from tasks.training.train import train

    weights, buffers = {}, {}
    for name in ("HerReplayBuffer", "tasks.policies.her_buffer.SlimHerReplayBuffer"):
        run = train("position", "sac", seed=2000, steps=150, log_dir=tmp_path / name, eval_freq=150,
                    eval_episodes=1, progress_bar=False, rerun=False, checkpoint_freq=0, threads=1, conf_file=HER_SAC,
                    hyper_overrides={**SMOKE, "replay_buffer_class": name}, env_overrides={"max_episode_steps": 50})
        from stable_baselines3 import SAC
        from stable_baselines3.common.save_util import load_from_pkl

        folder = RunFolder.open(run)
        buffers[name] = load_from_pkl(folder.replay_buffer)
        model = SAC.load(folder.model, custom_objects={"replay_buffer_class": None, "replay_buffer_kwargs": {}})
        weights[name] = torch.cat([p.detach().flatten() for p in model.policy.parameters()])
    slim = buffers["tasks.policies.her_buffer.SlimHerReplayBuffer"]
    assert isinstance(slim, SlimHerReplayBuffer) and set(slim.infos[0, 0]) == set(INFO_KEYS)
    assert len(buffers["HerReplayBuffer"].infos[0, 0]) > len(INFO_KEYS)  # SB3's keeps the whole info
    import copy

    stored = slim.infos[0, 0]  # read-only, so SB3's deep copy of a batch's infos returns them as they are
    assert copy.deepcopy(slim.infos[[0, 1], [0, 0]])[0] is stored
    with pytest.raises(TypeError, match="read-only"):
        stored["reward_terms"] = {}
    with pytest.raises(TypeError, match="read-only"):
        stored["reward_terms"]["distance"] = 0.0
    with pytest.raises(ValueError, match="read-only"):
        stored["true_velocities"][0] = 1.0
    assert torch.equal(weights["HerReplayBuffer"], weights["tasks.policies.her_buffer.SlimHerReplayBuffer"])
    with pytest.raises(ValueError, match="info_keys must be a sequence"):
        SlimHerReplayBuffer(10, None, None, env=None, info_keys="reward_terms")  # type: ignore[arg-type]


def test_an_arms_learning_rate_drops_at_its_step(tmp_path: Path) -> None:
    """Arm.lr_after: the updates after its step use its learning rate (the optimisers' own rate), and a chunk
    ends at that step so none of the updates before it does."""
    from stable_baselines3.common.save_util import load_from_zip_file

    from benchmarks import her

    def rates() -> list[float]:  # the actor's and the critic's optimiser rates saved with the model
        _, params, _ = load_from_zip_file(tmp_path / "state" / "drop" / "seed_2000" / "model.zip", device="cpu")
        return [g["lr"] for name in ("actor.optimizer", "critic.optimizer") for g in params[name]["param_groups"]]

    arm = her.Arm(her.ROOT / "zoo_configs" / "recipes" / "her" / "sac.yml",
                  overrides={"replay_buffer_class": "HerReplayBuffer", "learning_rate": 1e-3},
                  lr_after=(90, 2e-5))
    tiny = {"learning_starts": 40, "batch_size": 16, "policy_kwargs": "dict(net_arch=[16, 16])"}
    kwargs = {"state_root": tmp_path / "state", "records": tmp_path / "records", "hyper_overrides": tiny,
              "env_overrides": {"max_episode_steps": 30}, "seeds": range(3000, 3001), "arms": {"drop": arm}}
    record = her.run("drop", 2000, steps=60, eval_every=60, **kwargs)
    assert record["lr_after"] == [90, 2e-5] and rates() == pytest.approx([1e-3, 1e-3])
    record = her.run("drop", 2000, steps=150, eval_every=60, **kwargs)
    assert [e["steps"] for e in record["evaluations"]] == [60, 90, 120, 150]  # a chunk ends at the drop
    assert rates() == pytest.approx([2e-5, 2e-5])
