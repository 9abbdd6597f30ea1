"""The headless commands as a user runs them: output, exit codes, one-line errors, nothing half written."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from app.main import main
from core.io.ufo import read_font

ROOT = Path(__file__).parents[2]
SAMPLE = ROOT / "resources" / "Sample.ufo"
HEROS = Path("/usr/share/texmf/fonts/opentype/public/tex-gyre/texgyreheros-regular.otf")


def glyphsmith(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "app", *args], capture_output=True, text=True, cwd=ROOT, timeout=60
    )


def test_help_and_version_without_a_display():
    assert "convert, info" in glyphsmith("--help").stdout
    assert glyphsmith("--version").stdout.strip() == "glyphsmith 0.1.0"


def test_info_shows_names_metrics_and_segment_statistics(capsys):
    assert main(["info", str(SAMPLE)]) == 0
    out = capsys.readouterr().out
    assert "family:" in out and "Glyphsmith Sample" in out
    assert "units per em:  1000" in out and "cap height:    700" in out
    assert "glyphs:        20" in out
    assert "line" in out.split("segments:")[1].splitlines()[0]


def test_convert_ufo_to_ufo(tmp_path, capsys):
    assert main(["convert", str(SAMPLE), "-o", str(tmp_path / "copy.ufo")]) == 0
    assert read_font(tmp_path / "copy.ufo") == read_font(SAMPLE)


def test_convert_otf_to_ufo_prints_what_was_not_imported(tmp_path, capsys):
    if not HEROS.exists():
        pytest.skip(f"{HEROS} missing (Debian package fonts-texgyre)")
    assert main(["convert", str(HEROS), "-o", str(tmp_path / "heros.ufo")]) == 0
    assert "not imported: glyph substitutions" in capsys.readouterr().err
    assert len(read_font(tmp_path / "heros.ufo").glyphs) == 1090


def broken_glif(tmp_path: Path) -> Path:
    ufo = tmp_path / "broken.ufo"
    main(["convert", str(SAMPLE), "-o", str(ufo)])
    (ufo / "glyphs" / "A_.glif").write_text("<glyph name='A' format='2'><outline><contour><point x='1'")
    return ufo


def broken_plist(tmp_path: Path) -> Path:
    ufo = tmp_path / "broken.ufo"
    main(["convert", str(SAMPLE), "-o", str(ufo)])
    (ufo / "glyphs" / "contents.plist").write_text("<plist><dict><key>A</key></plist>")
    return ufo


def not_a_font(tmp_path: Path) -> Path:
    (tmp_path / "notes.ttf").write_text("this is a shopping list\n" * 20)
    return tmp_path / "notes.ttf"


def corrupt_table(tmp_path: Path) -> Path:
    if not HEROS.exists():
        pytest.skip(f"{HEROS} missing (Debian package fonts-texgyre)")
    from fontTools.ttLib import TTFont

    data = bytearray(HEROS.read_bytes())
    entry = TTFont(HEROS).reader.tables["hmtx"]
    del data[entry.offset + 8 : entry.offset + entry.length]  # hmtx cut short; later tables shift
    (tmp_path / "corrupt.otf").write_bytes(bytes(data))
    return tmp_path / "corrupt.otf"


@pytest.mark.parametrize(
    ("make", "problem"),
    [
        (lambda tmp: tmp / "missing.ufo", "missing.ufo: no such file"),
        (not_a_font, "notes.ttf: not an OpenType or TrueType font"),
        (broken_glif, "broken.ufo: not a readable UFO"),
        (broken_plist, "broken.ufo: not a readable UFO"),
        (corrupt_table, "corrupt.otf: corrupt"),
    ],
    ids=["missing", "not-a-font", "broken-glif", "broken-plist", "corrupt-table"],
)
def test_bad_input_is_one_line_exit_2_and_nothing_written(make, problem, tmp_path, capsys):
    source = make(tmp_path)
    capsys.readouterr()
    out = tmp_path / "out"
    out.mkdir()
    for command in (["convert", str(source), "-o", str(out / "x.ufo")], ["info", str(source)]):
        assert main(command) == 2
        err = capsys.readouterr().err
        assert problem in err and len(err.strip().splitlines()) == 1
    assert os.listdir(out) == []


def test_the_installed_command_reports_bad_input_without_a_traceback(tmp_path):
    result = glyphsmith("convert", str(broken_glif(tmp_path)), "-o", str(tmp_path / "out.ufo"))
    assert result.returncode == 2
    assert (
        result.stderr.startswith("glyphsmith convert: ") and "broken.ufo: not a readable UFO" in result.stderr
    )
    assert len(result.stderr.strip().splitlines()) == 1 and "Traceback" not in result.stderr
    assert not (tmp_path / "out.ufo").exists()


def test_unwritable_output_format_is_refused_before_reading(tmp_path, capsys):
    assert main(["convert", str(SAMPLE), "-o", str(tmp_path / "x.woff")]) == 2
    assert "cannot write '.woff'" in capsys.readouterr().err
    assert os.listdir(tmp_path) == []


def test_output_cut_short_by_the_reader_ends_quietly():
    """`glyphsmith check FONT | head`: the reader closes the pipe; no traceback, no error line."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "app", "check", str(SAMPLE)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        cwd=ROOT,
    )
    proc.stdout.close()  # no reader at all: the first write meets a broken pipe
    _, err = proc.communicate(timeout=60)
    assert b"Traceback" not in err and b"BrokenPipe" not in err
