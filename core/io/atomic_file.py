"""Write a file so that it is either complete or absent: a temp sibling, then ``os.replace``."""

from __future__ import annotations

import contextlib
import itertools
import os
import stat
from collections.abc import Iterator
from pathlib import Path

# tempfile.mkstemp's flags; its module is not used: it imports shutil, random, bz2 and lzma, ~3 ms of every
# command's start-up
_FLAGS = os.O_RDWR | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_CLOEXEC", 0)
_FLAGS |= getattr(os, "O_BINARY", 0)
_serial = itertools.count()


@contextlib.contextmanager
def _sibling(path: str | os.PathLike) -> Iterator[tuple[int, str]]:
    """An open descriptor and the name of a new temporary file next to ``path``; on success the file
    replaces ``path``, on error it is removed.

    The temp file lives in the same directory so ``os.replace`` is an atomic rename on one file system. The
    result has the permissions a plain ``open`` would give it: a new file those the umask allows, a replaced
    one its own.
    """
    target = Path(path)
    while True:  # a name no other process or call uses; O_EXCL passes over one a killed process left
        tmp = str(target.with_name(f".{target.name}.{os.getpid()}-{next(_serial)}.tmp"))
        try:
            fd = os.open(tmp, _FLAGS, 0o666)
            break
        except FileExistsError:
            continue
    try:
        with contextlib.suppress(FileNotFoundError):
            os.chmod(tmp, stat.S_IMODE(os.stat(target).st_mode))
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
