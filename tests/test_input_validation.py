"""Bad input to the envs and the catalogue's wrapped tasks is refused with one ValueError naming it (issue 27,
section 3): body counts the arena cannot hold (before anything is built), non-finite or wrongly shaped
actions through every action-changing wrapper, and reset options an env does not take."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from conftest import make

import magman_env
from magman_env import Ball, core
from magman_env.bodies import HEX_PACKING_DENSITY, footprint, max_count
from magman_env.physics.constants import BALL_15MM
from tasks.catalogue.tasks import TASKS

HIER_TASKS = tuple(name for name, t in TASKS.items() if any(w == "HierarchicalAction" for w, _ in t.wrappers))
PLATFORM_OPTIONS = ("max_objects", "min_objects", "starting_angles", "starting_positions", "starting_velocities")


def _one_line(err: pytest.ExceptionInfo[BaseException]) -> str:
    text = str(err.value)
    assert "\n" not in text, text
    return text


# --- how many bodies the arena holds ------------------------------------------------------------------------
def _hexagonal_rows(r: float, side: float) -> np.ndarray:
    """Ball centres (m) of a hexagonal arrangement of radius-r balls in a side x side box, rows 2 r apart
    in x and sqrt(3) r in y, every other row shifted by r."""
    rows = []
    for j in range(int(np.floor((side - 2 * r) / (np.sqrt(3) * r))) + 1):
        x0 = r + (r if j % 2 else 0.0)
        xs = np.arange(x0, side - r + 1e-12, 2 * r)
        rows.append(np.stack([xs, np.full(len(xs), r + j * np.sqrt(3) * r)], axis=1))
    return np.concatenate(rows)


def test_the_limit_is_the_hexagonal_packing_bound() -> None:
    """15 mm balls in the 0.2 m square: at most floor(0.04 / (2 sqrt(3) r^2)) = 205; a hexagonal arrangement
    in the box holds 188, so the bound refuses no count the arena can hold."""
    ball, r = Ball(BALL_15MM), BALL_15MM.radius
    assert footprint(ball, equal_discs=True) == pytest.approx(np.pi * r ** 2 / HEX_PACKING_DENSITY)
    assert max_count(ball, 0.2, 0.2) == 205
    centres = _hexagonal_rows(r, 0.2)
    gaps = np.hypot(*(centres[:, None] - centres[None]).transpose(2, 0, 1)) + np.eye(len(centres))
    assert gaps.min() >= 2 * r - 1e-12 and centres.min() >= r - 1e-12 and centres.max() <= 0.2 - r + 1e-12
    assert len(centres) == 188 <= max_count(ball, 0.2, 0.2)


def test_a_dense_arrangement_the_sampler_cannot_reach_can_be_given(monkeypatch: pytest.MonkeyPatch) -> None:
    """14 balls hexagonally packed in a 0.06 m square (density 0.69, beyond random placement's ~0.55): the
    sampler fails (given 200 tries per ball here, to keep the test fast), the given positions are taken."""
    monkeypatch.setattr(core, "PLACEMENT_TRIES", 200)
    r = BALL_15MM.radius
    centres = _hexagonal_rows(r, 0.06)
    assert len(centres) == 14
    env = make(width=0.06, height=0.06, n_objects=14, simulate_dynamics=False).unwrapped
    with pytest.raises(ValueError, match=r"could not place the 14 objects .*'starting_positions'") as err:
        env.reset(seed=0)
    _one_line(err)
    env.reset(seed=0, options={"starting_positions": centres})
    np.testing.assert_array_equal(env.engine.positions, centres)


@pytest.mark.parametrize("env_id", ["MagMan/Position-v0", "MagMan/Shaping-v0", "MagMan/Brownian-v0",
                                    "MagMan/CoilForce-v0"])
def test_too_many_balls_are_refused_before_anything_is_built(env_id: str) -> None:
    """10**9 balls would take gigabytes to build: the check runs first (this test would run out of memory)."""
    with pytest.raises(ValueError, match=r"parameter 'n_objects' = 1000000000: 1000000000 balls of 15 mm do not "
                                         r"fit in the 0\.2 m x 0\.2 m arena; allowed: at most 205 ") as err:
        make(env_id, n_objects=10 ** 9)
    _one_line(err)


def test_the_count_at_the_limit_is_accepted_and_one_more_is_refused() -> None:
    gym.make("MagMan/Shaping-v0", n_objects=205, simulate_dynamics=False)  # construction only, no placement
    with pytest.raises(ValueError, match="at most 205"):
        gym.make("MagMan/Shaping-v0", n_objects=206, simulate_dynamics=False)


def test_the_limit_scales_with_the_arena() -> None:
    with pytest.raises(ValueError, match=r"0\.1 m x 0\.1 m arena.*at most 51 "):
        make(width=0.1, height=0.1, n_objects=52)


@pytest.mark.parametrize(("n_red", "n_blue"), [(10 ** 9, 5), (5, 10 ** 9), (103, 103)])
def test_too_many_mixing_balls_are_refused(n_red: int, n_blue: int) -> None:
    with pytest.raises(ValueError, match="at most 205") as err:
        make("MagMan/Mixing-v0", n_red=n_red, n_blue=n_blue)
    _one_line(err)


@pytest.mark.parametrize("n_red", [0, -1, 2.5, "lots"])
def test_mixing_group_sizes_must_be_positive_integers(n_red: object) -> None:
    with pytest.raises(ValueError, match=r"MixingEnv: parameter 'n_red' must be an integer >= 1"):
        make("MagMan/Mixing-v0", n_red=n_red)


def test_an_explicit_objects_list_is_counted_by_its_footprints() -> None:
    with pytest.raises(ValueError, match=r"parameter 'objects': 206 balls of 15 mm do not fit.*at most 205") as err:
        make(objects=["ball15"] * 206)
    _one_line(err)
    # triangles count by their area: 60 x 1.25e-3 m^2
    with pytest.raises(ValueError, match=r"parameter 'objects': 60 bodies do not fit.*footprints sum to 0\.075 m\^2"):
        make(objects=["triangle"] * 60, simulation_mode="coils")
    make(objects=["ball10", "ball20", "triangle"], simulation_mode="coils")  # a few mixed bodies still fit


# --- actions through every wrapper ----------------------------------------------------------------------------
@pytest.mark.parametrize("bad", [np.inf, -np.inf, np.nan])
@pytest.mark.parametrize("name", sorted(TASKS))
def test_every_catalogue_task_refuses_a_non_finite_action(name: str, bad: float) -> None:
    env = TASKS[name].make()
    env.reset(seed=0)
    action = np.zeros(env.action_space.shape)
    action[-1] = bad
    n = env.action_space.shape[0]
    with pytest.raises(ValueError, match=rf"action element {n - 1} is {bad} \(NaN or inf") as err:
        env.step(action)
    _one_line(err)


@pytest.mark.parametrize("env_id", magman_env.ENV_IDS)
@pytest.mark.parametrize("bad", [np.inf, -np.inf])
def test_every_registered_id_refuses_an_infinite_action(env_id: str, bad: float) -> None:
    env = make(env_id)
    env.reset(seed=0)
    action = np.zeros(env.action_space.shape)
    action[0] = bad
    with pytest.raises(ValueError, match=rf"action element 0 is {bad}"):
        env.step(action)


@pytest.mark.parametrize("name", ["coil-arena", *HIER_TASKS])
def test_wrapped_actions_of_the_wrong_shape_are_refused(name: str) -> None:
    env = TASKS[name].make()
    env.reset(seed=0)
    n = env.action_space.shape[0]
    with pytest.raises(ValueError, match=rf"action must have shape \({n},\), got \(1, {n}\).*same size") as err:
        env.step(np.zeros((1, n)))
    _one_line(err)
    with pytest.raises(ValueError, match=rf"action must have shape \({n},\), got \({n + 1},\)"):
        env.step(np.zeros(n + 1))
    with pytest.raises(ValueError, match="action must be real numbers"):
        env.step(np.array(["0"] * n))


def test_the_hierarchy_tasks_are_the_catalogues() -> None:
    """The parametrised checks above cover every hierarchical task (the method-tasks of before are recipes)."""
    assert set(HIER_TASKS) == {"shaping-hier", "shaping-hier-mean", "shaping-20-hier", "shaping-hier-real",
                               "mixing-hier"}


def test_a_valid_hierarchy_action_still_steps() -> None:
    env = TASKS["shaping-hier"].make()
    env.reset(seed=0)
    _, _, _, _, info = env.step(np.full(env.action_space.shape, 0.1, dtype=np.float32))
    assert info["hold_steps"] == 10


# --- reset options ------------------------------------------------------------------------------------------
@pytest.mark.parametrize("env_id", ["MagMan/Shaping-v0", "MagMan/Mixing-v0", "MagMan/Brownian-v0",
                                    "MagMan/CoilForce-v0"])
@pytest.mark.parametrize("goals", [[[0.1, 0.1]], [[np.nan, np.nan]]])
def test_goals_are_refused_where_the_task_has_none(env_id: str, goals: list[list[float]]) -> None:
    env = make(env_id)
    with pytest.raises(ValueError, match=r"unknown reset option\(s\) \['goals'\] for \w+Env; valid: \[") as err:
        env.reset(seed=0, options={"goals": goals})
    text = _one_line(err)
    assert all(repr(o) in text for o in PLATFORM_OPTIONS), text


def test_goals_are_refused_through_the_hierarchy() -> None:
    env = TASKS["shaping-hier"].make()
    with pytest.raises(ValueError, match=r"unknown reset option\(s\) \['goals'\]"):
        env.reset(seed=0, options={"goals": [[0.1, 0.1]] * 10})


def test_position_takes_goals_and_refuses_nan_ones() -> None:
    env = make(n_objects=2)
    env.reset(seed=0, options={"goals": [[0.05, 0.05], [0.15, 0.15]]})
    np.testing.assert_array_equal(env.unwrapped.goals, [[0.05, 0.05], [0.15, 0.15]])
    with pytest.raises(ValueError, match=r"reset option 'goals': row 1 is \(nan, 0\.1\); allowed: finite"):
        env.reset(seed=0, options={"goals": [[0.05, 0.05], [np.nan, 0.1]]})


def test_coil_force_lists_its_own_option() -> None:
    with pytest.raises(ValueError, match=r"valid: \[.*'desired_forces'"):
        make("MagMan/CoilForce-v0").reset(seed=0, options={"goal": [[0.1, 0.1]]})
