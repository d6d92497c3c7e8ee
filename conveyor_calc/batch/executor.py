"""One executor behind ``batch``, ``sweep`` and ``convert``.

A task is a top-level function and one picklable argument; it returns a plain dict (the
task catches the design's own errors and reports them in that dict). The executor runs
every task, never lets one task stop the others, stops a task that runs past its timeout,
and reports a process that died.

- :class:`LocalExecutor` (the default): each task in its own process, at most ``workers``
  at a time (default: the number of cores). The processes are forked from a server that
  has imported the calculator once (``forkserver``), so a task starts in milliseconds.
- :class:`DaskExecutor`: the same tasks on a Dask distributed cluster, an existing one
  (``tcp://HOST:PORT``) or a LocalCluster started here (``local``). ``dask[distributed]``
  is an optional extra. A Dask worker hands each task to a task server of its own (``python
  -m conveyor_calc.batch.child``, one per task running at once): the server is the local
  pool above, one task at a time, so a task on Dask starts warm, is stopped at its timeout
  the same way, and a task that ends its process ends only that process, never the worker.

Results are the same whichever executor runs them: the task is the same function on the
same argument, and every number it returns comes from it, not from the executor.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import pickle
import subprocess
import sys
import threading
import time
import traceback
from dataclasses import dataclass
from multiprocessing.connection import wait
from typing import Any, Callable, Iterable

from ..cli import UsageError

#: the modules a forked task needs; imported once in the fork server
PRELOAD = ["conveyor_calc.batch.preload"]

DONE, TIMEOUT, CRASHED = "done", "timeout", "crashed"
INSTALL_HINT = "pip install 'conveyor_calc[distributed]'"


class ExecutorError(UsageError):
    """The executor cannot start (bad --workers, no Dask, unreachable scheduler)."""


class Stopped(Exception):
    """A run ended by its ``stop`` callback (a task server whose Dask worker died)."""


@dataclass
class Outcome:
    """What came back for one task."""

    index: int
    state: str  # done, timeout, crashed
    value: dict[str, Any] | None  # the task's dict when done
    error: str  # why, when not done
    seconds: float  # wall time of the task as the executor saw it


def default_workers() -> int:
    return max(1, os.cpu_count() or 1)


def call_safely(fn: Callable[[Any], dict], arg: Any) -> tuple[str, Any]:
    """Run one task; an exception the task did not catch comes back as text, not a crash."""
    try:
        return DONE, fn(arg)
    except BaseException as exc:  # noqa: BLE001 - reported, never lost
        tb = traceback.format_exception(type(exc), exc, exc.__traceback__)
        return CRASHED, f"internal error: {type(exc).__name__}: {exc}\n" + "".join(tb[-3:])


def _child(conn, fn, arg) -> None:
    state, value = call_safely(fn, arg)
    try:
        conn.send((state, value))
    finally:
        conn.close()


def timeout_error(timeout: float) -> str:
    """The error of a task stopped at its limit; the same words on every executor."""
    return f"stopped after {timeout:g} s (--timeout)"


def died_error(code: int | None, what: str = "the process running it") -> str:
    """The error of a task whose process died: how (exit code or signal)."""
    why = f"signal {-code}" if code is not None and code < 0 else f"exit code {code}"
    return f"{what} died ({why})"


def probe(job: dict[str, Any]) -> dict:
    """A task for checking an executor (and its tests): writes its process id to the file ``pidfile``
    (so a test can see that a stopped task's process is gone), sleeps ``sleep`` s, then exits the
    process with ``exit``, raises ``raise``, or returns ``{"value": value, "pid": ...}``. With
    ``design`` (a batch job), it runs that design as ``conveyor batch`` does and returns the
    modules the task imported (``imported``: a warm fork server leaves none to import)."""
    if "design" in job:
        import sys

        from .tasks import run_design
        before = set(sys.modules)
        row = run_design(job["design"])
        return {"status": row["status"], "imported": sorted(set(sys.modules) - before), "pid": os.getpid()}
    if "pidfile" in job:
        with open(job["pidfile"], "w") as f:
            f.write(str(os.getpid()))
    time.sleep(float(job.get("sleep", 0)))
    if "exit" in job:
        os._exit(int(job["exit"]))
    if "raise" in job:
        raise RuntimeError(job["raise"])
    return {"value": job.get("value"), "pid": os.getpid()}


class LocalExecutor:
    """Each task in its own process; ``workers`` at a time."""

    name = "local"

    def __init__(self, workers: int | None = None):
        if workers is not None and workers < 1:
            raise ExecutorError(f"--workers: found {workers}, expected a whole number >= 1")
        self.workers = workers or default_workers()
        method = "forkserver" if "forkserver" in mp.get_all_start_methods() else "spawn"
        self.ctx = mp.get_context(method)
        if method == "forkserver":
            self.ctx.set_forkserver_preload(PRELOAD)

    def describe(self) -> str:
        return f"local process pool, {self.workers} worker(s)"

    def _warm(self) -> None:
        """Start the fork server (it imports the calculator once) before any task's clock runs."""
        if getattr(self, "_warmed", False):
            return
        p = self.ctx.Process(target=time.sleep, args=(0,), daemon=True)
        p.start()
        p.join()
        self._warmed = True

    def run(self, fn: Callable[[Any], dict], args: Iterable[Any], *, timeout: float | None = None,
            on_start: Callable[[int], None] | None = None,
            on_done: Callable[[Outcome], None] | None = None,
            stop: Callable[[], bool] | None = None) -> list[Outcome]:
        """Every task, ``workers`` at a time, in order of ``args``. ``stop`` (asked about twice a
        second) ends the run: the running tasks are killed and :class:`Stopped` is raised."""
        todo = list(enumerate(args))
        todo.reverse()
        self._warm()
        running: dict[int, tuple[Any, Any, float]] = {}  # index -> (process, pipe end, start time)
        out: dict[int, Outcome] = {}

        def finish(i: int, o: Outcome) -> None:
            proc, conn, _ = running.pop(i)
            conn.close()
            if proc.is_alive():
                proc.kill()
            proc.join()
            out[i] = o
            if on_done:
                on_done(o)

        try:
            while todo or running:
                if stop is not None and stop():
                    raise Stopped("the run was stopped")
                while todo and len(running) < self.workers:
                    i, arg = todo.pop()
                    recv, send = self.ctx.Pipe(duplex=False)
                    proc = self.ctx.Process(target=_child, args=(send, fn, arg), daemon=True)
                    proc.start()
                    send.close()
                    running[i] = (proc, recv, time.perf_counter())
                    if on_start:
                        on_start(i)
                now = time.perf_counter()
                limit = 0.5 if timeout is None else max(0.01, min(
                    0.5, min(t0 + timeout - now for _, _, t0 in running.values())))
                ready = wait([c for _, c, _ in running.values()] + [p.sentinel for p, _, _ in running.values()],
                             timeout=limit)
                for i in list(running):
                    proc, conn, t0 = running[i]
                    elapsed = time.perf_counter() - t0
                    if conn in ready or proc.sentinel in ready:
                        try:
                            state, value = conn.recv()
                        except (EOFError, OSError):
                            proc.join(1)
                            finish(i, Outcome(i, CRASHED, None, died_error(proc.exitcode), elapsed))
                            continue
                        if state == DONE:
                            finish(i, Outcome(i, DONE, value, "", elapsed))
                        else:
                            finish(i, Outcome(i, CRASHED, None, value, elapsed))
                    elif timeout is not None and elapsed > timeout:
                        finish(i, Outcome(i, TIMEOUT, None, timeout_error(timeout), elapsed))
        finally:
            for i in list(running):
                proc, conn, _ = running.pop(i)
                proc.kill()
                proc.join()
                conn.close()
        return [out[i] for i in sorted(out)]

    def close(self) -> None:
        pass


def send_frame(f, data: bytes) -> None:
    """One message of the task server's protocol: its length (8 bytes) and its bytes."""
    f.write(len(data).to_bytes(8, "big") + data)
    f.flush()


def recv_frame(f) -> bytes | None:
    """The next message, or None at the end of the stream (the other side closed it or died)."""
    head = f.read(8)
    if len(head) < 8:
        return None
    data = f.read(int.from_bytes(head, "big"))
    return data if len(data) == int.from_bytes(head, "big") else None


_idle_lock = threading.Lock()
_idle: list[subprocess.Popen] = []  # this (Dask worker) process's task servers waiting for a task


def _task_server() -> subprocess.Popen:
    """An idle task server of this process, or a new one (it warms up on its first task)."""
    with _idle_lock:
        while _idle:
            srv = _idle.pop()
            if srv.poll() is None:
                return srv
    # stderr: the worker's own, so what a task writes there is in the worker's log
    return subprocess.Popen([sys.executable, "-m", "conveyor_calc.batch.child"], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE)


def drop_task_servers() -> int:
    """End this process's idle task servers (run on every worker when a run ends, so that no
    process of ours stays on a cluster between runs). Returns how many."""
    with _idle_lock:
        servers = list(_idle)
        _idle.clear()
    for srv in servers:
        srv.stdin.close()  # the end of its input: it exits, and its fork server with it
        try:
            srv.wait(10)
        except subprocess.TimeoutExpired:
            srv.kill()
            srv.wait()
        srv.stdout.close()
    return len(servers)


def _on_worker(payload: tuple[bytes, float | None]) -> tuple[str, Any, float]:
    """One task on a Dask worker, run by a task server (:mod:`.child`) of the worker.

    The task comes pickled and goes to the server as it came: the worker never loads it, so
    the worker needs nothing of the calculator. Returns (state, value or error, seconds).
    """
    task, timeout = payload
    srv = _task_server()
    reply = None
    try:
        send_frame(srv.stdin, pickle.dumps((task, timeout)))
        reply = recv_frame(srv.stdout)
    except OSError:  # BrokenPipeError: the server had died
        pass
    if reply is None:  # the server itself died (a task that dies is in the reply)
        if srv.poll() is None:
            srv.kill()
        srv.wait()
        return CRASHED, died_error(srv.returncode, "the task server running it"), 0.0
    with _idle_lock:
        _idle.append(srv)
    return pickle.loads(reply)


class DaskExecutor:
    """The same tasks on a Dask distributed cluster."""

    name = "dask"

    def __init__(self, address: str, workers: int | None = None):
        try:
            from dask.distributed import Client, LocalCluster
        except ImportError:
            raise ExecutorError(f"--scheduler {address}: Dask is not installed; it is an optional extra: "
                                f"{INSTALL_HINT} (or run without --scheduler on the local process pool)") from None
        self.cluster = None
        self.address = address
        self.asked_workers = workers
        if workers is not None and workers < 1:
            raise ExecutorError(f"--workers: found {workers}, expected a whole number >= 1")
        if address == "local":
            n = workers or default_workers()
            self.cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                                        dashboard_address=None)
            self.client = Client(self.cluster)
        else:
            if not address.startswith(("tcp://", "tls://", "ws://", "wss://", "inproc://", "ucx://")):
                raise ExecutorError(f"--scheduler: found {address!r}, expected 'local' or a scheduler address "
                                    "such as tcp://HOST:8786")
            try:
                self.client = Client(address, timeout="10s")
            except (OSError, TimeoutError) as exc:
                raise ExecutorError(f"--scheduler {address}: no Dask scheduler answered ({exc}); start one with "
                                    "`dask scheduler` and workers with `dask worker ADDRESS`") from None
        self.workers = len(self.client.scheduler_info().get("workers", {}))

    def describe(self) -> str:
        where = "a LocalCluster" if self.cluster is not None else f"the Dask cluster at {self.address}"
        note = " (--workers is the cluster's own)" if self.cluster is None and self.asked_workers else ""
        return f"{where}, {self.workers} worker(s){note}"

    def run(self, fn: Callable[[Any], dict], args: Iterable[Any], *, timeout: float | None = None,
            on_start: Callable[[int], None] | None = None,
            on_done: Callable[[Outcome], None] | None = None) -> list[Outcome]:
        from dask.distributed import as_completed
        futures: dict[Any, int] = {}
        for i, arg in enumerate(args):
            fut = self.client.submit(_on_worker, (pickle.dumps((fn, arg)), timeout), pure=False)
            futures[fut] = i
            if on_start:
                on_start(i)
        out: dict[int, Outcome] = {}
        t_submit = time.perf_counter()
        try:
            for fut in as_completed(futures):
                # forget each future once its result is here: a result the client still holds is
                # recomputed when the worker that keeps it dies, i.e. a design would run again
                i = futures.pop(fut)
                try:
                    state, value, seconds = fut.result()
                except Exception as exc:  # the worker died (KilledWorker) or the task could not be sent
                    o = Outcome(i, CRASHED, None, f"the Dask task failed: {type(exc).__name__}: {exc}",
                                time.perf_counter() - t_submit)
                else:
                    if state == DONE:
                        o = Outcome(i, DONE, value, "", seconds)
                    else:
                        o = Outcome(i, state, None, value, seconds)
                del fut
                out[i] = o
                if on_done:
                    on_done(o)
        finally:
            if futures:  # interrupted: what is still queued never starts
                self.client.cancel(list(futures))
            # a worker that died took its servers with it; the others end theirs
            self.client.run(drop_task_servers, on_error="ignore")
        return [out[i] for i in sorted(out)]

    def close(self) -> None:
        self.client.close()
        if self.cluster is not None:
            self.cluster.close()


def make_executor(workers: int | None = None, scheduler: str | None = None):
    """The executor the options ask for: ``--scheduler`` (Dask) or the local process pool."""
    if scheduler:
        return DaskExecutor(scheduler, workers)
    return LocalExecutor(workers)
