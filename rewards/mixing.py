"""Mixing of two groups (model.md 8): L = ||G_r - u|| + ||G_b - u|| + ||G_r - G_b||.

G_r and G_b are the kernel sums of the red and blue balls, each normalised like the shaping kernels (sigma and
k from the group's own count); u is the uniform density; ||.|| is the L2 norm over the arena, computed in
closed form. Positions in metres; the loss has units 1/m.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
from numpy.typing import NDArray

from rewards import squared_sum
from rewards.kernels import GaussianSet, cross_integral, self_integral, uniform_integral

FloatArray = NDArray[np.float64]


def mixing_terms(red: FloatArray, blue: FloatArray, width: float, height: float) -> dict[str, float]:
    """The three distances: ``red_uniform``, ``blue_uniform``, ``red_blue`` (1/m), and their sum ``mixing``."""
    area = width * height

    def alone(pos: FloatArray) -> tuple[GaussianSet | None, float, float]:
        """An absent group (a variable-count episode) has density 0."""
        if len(pos) == 0:
            return None, 0.0, 0.0
        g = GaussianSet.balls(pos, area)
        return g, self_integral(g, width, height)[0], uniform_integral(g, width, height)[0]

    gr, rr, ru = alone(red)
    gb, bb, bu = alone(blue)
    rb = cross_integral(gr, gb, width, height)[0] if gr is not None and gb is not None else 0.0
    uu = 1.0 / area
    d_ru = float(np.sqrt(max(rr - 2.0 * ru + uu, 0.0)))
    d_bu = float(np.sqrt(max(bb - 2.0 * bu + uu, 0.0)))
    d_rb = float(np.sqrt(max(rr - 2.0 * rb + bb, 0.0)))
    return {"red_uniform": d_ru, "blue_uniform": d_bu, "red_blue": d_rb, "mixing": d_ru + d_bu + d_rb}


def mixing_loss(red: FloatArray, blue: FloatArray, width: float, height: float) -> float:
    """L = ||G_r - u|| + ||G_b - u|| + ||G_r - G_b|| (1/m)."""
    return mixing_terms(red, blue, width, height)["mixing"]


class MixingReward:
    """Terms: ``mixing`` (the loss), its three parts, and ``action`` (mean squared action per ball);
    reward = -mixing - action. ``ctx``: positions, groups (N,) of 0 (red) / 1 (blue), action_per_object,
    width, height."""

    TERMS = ("mixing", "red_uniform", "blue_uniform", "red_blue", "action")
    DEFAULT_WEIGHTS: Mapping[str, float] = {"mixing": -1.0, "action": -1.0}

    def terms(self, ctx: Mapping[str, Any]) -> dict[str, float]:
        pos, groups, act = ctx["positions"], ctx["groups"], ctx["action_per_object"]
        out = mixing_terms(pos[groups == 0], pos[groups == 1], ctx["width"], ctx["height"])
        out["action"] = squared_sum(act) / len(act)
        return out


def mixing_loss_and_grad(red: FloatArray, blue: FloatArray, width: float,
                         height: float) -> tuple[float, FloatArray, FloatArray]:
    """The mixing loss and its gradients with respect to the red (R, 2) and blue (B, 2) positions (1/m^2)."""
    area = width * height
    gr, gb = GaussianSet.balls(red, area), GaussianSet.balls(blue, area)
    rr, d_rr = self_integral(gr, width, height, True)
    bb, d_bb = self_integral(gb, width, height, True)
    ru, d_ru = uniform_integral(gr, width, height, True)
    bu, d_bu = uniform_integral(gb, width, height, True)
    rb, d_rb_blue = cross_integral(gr, gb, width, height, True)
    _, d_rb_red = cross_integral(gb, gr, width, height, True)
    uu = 1.0 / area
    eps = 1e-12
    n_ru = np.sqrt(max(rr - 2 * ru + uu, eps))
    n_bu = np.sqrt(max(bb - 2 * bu + uu, eps))
    n_rb = np.sqrt(max(rr - 2 * rb + bb, eps))
    grad_red = (d_rr - 2 * d_ru) / (2 * n_ru) + (d_rr - 2 * d_rb_red) / (2 * n_rb)
    grad_blue = (d_bb - 2 * d_bu) / (2 * n_bu) + (d_bb - 2 * d_rb_blue) / (2 * n_rb)
    return float(n_ru + n_bu + n_rb), grad_red, grad_blue
