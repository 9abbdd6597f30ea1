"""Atomic writes leave the permissions a plain write would: an exported font or traced SVG is readable by
whoever the umask lets read new files, and a file written over keeps its own mode."""

import os
import stat

import pytest

from core.io.atomic_file import atomic_path, write_text


def _mode(path) -> int:
    return stat.S_IMODE(os.stat(path).st_mode)


@pytest.mark.skipif(os.name != "posix", reason="POSIX permissions")
def test_new_files_follow_the_umask_and_replaced_ones_keep_their_mode(tmp_path):
    old = os.umask(0o022)
    try:
        write_text(tmp_path / "a.svg", "<svg/>")
        with atomic_path(tmp_path / "b.otf") as tmp:
            tmp.write_bytes(b"OTTO")
        assert _mode(tmp_path / "a.svg") == _mode(tmp_path / "b.otf") == 0o644
        os.chmod(tmp_path / "a.svg", 0o640)
        write_text(tmp_path / "a.svg", "<svg></svg>")
        assert _mode(tmp_path / "a.svg") == 0o640
        assert (tmp_path / "a.svg").read_text() == "<svg></svg>"
    finally:
        os.umask(old)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.svg", "b.otf"]  # no temporaries left
