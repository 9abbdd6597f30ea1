"""Start-up of a command: its imports run with the cyclic garbage collector paused.

Importing creates only long-lived objects (modules, classes, functions), so the collections that their sheer
number sets off find nothing to free: ~7 ms of a ``glyphsmith trace`` start-up (numpy, OpenCV, the pipeline).
What was imported is then frozen (``gc.freeze``): later collections skip it, and forked workers leave its
memory pages shared instead of touching them.
"""

from __future__ import annotations

import gc
from contextlib import contextmanager


@contextmanager
def imports_uncollected():
    """Pause the cyclic collector for a block of imports; on leaving, freeze what exists and resume it."""
    was_on = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        gc.freeze()
        if was_on:
            gc.enable()
