"""Every physical constant of the simulator, named once, with its source.

"model.md N" is section N of ``docs/model.md``, the model's own document; "seed x.y" is section x.y of the
source thesis it cites.
All values are SI: metres, kilograms, seconds, newtons, amperes, tesla.
"""

from __future__ import annotations

from dataclasses import dataclass

# --- The platform (model.md 1) ---------------------------------------------------------------------------
COIL_PITCH = 0.025  # m, distance between neighbouring coil centres (model.md 1)
COIL_OFFSET = 0.0125  # m, centre of the first coil from the arena edge (model.md 1)
GRID_SIZE = 8  # coils per side of the MagMan array (model.md 1)
ARENA_WIDTH = 0.2  # m (model.md 1)
ARENA_HEIGHT = 0.2  # m (model.md 1)
CURRENT_MIN = 0.0  # A, hardware range (model.md 1)
CURRENT_MAX = 0.44  # A, hardware range (model.md 1)

# Field gain f(i) = F_GAIN_SCALE * atan(F_GAIN_LINEAR |i| + F_GAIN_QUADRATIC i^2) * sgn(i) (model.md 1).
F_GAIN_SCALE = 0.889  # dimensionless
F_GAIN_LINEAR = 2.51  # 1/A
F_GAIN_QUADRATIC = 5.38  # 1/A^2

CONTROL_PERIOD = 0.02  # s, camera and control loop at 50 frames/s (model.md 1)
POSITION_NOISE_STD_REAL = 0.0007  # m, camera measurement noise of the real platform (model.md 1)
LOOP_DELAY_FRAMES_REAL = 2  # frames (40 ms) of loop delay of the real platform (model.md 1)

# --- Field model (model.md 3) ----------------------------------------------------------------------------
FIELD_A = 3.565e-5  # T m^2, monopole field constant a (model.md 3)

# --- Ball dynamics (model.md 3) --------------------------------------------------------------------------
ROLLING_MASS_FACTOR = 7.0 / 5.0  # m_eff = 7/5 m for a rolling solid sphere (model.md 3)
C_RR_15MM = 4.25e-4  # rolling-resistance coefficient of the 15 mm ball (model.md 3)
C_RR_REFERENCE_DIAMETER = 0.015  # m; C_rr = C_RR_15MM * (15 mm / D) (model.md 3)
C_EDDY = 0.115  # N s/T, eddy-current damping coefficient, all sizes (model.md 3, seed 3.1.1)
GRAVITY = 9.81  # m/s^2, standard gravity (normal force m g, model.md 3)

# --- Polygons (model.md 4) -------------------------------------------------------------------------------
TRIANGLE_DAMPING = 0.58  # 1/s, casing friction k of the right triangle (model.md 4, seed eq. 3.2-3.3)
# Decision (model.md 4 leaves it to us): the casing is 3 mm PLA, 1240 kg/m^3 -> 3.72 kg/m^2 of plate.
PLASTIC_AREAL_DENSITY = 1240.0 * 0.003  # kg/m^2
TRIANGLE_LEG = 0.05  # m, default leg of the right isosceles triangle (decision; seed fig. 1.3 shows ~5 cm)

# --- Collisions (model.md 5) -----------------------------------------------------------------------------
BALL_RESTITUTION = 0.7
BALL_FRICTION = 0.2
POLYGON_RESTITUTION = 0.1
POLYGON_FRICTION = 0.3
COLLISION_SLOP = 1e-4  # m; pymunk's default 0.1 would be 100 mm in metre units (model.md 5)

