"""The local pool's fork server holds every module a design's task needs, so a forked task
does not import scipy or the calculator again (that cost 0.5 s per design, more than the
calculation). The modules a task may still import are small ones of the standard library and
of openpyxl or rich that load on first use."""
import shutil

import pytest

from conveyor_calc.batch.executor import DONE, LocalExecutor, probe

HEAVY = ("conveyor_calc", "scipy", "numpy", "numba", "pandas", "openpyxl.workbook", "openpyxl.reader",
         "openpyxl.writer", "matplotlib", "pint", "tomlkit")


@pytest.mark.parametrize("sample", ["short_horizontal.toml", "downhill_regenerative.toml"])
def test_a_forked_task_imports_nothing_heavy(tmp_path, sample):
    src = tmp_path / sample
    shutil.copy(f"samples/{sample}", src)
    job = {"design": {"path": str(src), "out": str(tmp_path / "out.xlsx"),
                      "json": str(tmp_path / "out.json"), "no_dynamics": True}}
    ex = LocalExecutor(1)
    (o,) = ex.run(probe, [job], timeout=120)
    assert o.state == DONE, o.error
    assert o.value["status"] == "done"
    heavy = [m for m in o.value["imported"] if m.split(".")[0] in HEAVY or m.startswith(HEAVY)]
    assert heavy == [], f"imported by the task, not held by the fork server: {heavy}"
