"""The AML front end: source text → syntax tree → checked IR, the same IR as AL."""

from __future__ import annotations

from pathlib import Path

from robolang.al import Checked
from robolang.diagnostics import RobolangError
from robolang.frontend import TooDeep, by_position, front_end_pass, too_deep
from robolang.source import SourceFile

#: The robot an AML program is checked for when none is named: the seed's AML is the RS-1's.
DEFAULT_ROBOT = "rs1"


def check_source(source: SourceFile, robot: str = DEFAULT_ROBOT, strict: bool = False,
                 frames: tuple[str, ...] = ()) -> Checked:
    """Parse and check one AML program for ``robot``; ``frames``: the workcell's named frames."""
    from robolang.aml.check import check_program
    from robolang.aml.parser import parse_program

    try:
        with front_end_pass():
            try:
                program = parse_program(source)
            except RobolangError as exc:
                return Checked(None, exc.diagnostics, {source.name: source})
            result = check_program(program, robot, (source.name,), strict, frames)
            return Checked(result.program, by_position(result.diagnostics), {source.name: source})
    except TooDeep:
        return Checked(None, (too_deep(source),), {source.name: source})


def check_text(text: str, name: str = "<input>", robot: str = DEFAULT_ROBOT, strict: bool = False) -> Checked:
    """Check AML source given as a string."""
    return check_source(SourceFile(name, text), robot, strict)


def check_file(path: Path, robot: str = DEFAULT_ROBOT, strict: bool = False,
               frames: tuple[str, ...] = ()) -> Checked:
    """Check an AML file; raises OSError/UnicodeDecodeError if it cannot be read."""
    return check_source(SourceFile.read(path), robot, strict, frames)
