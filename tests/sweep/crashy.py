"""Case functions that kill their Dask worker (for the killed-worker tests; imported by the workers)."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from robolang.sweep.case import Case, run_case


def die_once(case: Case) -> dict[str, Any]:
    """Case 1 kills its worker the first time (a marker file beside the program says it did)."""
    marker = Path(case.program).with_suffix(".died")
    if case.index == 1 and not marker.exists():
        marker.write_text("died", encoding="utf-8")
        os._exit(9)
    return run_case(case)


def die_always(case: Case) -> dict[str, Any]:
    """Case 0 kills every worker that runs it."""
    if case.index == 0:
        os._exit(9)
    return run_case(case)
