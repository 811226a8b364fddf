"""``python -m tasks.cli view --run RUN [--web]``: open a run's Rerun recordings in the native or web viewer
(``make view`` / ``make view-web``); a folder without recordings is a one-line error, not an empty viewer.

``view --agent FOLDER [--task T] [--seed 1000] [--param key=value ...]`` (``make view AGENT=...``) first
records one episode of a trained agent (an agent folder or a run folder) into ``logs/views/`` and opens that.

The viewer is the Rerun CLI binary itself, run in place of this process (``execve``): a signal (SIGTERM from
``make``, Ctrl-C, SIGHUP) reaches the server directly, which stops and frees its ports. (The ``rerun``
launcher in ``.venv/bin`` is a Python script that runs the binary as a child; a SIGTERM killed the script
and left the server running.) Every server listens on 127.0.0.1 only (the CLI's default is 0.0.0.0), and
the viewer's analytics are off (:func:`viewer_env`)."""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

from tasks.errors import Parser, UsageError
from tasks.training.run_folder import RunFolder


def recordings(run: str | Path) -> list[Path]:
    """The recordings of run folder ``run`` (:class:`UsageError` when there is no such run or none in it)."""
    folder = RunFolder.open(run)
    found = folder.recordings()
    if not found:
        raise UsageError(f"{folder.path} has no recording*.rrd (trained with --no-rerun?)")
    return found


VIEW_DIR = Path("logs") / "views"
#: the address every viewer server binds (the Rerun CLI's default, 0.0.0.0, is every interface)
LOOPBACK = "127.0.0.1"
#: the native viewer's gRPC port: where ``render_mode="rerun"`` streams to (:func:`magman_env.rerun_view.new_stream`)
NATIVE_GRPC_PORT = 9876
#: the web viewer's HTTP and gRPC ports (``WEB_PORT=`` / ``GRPC_PORT=`` of ``make view-web``)
WEB_PORT, WEB_GRPC_PORT = 9090, 9877


def rerun_binary() -> str:
    """The Rerun CLI executable: ``RERUN_CLI_PATH`` when set (as the rerun-cli wheel's launcher reads it), else
    the binary inside the rerun-cli wheel, else ``rerun`` on the PATH (beside this Python first)."""
    override = os.environ.get("RERUN_CLI_PATH")
    if override:
        return override
    try:
        import rerun_cli
    except ImportError:
        pass
    else:
        binary = Path(rerun_cli.__file__).with_name("rerun")
        if binary.is_file() and os.access(binary, os.X_OK):
            return str(binary)
    return shutil.which("rerun", path=str(Path(sys.executable).parent)) or shutil.which("rerun") or "rerun"


def viewer_command(files: list[str], web: bool = False, web_port: int = WEB_PORT,
                   grpc_port: int | None = None) -> list[str]:
    """The Rerun CLI command opening ``files`` in the native viewer (its gRPC server on ``grpc_port``,
    default 9876) or, with ``web``, serving the web viewer on ``web_port`` and gRPC on ``grpc_port`` (default
    9877); every server bound to 127.0.0.1."""
    cmd = [rerun_binary(), "--bind", LOOPBACK]
    if web:
        cmd += ["--serve-web", "--web-viewer-port", str(web_port), "--port", str(grpc_port or WEB_GRPC_PORT)]
    else:
        cmd += ["--port", str(grpc_port or NATIVE_GRPC_PORT)]
    return [*cmd, *files]


def viewer_env(environ: dict[str, str] | None = None) -> dict[str, str]:
    """``environ`` (default ``os.environ``) for a Rerun process with its analytics off. Rerun 0.41's viewer
    (``re_analytics``) sends usage data unless ``CI`` is set or the user ran ``rerun analytics disable`` (a
    user-wide setting this project leaves alone); with ``CI`` it writes no analytics config or session file
    and sends nothing. ``FORCE_RERUN_ANALYTICS``, which would turn them back on, is dropped. (The SDK in the
    training processes only writes .rrd files and sends no analytics.)"""
    env = dict(os.environ if environ is None else environ)
    env.pop("FORCE_RERUN_ANALYTICS", None)
    env.setdefault("CI", "1")
    return env


def record_agent(agent_path: str | Path, task: str | None = None, seed: int = 1000,
                 params: dict | None = None, out: Path | None = None) -> Path:
    """Record one episode (reset with ``seed``) of a trained agent into a Rerun file; returns its path."""
    from magman_env.rerun_view import record_episode
    from tasks.training.agent import Agent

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
    from tasks.training.agent import parse_params

    parser = Parser(prog="view", description="Open a run's Rerun recordings, or record and open an agent's episode.")
    parser.add_argument("--run", default=None, help="a run folder, e.g. logs/sac/MagManTask-position-v0_1")
    parser.add_argument("--agent", default=None, help="an agent folder: record one episode of it and open that")
    parser.add_argument("--task", default=None, help="with --agent: the task (default the agent's own)")
    parser.add_argument("--seed", type=int, default=1000, help="with --agent: the episode's seed")
    parser.add_argument("--param", nargs="*", action="extend", default=[], metavar="KEY=VALUE")
    parser.add_argument("--web", action="store_true", help="serve the web viewer on 127.0.0.1")
    parser.add_argument("--web-port", type=int, default=WEB_PORT)
    parser.add_argument("--grpc-port", type=int, default=None,
                        help=f"the viewer's gRPC port (default {NATIVE_GRPC_PORT}, with --web {WEB_GRPC_PORT})")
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
    cmd = viewer_command(files, args.web, args.web_port, args.grpc_port)
    if args.web:
        grpc = args.grpc_port or WEB_GRPC_PORT
        print(f"web viewer: http://{LOOPBACK}:{args.web_port}/?url=rerun%2Bhttp%3A%2F%2F{LOOPBACK}%3A"
              f"{grpc}%2Fproxy", flush=True)
    if args.dry_run:
        print(" ".join(cmd))
        return
    try:
        os.execve(cmd[0], cmd, viewer_env())  # the server is this process: signals reach it (module docstring)
    except OSError as exc:
        raise UsageError(f"cannot start the Rerun viewer {cmd[0]!r} ({exc.strerror or exc}); it comes with "
                         "the rerun-sdk package (make install), or set RERUN_CLI_PATH") from None
