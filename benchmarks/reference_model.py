"""An independent reference of the identified ball model (model.md 1-3), for judging the engine's trajectories.

Written from the spec's formulas alone: nothing here imports the simulator's physics. Forces and fields are
summed coil by coil in plain numpy, grad |B| is taken by central finite differences of |B| (the engine uses
the analytic Jacobian), and the ODE

    m_eff dv/dt = F(x) - C_eddy |v . grad|B|| v/|v| - C_rr (m g + sum |F_z|) v/|v|,   dx/dt = v

is integrated by classical RK4 (0.4 ms in the tests, 0.2 ms in the benchmark: converged to ~1 um, a fourth-order
scheme at 1/12 .. 1/25 of the engine's nominal step). v/|v| is regularised as v / sqrt(|v|^2 + eps^2) with
eps = 1e-5 m/s so that RK4 stays stable when a ball comes to rest (speeds of interest are 1e-2 .. 1 m/s).
Free balls only, away from the walls: contacts are pymunk's. The contact scenarios (``Scenario.contact``) are
judged against :func:`engine_reference` instead, the simulator's own model integrated 100 x finer than its
default step (1,600 fixed sub-steps of 12.5 us per control step; 400 before the default became 16 sub-steps, and
the two references agree to 0.06 mm), which is not independent of the engine but is of its step control.

The scenarios (coils mode, 1 s) are the ones of the physics-accuracy issue (issue 30); ``benchmarks/fidelity.py``
and ``tests/test_fidelity.py`` both use them and :func:`engine_trajectory`, which runs a scenario through the
simulator's public env (only it and :func:`engine_reference` touch the simulator).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from magman_env.physics.constants import DEFAULT_COILS_SUBSTEPS  # step control only, no physics

# Constants re-typed from model.md 1-3 on purpose (not imported from the simulator).
PITCH = 0.025  # m
OFFSET = 0.0125  # m
GAIN = (0.889, 2.51, 5.38)  # f(i) = 0.889 atan(2.51 |i| + 5.38 i^2) sgn(i)
A_FIELD = 3.565e-5  # T m^2
C_EDDY = 0.115  # N s / T
G = 9.81  # m/s^2
BALLS = {  # diameter mm: (mass kg, c N m^5, d m)
    10: (4.09e-3, -2.041e-10, 0.0133),
    15: (13.76e-3, -5.407e-10, 0.0143),
    20: (32.64e-3, -16.60e-10, 0.0166),
    30: (110e-3, -18.5e-10, 0.0216),
}
CONTROL_DT = 0.02  # s
EPS_SPEED = 1e-5  # m/s

COILS = np.array([[OFFSET + PITCH * (k % 8), OFFSET + PITCH * (k // 8)] for k in range(64)])


def coil_index(col: int, row: int) -> int:
    """Index of the coil in column ``col`` and row ``row`` (the env's ordering: row-major from (0, 0))."""
    return row * 8 + col


def gain(i: np.ndarray) -> np.ndarray:
    s, lin, quad = GAIN
    a = np.abs(i)
    return s * np.arctan(lin * a + quad * a * a) * np.sign(i)


@dataclass
class Ball:
    diameter_mm: int

    @property
    def mass(self) -> float:
        return BALLS[self.diameter_mm][0]

    @property
    def m_eff(self) -> float:
        return 1.4 * self.mass

    @property
    def c(self) -> float:
        return BALLS[self.diameter_mm][1]

    @property
    def d(self) -> float:
        return BALLS[self.diameter_mm][2]

    @property
    def c_rr(self) -> float:
        return 4.25e-4 * 15.0 / self.diameter_mm


def _field_norm(p: np.ndarray, f: np.ndarray, d: float) -> float:
    """|B| at p (m) of the monopole coils with gains f, T (model.md 3)."""
    x, y = p[0] - COILS[:, 0], p[1] - COILS[:, 1]
    w = A_FIELD * f / (x * x + y * y + d * d) ** 1.5
    b = np.array([w @ x, w @ y, d * w.sum()])
    return float(np.sqrt(b @ b))


def acceleration(p: np.ndarray, v: np.ndarray, f: np.ndarray, ball: Ball) -> np.ndarray:
    """dv/dt (m/s^2) of one free ball at position p (m), velocity v (m/s), coil field gains f = f(i)."""
    x, y = p[0] - COILS[:, 0], p[1] - COILS[:, 1]
    w = f * f * ball.c / (x * x + y * y + ball.d**2) ** 3
    force = np.array([w @ x, w @ y])
    fz = float(np.abs(w * ball.d).sum())
    h = 1e-7
    grad = np.array([
        (_field_norm(p + [h, 0.0], f, ball.d) - _field_norm(p - [h, 0.0], f, ball.d)) / (2 * h),
        (_field_norm(p + [0.0, h], f, ball.d) - _field_norm(p - [0.0, h], f, ball.d)) / (2 * h),
    ])
    unit = v / np.sqrt(v @ v + EPS_SPEED**2)
    eddy = -C_EDDY * abs(v @ grad) * unit
    rolling = -ball.c_rr * (ball.mass * G + fz) * unit
    return (force + eddy + rolling) / ball.m_eff


def rk4_trajectory(p0: np.ndarray, schedule: Callable[[int], np.ndarray], ball: Ball, steps: int,
                   substeps: int = 100, velocities: list[np.ndarray] | None = None,
                   v0: tuple[float, float] = (0.0, 0.0)) -> np.ndarray:
    """Positions (steps + 1, 2) at every control step; currents ``schedule(k)`` held over control step k.

    ``substeps`` RK4 steps per 20 ms control step (100: 0.2 ms, 6 x finer than the engine's default 1.25 ms and
    fourth order; halving it moves the result by under 1e-7 m, see tests/test_fidelity.py). ``velocities``, when
    given, receives the velocity at every control step. ``v0``: the starting velocity, m/s.
    """
    p, v = np.array(p0, dtype=float), np.array(v0, dtype=float)
    out = [p.copy()]
    if velocities is not None:
        velocities.append(v.copy())
    h = CONTROL_DT / substeps
    for k in range(steps):
        f = gain(schedule(k))

        def rhs(p_: np.ndarray, v_: np.ndarray, f: np.ndarray = f) -> tuple[np.ndarray, np.ndarray]:
            return v_, acceleration(p_, v_, f, ball)

        for _ in range(substeps):
            k1p, k1v = rhs(p, v)
            k2p, k2v = rhs(p + 0.5 * h * k1p, v + 0.5 * h * k1v)
            k3p, k3v = rhs(p + 0.5 * h * k2p, v + 0.5 * h * k2v)
            k4p, k4v = rhs(p + h * k3p, v + h * k3v)
            p = p + h / 6.0 * (k1p + 2 * k2p + 2 * k3p + k4p)
            v = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v)
        out.append(p.copy())
        if velocities is not None:
            velocities.append(v.copy())
    return np.array(out)


