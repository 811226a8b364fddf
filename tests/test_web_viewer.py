"""The served Rerun web viewer loads a recording, seen in a real (headless) browser; the screenshot is kept
in ``test-artifacts/web_viewer.png``. The balls start and stay in the arena's lower-left corner, and the
arena view must show them there (y up, as the model's coordinates), like the rgb frames do."""

from __future__ import annotations

import io
import os
import signal
import socket
import subprocess
import time
import urllib.request
from pathlib import Path

import numpy as np
import pytest
from browser import Browser, chromium_path
from conftest import make

pytest.importorskip("rerun")
pytest.importorskip("websocket")

from magman_env.palette import STEEL, WALL  # noqa: E402
from magman_env.rerun_view import record_episode  # noqa: E402
from tasks.evaluation.view import viewer_command, viewer_env  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
ARTIFACTS = ROOT / "test-artifacts"
# ten 15 mm balls in two rows in the lower-left corner of the 0.2 m arena; zero actions keep them there
LOWER_LEFT = [[0.02 + 0.016 * (k % 5), 0.02 + 0.016 * (k // 5)] for k in range(10)]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def near(png: bytes, colour: tuple[int, int, int], tol: int) -> np.ndarray:
    """(H, W) mask of the screenshot's pixels within ``tol`` of ``colour`` in every channel."""
    from PIL import Image

    img = np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)
    return np.abs(img - np.array(colour)).max(axis=2) <= tol


def pixels_near(png: bytes, colour: tuple[int, int, int], tol: int) -> int:
    return int(near(png, colour, tol).sum())


def balls_in_arena(png: bytes) -> tuple[float, float]:
    """Where the balls' centroid is in the arena view, as fractions (0, 0) = top-left of the walls' bounding
    box, (1, 1) = bottom-right: found as the steel pixels inside the box of the wall-coloured ones."""
    walls, steel = near(png, WALL, 8), near(png, STEEL, 15)
    rows, cols = np.nonzero(walls)
    # the walls are the largest wall-coloured frame: take the rows and columns with many such pixels
    heavy_rows = np.flatnonzero(walls.sum(axis=1) > 0.5 * walls.sum(axis=1).max())
    heavy_cols = np.flatnonzero(walls.sum(axis=0) > 0.5 * walls.sum(axis=0).max())
    top, bottom, left, right = heavy_rows.min(), heavy_rows.max(), heavy_cols.min(), heavy_cols.max()
    inside = np.zeros_like(steel)
    inside[top:bottom + 1, left:right + 1] = True
    r, c = np.nonzero(steel & inside)
    assert len(r) > 100, "no balls inside the arena walls: see test-artifacts/web_viewer.png"
    return float((c.mean() - left) / (right - left)), float((r.mean() - top) / (bottom - top))


@pytest.mark.skipif(chromium_path() is None, reason="chromium not installed (.ci/run installs it)")
def test_served_web_viewer_shows_the_recording(tmp_path: Path) -> None:
    path = tmp_path / "episode.rrd"
    env = make("MagMan/Shaping-v0", simulate_dynamics=False)
    record_episode(env, lambda obs: np.zeros(env.action_space.shape, np.float32), path, seed=0,
                   options={"starting_positions": LOWER_LEFT})
    web, grpc = free_port(), free_port()
    # the command and environment `make view-web` runs: the binary itself on 127.0.0.1, analytics off
    server = subprocess.Popen(viewer_command([str(path)], web=True, web_port=web, grpc_port=grpc), env=viewer_env(),
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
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
        fx, fy = balls_in_arena(shot)
        assert fx < 0.5 and fy > 0.5, f"balls drawn at ({fx:.2f}, {fy:.2f}) of the arena box (0, 0 top-left), " \
            "expected lower-left: see test-artifacts/web_viewer.png"
        title = browser.call("Runtime.evaluate", expression="document.title")["result"]["value"]
        assert title == "Rerun Viewer"
    finally:
        if browser is not None:
            browser.close()
        os.killpg(server.pid, signal.SIGTERM)
        server.wait(timeout=10)
