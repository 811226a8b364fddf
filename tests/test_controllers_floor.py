"""The classical references on the settings and seeds beyond the tested ones (issue 27, section 5): the PID on
``position-5`` with goals too close for two balls to reach head-on, the planned-arrangement mixing controller
with dynamics against its floor, and the one-line error of ``benchmarks/baselines.py --only`` for a TEXT that
selects nothing.

The episode checks are quick checks on a handful of seeds (the full figures, 40 development and 40 held-out
seeds, are in ``benchmarks/results/baselines.md``); the mixing one takes about 5-10 s (the arrangement is
planned once, a few seconds; two episodes)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from magman_env.control import ArrangementController
from magman_env.control.pid import CONTACT_CLEARANCE, pass_around, separate_targets
from rewards.position import GOAL_TOLERANCE
from tasks.catalogue.tasks import get_task
from tasks.evaluation.evaluate import evaluate, optimal_loss, run_episode

ROOT = Path(__file__).resolve().parent.parent
RADIUS = 0.0075  # m, the default 15 mm ball
MIXING_FLOOR = 0.80  # normalised score of a classical mixing reference with dynamics (issue 27)
L_OPT_MARGIN = 0.01  # the score's overestimate from the one-start L_opt below is about 0.005


def _pair_distance(p: np.ndarray) -> float:
    return float(np.hypot(*(p[0] - p[1])))


def test_separate_targets_moves_close_goals_apart_within_the_tolerance() -> None:
    goals = np.array([[0.10, 0.10], [0.108, 0.10], [0.15, 0.05]])
    radius, present = np.full(3, RADIUS), np.ones(3, dtype=bool)
    targets = separate_targets(goals, radius, present)
    assert _pair_distance(targets[:2]) >= 2 * RADIUS + CONTACT_CLEARANCE - 1e-9
    assert np.all(np.hypot(*(targets - goals).T) < GOAL_TOLERANCE)
    assert np.array_equal(targets[2], goals[2])  # a ball far from the others keeps its goal
    apart = np.array([[0.05, 0.05], [0.15, 0.15]])
    assert np.array_equal(separate_targets(apart, radius[:2], present[:2]), apart)


def test_separate_targets_keeps_goals_no_ball_pair_can_reach() -> None:
    """Goals 2 mm apart: no two 15 mm balls can both be within 5 mm; both keep their goals."""
    goals = np.array([[0.10, 0.10], [0.102, 0.10]])
    assert np.array_equal(separate_targets(goals, np.full(2, RADIUS), np.ones(2, dtype=bool)), goals)


def test_separate_targets_ignores_absent_balls() -> None:
    goals = np.array([[0.10, 0.10], [0.108, 0.10]])
    assert np.array_equal(separate_targets(goals, np.full(2, RADIUS), np.array([True, False])), goals)


def test_pass_around_turns_a_head_on_pair_and_leaves_an_ordered_one() -> None:
    x = np.array([[0.10, 0.10], [0.115, 0.10]])  # touching, ball 0 on the left
    swapped = np.array([[0.13, 0.101], [0.08, 0.10]])  # each target beyond the other ball
    push = np.array([[0.05, 0.0], [-0.05, 0.0]])  # head-on
    radius, present = np.full(2, RADIUS), np.ones(2, dtype=bool)
    extra = pass_around(x, push, swapped, radius, present)
    assert np.allclose(extra[:, 0], 0.0) and abs(extra[0, 1]) > 0.01
    assert np.allclose(extra[0], -extra[1])
    assert extra[0, 1] > 0  # toward the side its target lies on (y of the target above the other's)
    ordered = swapped[::-1]
    assert np.all(pass_around(x, push, ordered, radius, present) == 0.0)
    assert np.all(pass_around(x, push, swapped, radius, np.array([True, False])) == 0.0)


@pytest.mark.parametrize("seed", [2020, 2102])
def test_pid_finishes_position_5_with_goals_closer_than_two_balls(seed: int) -> None:
    """Seed 2020: two goals 8.2 mm apart; seed 2102: 8.1 mm, the balls arriving from the wrong sides. Both
    reachable (each ball 5 mm from its goal leaves 15 mm between them); the PID without target separation and
    passing stalled with two balls 11 mm off their goals until the episode ended."""
    summary = evaluate("position-5", seeds=range(seed, seed + 1))
    assert summary["success_rate"] == 1.0


def test_arrangement_mixing_with_dynamics_meets_the_floor() -> None:
    """Quick check on 2 held-out-style seeds (40 seeds: benchmarks/results/baselines.md); the gradient
    controller scored 0.75 and 0.84 on these, 0.79 on 6000-6019."""
    spec = get_task("mixing")
    env = spec.make()
    controller = ArrangementController()
    results = [run_episode(env, controller, seed, spec.metric) for seed in (6000, 6001)]
    base = env.unwrapped
    places = controller.targets[base.active_idx]
    gaps = np.hypot(*(places[:, None] - places[None]).transpose(2, 0, 1)) + np.eye(len(places))
    assert gaps.min() >= 2 * RADIUS  # the plan is one the balls can take
    n_red = int((base.scene.groups == 0).sum())
    # L_opt from the checkerboard start only (about 1 s, the harness's 25 starts about 20 s): 6.10 against the
    # harness's 6.03, which makes a score here about 0.005 higher than the harness's -- hence the margin
    l_opt = optimal_loss(spec.env_id, n_red, len(places) - n_red, '"uniform"', base.width, base.height,
                         float(base.world.radius.max()), starts=0)
    env.close()
    scores = [(r.initial_loss - r.final_loss) / (r.initial_loss - l_opt) for r in results]
    assert min(scores) >= MIXING_FLOOR + L_OPT_MARGIN, scores


def test_baselines_only_with_no_match_is_a_one_line_error() -> None:
    proc = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "baselines.py"), "--only", "nosuch"],
                          capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "'nosuch'" in lines[0] and "position-5" in lines[0] and "mixing" in lines[0]
    assert "Traceback" not in proc.stderr and proc.stdout == ""