# --- Simulation modes (model.md 6) -----------------------------------------------------------------------
COILS_PHYSICS_DT = 1.0 / 200.0  # s, the source's sub-step in coils mode (model.md 6; the default is finer, below)
FORCES_PHYSICS_DT = 1.0 / 50.0  # s, the source's step in forces mode (model.md 6)
COILS_SUBSTEPS = round(CONTROL_PERIOD / COILS_PHYSICS_DT)  # 4: the source's sub-steps per control step (model.md 6)
# Decision: at most 64 sub-steps per control step (0.3 ms), however fast or stiff the motion.
MAX_SUBSTEPS = 64
# Decision (issue 30): the tolerance of coils mode's error control (an option, ``substep_tolerance``; not the
# default): the estimated position error each sub-step may make, m (magman_env.engines.rigid,
# RigidEngine._step_adaptive). Chosen so that every 1 s scenario of benchmarks/fidelity.py stays within 1 mm of the
# converged reference (benchmarks/results/fidelity.md).
SUBSTEP_TOLERANCE = 1e-8
# Decision (issue 30): the error control takes at least 16 sub-steps per control step (1.25 ms) while a body can
# reach another or a wall within the control step: pymunk applies a contact's impulse to the positions one
# sub-step late, an error of first order in the sub-step that the force-based estimate does not see.
CONTACT_SUBSTEPS = 16
# Decision (issue 30: accurate by default; departs from model.md 6's 1/200 s, the same model integrated finer): in
# coils mode the default is a fixed CONTACT_SUBSTEPS sub-steps per control step (1.25 ms). Measured on every 1 s
# scenario of benchmarks/fidelity.py (benchmarks/results/fidelity.md): worst error 0.96 mm against the engine 100x
# finer (ball-ball contact, the binding case; first order in the step), against 6.1 mm at 4 (neighbours toggled
# near a 15 mm ball's resonance), 1.2 mm at 12; the error control at SUBSTEP_TOLERANCE is within 1 mm too but
# about 6x slower (not fused).
DEFAULT_COILS_SUBSTEPS = CONTACT_SUBSTEPS
FORCE_ACTION_LIMIT = 0.2  # N per axis, position-control bound of the requested force (model.md 6, seed 4.2.2)
VIRTUAL_COIL_DISTANCE = COIL_PITCH / 2.0  # m, l in the forces-mode resistance model (model.md 6, seed 3.1.2)
# Decision (model.md 6 says only "proportional"): without dynamics a ball moves KINEMATIC_GAIN metres per
# newton each control step, so the 0.2 N bound moves it 5 mm per step (0.25 m/s).
KINEMATIC_GAIN = 0.025  # m/N per control step


@dataclass(frozen=True)
class BallSpec:
    """Identified constants of one steel ball size (model.md 2, table; the column is the DIAMETER).

    Attributes:
        diameter: m.
        mass: kg.
        c: N m^5, force constant of the coil model (negative: the coil attracts).
        d: m, height of the virtual monopole below the ball centre.
    """

    diameter: float
    mass: float
    c: float
    d: float

    @property
    def radius(self) -> float:
        """Ball radius in metres."""
        return self.diameter / 2.0

    @property
    def rolling_resistance(self) -> float:
        """C_rr = 4.25e-4 * (15 mm / D), dimensionless (model.md 3: C_rr = b / r)."""
        return C_RR_15MM * (C_RR_REFERENCE_DIAMETER / self.diameter)


# model.md 2, table 1.1 of the source (diameters).
BALL_10MM = BallSpec(diameter=0.010, mass=4.09e-3, c=-2.041e-10, d=0.0133)
BALL_15MM = BallSpec(diameter=0.015, mass=13.76e-3, c=-5.407e-10, d=0.0143)
BALL_20MM = BallSpec(diameter=0.020, mass=32.64e-3, c=-16.60e-10, d=0.0166)
BALL_30MM = BallSpec(diameter=0.030, mass=110e-3, c=-18.5e-10, d=0.0216)
BALL_SPECS: dict[int, BallSpec] = {10: BALL_10MM, 15: BALL_15MM, 20: BALL_20MM, 30: BALL_30MM}

# --- Validation of user-given states -------------------------------------------------------------------
# Decision (issue 9): a starting speed above MAX_STARTING_SPEED m/s is refused. The actuators never drive a
# body that fast: the fastest measured is 0.52 m/s (30 mm ball, 0.2 N on both axes for 0.8 s, forces mode),
# 0.25 m/s (10 mm ball, coils bang-bang at 0.44 A) and 0.25 m/s without dynamics (5 mm per step). A round
# 1 m/s leaves room for a collision's rebound and still crosses the 0.2 m arena in no less than 0.2 s.
MAX_STARTING_SPEED = 1.0  # m/s, per body, |v|

# --- No dynamics, the source's rule (seed eq. 3.28) -----------------------------------------------------
# Decision (the seed gives no constant): K in Delta x = -K sum_m i_m (x - x_m) / |x - x_m|^3, m^3/A, chosen
# so that a 15 mm ball one pitch (25 mm) from a coil at 0.44 A moves as far as under the model law
# (KINEMATIC_GAIN * 0.0241 N = 0.60 mm per step): K = 6.03e-4 m * (0.025 m)^2 / 0.44 A.
SEED_KINEMATIC_GAIN = 8.56e-7  # m^3/A per control step
# Longest displacement of one step under the seed's rule, m: what the largest requested force
# (FORCE_ACTION_LIMIT) gives along one axis without dynamics, 0.2 N * 0.025 m/N.
KINEMATIC_MAX_STEP = FORCE_ACTION_LIMIT * KINEMATIC_GAIN
