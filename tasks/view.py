"""``python -m tasks.cli view --run RUN [--web]``: open a run's Rerun recordings in the native or web viewer
(``make view`` / ``make view-web``); a folder without recordings is a one-line error, not an empty viewer.

``view --agent FOLDER [--task T] [--seed 1000] [--param key=value ...]`` (``make view AGENT=...``) first
records one episode of a trained agent (an agent folder or a run folder) into ``logs/views/`` and opens that."""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

from tasks.errors import Parser, UsageError
from tasks.run_folder import RunFolder


def recordings(run: str | Path) -> list[Path]:
    """The recordings of run folder ``run`` (:class:`UsageError` when there is no such run or none in it)."""
    folder = RunFolder.open(run)
    found = folder.recordings()
    if not found:
        raise UsageError(f"{folder.path} has no recording*.rrd (trained with --no-rerun?)")
    return found


VIEW_DIR = Path("logs") / "views"


def record_agent(agent_path: str | Path, task: str | None = None, seed: int = 1000,
                 params: dict | None = None, out: Path | None = None) -> Path:
    """Record one episode (reset with ``seed``) of a trained agent into a Rerun file; returns its path."""
    from magman_env.rerun_view import record_episode
    from tasks.agent import Agent

    agent = Agent.open(agent_path)
    factory = agent.factory(task, params)
    env = factory.make()
    policy = agent.policy()
    path = out or VIEW_DIR / f"{factory.task}-{agent.algo}-seed{seed}.rrd"
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        record_episode(env, policy, path, seed=seed)
    finally:
        env.close()
    return path


def main(argv: list[str] | None = None) -> None:
    from tasks.agent import parse_params

    parser = Parser(prog="view", description="Open a run's Rerun recordings, or record and open an agent's episode.")
    parser.add_argument("--run", default=None, help="a run folder, e.g. logs/sac/MagManTask-position-v0_1")
    parser.add_argument("--agent", default=None, help="an agent folder: record one episode of it and open that")
    parser.add_argument("--task", default=None, help="with --agent: the task (default the agent's own)")
    parser.add_argument("--seed", type=int, default=1000, help="with --agent: the episode's seed")
    parser.add_argument("--param", nargs="*", action="extend", default=[], metavar="KEY=VALUE")
    parser.add_argument("--web", action="store_true", help="serve the web viewer on 127.0.0.1")
    parser.add_argument("--web-port", type=int, default=9090)
    parser.add_argument("--grpc-port", type=int, default=9877)
    parser.add_argument("--dry-run", action="store_true", help="print the command instead of running it")
    args = parser.parse_args(argv)
    if (args.run is None) == (args.agent is None):
        parser.error("give --run RUN (RUN=) or --agent FOLDER (AGENT=)")
    if args.agent is not None:
        path = record_agent(args.agent, args.task, args.seed, parse_params(args.param))
        print(f"recorded one episode: {path}", flush=True)
        files = [str(path)]
    else:
        files = [str(p) for p in recordings(args.run)]
    rerun = shutil.which("rerun", path=str(Path(sys.executable).parent)) or shutil.which("rerun") or "rerun"
    cmd = [rerun, *files]
    if args.web:
        cmd = [rerun, "--serve-web", "--bind", "127.0.0.1", "--web-viewer-port", str(args.web_port),
               "--port", str(args.grpc_port), *files]
        print(f"web viewer: http://127.0.0.1:{args.web_port}/?url=rerun%2Bhttp%3A%2F%2F127.0.0.1%3A"
              f"{args.grpc_port}%2Fproxy", flush=True)
    if args.dry_run:
        print(" ".join(cmd))
        return
    os.execv(cmd[0], cmd)
