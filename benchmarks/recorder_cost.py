"""Cost of the Rerun recorder per logged step, against an evaluation episode's own time (target: logging
under 20 % of the episode). The policy is an SB3 SAC [256, 256] actor (untrained: the cost, not the skill,
is measured); the stream is the run's one stream, so its set-up is paid once, as in training.

Run: ``.venv/bin/python benchmarks/recorder_cost.py``; the table is saved to ``benchmarks/results/``.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import gymnasium as gym

import magman_env  # noqa: F401
from benchmarks.table import save_table
from magman_env.rerun_view import EpisodeRecorder, new_stream

CASES = [("MagMan/Position-v0", {}), ("MagMan/Position-v0", {"simulation_mode": "coils"}),
         ("MagMan/CoilForce-v0", {}), ("MagMan/Shaping-v0", {"simulate_dynamics": False}),
         ("MagMan/Shaping-v0", {}), ("MagMan/Mixing-v0", {}), ("MagMan/Brownian-v0", {})]


def episode(env: gym.Env, model, recorder: EpisodeRecorder | None, seed: int) -> tuple[int, float]:  # type: ignore[no-untyped-def]
    obs, _ = env.reset(seed=seed)
    start = time.perf_counter()
    if recorder is not None:
        recorder.begin()
    n = 0
    while True:
        action, _ = model.predict(obs, deterministic=True)
        obs, reward, terminated, truncated, info = env.step(action)
        n += 1
        if recorder is not None:
            recorder.record(info, reward)
        if terminated or truncated:
            break
    if recorder is not None:
        recorder.flush()
    return n, time.perf_counter() - start


def main() -> None:
    from stable_baselines3 import SAC

    rows = ["| env | parameters | episode step [us] | recorder per step [us] | share of the episode |",
            "|---|---|---:|---:|---:|"]
    with tempfile.TemporaryDirectory() as tmp:
        stream = new_stream(Path(tmp) / "bench.rrd")
        for env_id, kwargs in CASES:
            env = gym.make(env_id, **kwargs)
            model = SAC("MlpPolicy", env, policy_kwargs={"net_arch": [256, 256]}, seed=0)
            recorder = EpisodeRecorder(env, stream, root="eval")
            episode(env, model, recorder, 0)  # warm-up
            plain = [episode(env, model, None, s) for s in range(3)]
            logged = [episode(env, model, recorder, s) for s in range(3)]
            t_plain = sum(t for _, t in plain) / sum(n for n, _ in plain)
            t_logged = sum(t for _, t in logged) / sum(n for n, _ in logged)
            cost = max(t_logged - t_plain, 0.0)
            rows.append(f"| {env_id} | {kwargs or 'default'} | {t_plain * 1e6:,.0f} | {cost * 1e6:,.0f} | "
                        f"{cost / t_logged:.1%} |")
            print(rows[-1], flush=True)
        stream.disconnect()
    save_table(rows, "recorder_cost")


if __name__ == "__main__":
    main()
