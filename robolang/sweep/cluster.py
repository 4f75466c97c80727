"""Running the cases on Dask: a LocalCluster started and stopped here, or an existing scheduler.

The scheduling, the retries and the transfer of cases and rows are Dask's: each case is one
future (``retries=1``: a worker that dies running it gets it run once more elsewhere); a case
whose worker died twice is a ``failed`` row with the reason, and the sweep goes on. Rows come
back as they finish and go to ``on_row`` (the journal and the progress bar).
"""

from __future__ import annotations

import logging
import os
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from robolang.app.errors import CommandError
from robolang.sweep.case import Case, run_case

#: Worker deaths a case may cause before it is a failed row (the local cluster's scheduler; an
#: existing scheduler has its own ``distributed.scheduler.allowed-failures``).
ALLOWED_FAILURES = 1


class SweepFailure(CommandError):
    """The sweep machinery itself failed (no cluster, a lost scheduler): exit 3."""

    exit_code = 3


@dataclass(frozen=True)
class Where:
    """Where the runs go: ``workers`` local processes, or the Dask scheduler at ``scheduler``."""

    workers: int | None = None
    scheduler: str | None = None

    def describe(self) -> str:
        """How the summary names it."""
        if self.scheduler:
            return f"the Dask scheduler at {self.scheduler}"
        n = self.local_workers()
        return f"a local Dask cluster of {n} worker process{'es' if n != 1 else ''}"

    def local_workers(self) -> int:
        """The local cluster's size: ``workers``, or one per core."""
        return self.workers or max(
            1, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1
        )


def failed_row(case: Case, reason: str) -> dict[str, Any]:
    """The row of a case that did not give one (its worker died, the run could not be sent)."""
    row: dict[str, Any] = {"case": case.index}
    if case.many_programs:
        row["program"] = case.program_shown
    row.update(dict(case.shown))
    row.update(
        {
            "outcome": "failed",
            "code": "",
            "line": None,
            "message": reason,
            "sim_time_s": None,
            "statements": None,
        }
    )
    row.update({m.field: None for m in case.measures})
    return row


def _client(where: Where) -> tuple[Any, Any]:
    """A Dask client and the local cluster behind it (None for --scheduler)."""
    from distributed import Client, LocalCluster

    if where.scheduler:
        try:
            # how long it keeps trying: Dask's distributed.comm.timeouts.connect (30 s; the
            # environment's DASK_DISTRIBUTED__COMM__TIMEOUTS__CONNECT=5s says otherwise)
            return Client(where.scheduler), None  # type: ignore[no-untyped-call]
        except (OSError, TimeoutError, ValueError) as exc:
            raise SweepFailure(
                f"--scheduler {where.scheduler}: cannot connect ({type(exc).__name__}: {exc})"
            ) from None
    for name in ("distributed", "distributed.nanny", "distributed.scheduler", "distributed.worker"):
        logging.getLogger(name).setLevel(logging.CRITICAL)
    import dask

    # a worker that dies running a case (a crash of the physics engine, the memory killer): the
    # case goes to another worker once more; a second death makes it a failed row (KilledWorker)
    dask.config.set({"distributed.scheduler.allowed-failures": ALLOWED_FAILURES})
    try:
        with warnings.catch_warnings():  # the scheduler's HTTP port (health checks) taken: it finds another
            warnings.filterwarnings("ignore", message="Port .* is already in use")
            cluster = LocalCluster(  # type: ignore[no-untyped-call]
                n_workers=where.local_workers(),
                threads_per_worker=1,
                processes=True,
                dashboard_address=None,
                silence_logs=logging.CRITICAL,
                memory_limit=0,
            )
    except Exception as exc:
        raise SweepFailure(f"cannot start a local Dask cluster: {type(exc).__name__}: {exc}") from None
    return Client(cluster), cluster  # type: ignore[no-untyped-call]


def run_cases(
    cases: Sequence[Case],
    where: Where,
    on_row: Callable[[dict[str, Any]], None],
    key: str = "robolang",
    fn: Callable[[Case], dict[str, Any]] = run_case,
) -> None:
    """Run ``fn`` (:func:`run_case`) on each case on Dask; each row goes to ``on_row`` as it comes.

    ``key`` names the futures (a sweep's identity: two sweeps on one scheduler do not mix).
    """
    from distributed import as_completed

    if not cases:
        return
    client, cluster = _client(where)
    try:
        # every worker imports what a run needs first (about a second of imports): left to the
        # first case on each worker, it showed as that case's time and held back its runs
        client.run(_preload)
        keys = [f"{key}-case-{c.index}" for c in cases]
        futures = client.map(fn, list(cases), key=keys, retries=1, pure=False)
        by_key = {f.key: c for f, c in zip(futures, cases, strict=True)}
        for future in as_completed(futures):  # type: ignore[no-untyped-call]
            case = by_key[future.key]
            on_row(_row(future, case))
            future.release()
    finally:
        _close(client, cluster)


def _preload() -> None:
    """On a worker: import the front ends, the runtime and both backends' modules."""
    import robolang.al.check
    import robolang.aml
    import robolang.app.running
    import robolang.backends.bullet
    import robolang.runtime.run

    del robolang


def _row(future: Any, case: Case) -> dict[str, Any]:
    from distributed import CancelledError

    try:
        row: dict[str, Any] = future.result()
    except CancelledError:
        return failed_row(case, "cancelled: the scheduler dropped the run")
    except Exception as exc:  # KilledWorker: its worker died running it, twice
        name = type(exc).__name__
        if name == "KilledWorker":
            return failed_row(
                case,
                "the worker running it died (twice, retried once): "
                f"{str(exc).splitlines()[0] if str(exc) else name}",
            )
        return failed_row(case, f"{name}: {exc}")
    return row


def _close(client: Any, cluster: Any) -> None:
    import contextlib

    with contextlib.suppress(Exception):
        client.close(timeout=10)
    if cluster is not None:
        with contextlib.suppress(Exception):
            cluster.close(timeout=10)
