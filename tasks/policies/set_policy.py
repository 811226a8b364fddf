"""Object-set (permutation-equivariant) actors and critics for SB3's SAC and DDPG (and TD3).

A flat MLP over the padded observation has to learn the same per-ball behaviour once per input slot and
cannot know that swapping two balls changes nothing. These networks split the observation into objects with
the env's :class:`~magman_env.layout.ObservationLayout` and share every weight across objects:

* **Per-object features.** Object i's feature vector is its columns in every stacked frame (oldest first:
  ``x, y, [vx, vy], task columns``), followed by its own two entries (Fx_i, Fy_i) of every stacked action block
  (delay line, :class:`~magman_env.wrappers.HistoryStack`). Decision: an object gets only its *own* past
  forces, not the whole stacked action; the others' reach it through the pooled context, and the features stay
  equivariant. Every feature is divided by the observation space's finite positive upper bound (positions by
  the arena size, forces by the force limit; unbounded columns such as velocities as they are).
* **Mask.** An object is present when its ``x`` in the newest frame is not :data:`~magman_env.layout.ABSENT`.
  Absent objects' features are replaced by zeros before any layer reads them and are left out of every pool, so
  whatever their padding holds, nothing changes (tested).
* **Actor.** A shared encoder MLP e_i = phi(x_i); a context c = [masked mean, masked max] of the e_i over the
  present objects; a shared head psi([e_i, c]) giving object i's action (Fx_i, Fy_i) (SAC: its mean and log
  std). The action vector is laid out as the forces-mode action (Fx_1, Fy_1, Fx_2, ...); absent objects get 0.
* **Critic.** The same two stages over (object, action) pairs: e_i = phi([x_i, a_i]), c = pool(e), h_i =
  psi([e_i, c]), Q = g(pool(h)) with the same masked mean/max pool: one value, invariant to the order.
* **Pooling.** ``pooling="meanmax"`` (the default): masked mean + max, O(N) per sample and exactly invariant.
  ``pooling="relation"`` adds, for every object i, a pool over the others of pair messages that see where
  they are from i: m_ij = act(W_e e_j + W_p (p_j - p_i)) (a quarter of the encoder's width),
  r_i = [masked mean, max]_j m_ij, with p the newest
  measured positions, so each object's output can depend on its neighbours' relative positions, not only on
  a summary of the whole set. It is O(N^2) per sample (a relational layer rather than softmax attention: the
  same pairwise reach without a softmax over a handful of objects). Measured on shaping, 10 balls (issue 12):
  the mean/max policy missed the flat MLP's score in half its steps; ``benchmarks/policy_cost.py`` gives the
  relation pool's cost. ``pooling="pairs"`` makes the message a two-layer function of both objects,
  m_ij = act(W_2 act(W_e e_j + W_s e_i + W_p (p_j - p_i))) (half the encoder's width), so it can depend on
  whether i and j match (mixing's groups); a one-layer message cannot make a local bump of p_j - p_i.
* **SAC's entropy over absent objects.** Their Gaussian dimensions are fixed (mean 0, std 1, action set to 0)
  and left out of the log-probability, which is the present dimensions' sum scaled by
  ``action_dim / present_dims``: the per-dimension entropy SAC's target ``-action_dim`` asks for stays -1
  whatever the number of present objects (with every object present it is SB3's log-probability exactly).

**Speed (issue 31).** With ReLU (the default) :class:`SetEncoder` runs every layer on (B * N, D) rows with
in-place ReLUs, computes the mask's float forms once per forward for the actor or for all critics together,
pools with one multiply (none when every object is present) and a custom backward, and batches the
relation's pairs: its max pool needs no pair tensor (relu is monotone), its mean one (B, N, N, P) tensor.
The critics skip the weight gradients of the actor loss (:class:`SetCritic`), the optimizers are
torch's fused Adam (:mod:`tasks.policies.optimizers`), and building a set policy tells glibc to keep freed memory
(:func:`retain_freed_memory`). The outputs are those of :meth:`SetEncoder.reference`, the straightforward
computation (bit for bit on the shipped agents; tested on random inputs, gradients too).

Use it by name, ``policy: "SetPolicy"`` in a zoo entry of ``sac.yml`` or ``ddpg.yml``: importing this module
adds the name to ``SAC.policy_aliases`` and ``TD3.policy_aliases`` (DDPG's); :func:`tasks.catalogue.configs.algo_class`
imports it, so ``make train`` and sweeps know it, and ``python -m rl_zoo3.train ... --gym-packages
tasks.catalogue.tasks tasks.policies.set_policy`` does too. The layout comes in ``policy_kwargs["layout"]`` (``make
train`` fills it from ``observation_layout(env)``, see :func:`layout_kwargs`), or is inferred from the spaces
(:func:`infer_layout`, for rl_zoo3); it is saved with the model, so ``SAC.load`` works in a fresh process.
Since no weight depends on the number of objects, :func:`adapt_model` moves a trained model to an env with
another object count (e.g. 20 balls after training on 15).

Not supported: coils mode (the action is not per object), the zoo's ``frame_stack`` (FrameStackObservation
publishes no layout; use ``HistoryStack``), ``normalize`` (VecNormalize would move the ABSENT marker the mask
reads), gSDE.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import asdict
from typing import Any

import numpy as np
import torch as th
from gymnasium import spaces
from stable_baselines3.common.distributions import SquashedDiagGaussianDistribution
from stable_baselines3.common.policies import BaseModel, BasePolicy
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
from stable_baselines3.sac.policies import LOG_STD_MAX, LOG_STD_MIN, SACPolicy
from stable_baselines3.td3.policies import TD3Policy
from torch import nn

from magman_env.layout import ABSENT, ObservationLayout, observation_layout
from tasks.policies.constant_critic import weights_as_constants
from tasks.policies.optimizers import fast_optimizer_kwargs

__all__ = ["POLICY_NAME", "SetActor", "SetCritic", "SetSACActor", "SetSACPolicy", "SetTD3Policy", "adapt_model",
           "infer_layout", "is_set_policy", "layout_from", "layout_kwargs", "register", "retain_freed_memory"]

#: the name zoo entries use: ``policy: "SetPolicy"``
POLICY_NAME = "SetPolicy"
DEFAULT_ARCH = [64, 64]
POOLINGS = ("meanmax", "relation", "pairs")
#: the poolings with pair messages (``relation``: one layer from e_j and p_j - p_i; ``pairs``: two layers
#: that also read e_i, so a message can depend on both objects' features, e.g. whether their groups match)
PAIR_POOLINGS = ("relation", "pairs")
#: the pair messages of ``pooling="relation"`` are this many times narrower than the encoder (their cost is
#: O(N^2) per sample: at the full width a SAC update on 10 balls took 272 ms against 59 for mean/max)
PAIR_WIDTH_DIVISOR = 4
#: how far below the present objects an absent object's activations are put before the max pool
ABSENT_OFFSET = 1e30
LayoutLike = ObservationLayout | Mapping[str, Any]


# --- the layout ------------------------------------------------------------------------------------------
def layout_from(value: LayoutLike) -> ObservationLayout:
    """An :class:`ObservationLayout` from itself or its dict (as saved with a model; lists for tuples)."""
    if isinstance(value, ObservationLayout):
        return value
    d = dict(value)
    return ObservationLayout(int(d["n_objects"]), tuple(d["columns"]), tuple(int(s) for s in d["frame_offsets"]),
                             tuple((int(s), int(n)) for s, n in d.get("action_blocks", ())), int(d["size"]))


def layout_kwargs(env: Any) -> dict[str, Any]:
    """``{"layout": {...}}`` for ``policy_kwargs``: the layout of ``env`` (a gym env or a VecEnv) as a plain
    dict, which is what a saved model keeps."""
    if hasattr(env, "get_attr") and hasattr(env, "num_envs"):
        layout = env.get_attr("observation_layout", [0])[0]
    else:
        layout = observation_layout(env)
    return {"layout": asdict(layout_from(layout))}


def infer_layout(observation_space: spaces.Box, action_space: spaces.Box) -> ObservationLayout:
    """The layout of a forces-mode MagMan observation from its spaces alone (for ``rl_zoo3``, which cannot pass
    the env's): N = action size / 2; a stack alternates F frames of N x C entries with F - 1 actions, so every
    (F, C) that fills the vector is tried, and the one whose action blocks carry the action space's bounds and
    whose frames have ABSENT as the lower bound of every x and y is taken. ``ValueError`` when none or several
    fit (then give ``policy_kwargs["layout"]``)."""
    size = int(np.prod(observation_space.shape))
    act = int(np.prod(action_space.shape))
    if len(observation_space.shape) != 1 or act % 2:
        raise ValueError(f"SetPolicy needs a flat observation and a forces-mode action (2 per object); got "
                         f"observation shape {observation_space.shape}, action shape {action_space.shape}")
    n = act // 2
    low, high = observation_space.low.reshape(-1), observation_space.high.reshape(-1)
    a_low, a_high = action_space.low.reshape(-1), action_space.high.reshape(-1)
    found: list[ObservationLayout] = []
    for frames in range(1, size // n + 1):
        rest = size - (frames - 1) * act
        if rest <= 0:
            break
        if rest % (frames * n) or rest // (frames * n) < 2:
            continue
        per = rest // (frames * n)
        fsize, period = n * per, n * per + act
        offsets = tuple(f * period for f in range(frames))
        blocks = tuple((f * period + fsize, act) for f in range(frames - 1))
        ok = all(np.array_equal(low[s:s + act], a_low) and np.array_equal(high[s:s + act], a_high) for s, _ in blocks)
        first = (low[:fsize], high[:fsize])
        for s in offsets:  # frames alike, rows alike, lows ABSENT or unbounded, x and y from ABSENT
            lo, hi = low[s:s + fsize], high[s:s + fsize]
            rows = lo.reshape(n, per)
            ok = (ok and np.array_equal(lo, first[0]) and np.array_equal(hi, first[1])
                  and bool(np.all(rows == rows[0])) and bool(np.all(hi.reshape(n, per) == hi[:per]))
                  and bool(np.all((lo == ABSENT) | np.isneginf(lo))) and bool(np.all(rows[:, :2] == ABSENT)))
        if ok:
            columns = ("x", "y", *(f"c{j}" for j in range(2, per)))
            found.append(ObservationLayout(n, columns, offsets, blocks, size))
    if len(found) != 1:
        raise ValueError(f"cannot infer the observation layout from the spaces ({len(found)} candidates for "
                         f"observation size {size}, {n} objects); give policy_kwargs layout=... (make train does)")
    return found[0]


class ObjectView(nn.Module):
    """Reads a flat observation batch as per-object features and the mask of present objects.

    ``features(obs)``: (B, N, D), absent objects' rows zero; ``mask``: (B, N) bool. The index tensors depend
    on N and are not part of the state dict, so the weights fit any object count.
    """

    def __init__(self, layout: ObservationLayout, observation_space: spaces.Box, action_dim: int) -> None:
        super().__init__()
        n, per = layout.n_objects, layout.per_object
        if layout.size != int(np.prod(observation_space.shape)) or len(observation_space.shape) != 1:
            raise ValueError(f"the layout describes {layout.size} entries, the observation space has shape "
                             f"{observation_space.shape} (the zoo's frame_stack is not supported; use HistoryStack)")
        if action_dim != 2 * n:
            raise ValueError(f"SetPolicy needs the forces-mode action (Fx_1, Fy_1, ...): {2 * n} entries for {n} "
                             f"objects, got {action_dim} (coils mode is not supported)")
        bad = [blk for blk in layout.action_blocks if blk[1] != 2 * n]
        if bad:
            raise ValueError(f"stacked action blocks {bad} are not forces-mode actions of {2 * n} entries")
        idx = np.empty((n, layout.n_frames * per + 2 * len(layout.action_blocks)), dtype=np.int64)
        for i in range(n):
            cols = [s + i * per + c for s in layout.frame_offsets for c in range(per)]
            cols += [s + 2 * i + k for s, _ in layout.action_blocks for k in range(2)]
            idx[i] = cols
        high = np.asarray(observation_space.high, dtype=np.float64).reshape(-1)[idx[0]]
        scale = np.where(np.isfinite(high) & (high > 0), 1.0 / np.where(high > 0, high, 1.0), 1.0)
        self.n_objects = n
        self.feature_dim = idx.shape[1]
        #: where the newest frame's x and y sit in an object's feature vector
        self.position_features = ((layout.n_frames - 1) * per + layout.column("x"),
                                  (layout.n_frames - 1) * per + layout.column("y"))
        self.register_buffer("index", th.as_tensor(idx), persistent=False)
        self.register_buffer("x_index", th.as_tensor(layout.frame_offsets[-1] + per * np.arange(n)), persistent=False)
        self.register_buffer("scale", th.as_tensor(scale, dtype=th.float32), persistent=False)

    def forward(self, obs: th.Tensor) -> tuple[th.Tensor, th.Tensor]:
        mask = obs[:, self.x_index] != ABSENT
        feats = obs[:, self.index] * self.scale
        return feats.masked_fill(~mask.unsqueeze(-1), 0.0), mask


def mlp(sizes: Sequence[int], activation: type[nn.Module], last_activation: bool = True) -> nn.Sequential:
    """Linear layers through ``sizes`` with ``activation`` between them (and after the last with
    ``last_activation``)."""
    layers: list[nn.Module] = []
    for k, (a, b) in enumerate(zip(sizes[:-1], sizes[1:], strict=True)):
        layers.append(nn.Linear(a, b))
        if last_activation or k < len(sizes) - 2:
            layers.append(_activation(activation))
    return nn.Sequential(*layers)


def _activation(activation: type[nn.Module]) -> nn.Module:
    """An instance of ``activation``; ReLU in place: every one here follows a linear layer or a sum, whose
    backward does not read its output, and writing over it saves a fresh (B, N, H) tensor per layer."""
    return activation(inplace=True) if issubclass(activation, nn.ReLU) else activation()


def masked_pool(h: th.Tensor, mask: th.Tensor) -> th.Tensor:
    """[mean, max] of ``h`` (B, N, H) over the present objects (mask (B, N)): (B, 2H); zeros with none. Any
    activations; the set networks use :func:`_pool_nonnegative` where ``h`` is a ReLU's output (the same
    values)."""
    present = mask.unsqueeze(-1).to(h.dtype)
    count = mask.sum(dim=1, keepdim=True).clamp(min=1)
    mean = (h * present).sum(dim=1) / count
    # absent entries pushed far below any activation (a multiply and an add: faster than masked_fill, whose
    # backward dominated the set policy's update time); all-absent rows are set to 0 below
    top = (h + (present - 1.0) * ABSENT_OFFSET).amax(dim=1).masked_fill(~mask.any(dim=1, keepdim=True), 0.0)
    return th.cat([mean, top], dim=-1)


class _Mask:
    """The float forms of a (B, N) mask of present objects, computed once per forward and shared by every pool
    of the actor or of all the critics: ``present`` (B, N, 1) 1/0, ``count`` (B, 1) present objects (at least
    1) and ``offset`` (B, N, 1) 0 for present, -ABSENT_OFFSET for absent objects; ``full``: every object of
    the batch present (then the pools skip the multiply by ``present``, a factor of 1)."""

    __slots__ = ("count", "full", "mask", "offset", "present")

    def __init__(self, mask: th.Tensor, dtype: th.dtype) -> None:
        self.mask = mask
        self.present = mask.unsqueeze(-1).to(dtype)
        self.count = self.present.sum(dim=1).clamp(min=1)
        self.offset = (self.present - 1.0) * ABSENT_OFFSET
        self.full = bool(mask.all())

    @property
    def factor(self) -> th.Tensor | None:
        """``present``, or None when every object is present (what :func:`_pool_nonnegative` takes)."""
        return None if self.full else self.present


class _MaxOverDim1(th.autograd.Function):
    """``h.amax(dim=1)`` with amax's gradient (split evenly over tied maxima) computed with float operations
    only: on this CPU build the boolean comparison and the bool-to-float copy in amax's backward took ~0.9 ms
    for a (256, 10, 64) tensor, three times this one (issue 31). Finite inputs only (the pools' are)."""

    @staticmethod
    def forward(ctx: Any, h: th.Tensor) -> th.Tensor:
        top = h.amax(dim=1)
        ctx.save_for_backward(h, top)
        return top

    @staticmethod
    def backward(ctx: Any, grad: th.Tensor) -> th.Tensor:
        h, top = ctx.saved_tensors
        hit = (h - top.unsqueeze(1)).sign_().add_(1.0)  # 1 where h is the maximum (h <= top), else 0
        return hit.mul_((grad / hit.sum(dim=1)).unsqueeze(1))


def _max_over_objects(h: th.Tensor) -> th.Tensor:
    return _MaxOverDim1.apply(h) if th.is_grad_enabled() and h.requires_grad else h.amax(dim=1)


class _NonnegativePool(th.autograd.Function):
    """[mean, max] over dim 1 of ``h * present`` / ``count`` (see :func:`_pool_nonnegative`) with a backward
    that builds one (B, N, H) tensor instead of autograd's four (the multiply's, the sum's expansion, their
    sum, amax's): the mean's share, grad_mean / count, and the max's, split over tied maxima as amax does,
    summed and masked in place. Float operations only (module :class:`_MaxOverDim1`)."""

    @staticmethod
    def forward(ctx: Any, h: th.Tensor, present: th.Tensor | None, count: th.Tensor) -> th.Tensor:
        hm = h * present if present is not None else h  # None: all present
        top = hm.amax(dim=1)
        ctx.save_for_backward(hm, top, present, count)
        return th.cat([hm.sum(dim=1) / count, top], dim=-1)

    @staticmethod
    def backward(ctx: Any, grad: th.Tensor) -> tuple[th.Tensor | None, None, None]:
        hm, top, present, count = ctx.saved_tensors
        width = top.shape[-1]
        hit = (hm - top.unsqueeze(1)).sign_().add_(1.0)  # 1 where hm is the maximum, else 0
        hit.mul_((grad[:, width:] / hit.sum(dim=1)).unsqueeze(1))
        hit.add_((grad[:, :width] / count).unsqueeze(1))
        return (hit.mul_(present) if present is not None else hit), None, None


def _pool_nonnegative(h: th.Tensor, present: th.Tensor | None, count: th.Tensor) -> th.Tensor:
    """:func:`masked_pool` of a non-negative ``h`` (B, N, H) (a ReLU's output), the same values, from the
    mask's float forms ``present`` (B, N, 1) and ``count`` (B, 1) (:class:`_Mask`): with absent objects zeroed
    by one multiply, their zeros change neither the sum nor the maximum over the present (>= 0) ones, and with
    none present both are 0. ``present`` None: every object present (no multiply)."""
    if th.is_grad_enabled() and h.requires_grad:
        return _NonnegativePool.apply(h, present, count)
    hm = h * present if present is not None else h
    return th.cat([hm.sum(dim=1) / count, hm.amax(dim=1)], dim=-1)


class SetEncoder(nn.Module):
    """phi, pool, psi: per-object outputs (B, N, out) = psi([e_i, pool(e)]) with e_i = phi(x_i), from
    per-object inputs (B, N, D) and the mask. psi's first layer is split into its object and context parts
    (the same linear map as on the concatenation), so the context's part is computed once per sample.

    ``relation``: the indices of x and y in the inputs; then psi also reads r_i, the pool over j of
    act(W_e e_j + W_p (p_j - p_i)) (module docstring), W_p applied to each position once (it is linear).
    ``pair_mlp``: the message is act(W_2 act(W_e e_j + W_s e_i + W_p (p_j - p_i))) instead, twice as wide."""

    def __init__(self, in_dim: int, arch: Sequence[int], out_dim: int, activation: type[nn.Module],
                 last_activation: bool = False, relation: tuple[int, int] | None = None,
                 pair_mlp: bool = False) -> None:
        super().__init__()
        width = int(arch[-1])
        self.phi = mlp([in_dim, *arch], activation)
        self.psi_object = nn.Linear(width, width)
        self.psi_context = nn.Linear(2 * width, width, bias=False)
        self.psi = nn.Sequential(_activation(activation), *mlp([width, out_dim], activation, last_activation))
        self.relation = relation
        self.pair_mlp = pair_mlp
        #: the pools' fast paths need ReLU (non-negative, monotone, 0 far below zero); other activations take
        #: :meth:`reference`
        self.fast = issubclass(activation, nn.ReLU)
        self.relation_columns = list(relation) if relation is not None else []
        if relation is not None:
            pair = max(1, (2 if pair_mlp else 1) * width // PAIR_WIDTH_DIVISOR)
            self.pair_object = nn.Linear(width, pair)
            self.pair_position = nn.Linear(2, pair, bias=False)
            self.pair_activation = _activation(activation)
            self.psi_relation = nn.Linear(2 * pair, width, bias=False)
            if pair_mlp:
                self.pair_self = nn.Linear(width, pair, bias=False)
                self.pair_hidden = nn.Linear(pair, pair)

    def forward(self, x: th.Tensor, mask: th.Tensor) -> th.Tensor:
        """Per-object outputs (B, N, out) from inputs ``x`` (B, N, D) whose absent rows are zero."""
        return self.encode(x, _Mask(mask, x.dtype))

    def encode(self, x: th.Tensor, m: _Mask) -> th.Tensor:
        """:meth:`forward` with the mask's float forms computed by the caller (once for several encoders).
        With ReLU (the default) the pools take the fast paths (:func:`_pool_nonnegative`, :meth:`_relation`),
        otherwise :meth:`reference`; both give the same values (tested)."""
        if not self.fast:
            return self.reference(x, m.mask)
        b, n, _ = x.shape
        # every layer on (B * N, D) rows: a linear layer's output is then a fresh tensor, not a view, so the
        # in-place ReLUs and sums below write over it (on a view, autograd would copy the whole gradient back)
        x2 = x.reshape(b * n, -1)
        e2 = self.phi(x2)
        context = self.psi_context(_pool_nonnegative(e2.view(b, n, -1), m.factor, m.count))
        h = self.psi_object(e2).add_(context.repeat_interleave(n, dim=0))
        if self.relation is not None:
            h = h.add_(self.psi_relation(self._relation(x2, e2, m)))
        return self.psi(h).view(b, n, -1)

    def _relation(self, x2: th.Tensor, e2: th.Tensor, m: _Mask) -> th.Tensor:
        """r (B * N, 2P), all pairs at once, ReLU messages, from the rows ``x2`` and ``e2`` (B * N, .).
        ``relation``: with u_j = W_e e_j + b + W_p p_j and absent j's u pushed to -ABSENT_OFFSET (so their
        messages relu(u_j - W_p p_i) are exactly 0), the mean is a plain sum over j of the (B, i, j, P)
        messages; the max needs no pair tensor at all, since relu and the subtraction are monotone:
        max_j relu(u_j - w_i) = relu(max_j u_j - w_i) (the same floats). ``pairs``: the two-layer messages,
        pooled like :func:`_pool_nonnegative` over j."""
        b, n = m.mask.shape
        wp = self.pair_position(x2[:, self.relation_columns])  # (B * N, P): W_p p, once per object
        u = (self.pair_object(e2) + wp).view(b, n, -1)
        wp = wp.view(b, n, -1)
        if not self.pair_mlp:
            um = u if m.full else u + m.offset
            msg = (um.unsqueeze(1) - wp.unsqueeze(2)).relu_()  # [b, i, j] = relu(u_j - w_i), 0 for absent j
            mean = msg.sum(dim=2) / m.count.unsqueeze(1)
            top = (_max_over_objects(um).unsqueeze(1) - wp).relu_()
            return th.cat([mean, top], dim=-1).view(b * n, -1)
        width = u.shape[-1]
        hidden = (u.unsqueeze(1) - wp.unsqueeze(2)).add_(self.pair_self(e2).view(b, n, 1, width)).relu_()
        pair = self.pair_hidden(hidden.view(-1, width)).relu_().view(b * n, n, width)  # [b * n + i, j]
        present = None if m.full else m.present.repeat_interleave(n, dim=0)
        return _pool_nonnegative(pair, present, m.count.repeat_interleave(n, dim=0))

    def reference(self, x: th.Tensor, mask: th.Tensor) -> th.Tensor:
        """The straightforward computation (any activation): :func:`masked_pool` everywhere, the pair
        messages as a (B, i, j, P) tensor pooled over j."""
        e = self.phi(x)
        h = self.psi_object(e) + self.psi_context(masked_pool(e, mask)).unsqueeze(1)
        if self.relation is not None:
            b, n = mask.shape
            wp = self.pair_position(x[..., list(self.relation)])  # (B, N, P)
            pre = (self.pair_object(e) + wp).unsqueeze(1) - wp.unsqueeze(2)  # [b, i, j]
            if self.pair_mlp:
                pre = self.pair_hidden(self.pair_activation(pre + self.pair_self(e).unsqueeze(2)))
            pair = self.pair_activation(pre)
            w = pair.shape[-1]
            r = masked_pool(pair.reshape(b * n, n, w), mask.unsqueeze(1).expand(b, n, n).reshape(b * n, n))
            h = h + self.psi_relation(r.reshape(b, n, 2 * w))
        return self.psi(h)


def _check_arch(net_arch: Any, pooling: str) -> list[int]:
    arch = list(net_arch) if net_arch is not None else list(DEFAULT_ARCH)
    if not arch or not all(isinstance(v, int) and v > 0 for v in arch):
        raise ValueError(f"SetPolicy net_arch must be a non-empty list of positive widths, got {net_arch!r}")
    if pooling not in POOLINGS:
        raise ValueError(f"SetPolicy pooling {pooling!r}; valid: {', '.join(POOLINGS)}")
    return arch


class _SetModule:
    """What the set actors and critics share: the object view and the per-object widths."""

    view: ObjectView

    def _objects(self, obs: th.Tensor) -> tuple[th.Tensor, th.Tensor]:
        flat = self.extract_features(obs, self.features_extractor)  # type: ignore[attr-defined]
        return self.view(flat)


class _SetActorBase(_SetModule, BasePolicy):
    """What both set actors are: the object view and one set encoder with ``head_dim`` outputs per object
    (the constructor's arguments are what the model saves)."""

    head_dim: int

    def __init__(self, observation_space: spaces.Box, action_space: spaces.Box, layout: LayoutLike,
                 features_extractor: nn.Module, features_dim: int, net_arch: Sequence[int] = DEFAULT_ARCH,
                 activation_fn: type[nn.Module] = nn.ReLU, pooling: str = "meanmax",
                 normalize_images: bool = True) -> None:
        super().__init__(observation_space, action_space, features_extractor=features_extractor,
                         normalize_images=normalize_images, squash_output=True)
        self.layout = layout_from(layout)
        self.net_arch, self.activation_fn, self.pooling = _check_arch(net_arch, pooling), activation_fn, pooling
        self.features_dim = features_dim
        self.view = ObjectView(self.layout, observation_space, int(np.prod(action_space.shape)))
        self.net = SetEncoder(self.view.feature_dim, self.net_arch, self.head_dim, activation_fn,
                              relation=self.view.position_features if pooling in PAIR_POOLINGS else None,
                              pair_mlp=pooling == "pairs")

    def _get_constructor_parameters(self) -> dict[str, Any]:
        data = super()._get_constructor_parameters()
        data.update(layout=asdict(self.layout), net_arch=self.net_arch, activation_fn=self.activation_fn,
                    pooling=self.pooling, features_extractor=self.features_extractor,
                    features_dim=self.features_dim)
        return data


class SetActor(_SetActorBase):
    """The deterministic set actor of TD3 / DDPG: tanh of each present object's head, 0 for absent ones."""

    head_dim = 2  # (Fx, Fy)

    def forward(self, obs: th.Tensor) -> th.Tensor:
        x, mask = self._objects(obs)
        out = th.tanh(self.net(x, mask)) * mask.unsqueeze(-1)
        return out.reshape(out.shape[0], -1)

    def _predict(self, observation: th.Tensor, deterministic: bool = False) -> th.Tensor:
        return self(observation)


class SetSACActor(_SetActorBase):
    """The stochastic set actor of SAC: each present object's head gives the mean and log std of its two
    squashed Gaussian dimensions; absent objects' actions are 0 and out of the log-probability (module
    docstring)."""

    head_dim = 4  # mean and log std of (Fx, Fy)

    def __init__(self, observation_space: spaces.Box, action_space: spaces.Box, layout: LayoutLike,
                 features_extractor: nn.Module, features_dim: int, net_arch: Sequence[int] = DEFAULT_ARCH,
                 activation_fn: type[nn.Module] = nn.ReLU, pooling: str = "meanmax",
                 normalize_images: bool = True) -> None:
        super().__init__(observation_space, action_space, layout, features_extractor, features_dim, net_arch,
                         activation_fn, pooling, normalize_images)
        self.use_sde = False
        self.action_dist = SquashedDiagGaussianDistribution(int(np.prod(action_space.shape)))

    def get_action_dist_params(self, obs: th.Tensor) -> tuple[th.Tensor, th.Tensor, th.Tensor]:
        """Mean and log std (B, 2N) of the Gaussian before the tanh, and the (B, 2N) mask of present
        dimensions; absent dimensions have mean 0 and log std 0."""
        x, mask = self._objects(obs)
        out = self.net(x, mask)
        m = mask.unsqueeze(-1).expand(-1, -1, 2)
        keep = m.to(out.dtype)
        b = obs.shape[0]
        mean = (out[..., :2] * keep).reshape(b, -1)
        log_std = (th.clamp(out[..., 2:], LOG_STD_MIN, LOG_STD_MAX) * keep).reshape(b, -1)
        return mean, log_std, m.reshape(b, -1)

    def forward(self, obs: th.Tensor, deterministic: bool = False) -> th.Tensor:
        mean, log_std, m = self.get_action_dist_params(obs)
        actions = self.action_dist.actions_from_params(mean, log_std, deterministic=deterministic)
        return actions * m

    def action_log_prob(self, obs: th.Tensor) -> tuple[th.Tensor, th.Tensor]:
        """A sampled action and its log-probability over the present dimensions, scaled to all of them."""
        mean, log_std, m = self.get_action_dist_params(obs)
        std = log_std.exp()
        gauss = mean + std * th.randn_like(mean)
        actions = th.tanh(gauss)
        per_dim = (-0.5 * ((gauss - mean) / std) ** 2 - log_std - 0.5 * np.log(2 * np.pi)
                   - th.log(1 - actions**2 + 1e-6))
        present = m.float()
        log_prob = (per_dim * present).sum(dim=1) * (m.shape[1] / present.sum(dim=1).clamp(min=1))
        return actions * m, log_prob

    def _predict(self, observation: th.Tensor, deterministic: bool = False) -> th.Tensor:
        return self(observation, deterministic)


class SetCritic(_SetModule, BaseModel):
    """``n_critics`` set critics: Q(s, a) = g(pool(psi([e_i, pool(e)]))) with e_i = phi([x_i, a_i]); the
    interface of SB3's ``ContinuousCritic`` (``forward`` gives every critic's value, ``q1_forward`` the
    first's).

    Called with actions that carry a gradient while gradients are on (SAC's and TD3's actor loss, Q(s, pi(s))),
    the critics' weights are read as constants (``requires_grad`` off while the graph is recorded): the
    gradient reaching the actions, and so the actor's update, is the same, but the critics' weight gradients
    of that loss, which SB3 zeroes before the critics' own update and never uses, are not computed (a sixth of
    a SAC update's matrix products). ``detach_weights_for_action_gradients = False`` turns it off.
    """

    #: read the weights as constants when the actions carry a gradient (see the class docstring)
    detach_weights_for_action_gradients = True

    def __init__(self, observation_space: spaces.Box, action_space: spaces.Box, layout: LayoutLike,
                 features_extractor: BaseFeaturesExtractor, features_dim: int,
                 net_arch: Sequence[int] = DEFAULT_ARCH, activation_fn: type[nn.Module] = nn.ReLU,
                 pooling: str = "meanmax", normalize_images: bool = True, n_critics: int = 2,
                 share_features_extractor: bool = True) -> None:
        super().__init__(observation_space, action_space, features_extractor=features_extractor,
                         normalize_images=normalize_images)
        self.layout = layout_from(layout)
        arch = _check_arch(net_arch, pooling)
        self.share_features_extractor = share_features_extractor
        self.n_critics = n_critics
        self.view = ObjectView(self.layout, observation_space, int(np.prod(action_space.shape)))
        width = arch[-1]
        self.q_networks: list[nn.Module] = []
        for k in range(n_critics):
            relation = self.view.position_features if pooling in PAIR_POOLINGS else None
            q = nn.ModuleDict({"objects": SetEncoder(self.view.feature_dim + 2, arch, width, activation_fn, True,
                                                     relation, pooling == "pairs"),
                               "value": mlp([2 * width, width, 1], activation_fn, last_activation=False)})
            self.add_module(f"qf{k}", q)
            self.q_networks.append(q)

    def _values(self, obs: th.Tensor, actions: th.Tensor, nets: Sequence[nn.Module]) -> tuple[th.Tensor, ...]:
        with weights_as_constants(nets if self.detach_weights_for_action_gradients else (), actions):
            return self._q_values(obs, actions, nets)

    def _q_values(self, obs: th.Tensor, actions: th.Tensor, nets: Sequence[nn.Module]) -> tuple[th.Tensor, ...]:
        with th.set_grad_enabled(th.is_grad_enabled() and not self.share_features_extractor):
            x, mask = self._objects(obs)
        a = actions.reshape(actions.shape[0], -1, 2)
        pairs = th.cat([x, a.masked_fill(~mask.unsqueeze(-1), 0.0)], dim=-1)
        m = _Mask(mask, pairs.dtype)  # once for every critic

        def value(q: nn.Module) -> th.Tensor:
            enc: SetEncoder = q["objects"]  # type: ignore[index]
            h = enc.encode(pairs, m)
            pooled = _pool_nonnegative(h, m.factor, m.count) if enc.fast else masked_pool(h, mask)
            return q["value"](pooled)  # type: ignore[index]

        return tuple(value(q) for q in nets)

    def forward(self, obs: th.Tensor, actions: th.Tensor) -> tuple[th.Tensor, ...]:
        return self._values(obs, actions, self.q_networks)

    def q1_forward(self, obs: th.Tensor, actions: th.Tensor) -> th.Tensor:
        return self._values(obs, actions, self.q_networks[:1])[0]


#: glibc's ``mallopt`` parameters (malloc.h): allocations below M_MMAP_THRESHOLD come from the heap, and free
#: memory at the heap's top is returned to the OS only beyond M_TRIM_THRESHOLD
M_TRIM_THRESHOLD, M_MMAP_THRESHOLD = -1, -3
#: 32 MiB, glibc's largest mmap threshold on 64-bit (DEFAULT_MMAP_THRESHOLD_MAX): every activation of a set
#: network update (0.66 MB for 256 x 10 x 64 floats, 1.6 MB for relation messages) is served from the heap
MMAP_THRESHOLD_BYTES = 32 << 20
#: keep up to 1 GiB of freed heap instead of trimming it after each update
TRIM_THRESHOLD_BYTES = 1 << 30
_memory_retained = False


def retain_freed_memory() -> bool:
    """Tell glibc's malloc to keep freed blocks for reuse (mmap threshold 32 MiB, trim threshold 1 GiB), once per
    process; True when set. By default every fresh 0.66 MB activation of a set network came from mmap and
    page-faulted its pages in on first write: ~600 page faults and 15-30 % of a critic's forward and backward
    pass on this machine (issue 31; measured under load). The process keeps its peak heap instead. A no-op
    (False) without glibc."""
    global _memory_retained
    if not _memory_retained:
        try:
            import ctypes

            libc = ctypes.CDLL("libc.so.6")
            _memory_retained = bool(libc.mallopt(M_MMAP_THRESHOLD, MMAP_THRESHOLD_BYTES)
                                    and libc.mallopt(M_TRIM_THRESHOLD, TRIM_THRESHOLD_BYTES))
        except (OSError, AttributeError):
            return False
    return _memory_retained


# --- the policies --------------------------------------------------------------------------------------------
def _set_kwargs(observation_space: spaces.Space, action_space: spaces.Space, layout: LayoutLike | None,
                net_arch: Any, pooling: str) -> dict[str, Any]:
    if not isinstance(observation_space, spaces.Box) or not isinstance(action_space, spaces.Box):
        raise ValueError("SetPolicy needs Box observation and action spaces")
    lay = layout_from(layout) if layout is not None else infer_layout(observation_space, action_space)
    if isinstance(net_arch, Mapping):
        raise ValueError("SetPolicy net_arch is one list of per-object widths (actor and critic alike)")
    return {"layout": asdict(lay), "net_arch": _check_arch(net_arch, pooling), "pooling": pooling}


class _SetParts:
    """What the SAC and TD3 set policies share: the set critic and the saved constructor arguments."""

    _set: dict[str, Any]

    def _set_up(self, observation_space: spaces.Space, action_space: spaces.Box, layout: LayoutLike | None,
                net_arch: list[int] | None, pooling: str, features_extractor_class: type | None,
                optimizer_class: type[th.optim.Optimizer], optimizer_kwargs: dict[str, Any] | None
                ) -> dict[str, Any]:
        """The set arguments checked and kept (``_set``), before SB3's constructor runs; returns the
        optimizer's keyword arguments (fused Adam by default, :mod:`tasks.policies.optimizers`)."""
        if features_extractor_class is not None:
            raise ValueError("SetPolicy reads the flat observation itself: no features_extractor_class")
        self._set = _set_kwargs(observation_space, action_space, layout, net_arch, pooling)
        retain_freed_memory()
        return fast_optimizer_kwargs(optimizer_class, optimizer_kwargs)

    def _get_constructor_parameters(self) -> dict[str, Any]:
        data = super()._get_constructor_parameters()  # type: ignore[misc]
        data.pop("features_extractor_class", None)
        data.update(layout=self._set["layout"], pooling=self._set["pooling"])
        return data

    def make_critic(self, features_extractor: BaseFeaturesExtractor | None = None) -> SetCritic:
        kwargs = self._update_features_extractor(self.critic_kwargs, features_extractor)  # type: ignore[attr-defined]
        return SetCritic(**kwargs, layout=self._set["layout"], pooling=self._set["pooling"]).to(
            self.device)  # type: ignore[attr-defined]


class SetSACPolicy(_SetParts, SACPolicy):
    """SAC's policy with the set actor and critics (module docstring). ``layout``: the env's
    :class:`ObservationLayout` or its dict (inferred from the spaces when None); ``net_arch``: the per-object
    widths of the encoders (default [64, 64]); ``pooling``: "meanmax", "relation" or "pairs"."""

    def __init__(self, observation_space: spaces.Space, action_space: spaces.Box, lr_schedule: Any,
                 layout: LayoutLike | None = None, net_arch: list[int] | None = None,
                 activation_fn: type[nn.Module] = nn.ReLU, pooling: str = "meanmax", use_sde: bool = False,
                 log_std_init: float = -3, use_expln: bool = False, clip_mean: float = 2.0,
                 features_extractor_class: type[BaseFeaturesExtractor] | None = None,
                 features_extractor_kwargs: dict[str, Any] | None = None, normalize_images: bool = True,
                 optimizer_class: type[th.optim.Optimizer] = th.optim.Adam,
                 optimizer_kwargs: dict[str, Any] | None = None, n_critics: int = 2,
                 share_features_extractor: bool = False) -> None:
        if use_sde:
            raise ValueError("SetPolicy does not support gSDE (use_sde)")
        optimizer_kwargs = self._set_up(observation_space, action_space, layout, net_arch, pooling,
                                        features_extractor_class, optimizer_class, optimizer_kwargs)
        super().__init__(observation_space, action_space, lr_schedule, net_arch=self._set["net_arch"],
                         activation_fn=activation_fn, use_sde=False, log_std_init=log_std_init,
                         use_expln=use_expln, clip_mean=clip_mean, features_extractor_kwargs=features_extractor_kwargs,
                         normalize_images=normalize_images, optimizer_class=optimizer_class,
                         optimizer_kwargs=optimizer_kwargs, n_critics=n_critics,
                         share_features_extractor=share_features_extractor)

    def make_actor(self, features_extractor: BaseFeaturesExtractor | None = None) -> SetSACActor:  # type: ignore[override]
        kwargs = self._update_features_extractor(self.actor_kwargs, features_extractor)
        for key in ("use_sde", "log_std_init", "use_expln", "clip_mean"):
            kwargs.pop(key, None)
        return SetSACActor(**kwargs, layout=self._set["layout"], pooling=self._set["pooling"]).to(self.device)



class SetTD3Policy(_SetParts, TD3Policy):
    """TD3's (and so DDPG's) policy with the set actor and critics; arguments as :class:`SetSACPolicy`."""

    def __init__(self, observation_space: spaces.Space, action_space: spaces.Box, lr_schedule: Any,
                 layout: LayoutLike | None = None, net_arch: list[int] | None = None,
                 activation_fn: type[nn.Module] = nn.ReLU, pooling: str = "meanmax",
                 features_extractor_class: type[BaseFeaturesExtractor] | None = None,
                 features_extractor_kwargs: dict[str, Any] | None = None, normalize_images: bool = True,
                 optimizer_class: type[th.optim.Optimizer] = th.optim.Adam,
                 optimizer_kwargs: dict[str, Any] | None = None, n_critics: int = 2,
                 share_features_extractor: bool = False) -> None:
        optimizer_kwargs = self._set_up(observation_space, action_space, layout, net_arch, pooling,
                                        features_extractor_class, optimizer_class, optimizer_kwargs)
        super().__init__(observation_space, action_space, lr_schedule, net_arch=self._set["net_arch"],
                         activation_fn=activation_fn, features_extractor_kwargs=features_extractor_kwargs,
                         normalize_images=normalize_images, optimizer_class=optimizer_class,
                         optimizer_kwargs=optimizer_kwargs, n_critics=n_critics,
                         share_features_extractor=share_features_extractor)

    def make_actor(self, features_extractor: BaseFeaturesExtractor | None = None) -> SetActor:  # type: ignore[override]
        kwargs = self._update_features_extractor(self.actor_kwargs, features_extractor)
        return SetActor(**kwargs, layout=self._set["layout"], pooling=self._set["pooling"]).to(self.device)



SET_POLICIES: tuple[type, ...] = (SetSACPolicy, SetTD3Policy)


def is_set_policy(policy: Any) -> bool:
    """Whether ``policy`` (a name, a class or a policy object) is one of the set policies."""
    if isinstance(policy, str):
        return policy == POLICY_NAME
    return (isinstance(policy, type) and issubclass(policy, SET_POLICIES)) or isinstance(policy, SET_POLICIES)


def register() -> None:
    """Add ``SetPolicy`` to ``SAC.policy_aliases`` and ``TD3.policy_aliases`` (which DDPG inherits)."""
    from stable_baselines3 import DDPG, SAC, TD3

    SAC.policy_aliases[POLICY_NAME] = SetSACPolicy
    TD3.policy_aliases[POLICY_NAME] = SetTD3Policy
    if POLICY_NAME not in DDPG.policy_aliases:
        DDPG.policy_aliases = {**DDPG.policy_aliases, POLICY_NAME: SetTD3Policy}


def adapt_model(model: Any, observation_space: spaces.Box, action_space: spaces.Box,
                layout: LayoutLike | None = None) -> Any:
    """``model`` (with a set policy) moved to an env of another object count: a policy for the new spaces (and
    ``layout``, else inferred) with the same weights, since none depends on N. Returns the model; a flat
    model, or one whose spaces already match, is returned unchanged."""
    if not is_set_policy(model.policy) or (model.observation_space.shape == observation_space.shape
                                           and model.action_space.shape == action_space.shape):
        return model
    kwargs = {**model.policy_kwargs, "layout": layout if layout is not None else None}
    policy = type(model.policy)(observation_space, action_space, model.lr_schedule, **kwargs).to(model.device)
    policy.load_state_dict(model.policy.state_dict())
    policy.set_training_mode(False)
    model.policy = policy
    model.observation_space, model.action_space = observation_space, action_space
    for name in ("actor", "critic", "critic_target", "actor_target"):
        if hasattr(model, name) and hasattr(policy, name):
            setattr(model, name, getattr(policy, name))
    return model


register()
