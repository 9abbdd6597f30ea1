"""`glyphsmith trace` on a batch: a pool of workers writes what one process writes, reports bad files in
input order and goes on, and stops cleanly on Ctrl-C."""

import os
import signal
import subprocess
import sys
import time

import cv2
import numpy as np
import pytest

from core.cli import main


def shapes() -> dict[str, np.ndarray]:
    """Ten small images, each different: discs, bars, rings."""
    out = {}
    for k in range(10):
        img = np.full((70, 70), 255, np.uint8)
        if k % 3 == 0:
            cv2.circle(img, (35, 35), 12 + k, 0, -1)
        elif k % 3 == 1:
            cv2.rectangle(img, (15, 10 + k), (50 - k, 58), 0, -1)
        else:
            cv2.circle(img, (35, 35), 26, 0, -1)
            cv2.circle(img, (35, 35), 6 + k, 255, -1)
        out[f"s{k}.png"] = img
    return out


@pytest.fixture
def batch(write_png):
    return [write_png(name, img) for name, img in shapes().items()]


@pytest.mark.parametrize("fmt", ["svg", "glif"])
def test_a_parallel_batch_writes_what_one_process_writes(batch, tmp_path, fmt):
    outputs = {}
    for jobs in ("1", "2"):
        out = tmp_path / f"out{jobs}"
        assert main(["trace", *map(str, batch), "--out-dir", str(out), "--format", fmt, "--jobs", jobs]) == 0
        outputs[jobs] = {p.name: p.read_text() for p in out.iterdir()}
    assert sorted(outputs["1"]) == sorted(f"{p.stem}.{fmt}" for p in batch)
    assert outputs["1"] == outputs["2"]


def test_bad_files_in_a_parallel_batch_are_reported_in_order_and_the_rest_written(
    batch, tmp_path, write_png, capsys
):
    empty = tmp_path / "empty.png"
    empty.write_bytes(b"")
    text = tmp_path / "text.png"
    text.write_bytes(b"not an image\n")
    blank = write_png("blank.png", np.full((30, 30), 255, np.uint8))
    files = [batch[0], empty, *batch[1:5], blank, *batch[5:], text]
    out = tmp_path / "out"
    assert main(["trace", *map(str, files), "--out-dir", str(out), "--jobs", "2"]) == 1
    assert sorted(p.name for p in out.iterdir()) == sorted(f"{p.stem}.svg" for p in batch)
    errors = capsys.readouterr().err.strip().splitlines()
    assert [line.split(":")[1].strip() for line in errors] == ["empty.png", "blank.png", "text.png"]


def test_a_job_count_below_one_is_refused(batch, tmp_path, capsys):
    assert main(["trace", str(batch[0]), "--out-dir", str(tmp_path / "out"), "--jobs", "0"]) == 2
    assert "--jobs" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()


def test_ctrl_c_stops_a_parallel_batch_without_tracebacks_or_partial_files(tmp_path):
    images = tmp_path / "in"
    images.mkdir()
    img = np.full((120, 120), 255, np.uint8)
    cv2.putText(img, "Bg", (8, 90), cv2.FONT_HERSHEY_SIMPLEX, 2.6, 0, 7)
    paths = [images / f"g{k:03d}.png" for k in range(250)]
    for p in paths:
        cv2.imwrite(str(p), img)
    out = tmp_path / "out"
    proc = subprocess.Popen(
        [sys.executable, "-m", "app", "trace", *map(str, paths), "--out-dir", str(out), "--jobs", "2"],
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,  # its own process group, as a terminal's Ctrl-C signals the whole group
    )
    deadline = time.monotonic() + 60
    while not (out.exists() and any(out.iterdir())) and time.monotonic() < deadline:
        time.sleep(0.02)
    os.killpg(proc.pid, signal.SIGINT)
    _, err = proc.communicate(timeout=30)
    assert proc.returncode == 130
    assert "Traceback" not in err and err.strip().endswith("glyphsmith trace: interrupted")
    written = sorted(p.name for p in out.iterdir())
    assert 0 < len(written) < len(paths)
    assert all(name.endswith(".svg") and not name.startswith(".") for name in written)
    with pytest.raises(ProcessLookupError):  # no worker left behind in the group
        os.killpg(proc.pid, 0)


def _die_on_three(k: int) -> int:
    if k == 3:
        os._exit(1)  # a crash in the worker, as a segfault or the out-of-memory killer would end it
    return k * k


def test_a_worker_that_dies_costs_only_its_own_item():
    from core.parallel import ordered_map

    results = list(ordered_map(_die_on_three, list(range(12)), 2, lost=lambda k: f"lost {k}"))
    assert results == [0, 1, 4, "lost 3", *[k * k for k in range(4, 12)]]
