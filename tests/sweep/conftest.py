"""Shared by the sweep tests: one real local Dask cluster (two worker processes) for the module's sweeps."""

from __future__ import annotations

import logging
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

HERE = Path(__file__).resolve().parent
SUBE = HERE / "sube.al"


@pytest.fixture(scope="module")
def cluster() -> Iterator[str]:
    """A LocalCluster of two worker processes (allowed-failures 1, as the command's own); its address."""
    import dask
    from distributed import LocalCluster

    dask.config.set({"distributed.scheduler.allowed-failures": 1})
    with LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        dashboard_address=None,
        silence_logs=logging.CRITICAL,
        memory_limit=0,
    ) as local:
        yield str(local.scheduler_address)


def study(**changes: Any) -> Any:
    """The tests' small kinematic study: sube.al over its height and the arm's base."""
    from dataclasses import replace

    from robolang.sweep.plan import Entry, Study

    base = Study(
        programs=(str(SUBE),),
        cell="default",
        backend="kinematic",
        vary=(
            Entry("alto", "5in,12in", "--vary alto=5in,12in"),
            Entry("barm.base.z", "0mm,500mm", "--vary barm.base.z=0mm,500mm"),
        ),
        measures=("print.1", "printed"),
    )
    return replace(base, **changes)
