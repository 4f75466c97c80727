"""Source files and spans: the one place that defines how positions are counted.

A :class:`Span` is 1-based in both line and column with an *exclusive* end, which is Lark's
convention, so converting a Lark position changes nothing. A zero-width span (start == end)
marks a point, e.g. the end of the input for "missing END". Columns count characters
(code points), not bytes.
"""

from __future__ import annotations

import errno
import os
import stat
from dataclasses import dataclass, field
from pathlib import Path

#: The largest source file robolang reads (programs, REQUIREd files, cells, tasks, GDP, CSV logs).
MAX_SOURCE_BYTES = 16 * 1024 * 1024


@dataclass(frozen=True, slots=True)
class Span:
    """A region of one source file: 1-based line and column, end exclusive."""

    file: str
    line: int
    column: int
    end_line: int
    end_column: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"

    def to(self, other: Span) -> Span:
        """The span from the start of ``self`` to the end of ``other``."""
        return Span(self.file, self.line, self.column, other.end_line, other.end_column)


NO_SPAN = Span("<none>", 0, 0, 0, 0)


@dataclass(frozen=True, slots=True)
class SourceFile:
    """The text of one program file with a line index; ``name`` is how diagnostics show it."""

    name: str
    text: str
    path: Path | None = None
    _lines: tuple[str, ...] = field(default=(), compare=False, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_lines", tuple(self.text.splitlines()))

    @staticmethod
    def read(path: Path, name: str | None = None) -> SourceFile:
        """Read a UTF-8 program file (a BOM is dropped); raises OSError / UnicodeDecodeError."""
        return SourceFile(name or str(path), read_text_file(path), path)

    def line(self, number: int) -> str:
        """Line ``number`` (1-based) without its newline; empty past the end."""
        if 1 <= number <= len(self._lines):
            return self._lines[number - 1]
        return ""

    @property
    def line_count(self) -> int:
        """The number of lines."""
        return len(self._lines)

    def end_span(self) -> Span:
        """A zero-width span just after the last character."""
        if not self._lines:
            return Span(self.name, 1, 1, 1, 1)
        last = len(self._lines)
        col = len(self._lines[-1]) + 1
        return Span(self.name, last, col, last, col)


def read_text_file(path: Path, limit: int = MAX_SOURCE_BYTES) -> str:
    """The UTF-8 text of a file a user named (a BOM is dropped).

    Only regular files of at most ``limit`` bytes are read: a FIFO would block for ever and a
    device such as ``/dev/zero`` never ends. Raises OSError (with ``strerror`` saying why, in
    words a user can act on) or UnicodeDecodeError.
    """
    try:
        info = os.stat(path)
    except ValueError:  # os.stat refuses a name with a NUL character
        raise OSError(errno.EINVAL, "the file name contains a NUL character") from None
    if stat.S_ISDIR(info.st_mode):
        raise IsADirectoryError(errno.EISDIR, "it is a folder")
    if not stat.S_ISREG(info.st_mode):
        raise OSError(errno.EINVAL, "it is not a regular file (a device, FIFO or socket)")
    too_big = f"it is larger than {limit // (1024 * 1024)} MiB, the most robolang reads"
    if info.st_size > limit:
        raise OSError(errno.EFBIG, too_big)
    with open(path, "rb") as f:
        data = f.read(limit + 1)
    if len(data) > limit:
        raise OSError(errno.EFBIG, too_big)
    return data.decode("utf-8-sig")
