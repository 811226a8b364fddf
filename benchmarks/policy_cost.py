"""What a policy update costs (issues 12, 31): parameters, FLOPs and time of one gradient update, and its
ratio to the machine's compute bound.

Run: ``.venv/bin/python benchmarks/policy_cost.py [--updates 200] [--tasks shaping-nodyn position-5]
[--algos sac ddpg tqc crossq]``. For each task and algorithm, the zoo's flat MLP and (SAC, DDPG)
``policy: "SetPolicy"`` (the zoo's set widths, [64, 64]; pooling "meanmax" and "relation") are built on the
task's env, their buffers filled with 600 env steps, and ``model.train`` timed over ``--updates`` gradient
steps (batch 256, one torch thread). The FLOPs of one update are counted by ``torch.utils.flop_counter`` (the
matrix products of forward and backward passes, actor and critics; elementwise ops not counted) over
:data:`FLOP_STEPS` updates and averaged, so an actor updated every 2nd or 3rd step (TD3's and CrossQ's
``policy_delay``) counts at its share; the set critics and make train's SAC and DDPG MLP critics compute no
weight gradients for the actor loss (:class:`~tasks.policies.set_policy.SetCritic`,
:mod:`tasks.policies.constant_critic`; before 2026-12-24 21:00 the MLP rows counted them), so those rows count
fewer products than the same networks in SB3's critic would (TQC's and CrossQ's critics are sb3-contrib's). The
matmul rate is the best of float32 ``n x n`` products (n = 256, 512,
1024) on one thread, measured in the same process; the compute bound of a row is its FLOPs at that rate, and
"x bound" its measured time over that bound (1 would be the matmuls alone at the machine's rate). The last two
columns split it (:func:`time_shares`): the rate the products reach inside the update (small and skinny products
run below the n x n rate) and the share of the update's time that is not matrix products. Prints a
Markdown table, saved to ``benchmarks/results/policy_cost.md`` (``--no-save``: print only). Every row runs with
glibc's malloc keeping freed memory (:func:`tasks.policies.set_policy.retain_freed_memory`, which a set policy
sets when it is built; before the first row, so the flat rows get it too and the rows compare alike). Run it on
a quiet machine: a training run on the other core slows every row alike.
"""
from __future__ import annotations

import argparse
import os
import time
from typing import Any

os.environ.setdefault("OMP_NUM_THREADS", "1")

from benchmarks.table import save_table  # noqa: E402
from tasks.catalogue.configs import task_hyperparams, validate_hyperparams  # noqa: E402
from tasks.catalogue.tasks import get_task  # noqa: E402
from tasks.training.threads import set_threads  # noqa: E402
from tasks.training.train import build_model  # noqa: E402

FILL_STEPS = 600
SET_ARCH = [64, 64]
#: gradient steps the FLOPs are counted over (a multiple of policy delays 1, 2 and 3)
FLOP_STEPS = 6
MATMUL_SIZES = (256, 512, 1024)


def parameters(module) -> int:  # type: ignore[no-untyped-def]
    return sum(p.numel() for p in module.parameters())


def matmul_rate(sizes: tuple[int, ...] = MATMUL_SIZES, seconds: float = 0.5) -> float:
    """The machine's float32 matrix-product rate on the current torch threads (FLOP/s): the best over ``n x n``
    products of ``sizes``, each repeated for about ``seconds``."""
    import torch as th

    best = 0.0
    for n in sizes:
        a, b = th.randn(n, n), th.randn(n, n)
        th.mm(a, b)  # warm-up
        reps, start = 0, time.perf_counter()
        while (elapsed := time.perf_counter() - start) < seconds or reps < 3:
            th.mm(a, b)
            reps += 1
        best = max(best, 2 * n**3 * reps / elapsed)
    return best


def update_flops(model, batch_size: int, steps: int = FLOP_STEPS) -> float:  # type: ignore[no-untyped-def]
    """The FLOPs of one gradient update of ``model`` (mean over ``steps``), as ``torch.utils.flop_counter``
    counts them."""
    from torch.utils.flop_counter import FlopCounterMode

    with FlopCounterMode(display=False) as counter:
        model.train(gradient_steps=steps, batch_size=batch_size)
    return counter.get_total_flops() / steps


#: the profiler's names of the matrix products (their own time: addmm's copy of the bias into its output is not
#: in it)
MATMUL_OPS = ("aten::mm", "aten::addmm", "aten::bmm", "aten::baddbmm", "aten::matmul", "aten::addmv", "aten::mv")
#: updates the time breakdown is profiled over
PROFILE_STEPS = 30


def time_shares(model, batch_size: int, steps: int = PROFILE_STEPS) -> dict[str, float]:  # type: ignore[no-untyped-def]
    """Where an update's time goes (``torch.profiler`` over ``steps`` updates): seconds per update of the matrix
    products' own time and of the optimisers' steps (everything under ``Optimizer.step``; the profiler's own cost
    inflates its many small operations a little)."""
    from torch.profiler import ProfilerActivity, profile

    with profile(activities=[ProfilerActivity.CPU]) as prof:
        model.train(gradient_steps=steps, batch_size=batch_size)
    events = prof.key_averages()
    matmul = sum(e.self_cpu_time_total for e in events if e.key in MATMUL_OPS)
    optimizer = sum(e.cpu_time_total for e in events if e.key.startswith("Optimizer.step#"))
    return {"matmul_s": matmul * 1e-6 / steps, "optimizer_s": optimizer * 1e-6 / steps}


