"""Learning from a classical controller (zoo key ``demonstrations``, :mod:`tasks.policies.demonstrations`): DAgger moves
the actor towards the expert, the run records the demonstration env steps, and bad settings fail in one line."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

pytest.importorskip("stable_baselines3")

from tasks.training.train import train  # noqa: E402

TINY = {"learning_starts": 1000, "batch_size": 16, "buffer_size": 2000, "policy_kwargs": {"net_arch": [64, 64]}}
#: one expert iteration and one DAgger iteration of eight 200-step episodes each
DEMO = {"expert": "planner", "iterations": 2, "episodes": 8, "grad_steps": 600, "batch_size": 64,
        "learning_rate": 3e-3}


def _expert_error(model: Any, seeds: range) -> float:
    """Mean squared gap, in SB3's [-1, 1] action scale, between ``model``'s deterministic action and the
    gradient planner's over the first 40 steps of the planner's own shaping-nodyn episodes ``seeds``."""
    from tasks.catalogue.tasks import get_task
    from tasks.evaluation.evaluate import make_controller

    env = get_task("shaping-nodyn").make()
    expert = make_controller("planner")
    gaps = []
    for seed in seeds:
        obs, _ = env.reset(seed=seed)
        expert.reset(env)
        for _ in range(40):
            a = expert(obs)
            ours = model.predict(obs, deterministic=True)[0]
            gaps.append(np.mean((model.policy.scale_action(ours) - model.policy.scale_action(a)) ** 2))
            obs = env.step(a)[0]
    env.close()
    return float(np.mean(gaps))


@pytest.mark.parametrize("algo", ["sac", "ddpg"])
def test_dagger_moves_the_actor_to_the_expert_and_records_its_steps(tmp_path: Path, algo: str) -> None:
    import torch as th

    from tasks.catalogue.configs import algo_class

    name = "MagManTask-shaping-nodyn-v0"
    plain = train("shaping-nodyn", algo, seed=0, steps=10, log_dir=tmp_path / "plain", eval_freq=1000,
                  eval_episodes=1, progress_bar=False, rerun=False, hyper_overrides=TINY, recipe="scratch")
    taught = train("shaping-nodyn", algo, seed=0, steps=10, log_dir=tmp_path / "taught", eval_freq=1000,
                   eval_episodes=1, progress_bar=False, rerun=False,
                   hyper_overrides={**TINY, "demonstrations": DEMO}, recipe="scratch")
    # the first demonstration episode (the run's demo seed, 30 000 + seed 0): on states the actor was taught
    before = _expert_error(algo_class(algo).load(plain / f"{name}.zip"), range(30_000, 30_001))
    model = algo_class(algo).load(taught / f"{name}.zip")
    after = _expert_error(model, range(30_000, 30_001))
    assert after < 0.2 * before, (before, after)
    record = yaml.safe_load((taught / "demonstrations.yml").read_text())
    assert record["env_steps"] == 2 * 8 * 200  # iterations x episodes x the episode's 200 steps
    assert [h["env_steps"] for h in record["history"]] == [1600, 3200]
    assert record["first_env_seed"] == 30_000 and record["expert"] == "planner"
    assert not (plain / "demonstrations.yml").exists()
    timing = yaml.safe_load((taught / "timing.yml").read_text())
    assert timing["wall_s"] >= record["wall_s"]  # the run's wall time includes the demonstrations
    if algo == "ddpg":
        assert all(th.equal(a, b) for a, b in zip(model.actor.state_dict().values(),
                                                  model.actor_target.state_dict().values(), strict=True))


@pytest.mark.parametrize(("demo", "extra", "match"), [
    ({"expert": "oracle"}, {}, "demonstrations expert 'oracle': valid: pid"),
    ({"expert": "planner", "iterations": 0}, {}, "iterations must be an integer >= 1"),
    ({"expert": "planner", "epochs": 3}, {}, r"unknown field\(s\) epochs"),
    ({"expert": "planner", "learning_rate": -1}, {}, "learning_rate must be a number > 0"),
    ({"iterations": 2}, {}, r"takes dict\(expert=..."),
    ({"expert": "planner"}, {"normalize": True}, "give no normalize with them"),
])
def test_bad_demonstrations_fail_in_one_line_and_leave_no_run(tmp_path: Path, demo: dict[str, Any],
                                                             extra: dict[str, Any], match: str) -> None:
    with pytest.raises((ValueError, Exception), match=match) as info:
        train("shaping-nodyn", "sac", steps=10, log_dir=tmp_path, progress_bar=False, rerun=False,
              hyper_overrides={**TINY, **extra, "demonstrations": demo}, recipe="scratch")
    assert "\n" not in str(info.value)
    assert not (tmp_path / "sac").exists() or not any((tmp_path / "sac").iterdir())


def test_an_expert_of_another_action_space_is_refused(tmp_path: Path) -> None:
    """The PID's action (a force per ball) on the coil task, whose action is 16 currents: refused in one line,
    and the run folder removed."""
    from tasks.errors import UsageError

    with pytest.raises(UsageError, match="demonstrations expert 'pid'") as info:
        train("coil", "sac", steps=10, log_dir=tmp_path, progress_bar=False, rerun=False,
              hyper_overrides={**TINY, "normalize": False, "demonstrations": {"expert": "pid"}})
    assert "\n" not in str(info.value)
    assert not any((tmp_path / "sac").iterdir())


@pytest.fixture(scope="module")
def taught_set_policy(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """shaping-nodyn with the dagger recipe (relation set policy taught by the planner) on a smoke budget."""
    hyper = {"learning_starts": 1000, "batch_size": 16, "buffer_size": 2000,
             "demonstrations": {"expert": "planner", "iterations": 1, "episodes": 1, "grad_steps": 20}}
    return train("shaping-nodyn", "sac", seed=0, steps=5, log_dir=tmp_path_factory.mktemp("taught"),
                 eval_freq=1000, eval_episodes=1, progress_bar=False, rerun=False, hyper_overrides=hyper,
                 recipe="dagger")


def test_a_taught_set_policy_is_scored_per_count_by_the_learning_benchmark(taught_set_policy: Path) -> None:
    """The relation set policy taught on 10 balls is scored by the benchmark's per-count settings on an env of
    5 and of 20 balls, against those counts' optimum, with the count in the cached score's key."""
    from tasks.learning.matrix import load_matrix
    from tasks.learning.runner import SCORE_FILE, score_run
    from tasks.training.agent import evaluate_agent
    from tasks.training.run_folder import RunFolder

    path = taught_set_policy
    assert "relation" in (path / "MagManTask-shaping-nodyn-v0" / "config.yml").read_text()
    run = RunFolder.open(path)
    rows = load_matrix()
    for n in (5, 20):
        row = rows[f"shaping-nodyn-dagger-n{n}"]
        assert (row.task, row.recipe) == ("shaping-nodyn", "dagger")  # the matrix scores this very recipe per count
        score = score_run(run, row, episodes=1, first_seed=1000)
        direct = evaluate_agent(path, None, 1, 1000, {"n_objects": n})
        assert score["params"] == {"n_objects": n} and score["normalised_score"] == direct["normalised_score"]
        assert len(direct["episodes_detail"]) == 1
    cache = yaml.safe_load((path / SCORE_FILE).read_text())
    assert set(cache) == {"shaping-nodyn-dagger-n5", "shaping-nodyn-dagger-n20"}


def test_dagger_continues_from_a_trained_agent_through_the_hierarchy(taught_set_policy: Path,
                                                                    tmp_path: Path) -> None:
    """shaping-hier's dagger recipe (trained_agent + demonstrations): the taught no-dynamics planner is taught again
    on the hierarchical dynamics env; its actor starts from the agent's and moves, one episode of 100 decisions
    labelled."""
    import torch as th
    from stable_baselines3 import SAC

    hyper = {"trained_agent": str(taught_set_policy), "learning_starts": 1000,
             "demonstrations": {"expert": "planner", "iterations": 1, "episodes": 1, "grad_steps": 20}}
    path = train("shaping-hier", "sac", seed=0, steps=2, log_dir=tmp_path, eval_freq=1000, eval_episodes=1,
                 progress_bar=False, rerun=False, hyper_overrides=hyper, recipe="dagger")
    record = yaml.safe_load((path / "demonstrations.yml").read_text())
    assert record["env_steps"] == 100  # HIER_DECISIONS decisions of one episode
    src = SAC.load(taught_set_policy / "MagManTask-shaping-nodyn-v0.zip").actor.state_dict()
    new = SAC.load(path / "MagManTask-shaping-hier-v0.zip").actor.state_dict()
    assert src.keys() == new.keys() and not all(th.equal(src[k], new[k]) for k in src)


def test_a_run_stopped_during_dagger_resumes_to_the_uninterrupted_actor(tmp_path: Path,
                                                                       monkeypatch: pytest.MonkeyPatch) -> None:
    """A SIGTERM after DAgger's first iteration keeps that iteration in the run folder; the resumed run redoes
    nothing before it and ends with the actor, record and env steps of a run that was never stopped."""
    import os
    import signal

    import torch as th

    import tasks.policies.demonstrations as demonstrations
    from tasks.catalogue.configs import algo_class

    demo = {"expert": "planner", "iterations": 3, "episodes": 2, "grad_steps": 40, "batch_size": 64}
    kwargs: dict[str, Any] = {"seed": 0, "steps": 10, "eval_freq": 1000, "eval_episodes": 1, "progress_bar": False,
                              "rerun": False, "hyper_overrides": {**TINY, "demonstrations": demo}}
    whole = train("shaping-nodyn", "sac", log_dir=tmp_path / "whole", **kwargs, recipe="dagger")

    save = demonstrations._save_state
    saved: list[int] = []

    def save_then_sigterm(state_dir: Path, it: int, chunk: Any, state: dict[str, Any]) -> None:
        save(state_dir, it, chunk, state)
        saved.append(it)
        if it == 0:
            os.kill(os.getpid(), signal.SIGTERM)  # as `kill` would: the handler stops DAgger at the next episode

    monkeypatch.setattr(demonstrations, "_save_state", save_then_sigterm)
    # laid out as the learning benchmark lays out seed 0's runs of the task's default recipe (dagger), so that its
    # worker resumes it
    stopped = train("shaping-nodyn", "sac", log_dir=tmp_path / "bench" / "seed_0" / "dagger", **kwargs,
                    recipe="dagger")
    assert saved == [0]
    assert demonstrations.has_state(stopped) and not (stopped / "demonstrations.yml").exists()
    assert not list(stopped.glob("*.zip"))  # no model yet: only the finished iteration is kept
    # a copy with a truncated iteration file: its resume fails in one line and leaves the folder as it was
    import shutil

    from tasks.errors import UsageError

    broken = shutil.copytree(stopped, tmp_path / "broken" / "sac" / stopped.name)
    (broken / "dagger" / "iteration_0.npz").write_bytes(b"PK")
    before = {p: p.read_bytes() for p in sorted(broken.rglob("*")) if p.is_file()}
    with pytest.raises(UsageError, match="does not load as a DAgger state") as info:
        train(None, resume=broken, eval_freq=1000, progress_bar=False, rerun=False)
    assert "\n" not in str(info.value)
    assert {p: p.read_bytes() for p in sorted(broken.rglob("*")) if p.is_file()} == before

    from tasks.learning.matrix import Cell, load_matrix
    from tasks.learning.report import write_report
    from tasks.learning.runner import run_job

    write_report([load_matrix()["shaping-nodyn-dagger"]], ["sac"], 1, 10, tmp_path / "bench", tmp_path / "results",
                 episodes=1, figures=False, score_missing=False)
    assert "seed 0 stopped (DAgger iteration 1 done)" in (tmp_path / "results" / "learning" / "shaping-nodyn.md"
                                                          ).read_text()
    resumed = run_job(Cell("shaping-nodyn", "dagger", "sac", 0), 10, tmp_path / "bench", [], agents=None,
                      eval_freq=1000, eval_episodes=1)
    assert resumed == stopped and saved == [0, 1, 2]  # continued, not started afresh: iteration 0 not redone

    name = "MagManTask-shaping-nodyn-v0.zip"
    a, b = (algo_class("sac").load(run / name) for run in (whole, resumed))
    for part in ("actor", "critic"):
        pairs = zip(getattr(a, part).state_dict().values(), getattr(b, part).state_dict().values(), strict=True)
        assert all(th.equal(x, y) for x, y in pairs), part
    record, again = (yaml.safe_load((run / "demonstrations.yml").read_text()) for run in (whole, resumed))
    assert again["history"] == record["history"] and again["env_steps"] == record["env_steps"] == 3 * 2 * 200


def test_a_dagger_state_of_other_settings_is_refused(tmp_path: Path) -> None:
    """Continuing a DAgger state with other settings (here more episodes per iteration) fails in one line."""
    from tasks.errors import UsageError
    from tasks.policies.demonstrations import Demonstrations, _save_state, pretrain_actor

    demo = Demonstrations(expert="planner", iterations=2, episodes=1)
    _save_state(tmp_path, 0, (np.zeros((1, 2), np.float32), np.zeros((1, 2), np.float32)),
                {"iterations_done": 1, "demo": {**vars(demo), "episodes": 5}, "env_seed": 30_000})
    from tasks.catalogue.tasks import get_task

    with pytest.raises(UsageError, match="state of another DAgger") as info:
        pretrain_actor(None, get_task("shaping-nodyn").make, demo, 30_000, state_dir=tmp_path)
    assert "\n" not in str(info.value)


def test_a_stop_during_the_regression_acts_at_the_next_minibatch(tmp_path: Path,
                                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    """A stop asked during iteration 1's regression raises ``Terminated`` before the next minibatch (not after
    the iteration's ``grad_steps``) and keeps iteration 0 in the state (continuing from it is the same as after
    a stop at an episode's end: test_a_run_stopped_during_dagger_resumes_to_the_uninterrupted_actor)."""
    from stable_baselines3 import SAC

    import tasks.policies.demonstrations as demonstrations
    from tasks.catalogue.tasks import get_task
    from tasks.errors import Terminated

    make = get_task("shaping-nodyn").make
    demo = demonstrations.Demonstrations(expert="planner", iterations=2, episodes=1, grad_steps=30, batch_size=16)

    minibatches: list[int] = []
    act = demonstrations._deterministic_action

    def counted(m: Any, obs: Any) -> Any:
        minibatches.append(len(obs))
        return act(m, obs)

    monkeypatch.setattr(demonstrations, "_deterministic_action", counted)
    model = SAC("MlpPolicy", make(), policy_kwargs={"net_arch": [16]}, seed=0)
    with pytest.raises(Terminated):
        demonstrations.pretrain_actor(model, make, demo, 30_000, log=None,
                                      state_dir=tmp_path / demonstrations.STATE_DIR,
                                      stop=lambda: len(minibatches) > demo.grad_steps + 5)
    assert len(minibatches) == demo.grad_steps + 6  # stopped at the next minibatch of iteration 1
    assert demonstrations.iterations_done(tmp_path) == 1  # the finished iteration is kept


