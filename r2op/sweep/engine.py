"""The engines that run a sweep: one fresh process per run, locally or on Ray.

* ``local`` (:func:`run_local`): the parent has imported r2op, pinocchio, coal and OMPL and
  loaded the robot and the compiled operation; every run is a child *forked* from it
  (``multiprocessing``'s ``fork`` context), which plans (and runs) one seed, sends its row
  back through a pipe and exits. A fork costs milliseconds where a fresh ``r2op plan``
  spends a second importing and compiling, and a child starts from the parent's state, not
  from whatever the run before it left in its process.
* ``ray`` (:func:`run_ray`): one task per run on a Ray cluster (``--address``) or on a
  local instance it starts, each in a fresh worker process (``max_calls=1``) that imports
  r2op and compiles the operation itself (the file must be at the same path on every
  node); each worker's compiled fingerprint is checked against the driver's.

Rows come back in the order of the seeds, whatever order the runs finish in.
"""

from __future__ import annotations

import gc
import logging
import multiprocessing
import signal
import socket
import time
from collections import deque
from collections.abc import Callable, Sequence
from multiprocessing.connection import Connection, wait
from multiprocessing.process import BaseProcess
from typing import Any

from r2op.errors import R2opError
from r2op.sweep.rows import Row, SubtaskResult
from r2op.sweep.task import SweepSpec, SweepTask, prepare

OnRow = Callable[[Row], None]
"""Called in the parent with each row as it arrives."""
OnTick = Callable[[], None]
"""Called in the parent between rows, at least every :data:`TICK` seconds (progress)."""

TICK = 0.1
"""How long the parent waits for a row before calling ``on_tick`` [s]."""


class SweepError(R2opError):
    """A sweep that cannot go on (no Ray, a worker that compiled another operation)."""


class Collected:
    """The rows of a sweep as they arrive, in the order of its seeds: an engine's result, and
    what an interrupted sweep has so far when its caller passes one in."""

    def __init__(self, seeds: int) -> None:
        self._rows: list[Row | None] = [None] * seeds

    def add(self, index: int, row: Row) -> None:
        """The row of the ``index``-th seed."""
        self._rows[index] = row

    def rows(self) -> list[Row]:
        """The rows so far, in the order of the seeds."""
        return [row for row in self._rows if row is not None]


def _crashed(seed: int, names: Sequence[str], how: str) -> Row:
    skipped = tuple(SubtaskResult(name, "skipped") for name in names)
    return Row(seed, "crashed", None, skipped, message=f"the worker process died ({how})")


def _exit_reason(code: int | None) -> str:
    if code is not None and code < 0:
        try:
            return f"signal {signal.Signals(-code).name}"
        except ValueError:
            return f"signal {-code}"
    return f"exit code {code}"


def _child(task: SweepTask, seed: int, dispatched: float, send: Connection) -> None:
    """A forked child: one row, sent to the parent."""
    startup = time.perf_counter() - dispatched  # CLOCK_MONOTONIC: one clock for all processes
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    signal.signal(signal.SIGTERM, signal.SIG_DFL)  # the parent's terminate() ends it
    row = task.row(seed, startup)
    try:
        send.send(row)
    except Exception as error:  # a row that does not pickle: a bug of r2op, said as a row
        names = [s.name for s in task.compiled.subtasks]
        message = f"internal error: the row could not be sent: {type(error).__name__}: {error}"
        skipped = tuple(SubtaskResult(name, "skipped") for name in names)
        send.send(Row(seed, "error", None, skipped, message=message))
    send.close()


def run_local(
    task: SweepTask,
    seeds: Sequence[int],
    jobs: int,
    on_row: OnRow | None = None,
    on_tick: OnTick | None = None,
    *,
    into: Collected | None = None,
) -> list[Row]:
    """The rows of ``seeds``, each from a child forked for it, ``jobs`` at a time, collected
    in ``into`` (a new one when None).

    The parent starts no threads (a fork copies only the forking thread; a lock another
    thread held would stay locked in the child), and its objects are frozen out of the
    garbage collector while children run, so that the pages they share stay shared.
    """
    context = multiprocessing.get_context("fork")
    names = [s.name for s in task.compiled.subtasks]
    pending = deque(enumerate(seeds))
    running: dict[Connection, tuple[BaseProcess, int, int]] = {}
    collected = Collected(len(seeds)) if into is None else into
    gc.collect()
    gc.freeze()
    try:
        while pending or running:
            while pending and len(running) < max(1, jobs):
                index, seed = pending.popleft()
                receive, send = context.Pipe(duplex=False)
                dispatched = time.perf_counter()
                process: BaseProcess = context.Process(
                    target=_child, args=(task, seed, dispatched, send), daemon=True
                )
                process.start()
                send.close()  # the child's end: EOF here once it exits
                running[receive] = (process, index, seed)
            ready = wait(list(running), timeout=TICK)
            for connection in ready:
                assert isinstance(connection, Connection)
                child, index, seed = running.pop(connection)
                try:
                    row: Row = connection.recv()
                except EOFError:  # it died before sending its row
                    child.join()
                    row = _crashed(seed, names, _exit_reason(child.exitcode))
                connection.close()
                child.join()
                collected.add(index, row)
                if on_row is not None:
                    on_row(row)
            if on_tick is not None:
                on_tick()
    finally:
        for connection, (left, _, _) in running.items():  # interrupted: stop the children
            left.terminate()
            left.join()
            connection.close()
        gc.unfreeze()
    return collected.rows()


