"""The viewer processes ``make view`` / ``make view-web`` start (:mod:`tasks.evaluation.view`), as real processes: a
SIGTERM, Ctrl-C or SIGHUP stops the Rerun server with its whole process tree and frees its ports, every
server listens on 127.0.0.1 only, and Rerun's analytics write nothing (so send nothing)."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("rerun")
psutil = pytest.importorskip("psutil")

ROOT = Path(__file__).resolve().parent.parent
#: environment variables that would change what this test sees: an analytics switch, a display, a binary
CLEARED = ("CI", "FORCE_RERUN_ANALYTICS", "RERUN_CLI_PATH", "DISPLAY", "WAYLAND_DISPLAY", "WAYLAND_SOCKET",
           "XDG_CONFIG_HOME", "XDG_DATA_HOME")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def port_free(port: int) -> bool:
    """Whether nothing listens on ``port`` (any address): a socket may bind it (TIME_WAIT aside)."""
    with socket.socket() as s:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            s.bind(("0.0.0.0", port))
        except OSError:
            return False
    return True


@pytest.fixture
def run(tmp_path: Path) -> Path:
    """A run folder with one small recording."""
    import rerun as rr

    folder = tmp_path / "logs" / "sac" / "MagManTask-position-v0_1"
    (folder / "MagManTask-position-v0").mkdir(parents=True)
    (folder / "MagManTask-position-v0" / "args.yml").write_text("task: position\nalgo: sac\nsteps: 100\n")
    stream = rr.RecordingStream("magman-test")
    stream.save(str(folder / "recording.rrd"))
    stream.log("arena/balls", rr.Points2D([[0.05, 0.05]]))
    stream.flush()
    stream.disconnect()
    return folder


def home_env(tmp_path: Path) -> dict[str, str]:
    """This environment with HOME in ``tmp_path`` (where Rerun keeps its analytics config and session files),
    no display and no analytics switch."""
    env = {k: v for k, v in os.environ.items() if k not in CLEARED}
    env["HOME"] = str(tmp_path / "home")
    return env


def analytics_files(tmp_path: Path) -> list[Path]:
    """What Rerun's analytics wrote under the test's HOME: ``~/.config/rerun/analytics.json`` and the session
    files ``~/.local/share/rerun/analytics/<session>.json`` it sends from."""
    home = tmp_path / "home"
    return sorted(p for d in (home / ".config" / "rerun", home / ".local" / "share" / "rerun") if d.exists()
                  for p in d.rglob("*") if p.is_file())


def start_view(argv: list[str], tmp_path: Path) -> subprocess.Popen:
    """``python -m tasks.cli view ARGV`` with the default dispositions of SIGINT and SIGHUP (as from a terminal;
    a shell's background job would ignore SIGINT)."""
    def default_signals() -> None:
        signal.signal(signal.SIGINT, signal.SIG_DFL)
        signal.signal(signal.SIGHUP, signal.SIG_DFL)

    return subprocess.Popen([sys.executable, "-m", "tasks.cli", "view", *argv], cwd=ROOT, env=home_env(tmp_path),
                            stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            preexec_fn=default_signals)


def listening(pids: list[int], port: int) -> list[str]:
    """The addresses the processes ``pids`` listen on at ``port``."""
    out = []
    for pid in pids:
        try:
            conns = psutil.Process(pid).net_connections(kind="inet")
        except psutil.NoSuchProcess:
            continue
        out += [c.laddr.ip for c in conns if c.status == psutil.CONN_LISTEN and c.laddr.port == port]
    return out


def alive(pids: list[int]) -> list[int]:
    out = []
    for pid in pids:
        try:
            if psutil.Process(pid).status() != psutil.STATUS_ZOMBIE:
                out.append(pid)
        except psutil.NoSuchProcess:
            pass
    return out


def kill_all(pids: list[int]) -> None:
    for pid in alive(pids):
        try:
            psutil.Process(pid).kill()
        except psutil.NoSuchProcess:
            pass


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="Linux process and socket checks")
@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT, signal.SIGHUP], ids=["SIGTERM", "SIGINT", "SIGHUP"])
def test_a_signal_stops_the_web_viewer_with_its_process_tree_and_frees_its_ports(run: Path, tmp_path: Path,
                                                                                 sig: int) -> None:
    web, grpc = free_port(), free_port()
    proc = start_view(["--web", "--run", str(run), "--web-port", str(web), "--grpc-port", str(grpc)], tmp_path)
    tree = [proc.pid]
    try:
        deadline = time.monotonic() + 60
        while not listening(tree, web) or not listening(tree, grpc):
            assert proc.poll() is None, proc.communicate()[0]
            assert time.monotonic() < deadline, "the web viewer did not start listening within 60 s"
            time.sleep(0.2)
            tree = [proc.pid, *(c.pid for c in psutil.Process(proc.pid).children(recursive=True))]
        assert set(listening(tree, web)) == set(listening(tree, grpc)) == {"127.0.0.1"}
        proc.send_signal(sig)
        start = time.monotonic()
        while alive(tree) and time.monotonic() - start < 5:
            time.sleep(0.1)
        assert not alive(tree), f"still running 5 s after {signal.Signals(sig).name}: {alive(tree)} of {tree}"
        proc.wait(timeout=5)
        assert port_free(web) and port_free(grpc)
        assert analytics_files(tmp_path) == []
    finally:
        kill_all(tree)
        proc.wait(timeout=10)


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="needs a machine without a display")
def test_the_native_viewer_serves_on_loopback_and_writes_no_analytics(run: Path, tmp_path: Path) -> None:
    """``make view`` without a display: the native viewer starts its gRPC server, says where it listens, then
    fails to open a window and exits. It listened on 127.0.0.1 (the CLI's default is 0.0.0.0), and Rerun's
    analytics wrote neither its config nor a session file to send (they do on a first run without ``CI``)."""
    port = free_port()
    proc = start_view(["--run", str(run), "--grpc-port", str(port)], tmp_path)
    seen: list[str] = []
    try:
        while proc.poll() is None:  # the server is up only for a moment: look while it runs
            seen += listening([proc.pid], port)
            time.sleep(0.02)
        out = proc.communicate(timeout=60)[0]
    finally:
        kill_all([proc.pid])
        proc.wait(timeout=10)
    assert f"Listening for gRPC connections on 127.0.0.1:{port}" in out, out
    assert "0.0.0.0" not in out and set(seen) <= {"127.0.0.1"}, (seen, out)
    assert "Welcome to Rerun" not in out  # the first-run analytics notice
    assert analytics_files(tmp_path) == []


