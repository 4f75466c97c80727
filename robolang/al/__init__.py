"""The AL front end: source text → syntax tree → checked IR (see :func:`check_source`)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from robolang.diagnostics import Diagnostic
from robolang.frontend import TooDeep, by_position, front_end_pass, too_deep
from robolang.ir import nodes as ir
from robolang.source import SourceFile


@dataclass(frozen=True)
class Checked:
    """A checked program (None when there are errors), its diagnostics and every file read."""

    program: ir.Program | None
    diagnostics: tuple[Diagnostic, ...]
    sources: dict[str, SourceFile] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        """True when there is no error (warnings allowed)."""
        return self.program is not None and not any(d.is_error for d in self.diagnostics)


def check_source(source: SourceFile, strict: bool = False, allow_outside: bool = False,
                 frames: tuple[str, ...] = ()) -> Checked:
    """Parse, load REQUIREs and check one AL program; ``frames``: the workcell's named frames."""
    from robolang.al.check import check_program
    from robolang.al.loader import load

    try:
        with front_end_pass():
            loaded = load(source, allow_outside=allow_outside)
            if loaded.program is None or any(d.is_error for d in loaded.diagnostics):
                return Checked(None, by_position(loaded.diagnostics), loaded.sources)
            result = check_program(loaded.program, tuple(loaded.sources), strict, loaded.diagnostics,
                                   frames)
            return Checked(result.program, by_position(result.diagnostics), loaded.sources)
    except TooDeep:
        return Checked(None, (too_deep(source),), {source.name: source})


def check_text(text: str, name: str = "<input>", strict: bool = False) -> Checked:
    """Check AL source given as a string (REQUIREs resolve from the current folder)."""
    return check_source(SourceFile(name, text), strict)


def check_file(path: Path, strict: bool = False, allow_outside: bool = False,
               frames: tuple[str, ...] = ()) -> Checked:
    """Check an AL file; raises OSError/UnicodeDecodeError if it cannot be read."""
    return check_source(SourceFile.read(path), strict, allow_outside, frames)
