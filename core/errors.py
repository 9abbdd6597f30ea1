"""Errors the user sees: one line that names the file and the problem; warnings passed on to the caller."""

from __future__ import annotations

import warnings as _warnings


class GlyphsmithError(Exception):
    """A failure caused by the user's input, reported without a traceback (CLI exit code 2)."""


class GlyphsmithWarning(UserWarning):
    """Something the user should know that did not stop the operation (e.g. an outline changed elsewhere)."""


def one_line(exc: BaseException) -> str:
    """An exception's message on one line (library messages may span several)."""
    return " ".join(str(exc).split()) or type(exc).__name__


def deliver_warnings(messages: list[str], warnings: list[str] | None) -> None:
    """Append the messages to the caller's ``warnings`` list, or issue them as GlyphsmithWarning if none."""
    for message in messages:
        if warnings is None:
            _warnings.warn(message, GlyphsmithWarning, stacklevel=3)
        else:
            warnings.append(message)
