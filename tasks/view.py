"""``python -m tasks.cli view --run RUN [--web]``: open a run's Rerun recordings in the native or web viewer
(``make view`` / ``make view-web``); a folder without recordings is a one-line error, not an empty viewer."""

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


def main(argv: list[str] | None = None) -> None:
    parser = Parser(prog="view", description="Open a run's Rerun recordings.")
    parser.add_argument("--run", required=True, help="a run folder, e.g. logs/sac/MagManTask-position-v0_1")
    parser.add_argument("--web", action="store_true", help="serve the web viewer on 127.0.0.1")
    parser.add_argument("--web-port", type=int, default=9090)
    parser.add_argument("--grpc-port", type=int, default=9877)
    parser.add_argument("--dry-run", action="store_true", help="print the command instead of running it")
    args = parser.parse_args(argv)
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
