"""Whole sweeps on a real local Dask cluster: the table, its determinism, --resume, killed workers."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from robolang.app.errors import BadInput
from robolang.sweep.cluster import Where, run_cases
from robolang.sweep.driver import run_sweep
from robolang.sweep.plan import Entry, plan
from tests.sweep.conftest import SUBE, study

HEADER = "case,alto [in],barm.base.z [mm],outcome,code,line,message,sim_time_s,statements,print.1,printed"


def test_a_sweep_writes_its_table_and_pictures(cluster: str, tmp_path: Path) -> None:
    import pyarrow.parquet as pq

    the_plan = plan(study())
    done = run_sweep(the_plan, Where(scheduler=cluster), tmp_path / "out")
    assert (done.ran, done.kept) == (4, 0)
    assert done.counts == {"aborted": 1, "error": 3}
    lines = (tmp_path / "out" / "results.csv").read_text(encoding="utf-8").splitlines()
    assert lines[0] == HEADER
    assert lines[4] == "3,12.0,500.0,aborted,,10,demasiado alto,1.0,9,304.8,alto 304.8 mm"
    assert lines[2].startswith("1,5.0,500.0,error,E703,8,DURATION = 1.000 s is too short")
    table = pq.read_table(tmp_path / "out" / "results.parquet")
    assert table.column_names == HEADER.split(",")
    assert table.column("outcome").to_pylist() == ["error", "error", "error", "aborted"]
    assert table.column("line").to_pylist() == [8, 8, 8, 10]
    assert {p.name for p in done.files} == {"runs.jsonl", "results.parquet", "results.csv", "success_map.png"}
    assert (tmp_path / "out" / "success_map.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert done.region == ["alto: no value worked", "barm.base.z: no value worked"]


def test_the_same_sweep_gives_the_same_table(cluster: str, tmp_path: Path) -> None:
    the_plan = plan(
        study(
            vary=(
                Entry("alto", "normal(12in, 0.5in)", "--vary alto=normal(12in, 0.5in)"),
                Entry("barm.base.z", "500mm", "--vary barm.base.z=500mm"),
            ),
            samples=6,
            seed=3,
        )
    )
    for name in ("a", "b"):
        run_sweep(the_plan, Where(scheduler=cluster), tmp_path / name)
    a, b = ((tmp_path / n / "results.csv").read_bytes() for n in ("a", "b"))
    assert a == b
    assert (tmp_path / "a" / "results.parquet").read_bytes() == (
        tmp_path / "b" / "results.parquet"
    ).read_bytes()
    assert (tmp_path / "a" / "samples.png").is_file()
    rows = a.decode().splitlines()[1:]
    assert len(rows) == 6 and {r.split(",")[3] for r in rows} <= {"aborted", "ok", "error"}


def test_resume_keeps_the_finished_runs(cluster: str, tmp_path: Path) -> None:
    the_plan = plan(study())
    out = tmp_path / "out"
    run_sweep(the_plan, Where(scheduler=cluster), out)
    whole = (out / "results.csv").read_text(encoding="utf-8")
    journal = (out / "runs.jsonl").read_text(encoding="utf-8").splitlines()
    kept = [line for line in journal if json.loads(line)["case"] in (0, 3)]
    # an interrupted sweep: two runs finished, a torn last line, no table yet
    (out / "runs.jsonl").write_text("\n".join(kept) + '\n{"case": 1, "outc', encoding="utf-8")
    (out / "results.csv").unlink()
    done = run_sweep(the_plan, Where(scheduler=cluster), out, resume=True)
    assert (done.ran, done.kept) == (2, 2)
    assert (out / "results.csv").read_text(encoding="utf-8") == whole
    again = run_sweep(the_plan, Where(scheduler=cluster), out, resume=True)
    assert (again.ran, again.kept) == (0, 4)
    # a failed row is run again
    rows = [json.loads(line) for line in (out / "runs.jsonl").read_text(encoding="utf-8").splitlines()]
    rows[0]["outcome"] = "failed"
    (out / "runs.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows), encoding="utf-8")
    assert run_sweep(the_plan, Where(scheduler=cluster), out, resume=True).ran == 1


def test_resume_refuses_another_sweep(tmp_path: Path) -> None:
    out = tmp_path / "out"
    out.mkdir()
    with pytest.raises(BadInput, match=r"--resume: .* holds no sweep to continue"):
        run_sweep(plan(study()), Where(workers=1), out, resume=True)
    (out / "sweep.json").write_text(json.dumps(plan(study()).identity), encoding="utf-8")
    (out / "runs.jsonl").write_text("", encoding="utf-8")
    other = plan(study(vary=(Entry("alto", "5in", "--vary alto=5in"),), backend="kinematic"))
    with pytest.raises(BadInput, match=r"holds another sweep \(it differs in: vary\)"):
        run_sweep(other, Where(workers=1), out, resume=True)


def test_a_killed_worker_is_retried_once_then_its_run_fails(cluster: str, tmp_path: Path) -> None:
    from tests.sweep import crashy

    program = tmp_path / "sube.al"
    shutil.copy(SUBE, program)
    cases = plan(study(programs=(str(program),))).cases
    rows: list[dict[str, object]] = []
    run_cases(cases, Where(scheduler=cluster), rows.append, key="once", fn=crashy.die_once)
    assert program.with_suffix(".died").is_file()  # case 1 killed its first worker …
    by_case = {r["case"]: r for r in rows}
    assert by_case[1]["outcome"] == "error" and by_case[1]["code"] == "E703"  # … and ran again elsewhere
    rows.clear()
    run_cases(cases, Where(scheduler=cluster), rows.append, key="always", fn=crashy.die_always)
    by_case = {r["case"]: r for r in rows}
    assert sorted(by_case) == [0, 1, 2, 3]
    assert by_case[0]["outcome"] == "failed"
    assert str(by_case[0]["message"]).startswith("the worker running it died (twice, retried once)")
    assert by_case[3]["outcome"] == "aborted"  # the sweep went on
