"""`glyphsmith` opens a real window on a real X display (Xvfb), through Qt's xcb platform plugin."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

XVFB = shutil.which("Xvfb")
XWININFO = shutil.which("xwininfo")
GLYPHSMITH = Path(sys.executable).with_name("glyphsmith")


def launch_xvfb() -> tuple[subprocess.Popen, str]:
    """Xvfb on a display number it picks itself (-displayfd), so parallel runs never collide."""
    read, write = os.pipe()
    server = subprocess.Popen(
        [XVFB, "-displayfd", str(write), "-screen", "0", "1280x800x24", "-nolisten", "tcp"],
        pass_fds=(write,),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    os.close(write)
    with os.fdopen(read) as pipe:
        number = pipe.readline().strip()
    return server, f":{number}"


def answers(display: str) -> bool:
    probe = subprocess.run([XWININFO, "-root"], env={**os.environ, "DISPLAY": display}, capture_output=True)
    return probe.returncode == 0


def start_xvfb(attempts: int = 3) -> tuple[subprocess.Popen, str]:
    """A running Xvfb that answers clients; a server that dies or does not answer is replaced."""
    for _ in range(attempts):
        server, display = launch_xvfb()
        deadline = time.monotonic() + 5
        while display != ":" and server.poll() is None and time.monotonic() < deadline:
            if answers(display):
                return server, display
            time.sleep(0.1)
        server.kill()
        server.wait(timeout=10)
    pytest.fail(f"Xvfb did not start in {attempts} attempts")


def viewable_window(display: str, title: str) -> bool:
    env = {**os.environ, "DISPLAY": display}
    tree = subprocess.run([XWININFO, "-root", "-tree"], env=env, capture_output=True, text=True, timeout=10)
    for match in re.finditer(r"^\s*(0x[0-9a-f]+) \"([^\"]*)\"", tree.stdout, re.MULTILINE):
        if title in match.group(2):
            info = subprocess.run(
                [XWININFO, "-id", match.group(1)], env=env, capture_output=True, text=True, timeout=10
            )
            if "Map State: IsViewable" in info.stdout:
                return True
    return False


@pytest.mark.skipif(not (XVFB and XWININFO), reason="needs Debian packages xvfb and x11-utils")
def test_glyphsmith_shows_its_main_window_under_xvfb(tmp_path):
    server, display = start_xvfb()
    env = {
        **os.environ,
        "DISPLAY": display,
        "QT_QPA_PLATFORM": "xcb",
        "XDG_CONFIG_HOME": str(tmp_path / "config"),
        "XDG_DATA_HOME": str(tmp_path / "data"),
        "XDG_RUNTIME_DIR": str(tmp_path),
    }
    os.chmod(tmp_path, 0o700)
    log = tmp_path / "stderr.txt"
    with log.open("w") as err:
        app = subprocess.Popen([str(GLYPHSMITH)], env=env, stdout=subprocess.DEVNULL, stderr=err)
    try:
        deadline = time.monotonic() + 30
        shown = False
        while time.monotonic() < deadline and app.poll() is None:
            if viewable_window(display, "Glyphsmith"):
                shown = True
                break
            time.sleep(0.2)
        if not shown:
            app.kill()
            app.wait(timeout=10)
            message = log.read_text()[-2000:]
            pytest.fail(f"no Glyphsmith window appeared (exit code {app.returncode}): {message}")
        assert app.poll() is None, "the app quit after showing its window"
    finally:
        if app.poll() is None:
            app.terminate()
            try:
                app.wait(timeout=10)
            except subprocess.TimeoutExpired:
                app.kill()
        server.terminate()
        server.wait(timeout=10)
