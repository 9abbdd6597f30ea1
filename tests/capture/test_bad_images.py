"""Bad images give a clear error or an empty result, never a crash, and the CLI writes nothing for them."""

import struct
import zlib

import cv2
import numpy as np
import pytest

from core.capture.load import load_image
from core.capture.trace import trace_contours
from core.cli import main
from core.errors import GlyphsmithError


def _png_header(width: int, height: int) -> bytes:
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    chunk = b"IHDR" + ihdr
    return b"\x89PNG\r\n\x1a\n" + struct.pack(">I", 13) + chunk + struct.pack(">I", zlib.crc32(chunk))


@pytest.fixture
def bad_files(tmp_path):
    good = cv2.imencode(".png", np.full((40, 40), 255, np.uint8))[1].tobytes()
    files = {
        "empty.png": b"",
        "truncated.png": good[: len(good) // 2],
        "text.png": b"this is not an image at all\n",
        "huge.png": _png_header(100_000, 100_000) + b"\x00" * 64,
    }
    paths = {}
    for name, data in files.items():
        paths[name] = tmp_path / name
        paths[name].write_bytes(data)
    return paths


def test_unreadable_files_raise_a_clear_error(bad_files):
    for name, path in bad_files.items():
        with pytest.raises(GlyphsmithError, match=name):
            load_image(path)


def test_the_pixel_limit_is_checked_before_decoding(bad_files):
    with pytest.raises(GlyphsmithError, match="larger than the limit"):
        load_image(bad_files["huge.png"])


@pytest.mark.parametrize(
    "image",
    [
        np.zeros((1, 1), np.uint8),
        np.full((1, 1), 255, np.uint8),
        np.full((50, 50), 255, np.uint8),
        np.zeros((50, 50), np.uint8),
    ],
    ids=["1x1 black", "1x1 white", "all white", "all black"],
)
def test_blank_images_trace_to_nothing(image):
    contours, size = trace_contours(image)
    assert contours == []
    assert size == (image.shape[1], image.shape[0])


def test_cli_reports_bad_files_and_writes_nothing_for_them(bad_files, tmp_path, write_png, capsys):
    good = np.full((60, 60), 255, np.uint8)
    good[15:45, 20:40] = 0
    ok = write_png("ok.png", good)
    blank = write_png("blank.png", np.full((30, 30), 255, np.uint8))
    out = tmp_path / "out"
    status = main(["trace", *map(str, bad_files.values()), str(blank), str(ok), "--out-dir", str(out)])
    assert status == 1
    assert sorted(p.name for p in out.iterdir()) == ["ok.svg"]
    err = capsys.readouterr().err
    for name in [*bad_files, "blank.png"]:
        assert name in err


def test_cli_inserts_glyphs_into_a_ufo_named_from_the_files(tmp_path, write_png):
    from core.io.ufo import read_font

    img = np.full((80, 80), 255, np.uint8)
    cv2.circle(img, (40, 40), 25, 0, -1)
    paths = [write_png(name, img) for name in ("A.png", "uni0042.png", "U+0043.png")]
    ufo = tmp_path / "T.ufo"
    assert main(["trace", *map(str, paths), "--font", str(ufo)]) == 0
    assert main(["trace", str(paths[0]), "--font", str(ufo)]) == 0  # replaces, keeps the others
    font = read_font(ufo)
    assert {name: g.unicodes for name, g in font.glyphs.items()} == {"A": [0x41], "B": [0x42], "C": [0x43]}
    assert all(len(g.contours) == 1 for g in font.glyphs.values())
