"""``robolang sweep``: run a program over cell and program variations on Dask; print what worked.

Exit codes: 0 the sweep ran (whatever its runs' outcomes), 2 a bad spec, argument or file (one
line), 3 the sweep machinery failed (no cluster, a lost scheduler), 130 interrupted (the
finished runs are kept: ``--resume`` continues).
"""

from __future__ import annotations

import argparse
import json
import signal
import sys
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from robolang.cli.common import UsageError

#: Options of the study that a sweep file also says (given here, they override the file's).
_OVERRIDES = ("cell", "backend", "samples", "seed", "dialect", "max_sim_time")


def _study(args: argparse.Namespace) -> Any:
    """The study the arguments (and the sweep file, if FILE is one) say."""
    from dataclasses import replace

    from robolang.sweep.plan import Entry, Study
    from robolang.sweep.spec import split_assignment
    from robolang.sweep.sweepfile import expand_glob, read_sweep_file

    def entries(texts: list[str] | None, option: str) -> tuple[Entry, ...]:
        out = []
        for text in texts or ():
            name, spec = split_assignment(text, option)
            out.append(Entry(name, spec, f"{option} {name}={spec}"))
        return tuple(out)

    vary, sets = entries(args.vary, "--vary"), entries(args.set, "--set")
    if args.file and args.file.lower().endswith(".toml"):
        if args.programs:
            raise UsageError(f"--programs: the sweep file {args.file} names its programs")
        study = read_sweep_file(args.file).study
        given = {k: getattr(args, k) for k in _OVERRIDES if getattr(args, k) is not None}
        mine = {e.name.lower() for e in (*vary, *sets)}
        study = replace(
            study,
            **given,
            vary=tuple(e for e in study.vary if e.name.lower() not in mine) + vary,
            sets=tuple(e for e in study.sets if e.name.lower() not in mine) + sets,
            measures=study.measures + tuple(m for m in args.measure or () if m not in study.measures),
            requires=study.requires + tuple(args.require or ()),
        )
        return study
    if args.programs:
        programs = tuple(expand_glob(args.programs))
        if not programs:
            raise UsageError(f"--programs {args.programs}: no .al, .aml or .task file matches")
        if args.file:
            raise UsageError("give FILE or --programs GLOB, not both")
        many = True
    elif args.file:
        programs, many = (args.file,), False
    else:
        raise UsageError(
            "sweep: give a program (.al, .aml, .task), a sweep file (.toml) or --programs GLOB "
            "(see 'robolang sweep --help')"
        )
    return Study(
        programs=programs,
        many=many,
        cell=args.cell,
        backend=args.backend or "bullet",
        vary=vary,
        sets=sets,
        samples=args.samples,
        seed=0 if args.seed is None else args.seed,
        measures=tuple(args.measure or ()),
        requires=tuple(args.require or ()),
        dialect=args.dialect,
        max_sim_time=3600.0 if args.max_sim_time is None else args.max_sim_time,
    )


def _out_folder(args: argparse.Namespace, study: Any) -> Path:
    if args.out:
        return Path(args.out)
    stem = (
        Path(study.source or study.programs[0]).stem
        if (study.source or len(study.programs) == 1)
        else "programs"
    )
    return Path(f"{stem}-sweep")


class Progress:
    """The progress bar on stderr (tqdm, with its ETA), only on a terminal and without --quiet."""

    def __init__(self, quiet: bool) -> None:
        self.enabled = not quiet and sys.stderr.isatty()
        self.bar: Any = None

    def start(self, todo: int, kept: int) -> None:
        """The bar, sized to the runs left."""
        if kept:
            print(f"--resume: {kept} finished run(s) kept, {todo} to run", file=sys.stderr)
        if self.enabled and todo:
            from tqdm import tqdm  # type: ignore[import-untyped]

            self.bar = tqdm(total=todo, file=sys.stderr, unit="run", dynamic_ncols=True, smoothing=0.1)

    def row(self, row: Mapping[str, Any]) -> None:
        """A run finished."""
        if self.bar is not None:
            self.bar.set_postfix_str(str(row.get("outcome")), refresh=False)
            self.bar.update(1)

    def close(self) -> None:
        """Take the bar off the screen."""
        if self.bar is not None:
            self.bar.close()


def run(args: argparse.Namespace) -> int:
    """``robolang sweep``."""
    from robolang.sweep.cluster import Where
    from robolang.sweep.driver import run_sweep
    from robolang.sweep.plan import plan

    if args.workers is not None and args.workers < 1:
        raise UsageError(f"--workers must be at least 1, not {args.workers}")
    if args.workers is not None and args.scheduler:
        raise UsageError(
            "--workers sizes the local cluster; with --scheduler the cluster has its own workers"
        )
    study = _study(args)
    the_plan = plan(study)
    out = _out_folder(args, study)
    where = Where(args.workers, args.scheduler)
    progress = Progress(args.quiet or args.json)

    def terminate(signum: int, _frame: object) -> None:
        raise KeyboardInterrupt

    previous = signal.signal(signal.SIGTERM, terminate)
    t0 = time.perf_counter()
    try:
        finished = run_sweep(the_plan, where, out, args.resume, progress.row, progress.start)
    except KeyboardInterrupt:
        progress.close()
        print(
            f"robolang: sweep interrupted after {time.perf_counter() - t0:.0f} s; the finished runs are in "
            f"{out}: add --resume to continue",
            file=sys.stderr,
        )
        return 130
    finally:
        progress.close()
        signal.signal(signal.SIGTERM, previous)
    _summary(the_plan, finished, where, out, args.json)
    return 0


def _summary(the_plan: Any, finished: Any, where: Any, out: Path, as_json: bool) -> None:
    total = len(finished.rows)
    if as_json:
        print(
            json.dumps(
                {
                    "runs": total,
                    "ran": finished.ran,
                    "kept": finished.kept,
                    "outcomes": finished.counts,
                    "region": finished.region,
                    "files": [str(f) for f in finished.files],
                    "where": where.describe(),
                },
                indent=2,
            )
        )
        return
    study = the_plan.study
    name = study.source or (
        study.programs[0] if len(study.programs) == 1 else f"{len(study.programs)} programs"
    )
    kept = f", {finished.kept} kept from before" if finished.kept else ""
    print(f"{name}: {total} runs on {study.backend} ({finished.ran} run now{kept})")
    width = max(len(k) for k in finished.counts) if finished.counts else 0
    for kind, n in finished.counts.items():
        print(f"  {kind:<{width}}  {n:>5}  {100 * n / total:5.1f} %")
    for line in finished.region:
        print(f"  {line}")
    for path in finished.files:
        print(f"  wrote {path}")
    if finished.ran:
        print(f"  on {where.describe()}", file=sys.stderr)
