"""The active bodies of an episode as flat arrays: what the actuation and the engines work on.

Body i is either a free ball or a polygon. Every steel ball that a coil pulls on, free or carried, is a
"magnetic ball" m with an owner body and an offset from the owner's centre of mass (zero for free balls).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from magman_env.bodies import Ball, Body, Polygon

FloatArray = NDArray[np.float64]


@dataclass
class World:
    """Per-body and per-magnetic-ball constants, SI units. Built once per reset."""

    bodies: list[Body]
    is_ball: NDArray[np.bool_]  # (n,)
    mass: FloatArray  # (n,) kg; 7/5 m for free balls (rolling), plate + balls for polygons
    gravity_mass: FloatArray  # (n,) kg, the real mass (m g in the normal force)
    moment: FloatArray  # (n,) kg m^2; inf for balls (their spin is folded into the 7/5 mass)
    radius: FloatArray  # (n,) m, ball radius or bounding radius of a polygon
    rolling: FloatArray  # (n,) C_rr of free balls, 0 for polygons
    damping: FloatArray  # (n,) 1/s casing friction of polygons, 0 for balls
    owner: NDArray[np.intp]  # (B,) body of each magnetic ball
    offset: FloatArray  # (B, 2) m, body-frame offset from the owner's centre of mass
    c: FloatArray  # (B,) N m^5
    d: FloatArray  # (B,) m
    all_balls: bool  # no polygons: magnetic ball m is body m

    @classmethod
    def build(cls, bodies: Sequence[Body]) -> World:
        """Flatten ``bodies`` into arrays."""
        owner: list[int] = []
        offset: list[FloatArray] = []
        c: list[float] = []
        d: list[float] = []
        for i, b in enumerate(bodies):
            if isinstance(b, Ball):
                owner.append(i)
                offset.append(np.zeros(2))
                c.append(b.spec.c)
                d.append(b.spec.d)
            else:
                for off, spec in zip(b.local_balls, b.ball_specs, strict=True):
                    owner.append(i)
                    offset.append(off)
                    c.append(spec.c)
                    d.append(spec.d)
        is_ball = np.array([isinstance(b, Ball) for b in bodies])
        return cls(
            bodies=list(bodies),
            is_ball=is_ball,
            mass=np.array([b.effective_mass if isinstance(b, Ball) else b.mass for b in bodies]),
            gravity_mass=np.array([b.spec.mass if isinstance(b, Ball) else b.mass for b in bodies]),
            moment=np.array([np.inf if isinstance(b, Ball) else b.moment for b in bodies]),
            radius=np.array([b.bounding_radius for b in bodies]),
            rolling=np.array([b.spec.rolling_resistance if isinstance(b, Ball) else 0.0 for b in bodies]),
            damping=np.array([b.damping if isinstance(b, Polygon) else 0.0 for b in bodies]),
            owner=np.array(owner, dtype=np.intp),
            offset=np.array(offset).reshape(-1, 2),
            c=np.array(c),
            d=np.array(d),
            all_balls=bool(is_ball.all()),
        )

    @property
    def n(self) -> int:
        """Number of bodies."""
        return len(self.bodies)

    def magnetic_positions(self, positions: FloatArray, angles: FloatArray) -> FloatArray:
        """World positions (B, 2) of every magnetic ball, m."""
        if self.all_balls:
            return positions
        return positions[self.owner] + self.rotated_offsets(angles)

    def rotated_offsets(self, angles: FloatArray) -> FloatArray:
        """Body-frame offsets of the magnetic balls rotated into the world frame, (B, 2) m."""
        a = angles[self.owner]
        cos, sin = np.cos(a), np.sin(a)
        ox, oy = self.offset[:, 0], self.offset[:, 1]
        return np.stack([cos * ox - sin * oy, sin * ox + cos * oy], axis=1)

    def gather(self, per_ball: FloatArray) -> FloatArray:
        """Sum a (B, k) or (B,) array of magnetic-ball quantities onto their owner bodies."""
        if self.all_balls:
            return per_ball
        out = np.zeros((self.n,) + per_ball.shape[1:])
        np.add.at(out, self.owner, per_ball)
        return out
