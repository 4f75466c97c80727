"""``robolang lsp``'s usage errors: a bad port or an unknown cell is exit 2 with a one-line message."""

from __future__ import annotations

import subprocess
import sys

from tests.conftest import REPO


def _lsp(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "robolang", "lsp", *args],
        capture_output=True,
        text=True,
        timeout=60,
        cwd=REPO,
        stdin=subprocess.DEVNULL,
    )


def test_a_port_out_of_range_is_a_usage_error() -> None:
    proc = _lsp("--tcp", "70000")
    assert proc.returncode == 2
    assert proc.stderr == "robolang: error: --tcp 70000: a port is a number from 1 to 65535\n"


def test_an_unknown_cell_is_a_usage_error() -> None:
    proc = _lsp("--cell", "no_such_cell")
    assert proc.returncode == 2
    assert proc.stderr.startswith(
        "robolang: error: --cell no_such_cell: unknown cell 'no_such_cell' (known: "
    )


def test_stdin_closed_at_once_ends_the_server_cleanly() -> None:
    proc = _lsp()
    assert proc.returncode == 0
    assert "Traceback" not in proc.stderr