#: a run whose only DAgger iteration regresses for hours; the script says when its regression has begun
_ENDLESS_REGRESSION = """
import sys
import tasks.policies.demonstrations as d
from tasks.training.train import train

act = d._deterministic_action
def announce(model, obs):
    if not announce.said:
        announce.said = True
        print("regressing", flush=True)
    return act(model, obs)
announce.said = False
d._deterministic_action = announce
demo = {"expert": "planner", "iterations": 1, "episodes": 1, "grad_steps": 10**8, "batch_size": 16}
train("shaping-nodyn", "sac", seed=0, steps=10, log_dir=sys.argv[1], eval_freq=1000, eval_episodes=1,
      progress_bar=False, rerun=False, hyper_overrides={"learning_starts": 1000, "batch_size": 16,
      "buffer_size": 2000, "policy_kwargs": {"net_arch": [16]}, "demonstrations": demo}, recipe="scratch")
"""


def test_sigterm_during_the_regression_stops_the_run_within_seconds(tmp_path: Path) -> None:
    """A real process: a SIGTERM during DAgger's regression ends the run within a few seconds (it took the
    rest of the iteration's ``grad_steps`` before, 42 s on a default setting), saying where its state is."""
    import signal
    import subprocess
    import time

    root = Path(__file__).resolve().parent.parent
    proc = subprocess.Popen([sys.executable, "-c", _ENDLESS_REGRESSION, str(tmp_path)], cwd=root,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        lines = []
        assert proc.stdout is not None
        for line in proc.stdout:  # ends at EOF should the script fail before its regression
            lines.append(line)
            if line.strip() == "regressing":
                break
        assert lines and lines[-1].strip() == "regressing", "".join(lines)
        proc.send_signal(signal.SIGTERM)
        start = time.monotonic()
        out, _ = proc.communicate(timeout=60)
        waited = time.monotonic() - start
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    # 10^8 Adam steps would take hours: stopping within 15 s (under a loaded CI machine) is at the next minibatch
    assert waited < 15, f"the run took {waited:.1f} s to stop after SIGTERM"
    assert "terminated (SIGTERM) during the demonstrations" in out, out
    assert not list(tmp_path.rglob("*.zip"))  # no model: the only iteration had not finished