def test_viewer_commands_bind_loopback_and_run_the_binary_itself(monkeypatch: pytest.MonkeyPatch) -> None:
    """The commands and environment :mod:`tasks.evaluation.view` runs: the Rerun binary (not the Python launcher that
    leaves it orphaned), --bind 127.0.0.1 on every server, CI set (analytics off) and FORCE_RERUN_ANALYTICS
    dropped."""
    from tasks.evaluation.view import rerun_binary, viewer_command, viewer_env

    monkeypatch.delenv("RERUN_CLI_PATH", raising=False)
    binary = Path(rerun_binary())
    with open(binary, "rb") as fh:
        assert fh.read(4) == b"\x7fELF" or sys.platform != "linux"  # an executable, not a launcher script
    for cmd in (viewer_command(["a.rrd"]), viewer_command(["a.rrd"], web=True, web_port=1, grpc_port=2)):
        assert cmd[0] == str(binary) and cmd[cmd.index("--bind") + 1] == "127.0.0.1" and cmd[-1] == "a.rrd"
    assert viewer_command(["a.rrd"])[-3:-1] == ["--port", "9876"]
    env = viewer_env({"FORCE_RERUN_ANALYTICS": "1", "PATH": "/bin"})
    assert env == {"CI": "1", "PATH": "/bin"}