@dataclass(frozen=True)
class Scenario:
    """A 1 s coils-mode experiment: one ball from ``start`` with ``velocity`` (m, m/s), and ``others`` more balls
    of the same size at rest; ``contact``: the balls meet each other or a wall (judged by
    :func:`engine_reference`, the RK4 reference has no contacts)."""

    name: str
    start: tuple[float, float]
    schedule: Callable[[int], np.ndarray]
    steps: int = 50
    velocity: tuple[float, float] = (0.0, 0.0)
    others: tuple[tuple[float, float], ...] = ()
    contact: bool = False

    @property
    def starts(self) -> list[tuple[float, float]]:
        return [self.start, *self.others]


def _one_hot(*indices: int, current: float = 0.44) -> np.ndarray:
    cur = np.zeros(64)
    cur[list(indices)] = current
    return cur


_CENTRE = coil_index(3, 3)  # (87.5 mm, 87.5 mm)
_EDGE = coil_index(0, 3)  # (12.5 mm, 87.5 mm), 12.5 mm from the left wall


def _walking(k: int) -> np.ndarray:
    """The powered coil walks along row 3 from column 0, one coil every 120 ms."""
    return _one_hot(coil_index(min(k // 6, 7), 3))


def _toggled(k: int) -> np.ndarray:
    """Two neighbouring coils powered alternately, switching every 100 ms."""
    return _one_hot(_CENTRE if (k // 5) % 2 == 0 else _CENTRE + 1)


_C = COILS[_CENTRE]
SCENARIOS: tuple[Scenario, ...] = (
    Scenario("pulled 14 mm by one coil", (_C[0] + 0.014, _C[1]), lambda k: _one_hot(_CENTRE)),
    Scenario("pulled 14 mm diagonally", (_C[0] + 0.010, _C[1] + 0.0099), lambda k: _one_hot(_CENTRE)),
    Scenario("coil walking along a row", (COILS[_EDGE][0] + 0.002, COILS[_EDGE][1] + 0.001), _walking),
    Scenario("neighbours toggled every 100 ms", (_C[0] + 0.005, _C[1] + 0.002), _toggled),
    # rolls in at 0.15 m/s 0.3 mm off the line through a powered coil and swings back and forth over its centre
    Scenario("rolling over a powered coil's centre", (_C[0] - 0.030, _C[1] + 0.0003), lambda k: _one_hot(_CENTRE),
             velocity=(0.15, 0.0)),
    # two balls 40 mm apart pulled together onto one coil: they collide (restitution 0.7) again and again
    Scenario("two balls colliding over a coil", (_C[0] - 0.020, _C[1] + 0.0005), lambda k: _one_hot(_CENTRE),
             others=((_C[0] + 0.020, _C[1] - 0.0005),), contact=True),
    # the coil next to the left wall pulls the ball past its centre into the wall
    Scenario("pulled into a wall", (COILS[_EDGE][0] + 0.018, COILS[_EDGE][1] + 0.001), lambda k: _one_hot(_EDGE),
             contact=True),
)


def _env(scenario: Scenario, diameter: int, **params: object):  # type: ignore[no-untyped-def]
    import gymnasium as gym

    import magman_env  # noqa: F401  (registers the ids)

    env = gym.make("MagMan/Position-v0", simulation_mode="coils", objects=[f"ball{diameter}"] * len(scenario.starts),
                   **params)
    return env


def _run(env, scenario: Scenario, starts: list[tuple[float, float]], fine: bool = False) -> np.ndarray:  # type: ignore[no-untyped-def]
    velocities = [scenario.velocity] + [(0.0, 0.0)] * len(scenario.others)
    env.reset(seed=0, options={"starting_positions": starts, "starting_velocities": velocities})
    if fine:  # FINE_SUBSTEPS fixed sub-steps, past the env's own bound of 64 (config.MAX_SUBSTEPS)
        engine = env.unwrapped.engine
        engine.tolerance, engine.dt, engine.max_substeps = None, CONTROL_DT / FINE_SUBSTEPS, FINE_SUBSTEPS
    out = [np.array(starts, dtype=float)]
    for k in range(scenario.steps):
        *_, info = env.step(scenario.schedule(k).astype(np.float32))
        out.append(info["true_positions"].copy())
    env.close()
    return np.array(out)


#: the engine reference's sub-steps per control step: 100 x the default's (12.5 us)
FINE_SUBSTEPS = 100 * DEFAULT_COILS_SUBSTEPS


def engine_trajectory(scenario: Scenario, diameter: int, **params: object) -> np.ndarray:
    """The simulator's ball positions (steps + 1, balls, 2), m, over ``scenario`` through ``gym.make`` in coils
    mode with env ``params`` (e.g. ``physics_substeps``, ``substep_tolerance``)."""
    return _run(_env(scenario, diameter, **params), scenario, scenario.starts)


def engine_reference(scenario: Scenario, diameter: int, shift: float = 0.0) -> np.ndarray:
    """The simulator's model integrated 100 x finer than its default step (``FINE_SUBSTEPS`` fixed sub-steps per
    control step), positions (steps + 1, balls, 2) m; ``shift`` (m) moves the first ball's start along x."""
    starts = [(scenario.start[0] + shift, scenario.start[1]), *scenario.others]
    return _run(_env(scenario, diameter), scenario, starts, fine=True)


def reference(scenario: Scenario, diameter: int, substeps: int = 50, shift: float = 0.0) -> np.ndarray:
    """The scenario's reference positions (steps + 1, balls, 2), m: RK4 of the model (``substeps`` per control
    step) for a free ball, :func:`engine_reference` where it has contacts; ``shift`` (m) moves the start along x."""
    if scenario.contact:
        return engine_reference(scenario, diameter, shift)
    start = np.array(scenario.start) + [shift, 0.0]
    free = rk4_trajectory(start, scenario.schedule, Ball(diameter), scenario.steps, substeps=substeps,
                          v0=scenario.velocity)
    if touches_a_wall(free, diameter):  # e.g. a 20 mm ball swinging about the coil next to a wall
        return engine_reference(scenario, diameter, shift)
    return free[:, None, :]


ARENA = 0.2  # m, the arena's side (model.md 1)


def touches_a_wall(positions: np.ndarray, diameter: int) -> bool:
    """True when a ball of ``diameter`` mm at ``positions`` (..., 2) m would overlap a wall of the arena."""
    r = diameter * 5e-4
    return bool(((positions < r) | (positions > ARENA - r)).any())


def max_error(a: np.ndarray, b: np.ndarray) -> float:
    """Largest distance (m) between two trajectories' balls over all control steps."""
    return float(np.sqrt(((np.asarray(a) - np.asarray(b)) ** 2).sum(axis=-1)).max())
