"""An ordered parallel map over forked worker processes, for batch commands.

The workers are forked from the calling process, so they start with everything it has imported and with the
function and the items in memory: only item numbers go to them and only results come back, each worker over
its own pair of pipes (a length-prefixed pickle per message). There are no shared queues, locks or helper
threads, so stopping is simple and safe at any moment: on Ctrl-C, an error, or the consumer stopping early,
every worker is killed and reaped. A worker that dies (a crash, the out-of-memory killer) costs only the item
it held: ``lost(item)`` stands in for its result and a fresh worker takes its place. Without ``os.fork``
(Windows) the map runs in the calling process. Plain ``os.fork`` and pipes rather than ``multiprocessing``,
whose imports (sockets, selectors, subprocess, threading) cost each command ~7 ms of start-up.
"""

from __future__ import annotations

import os
import pickle
import select
import signal
import struct
import sys
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager, suppress
from typing import Any

_MASK = hasattr(signal, "pthread_sigmask")
_HEADER = struct.Struct("<Q")  # the byte length of the pickle that follows


def _write(fd: int, data: bytes) -> None:
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view) :]


def _read(fd: int, size: int) -> bytes:
    """Exactly ``size`` bytes; EOFError if the other end closed first."""
    chunks = []
    while size:
        chunk = os.read(fd, min(size, 1 << 20))
        if not chunk:
            raise EOFError
        chunks.append(chunk)
        size -= len(chunk)
    return b"".join(chunks)


def _send(fd: int, message: Any) -> None:
    data = pickle.dumps(message, pickle.HIGHEST_PROTOCOL)
    _write(fd, _HEADER.pack(len(data)) + data)


def _receive(fd: int) -> Any:
    (size,) = _HEADER.unpack(_read(fd, _HEADER.size))
    return pickle.loads(_read(fd, size))


def _serve(tasks: int, results: int, func: Callable[[Any], Any], items: Sequence[Any]) -> None:
    """A worker: item numbers in, (number, ok, result or exception) out, until the parent goes away."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C reaches the whole process group: the parent's
    if _MASK:
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
    try:
        while True:
            k = _receive(tasks)
            try:
                result = (k, True, func(items[k]))
            except Exception as exc:  # an unexpected error: raised again in the parent, as a serial map would
                result = (k, False, exc)
            try:
                data = pickle.dumps(result, pickle.HIGHEST_PROTOCOL)
            except Exception as exc:  # a result that cannot travel is an error, not a dead worker
                data = pickle.dumps((k, False, TypeError(f"a worker's result cannot be pickled: {exc}")))
            _write(results, _HEADER.pack(len(data)) + data)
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


class _Worker:
    """A forked worker: its process id, the pipe the parent writes item numbers to and the one it reads
    results from. Made with SIGINT held (``interrupts_held``), so that the worker starts with it blocked
    and the parent records the worker before a Ctrl-C can stop it."""

    def __init__(self, func, items, others: list[_Worker]) -> None:
        task_r, self.tasks = os.pipe()
        self.results, result_w = os.pipe()
        for stream in (sys.stdout, sys.stderr):  # what is buffered is written once, not once per process
            if stream is not None:
                stream.flush()
        self.pid = os.fork()
        if self.pid == 0:
            try:  # the worker keeps only its own two ends: a parent that dies then closes every pipe
                for fd in (self.tasks, self.results, *(fd for w in others for fd in (w.tasks, w.results))):
                    os.close(fd)
                _serve(task_r, result_w, func, items)
            finally:
                os._exit(0)
        os.close(task_r)
        os.close(result_w)

    def stop(self) -> None:
        """Kill the worker (idle, busy or already dead), reap it and close its pipes."""
        try:
            os.kill(self.pid, signal.SIGKILL)
            os.waitpid(self.pid, 0)
        except (ProcessLookupError, ChildProcessError):
            pass
        os.close(self.tasks)
        os.close(self.results)


def ordered_map(
    func: Callable[[Any], Any], items: Sequence[Any], jobs: int, lost: Callable[[Any], Any]
) -> Iterator[Any]:
    """func(item) for every item, in order, computed by ``jobs`` forked workers (in this process for one)."""
    if jobs <= 1 or len(items) <= 1 or not hasattr(os, "fork"):
        yield from map(func, items)
        return
    import gc

    gc.freeze()  # what exists now stays out of the collector: workers then share those pages, not copy them
    workers: dict[int, _Worker] = {}  # result pipe -> worker
    held: dict[int, int] = {}  # result pipe -> the item number its worker is working on
    done: dict[int, Any] = {}
    following = 0  # the next item to hand out
    ready = select.poll()

    def start() -> _Worker:
        with interrupts_held():  # recorded before a Ctrl-C, so that the ``finally`` below stops it
            worker = _Worker(func, items, list(workers.values()))
            workers[worker.results] = worker
        ready.register(worker.results, select.POLLIN)
        return worker

    def hand_out(worker: _Worker) -> None:
        nonlocal following
        if following == len(items):  # nothing left for it: it waits, unwatched, to be stopped
            ready.unregister(worker.results)
            return
        held[worker.results] = following
        following += 1
        with suppress(BrokenPipeError):  # it died idle: its result pipe reports that, as for a busy one
            _send(worker.tasks, held[worker.results])

    try:
        for _ in range(min(jobs, len(items))):
            hand_out(start())
        for k in range(len(items)):
            while k not in done:
                for fd, _ in ready.poll():
                    try:
                        j, ok, value = _receive(fd)
                    except EOFError:  # the worker died with its item
                        j, ok, value = held[fd], True, lost(items[held[fd]])
                        del held[fd]
                        ready.unregister(fd)
                        workers.pop(fd).stop()
                        worker = start()
                    else:
                        del held[fd]
                        worker = workers[fd]
                    if not ok:
                        raise value
                    done[j] = value
                    hand_out(worker)
            yield done.pop(k)
    finally:  # idle or busy, every worker is killed: no shared state can be left half-updated
        for worker in workers.values():
            worker.stop()
