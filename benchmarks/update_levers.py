"""What the remaining levers on a gradient update are worth (issue 31): measured, not assumed.

Run: ``.venv/bin/python benchmarks/update_levers.py [--rounds 5]``. One process, one torch thread, batch 256,
shaping-nodyn (10 balls) as ``benchmarks/policy_cost.py`` builds it; every A/B is timed in alternating rounds in
the same process and reported as medians, so a load change moves both sides alike. The rows:

* ``torch.compile`` (inductor, C++ on this CPU; default mode and ``max-autotune-no-cudagraphs``) of a set critic's
  encoder (:meth:`SetEncoder.encode`: the per-object MLP, the pools, the head; forward and backward of a sum of
  its outputs), against the eager encoder the policies run; the first call's compile time apart.
* Adam's step on the SAC critics' parameters: SB3's default (``foreach`` left to torch: one loop of small ops
  per parameter on CPU), ``foreach=True`` (the set policies' setting until 2026-12-24) and ``fused=True`` (one
  kernel per parameter, what :mod:`tasks.policies.optimizers` asks for now), on the flat MLP's and the mean/max set
  policy's critics.
* The target networks' Polyak update: SB3's ``polyak_update`` (a ``mul_`` and an ``add_`` per parameter) against
  one ``torch._foreach_lerp_``.
* The whole SAC update (``model.train``) with SB3's default Adam and with ``make train``'s fused Adam
  (:mod:`tasks.policies.optimizers`), with critics that compute their weights' gradients in the actor's loss (SB3's)
  and that do not (``make train``'s, :mod:`tasks.policies.constant_critic`; the set critics alike), and for the set
  policy also with ``torch.set_flush_denormal`` on (denormal floats in ReLU networks can make x86 arithmetic slow).
* The whole SAC and DDPG update of ``make train TASK=shaping``'s recipe (ResidualPolicy, [64, 64]) with SB3's
  critics and with the constant ones.

Prints a Markdown table, saved to ``benchmarks/results/update_levers.md`` (``--no-save``: print only).
"""
from __future__ import annotations

import argparse
import os
import statistics
import time
from collections.abc import Callable

os.environ.setdefault("OMP_NUM_THREADS", "1")

from benchmarks.policy_cost import measure  # noqa: E402
from benchmarks.table import save_table  # noqa: E402
from tasks.training.threads import set_threads  # noqa: E402

TASK = "shaping-nodyn"
BATCH = 256


def _time(fn: Callable[[], object], calls: int) -> float:
    """Milliseconds per call of ``fn`` over ``calls`` calls."""
    start = time.perf_counter()
    for _ in range(calls):
        fn()
    return (time.perf_counter() - start) / calls * 1e3


def interleaved(variants: dict[str, Callable[[], object]], calls: int, rounds: int) -> dict[str, float]:
    """Median milliseconds per call of each variant, timed in alternating rounds after one warm-up call each."""
    for fn in variants.values():
        fn()
    times: dict[str, list[float]] = {name: [] for name in variants}
    for _ in range(rounds):
        for name, fn in variants.items():
            times[name].append(_time(fn, calls))
    return {name: statistics.median(v) for name, v in times.items()}


def encoder_row(pooling: str, rounds: int) -> tuple[str, dict[str, float], str]:
    """Forward + backward of a SAC set critic's encoder on shaping-nodyn (14 features per object: 12 and its
    action; 10 objects), eager against ``torch.compile``."""
    import torch as th

    from tasks.policies.set_policy import SetEncoder, _Mask

    th.manual_seed(0)
    enc = SetEncoder(14, [64, 64], 64, th.nn.ReLU, True, relation=None if pooling == "meanmax" else (0, 1))
    x, mask = th.randn(BATCH, 10, 14), th.ones(BATCH, 10, dtype=th.bool)
    m = _Mask(mask, x.dtype)
    compiled = {"torch.compile": th.compile(enc.encode, dynamic=False),
                "max-autotune": th.compile(enc.encode, mode="max-autotune-no-cudagraphs", dynamic=False)}

    def step(f: Callable[..., th.Tensor]) -> None:
        enc.zero_grad(set_to_none=True)
        f(x, m).sum().backward()

    first = []
    for name, fn in compiled.items():
        start = time.perf_counter()
        step(fn)
        first.append(f"{name} {time.perf_counter() - start:.0f} s")
    ms = interleaved({"eager": lambda: step(enc.encode),
                      **{name: (lambda fn=fn: step(fn)) for name, fn in compiled.items()}}, 50, rounds)
    return (f"set critic encoder ({pooling}), forward + backward", ms,
            f"first call: {', '.join(first)} (compiling, or loading inductor's on-disk cache)")