def measure(task: str, algo: str, policy: str, updates: int, pooling: str = "meanmax") -> dict[str, Any]:
    from stable_baselines3.common.vec_env import DummyVecEnv

    env = DummyVecEnv([lambda: get_task(task).make()])
    hyper = {**task_hyperparams(algo, task, None), "learning_starts": 100, "normalize": False}
    if policy == "SetPolicy":
        hyper.update(policy="SetPolicy", policy_kwargs={"net_arch": SET_ARCH, "pooling": pooling})
    model = build_model(algo, validate_hyperparams(algo, hyper), env, seed=0, tb_dir=None)
    model.learn(FILL_STEPS)
    flops = update_flops(model, int(hyper["batch_size"]))
    start = time.perf_counter()
    model.train(gradient_steps=updates, batch_size=int(hyper["batch_size"]))
    ms = (time.perf_counter() - start) / updates * 1e3
    critic = model.critic if hasattr(model, "critic") else model.policy.critic
    return {"actor": parameters(model.actor), "critic": parameters(critic), "ms": ms, "flops": flops, "model": model,
            "batch_size": int(hyper["batch_size"])}


def main() -> None:
    from tasks.catalogue.configs import ALGOS, CUSTOM_POLICY_ALGOS, algo_name
    from tasks.sweeps.sweep import arch_label

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--updates", type=int, default=200)
    parser.add_argument("--tasks", nargs="*", default=["shaping-nodyn"])
    parser.add_argument("--algos", nargs="*", default=["sac", "ddpg"], choices=ALGOS)
    parser.add_argument("--no-save", action="store_true", help="print the table, do not write it")
    args = parser.parse_args()
    set_threads(1)
    from tasks.policies.set_policy import retain_freed_memory

    retain_freed_memory()
    rate = matmul_rate()
    load = os.getloadavg()[0] / (os.cpu_count() or 1)
    rows = [f"Matmul rate here: {rate / 1e9:.1f} GFLOP/s (float32, one thread, best of n x n products, n = "
            f"{', '.join(map(str, MATMUL_SIZES))}); compute bound = FLOPs per update at that rate. Load at the "
            f"start: {load:.1f} runnable processes per core (1-minute load average; above 1, every row is slowed "
            "and the rate is measured low). Where the time goes (torch.profiler over "
            f"{PROFILE_STEPS} more updates): the matrix products' own time, the optimisers' steps and the rest "
            "(activations, losses, copies, autograd, SB3's Python), as shares of the timed update; the rate the "
            "products reach inside the update is the FLOPs over their own time, so x bound = (machine's rate / that "
            "rate) / the products' share.", "",
            "| task | algorithm | policy | actor parameters | critic parameters (all Q nets) | MFLOP per update | "
            "ms per update (batch 256) | updates/s | compute bound (ms) | x bound | matmul GFLOP/s in the update | "
            "time: matmuls / optimisers / rest |",
            "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    print(rows[0], flush=True)
    timed: list[tuple[str, str, str, str, dict[str, Any]]] = []
    for task in args.tasks:
        for algo in args.algos:
            policies = [("MlpPolicy", "")]
            if algo in CUSTOM_POLICY_ALGOS:  # the set policy is built for SAC and DDPG (TD3) only
                policies += [("SetPolicy", "meanmax"), ("SetPolicy", "relation")]
            for policy, pooling in policies:
                timed.append((task, algo, policy, pooling,
                              measure(task, algo, policy, args.updates, pooling or "meanmax")))
    # the breakdowns after every timing: a profiler once started slows the updates timed after it
    for task, algo, policy, pooling, r in timed:
        r.update(time_shares(r.pop("model"), r["batch_size"]))
        mlp = task_hyperparams(algo, task, None)["policy_kwargs"]["net_arch"]
        arch = SET_ARCH if policy == "SetPolicy" else mlp
        shown = arch if isinstance(arch, list) else arch_label(algo, arch)[len(algo_name(algo)) + 1:]
        name = f"{policy} {shown}" + (f", {pooling}" if pooling else "")
        bound_ms = r["flops"] / rate * 1e3
        matmul, optimizer = r["matmul_s"] * 1e3 / r["ms"], r["optimizer_s"] * 1e3 / r["ms"]
        rows.append(f"| {task} | {algo_name(algo)} | {name} | {r['actor']:,} | {r['critic']:,} | "
                    f"{r['flops'] / 1e6:,.1f} | {r['ms']:.1f} | {1e3 / r['ms']:.0f} | {bound_ms:.2f} | "
                    f"{r['ms'] / bound_ms:.1f} | {r['flops'] / r['matmul_s'] / 1e9:.1f} | "
                    f"{matmul:.0%} / {optimizer:.0%} / {1 - matmul - optimizer:.0%} |")
        print(rows[-1], flush=True)
    save_table(rows, "policy_cost", save=not args.no_save)

if __name__ == "__main__":
    main()
