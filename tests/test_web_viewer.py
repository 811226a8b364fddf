"""The served Rerun web viewer loads a recording, seen in a real (headless) browser; the screenshot is kept
in ``test-artifacts/web_viewer.png``."""

from __future__ import annotations

import io
import os
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import numpy as np
import pytest
from browser import Browser, chromium_path
from conftest import make

pytest.importorskip("rerun")
pytest.importorskip("websocket")

from magman_env.rerun_view import STEEL, record_episode  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
ARTIFACTS = ROOT / "test-artifacts"
WALL = (60, 60, 70)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def pixels_near(png: bytes, colour: tuple[int, int, int], tol: int) -> int:
    from PIL import Image

    img = np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)
    return int((np.abs(img - np.array(colour)).max(axis=2) <= tol).sum())


@pytest.mark.skipif(chromium_path() is None, reason="chromium not installed (.ci/run installs it)")
def test_served_web_viewer_shows_the_recording(tmp_path: Path) -> None:
    path = tmp_path / "episode.rrd"
    record_episode(make("MagMan/Shaping-v0", simulate_dynamics=False), None, path, seed=0)
    web, grpc = free_port(), free_port()
    rerun = Path(sys.executable).with_name("rerun")
    server = subprocess.Popen([str(rerun), "--serve-web", "--bind", "127.0.0.1", "--web-viewer-port", str(web),
                               "--port", str(grpc), str(path)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                              start_new_session=True)  # the wrapper script starts the real binary as a child
    browser = None
    try:
        deadline = time.time() + 30
        while True:
            try:
                assert urllib.request.urlopen(f"http://127.0.0.1:{web}/", timeout=2).status == 200
                break
            except OSError:
                if time.time() > deadline:
                    raise
                time.sleep(0.3)
        browser = Browser()
        browser.goto(f"http://127.0.0.1:{web}/?url=rerun%2Bhttp%3A%2F%2F127.0.0.1%3A{grpc}%2Fproxy")
        shot = b""
        deadline = time.time() + 90
        while time.time() < deadline:  # the WASM viewer loads, connects, then draws the arena
            time.sleep(2)
            shot = browser.screenshot()
            if pixels_near(shot, STEEL, 15) > 1000 and pixels_near(shot, WALL, 8) > 5000:
                break
        ARTIFACTS.mkdir(exist_ok=True)
        (ARTIFACTS / "web_viewer.png").write_bytes(shot)
        assert pixels_near(shot, STEEL, 15) > 1000, "no balls drawn: see test-artifacts/web_viewer.png"
        assert pixels_near(shot, WALL, 8) > 5000, "no arena walls drawn: see test-artifacts/web_viewer.png"
        title = browser.call("Runtime.evaluate", expression="document.title")["result"]["value"]
        assert title == "Rerun Viewer"
    finally:
        if browser is not None:
            browser.close()
        os.killpg(server.pid, signal.SIGTERM)
        server.wait(timeout=10)
