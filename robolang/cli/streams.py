"""Standard output and error that survive a reader that goes away (``robolang check f.al | head -1``)."""

from __future__ import annotations

import contextlib
import os
import sys
from collections.abc import Iterator
from typing import Any


class PipeSafe:
    """A text stream that, after the first BrokenPipeError, drops the rest of the output.

    The stream's descriptor is pointed at /dev/null, so the command finishes and keeps its own
    exit code (a check with errors is still 1) instead of ending at the first write.
    """

    def __init__(self, stream: Any) -> None:
        self._stream = stream
        self._broken = False

    def write(self, text: str) -> int:
        """Write ``text``, or drop it once the reader has gone."""
        if not self._broken:
            try:
                return int(self._stream.write(text))
            except BrokenPipeError:
                self._break()
        return len(text)

    def flush(self) -> None:
        """Flush, unless the reader has gone."""
        if not self._broken:
            try:
                self._stream.flush()
            except BrokenPipeError:
                self._break()

    def _break(self) -> None:
        self._broken = True
        with contextlib.suppress(OSError, ValueError, AttributeError):
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, self._stream.fileno())  # so that the interpreter's last flush succeeds
            os.close(devnull)

    def __getattr__(self, name: str) -> Any:
        return getattr(self._stream, name)


@contextlib.contextmanager
def pipe_safe_output() -> Iterator[None]:
    """Guard the process's real stdout and stderr (not a test's captured streams) for the call."""
    saved = sys.stdout, sys.stderr
    if sys.stdout is sys.__stdout__ and sys.stdout is not None:
        sys.stdout = PipeSafe(sys.stdout)
    if sys.stderr is sys.__stderr__ and sys.stderr is not None:
        sys.stderr = PipeSafe(sys.stderr)
    try:
        yield
    finally:
        sys.stdout, sys.stderr = saved
