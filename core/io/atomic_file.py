"""Write a file so that it is either complete or absent: a temp sibling, then ``os.replace``."""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path


@contextlib.contextmanager
def _sibling(path: str | os.PathLike) -> Iterator[tuple[int, str]]:
    """An open descriptor and the name of a new temporary file next to ``path``; on success the file
    replaces ``path``, on error it is removed.

    The temp file lives in the same directory so ``os.replace`` is an atomic rename on one file system.
    """
    target = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        yield fd, tmp
        os.replace(tmp, target)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary path next to ``path`` (for a writer that opens files by name); on success it
    replaces ``path``, on error it is removed."""
    with _sibling(path) as (fd, tmp):
        os.close(fd)
        yield Path(tmp)


def write_text(path: str | os.PathLike, text: str) -> None:
    """Write UTF-8 text to ``path`` atomically, through the temporary's own descriptor: opening it again by
    name would truncate it, which on ext4 writes its blocks out at close (auto_da_alloc), ~75 us a file."""
    with _sibling(path) as (fd, _), open(fd, "w", encoding="utf-8") as file:
        file.write(text)
