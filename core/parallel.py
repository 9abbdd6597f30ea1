"""An ordered parallel map over forked worker processes, for batch commands.

The workers are forked from the calling process, so they start with everything it has imported and with the
function and the items in memory: only item numbers go to them and only results come back, each worker over
its own pipe. There are no shared queues, locks or helper threads, so stopping is simple and safe at any
moment: on Ctrl-C, an error, or the consumer stopping early, every worker is killed and reaped. A worker that
dies (a crash, the out-of-memory killer) costs only the item it held: ``lost(item)`` stands in for its result
and a fresh worker takes its place. Without ``fork`` (Windows) the map runs in the calling process.
"""

from __future__ import annotations

import signal
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from typing import Any

_MASK = hasattr(signal, "pthread_sigmask")


def _serve(conn, func: Callable[[Any], Any], items: Sequence[Any]) -> None:
    """A worker: item numbers in, (number, ok, result or exception) out, until the parent kills it."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C reaches the whole process group: the parent's
    if _MASK:
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
    try:
        while True:
            k = conn.recv()
            try:
                result = (k, True, func(items[k]))
            except Exception as exc:  # an unexpected error: raised again in the parent, as a serial map would
                result = (k, False, exc)
            conn.send(result)
    except (EOFError, OSError):
        pass  # the parent went away


@contextmanager
def interrupts_held():
    """Hold Ctrl-C (SIGINT) back until the block ends, then deliver it: for work that a KeyboardInterrupt
    must not cut in half, such as importing a module or forking a worker."""
    if not _MASK:
        yield
        return
    old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def _start(context, func, items):
    """A forked worker and the parent's end of its pipe (the worker starts with SIGINT blocked)."""
    mine, theirs = context.Pipe()
    with interrupts_held():
        process = context.Process(target=_serve, args=(theirs, func, items), daemon=True)
        process.start()
    theirs.close()
    return mine, process


def ordered_map(
    func: Callable[[Any], Any], items: Sequence[Any], jobs: int, lost: Callable[[Any], Any]
) -> Iterator[Any]:
    """func(item) for every item, in order, computed by ``jobs`` forked workers (in this process for one)."""
    import multiprocessing  # only for a batch that runs in parallel
    from multiprocessing.connection import wait

    if jobs <= 1 or len(items) <= 1 or "fork" not in multiprocessing.get_all_start_methods():
        yield from map(func, items)
        return
    context = multiprocessing.get_context("fork")
    import gc

    gc.freeze()  # what exists now stays out of the collector: workers then share those pages, not copy them
    workers: dict[Any, Any] = {}  # pipe -> process
    held: dict[Any, int] = {}  # pipe -> the item number it is working on
    done: dict[int, Any] = {}
    following = 0  # the next item to hand out

    def hand_out(conn) -> None:
        nonlocal following
        if following < len(items):
            conn.send(following)
            held[conn] = following
            following += 1

    try:
        for _ in range(min(jobs, len(items))):
            conn, process = _start(context, func, items)
            workers[conn] = process
            hand_out(conn)
        for k in range(len(items)):
            while k not in done:
                for conn in wait(list(held)):
                    try:
                        j, ok, value = conn.recv()
                    except (EOFError, OSError):  # the worker died with its item
                        j, ok, value = held[conn], True, lost(items[held[conn]])
                        workers.pop(conn).join()
                        conn.close()
                        del held[conn]
                        conn, process = _start(context, func, items)
                        workers[conn] = process
                    else:
                        del held[conn]
                    if not ok:
                        raise value
                    done[j] = value
                    hand_out(conn)
            yield done.pop(k)
    finally:  # idle or busy, every worker is killed: no shared state can be left half-updated
        for conn, process in workers.items():
            if process.is_alive():
                process.kill()
            process.join()
            conn.close()
