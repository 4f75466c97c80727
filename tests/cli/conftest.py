"""Run the real ``robolang`` CLI in a subprocess."""

from __future__ import annotations

import subprocess
import sys
from collections.abc import Callable

import pytest

Run = Callable[..., subprocess.CompletedProcess[str]]


@pytest.fixture
def run_cli() -> Run:
    def run(*args: str, expect: int = 0, stdin: str | None = None) -> subprocess.CompletedProcess[str]:
        proc = subprocess.run(
            [sys.executable, "-m", "robolang", *args], capture_output=True, text=True,
            input=stdin, timeout=120,
        )
        assert proc.returncode == expect, (
            f"exit {proc.returncode} (wanted {expect})\nstdout:\n{proc.stdout}\nstderr:\n{proc.stderr}"
        )
        assert "Traceback" not in proc.stderr
        return proc

    return run
