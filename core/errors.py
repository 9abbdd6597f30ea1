"""Errors the user sees: one line that names the file and the problem."""


class GlyphsmithError(Exception):
    """A failure caused by the user's input, reported without a traceback (CLI exit code 2)."""


class GlyphsmithWarning(UserWarning):
    """Something the user should know that did not stop the operation (e.g. an outline changed elsewhere)."""
