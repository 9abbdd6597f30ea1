"""Errors the user sees: one line that names the file and the problem."""


class GlyphsmithError(Exception):
    """A failure caused by the user's input, reported without a traceback (CLI exit code 2)."""