def _check_reachable(address: str, timeout: float = 5.0) -> None:
    """Fail fast on a ``HOST:PORT`` (or ``ray://HOST:PORT``) nothing listens on: Ray itself
    retries for minutes. Other forms (``auto``) are left to Ray."""
    host, colon, port = address.removeprefix("ray://").rpartition(":")
    if not colon or not host or not port.isdigit():
        return
    try:
        socket.create_connection((host, int(port)), timeout).close()
    except OSError as error:
        why = error.strerror or str(error) or type(error).__name__
        raise SweepError(f"cannot reach a Ray cluster at {address}: {why}") from None


def _ray_row(spec: SweepSpec, seed: int, submitted: float) -> tuple[Row, str]:
    """A Ray task: compile in this fresh worker, then the row and the fingerprint."""
    task, found = prepare(spec)
    return task.row(seed, time.time() - submitted), found


def run_ray(
    spec: SweepSpec,
    seeds: Sequence[int],
    names: Sequence[str],
    fingerprint: str,
    *,
    jobs: int | None = None,
    address: str | None = None,
    on_row: OnRow | None = None,
    on_tick: OnTick | None = None,
    into: Collected | None = None,
) -> list[Row]:
    """The rows of ``seeds`` as Ray tasks, at most ``jobs`` at a time (default: the
    cluster's CPUs), on the cluster at ``address`` or a local instance started here with
    ``jobs`` CPUs, collected in ``into`` (a new one when None). ``names`` are the subtasks
    (for a crashed worker's row), ``fingerprint`` the driver's compiled fingerprint every
    worker must match.

    Raises:
        SweepError: Ray is not installed, cannot connect, or a worker compiled another
            operation (another version of a file on its node).
    """
    try:
        import ray
    except ImportError:
        raise SweepError("the ray engine needs Ray: pip install 'r2op[ray]'") from None
    started = not ray.is_initialized()
    if started:
        options: dict[str, Any] = {
            "include_dashboard": False,
            "log_to_driver": False,
            "logging_level": logging.WARNING,
        }
        try:
            if address is not None:
                _check_reachable(address)
                ray.init(address=address, **options)
            else:
                ray.init(address="local", num_cpus=jobs, **options)  # a new instance
        except (ConnectionError, RuntimeError, ValueError) as error:
            where = f" at {address}" if address else ""
            raise SweepError(f"cannot start or reach a Ray cluster{where}: {error}") from None
    try:
        limit = jobs or max(1, int(ray.cluster_resources().get("CPU", 1)))
        remote = ray.remote(max_calls=1, num_cpus=1)(_ray_row)
        pending = deque(enumerate(seeds))
        running: dict[Any, tuple[int, int]] = {}
        collected = Collected(len(seeds)) if into is None else into
        try:
            while pending or running:
                while pending and len(running) < limit:
                    index, seed = pending.popleft()
                    running[remote.remote(spec, seed, time.time())] = (index, seed)
                ready, _ = ray.wait(list(running), num_returns=1, timeout=TICK)
                for ref in ready:
                    index, seed = running.pop(ref)
                    try:
                        row, found = ray.get(ref)
                    except ray.exceptions.RayError as error:
                        row = _crashed(seed, names, type(error).__name__)
                    else:
                        if found != fingerprint:
                            raise SweepError(
                                f"a Ray worker compiled another operation from {spec.file} "
                                "(its compiled fingerprint differs): every node needs the "
                                "same operation, scene and robot files"
                            )
                    collected.add(index, row)
                    if on_row is not None:
                        on_row(row)
                if on_tick is not None:
                    on_tick()
        finally:
            for ref in running:
                ray.cancel(ref, force=True)
    finally:
        if started:
            ray.shutdown()
    return collected.rows()
