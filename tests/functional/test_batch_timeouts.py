"""The executor's per-task timeout and a task whose process dies, on the local pool and on a
Dask LocalCluster: the task is reported (named, with the limit in seconds), the other tasks'
results are kept and right, the summary and exit code say what happened, and no process of a
task outlives the run.

The slow and crashing tasks are the executor's own probe task (``executor.probe``: sleep,
``os._exit``, raise) and a real design that runs for minutes (BC101 with its scenarios).
"""

import csv
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conveyor_calc.batch.executor import CRASHED, DONE, TIMEOUT, LocalExecutor, probe
from conveyor_calc.batch.tasks import RESULT_COLUMNS, run_design
from conveyor_calc.cli import main

psutil = pytest.importorskip("psutil")  # comes with distributed

ROOT = Path(__file__).resolve().parents[2]
SAMPLES = ROOT / "samples"
CHILD = "conveyor_calc.batch.child"


def rows_of(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def task_processes(wait_s: float = 5.0) -> list[str]:
    """The processes below this one's direct children, still running after up to ``wait_s``: the
    local pool's task processes (forked by the fork server, a direct child) and the child
    processes of Dask workers (the workers are direct children). Empty when no task outlived
    its run; a process that is dying gets ``wait_s`` to go."""
    me = os.getpid()
    deadline = time.monotonic() + wait_s
    while True:
        left = []
        for p in psutil.Process(me).children(recursive=True):
            try:
                if p.ppid() != me and p.status() != psutil.STATUS_ZOMBIE:
                    left.append(f"{p.pid} {' '.join(p.cmdline())[-80:]}")
            except psutil.NoSuchProcess:
                pass
        if not left or time.monotonic() > deadline:
            return left
        time.sleep(0.1)


def gone(pidfile: Path, wait_s: float = 5.0) -> bool:
    """The process whose id a probe task wrote to ``pidfile`` has ended (within ``wait_s``)."""
    pid = int(pidfile.read_text())
    deadline = time.monotonic() + wait_s
    while time.monotonic() < deadline:
        try:
            if psutil.Process(pid).status() == psutil.STATUS_ZOMBIE:
                return True
        except psutil.NoSuchProcess:
            return True
        time.sleep(0.1)
    return False


def dask_task_processes(client) -> dict[str, list[str]]:
    """Per Dask worker, its child processes still running (up to 5 s after the run): a task's that
    outlived its run, or a spare child left behind. Empty when there is none."""
    def left() -> list[str]:
        import psutil
        return [f"{p.pid} {' '.join(p.cmdline())[-60:]}" for p in psutil.Process().children(recursive=True)
                if p.status() != psutil.STATUS_ZOMBIE]
    deadline = time.monotonic() + 5
    while True:
        out = {w: v for w, v in client.run(left).items() if v}
        if not out or time.monotonic() > deadline:
            return out
        time.sleep(0.1)


def scheduler_tasks(client) -> int:
    """How many tasks the scheduler still holds (the client's releases reach it a moment later):
    a task it holds would be computed again if the worker keeping its result died."""
    deadline = time.monotonic() + 5
    while (n := client.run_on_scheduler(lambda dask_scheduler: len(dask_scheduler.tasks))) and \
            time.monotonic() < deadline:
        time.sleep(0.1)
    return n


@pytest.fixture(scope="module")
def no_scenarios(tmp_path_factory):
    """short_horizontal without its scenarios: a design that runs in about a second; a bad
    value; BC101 with hour-long scenarios (a slow design)."""
    d = tmp_path_factory.mktemp("designs")
    text = (SAMPLES / "short_horizontal.toml").read_text()
    (d / "quick.toml").write_text(text[:text.index("[[scenarios]]")])
    (d / "bad_value.toml").write_text(text.replace("width_mm = 1000", 'width_mm = "wide"'))
    # BC101 with hour-long scenarios: minutes of work, so a timeout of 10 s stops it for sure
    # while the quick design finishes well within it even on a loaded machine
    bc = (SAMPLES / "bc101.toml").read_text().replace("duration_s = 60", "duration_s = 3600")
    (d / "bc101.toml").write_text(bc.replace("duration_s = 90", "duration_s = 3600"))
    return d


@pytest.fixture(scope="module")
def dask_local():
    """A LocalCluster as ``--scheduler local`` starts it (two worker processes, the calculator preloaded)."""
    pytest.importorskip("distributed", reason="the Dask extra (pip install 'conveyor_calc[distributed]') is missing; "
                        "make test installs it")
    from conveyor_calc.batch.executor import DaskExecutor
    ex = DaskExecutor("local", 2)
    yield ex
    ours = [p for p in psutil.Process().children(recursive=True)
            if any(w in " ".join(p.cmdline()) for w in ("spawn_main", CHILD))]
    assert ours  # the workers and their spares, seen before the cluster closes
    ex.close()
    # the cluster's worker processes are gone with it, and so are their child processes
    _, alive = psutil.wait_procs(ours, timeout=15)
    assert not alive, f"processes of the cluster left running: {alive}"


def test_local_pool_timeout_and_crash_leave_no_process(tmp_path):
    ex = LocalExecutor(2)
    t0 = time.perf_counter()
    slow = tmp_path / "slow.pid"
    outs = ex.run(probe, [{"value": 1}, {"sleep": 60, "pidfile": str(slow)}, {"exit": 7}, {"value": 4}], timeout=1.5)
    wall = time.perf_counter() - t0
    assert [o.state for o in outs] == [DONE, TIMEOUT, CRASHED, DONE]
    assert outs[1].error == "stopped after 1.5 s (--timeout)" and 1.5 <= outs[1].seconds < 5
    assert outs[2].error == "the process running it died (exit code 7)"
    assert [outs[0].value["value"], outs[3].value["value"]] == [1, 4]
    assert wall < 10  # the 60 s task was stopped, not waited for
    assert gone(slow)
    assert task_processes() == []


def _check_batch_rows(code: int, out: Path, no_scenarios: Path, text: str, limit: int) -> None:
    assert code == 2  # a design stopped at the timeout and one invalid: 2, as docs/batch.md says
    rows = {Path(r["design"]).name: r for r in rows_of(out / "batch_summary.csv")}
    slow = rows["bc101.toml"]
    assert slow["status"] == "timeout" and slow["error"] == f"stopped after {limit} s (--timeout)"
    assert limit <= float(slow["seconds"]) < limit + 10
    assert not (out / "bc101.xlsx").exists() and not (out / "bc101.json").exists()  # a stopped design writes nothing
    assert rows["bad_value.toml"]["status"] == "invalid"
    # the design that ran is kept, with the numbers a run in this process gives
    quick = rows["quick.toml"]
    assert quick["status"] == "done" and (out / "quick.xlsx").exists()
    ref = run_design({"path": str(no_scenarios / "quick.toml"), "no_dynamics": False})
    for k in RESULT_COLUMNS:
        assert quick[k] == ("" if ref[k] is None else str(ref[k])), k
    assert quick["verdict"] == ref["verdict"] and quick["failing_checks"] == ref["failing_checks"]
    # the console names the stopped design and its limit, and counts what happened
    assert "designs that did not run" in text
    assert f"{no_scenarios / 'bc101.toml'} timeout stopped after {limit} s (--timeout)" in text
    assert "3 design(s): done 1, invalid 1, timeout 1;" in text


def test_batch_timeout_on_the_local_pool(no_scenarios, tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("COLUMNS", "250")  # the table of designs that did not run on one line each
    out = tmp_path / "o"
    code = main(["batch", str(no_scenarios / "bc101.toml"), str(no_scenarios / "quick.toml"),
                 str(no_scenarios / "bad_value.toml"), "--timeout", "10", "--out", str(out), "--workers", "2"])
    text = " ".join(capsys.readouterr().out.replace("│", " ").split())
    _check_batch_rows(code, out, no_scenarios, text, 10)
    assert task_processes() == []


def test_dask_timeout_crash_and_order(dask_local, tmp_path):
    ex = dask_local
    workers = set(ex.client.nthreads())
    slow = tmp_path / "slow.pid"
    t0 = time.perf_counter()
    outs = ex.run(probe, [{"value": 1}, {"sleep": 60, "pidfile": str(slow)}, {"exit": 7}, {"raise": "boom"},
                          {"value": 5}], timeout=2)
    assert time.perf_counter() - t0 < 30  # the 60 s task was stopped, not waited for
    assert [o.state for o in outs] == [DONE, TIMEOUT, CRASHED, CRASHED, DONE]
    assert [outs[0].value["value"], outs[4].value["value"]] == [1, 5]
    # the clock starts when the task's process starts (forked warm), as on the local pool
    assert outs[1].error == "stopped after 2 s (--timeout)" and 2 <= outs[1].seconds < 5
    assert gone(slow)
    assert outs[2].error == "the process running it died (exit code 7)"
    assert "RuntimeError: boom" in outs[3].error
    assert dask_task_processes(ex.client) == {}  # no task's process, no task server left
    assert scheduler_tasks(ex.client) == 0
    assert set(ex.client.nthreads()) == workers  # no worker died


def test_dask_task_that_ends_its_process_ends_only_that(dask_local):
    """Without a timeout too, a task runs in a process of its own: a task that ends its process
    is reported at once, the worker lives on and the other tasks' results are kept (in the worker
    itself, the worker would die with it and Dask would retry it on three more, taking the tasks
    queued there with them)."""
    ex = dask_local
    workers = set(ex.client.nthreads())
    t0 = time.perf_counter()
    outs = ex.run(probe, [{"value": 1}, {"exit": 7}, {"value": 3}, {"value": 4}])
    assert time.perf_counter() - t0 < 30
    assert [o.state for o in outs] == [DONE, CRASHED, DONE, DONE]
    assert [outs[i].value["value"] for i in (0, 2, 3)] == [1, 3, 4]
    assert outs[1].error == "the process running it died (exit code 7)"
    assert set(ex.client.nthreads()) == workers
    assert dask_task_processes(ex.client) == {}


def test_batch_timeout_on_dask(dask_local, no_scenarios, tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("COLUMNS", "250")
    out = tmp_path / "o"
    code = main(["batch", str(no_scenarios / "bc101.toml"), str(no_scenarios / "quick.toml"),
                 str(no_scenarios / "bad_value.toml"), "--timeout", "10", "--out", str(out),
                 "--scheduler", dask_local.cluster.scheduler_address])
    text = " ".join(capsys.readouterr().out.replace("│", " ").split())
    _check_batch_rows(code, out, no_scenarios, text, 10)
    assert dask_task_processes(dask_local.client) == {}  # BC101's child was stopped


def test_task_server_output_and_worker_death(tmp_path):
    """The task server (this process standing in for a Dask worker): what a task prints never
    spoils its result, a server stays up for the next task and ends with drop_task_servers;
    when its worker dies during a task, the task is killed and the server exits."""
    import pickle

    from conveyor_calc.batch.executor import _on_worker, drop_task_servers
    state, value, _ = _on_worker((pickle.dumps((print, "a task that prints to stdout")), None))
    assert (state, value) == (DONE, None)
    state, value, _ = _on_worker((pickle.dumps((probe, {"value": 2})), 5))
    assert state == DONE and value["value"] == 2
    assert drop_task_servers() == 1  # one server ran both
    assert task_processes() == []

    pidfile = tmp_path / "task.pid"
    worker = subprocess.Popen([sys.executable, "-c", "import pickle; from conveyor_calc.batch.executor import "
                               f"_on_worker, probe; _on_worker((pickle.dumps((probe, {{'sleep': 120, 'pidfile': "
                               f"{str(pidfile)!r}}})), 300))"], cwd=ROOT)
    try:
        deadline = time.monotonic() + 60
        while not (pidfile.exists() and pidfile.read_text()) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert pidfile.exists(), "the task did not start"
        (server,) = [p for p in psutil.Process(worker.pid).children() if CHILD in " ".join(p.cmdline())]
        worker.send_signal(signal.SIGKILL)
        worker.wait()
        _, alive = psutil.wait_procs([server], timeout=10)
        assert not alive, "the task server outlived its worker"
        assert gone(pidfile), "the task outlived its worker"
    finally:
        if worker.poll() is None:
            worker.kill()
            worker.wait()
