"""The task server of a Dask worker: ``python -m conveyor_calc.batch.child``.

A Dask worker's process is a daemon and may not start processes with multiprocessing, and a
task that ended the worker's process would take the worker with it. So a worker hands each
task to one of these servers (:func:`.executor._on_worker`), and the server runs it on the
local pool (:class:`.executor.LocalExecutor`, one task at a time): forked from a fork server
that has imported the calculator once, stopped at its timeout, its death reported. The
server stays up for the worker's next task until the run ends.

The protocol, on the server's stdin and stdout, in frames (:func:`.executor.send_frame`):
the worker sends the pickled ``(task, timeout)``, ``task`` itself the pickled ``(fn, arg)``;
the server answers with the pickled ``(state, value or error, seconds)``. What a task prints
goes to stderr (the server points file descriptor 1 there), so nothing but frames is ever on
stdout. At the end of stdin the server exits; when its worker dies during a task (the server
gets a new parent process), the task is killed and the server exits: nothing of ours runs on
unowned. (That last check is POSIX's; on Windows a server outlives a dead worker until its
task ends.)
"""

from __future__ import annotations

import os
import pickle
import sys

from .executor import CRASHED, DONE, LocalExecutor, Stopped, recv_frame, send_frame


def main() -> int:
    proto = os.fdopen(os.dup(1), "wb")  # the protocol's own stdout ...
    os.dup2(2, 1)  # ... and everything else, Python's, a C library's or the fork server's, to stderr
    sys.stdout = sys.stderr
    worker = os.getppid()
    pool = LocalExecutor(1)
    while (request := recv_frame(sys.stdin.buffer)) is not None:
        task, timeout = pickle.loads(request)
        try:
            fn, arg = pickle.loads(task)
        except Exception as exc:  # noqa: BLE001 - e.g. the task's module is not installed on this worker
            reply = (CRASHED, f"the task could not be loaded on the Dask worker: {type(exc).__name__}: {exc}", 0.0)
        else:
            try:
                (o,) = pool.run(fn, [arg], timeout=timeout, stop=lambda: os.getppid() != worker)
            except Stopped:
                return 3  # the worker died: its task was killed, no one waits for the answer
            reply = (o.state, o.value if o.state == DONE else o.error, o.seconds)
        send_frame(proto, pickle.dumps(reply))
    return 0


if __name__ == "__main__":
    sys.exit(main())