def optimizer_rows(policy: str, rounds: int) -> list[tuple[str, dict[str, float], str]]:
    """Adam's step and the Polyak update on the SAC critics of ``policy``, and the whole update with each Adam
    (for the set policy also with denormal floats flushed)."""
    import torch as th
    from stable_baselines3.common.utils import polyak_update

    model = measure(TASK, "sac", policy, 5)["model"]
    params, target = list(model.critic.parameters()), list(model.critic_target.parameters())
    for p in params:
        p.grad = th.randn_like(p)
    steps = {name: th.optim.Adam(params, lr=3e-4, **kw).step for name, kw in
             (("default", {}), ("foreach", {"foreach": True}), ("fused", {"fused": True}))}

    def lerp() -> None:
        with th.no_grad():
            th._foreach_lerp_(target, params, 0.005)

    rows = [(f"Adam step, SAC critics ({policy}, {len(params)} tensors)", interleaved(steps, 200, rounds), ""),
            (f"Polyak update of the critics' targets ({policy})",
             interleaved({"SB3 polyak_update": lambda: polyak_update(params, target, 0.005), "foreach lerp": lerp},
                         200, rounds), "")]
    # the whole update with SB3's default Adam (its per-tensor loop) and with make train's fused Adam, the same
    # parameters stepped alternately by the two optimiser pairs, and with the critics computing their weights'
    # gradients in the actor's loss (SB3's) or not (make train's: tasks/policies/constant_critic.py)
    fused = (model.actor.optimizer, model.critic.optimizer)
    plain = tuple(th.optim.Adam(o.param_groups[0]["params"], lr=o.param_groups[0]["lr"], fused=False) for o in fused)

    critic_class = type(model.critic)

    def train_with(optimizers: tuple[th.optim.Optimizer, ...], flush: bool = False,
                   constant: bool = True) -> Callable[[], object]:
        def run() -> None:
            model.actor.optimizer, model.critic.optimizer = optimizers
            th.set_flush_denormal(flush)
            critic_class.detach_weights_for_action_gradients = constant
            model.train(gradient_steps=20, batch_size=BATCH)
        return run

    variants = {"SB3's Adam, SB3's critic": train_with(plain, constant=False),
                "fused Adam, SB3's critic": train_with(fused, constant=False),
                "fused Adam, constant critic (make train's)": train_with(fused)}
    if policy == "SetPolicy":
        variants["the same, flush denormal on"] = train_with(fused, flush=True)
    ms = interleaved(variants, 1, rounds)
    th.set_flush_denormal(False)
    critic_class.detach_weights_for_action_gradients = True
    rows.append((f"whole SAC update ({policy}{', meanmax' if policy == 'SetPolicy' else ' [256, 256]'}), "
                 "20 updates a call", {k: v / 20 for k, v in ms.items()}, ""))
    return rows


def residual_row(algo: str, rounds: int) -> tuple[str, dict[str, float], str]:
    """The whole update of ``make train TASK=shaping``'s recipe (residual-arrangement: ResidualPolicy, [64, 64]) with
    the critics computing their weights' gradients in the actor's loss (SB3's) and not (make train's)."""
    from stable_baselines3.common.vec_env import DummyVecEnv

    from tasks.catalogue.configs import load_hyperparams, validate_hyperparams
    from tasks.catalogue.recipes import recipe_conf_file
    from tasks.catalogue.tasks import get_task
    from tasks.policies.constant_critic import ConstantWeightsCritic
    from tasks.training.envs import EnvFactory
    from tasks.training.train import build_model

    recipe, conf = recipe_conf_file("shaping", algo)
    hyper = validate_hyperparams(algo, {**load_hyperparams(algo, get_task("shaping").gym_id, conf),
                                        "learning_starts": 100, "normalize": False})
    model = build_model(algo, hyper, DummyVecEnv([EnvFactory("shaping", hyper).make]), seed=0, tb_dir=None)
    model.learn(600)

    def train_with(constant: bool) -> Callable[[], object]:
        def run() -> None:
            ConstantWeightsCritic.detach_weights_for_action_gradients = constant
            model.train(gradient_steps=20, batch_size=BATCH)
        return run

    ms = interleaved({"SB3's critic": train_with(False), "constant critic (make train's)": train_with(True)}, 1, rounds)
    ConstantWeightsCritic.detach_weights_for_action_gradients = True
    return (f"whole {algo.upper()} update of make train TASK=shaping ({recipe.name}: ResidualPolicy [64, 64], "
            "fused Adam), 20 updates a call", {k: v / 20 for k, v in ms.items()}, "")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--no-save", action="store_true", help="print the table, do not write it")
    args = parser.parse_args()
    set_threads(1)
    from tasks.policies.set_policy import retain_freed_memory

    retain_freed_memory()
    load = os.getloadavg()[0] / (os.cpu_count() or 1)
    rows = [f"{TASK}, batch {BATCH}, one thread; medians of {args.rounds} alternating rounds in one process "
            f"(1-minute load at the start: {load:.1f} runnable processes per core). Each row: the variants' ms per "
            "call and the change from the first.", "",
            "| what | variants (ms per call) | change against the first | note |", "|---|---|---|---|"]
    print(rows[0], flush=True)
    measured = [encoder_row(pooling, args.rounds) for pooling in ("meanmax", "relation")]
    for policy in ("MlpPolicy", "SetPolicy"):
        measured += optimizer_rows(policy, args.rounds)
    measured += [residual_row(algo, args.rounds) for algo in ("sac", "ddpg")]
    for what, ms, note in measured:
        names = list(ms)
        first = ms[names[0]]
        shown = ", ".join(f"{n} {ms[n]:.3f}" for n in names)
        change = ", ".join(f"{n} {ms[n] / first:.2f}x" for n in names[1:])
        rows.append(f"| {what} | {shown} | {change} | {note} |")
        print(rows[-1], flush=True)
    save_table(rows, "update_levers", save=not args.no_save)


if __name__ == "__main__":
    main()
