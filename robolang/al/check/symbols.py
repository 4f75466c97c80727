"""AL's symbols (variables, constants, devices, units, procedures, monitor labels) and the result."""

from __future__ import annotations

from dataclasses import dataclass

from robolang.al.prelude import Constant, DeviceInfo
from robolang.checking import Scope, VarSym
from robolang.diagnostics import Diagnostic
from robolang.ir import nodes as ir, types as t
from robolang.source import Span
from robolang.units import Dim


@dataclass
class ConstSym:
    """A predeclared constant."""

    const: Constant


@dataclass
class DeviceSym:
    """A predeclared device."""

    info: DeviceInfo


@dataclass
class UnitSym:
    """A unit name."""

    name: str
    scale: float
    dim: Dim


@dataclass
class ProcSym:
    """A procedure: parameter types and modes, result type."""

    name: str
    uid: int
    params: list[tuple[str, t.Type, bool]]
    result: t.Type | None
    span: Span


@dataclass
class LabelSym:
    """A monitor label."""

    name: str
    uid: int
    span: Span


Symbol = VarSym | ConstSym | DeviceSym | UnitSym | ProcSym | LabelSym
#: A level of AL names.
AlScope = Scope[Symbol]


@dataclass(frozen=True, slots=True)
class CheckResult:
    """The checker's output: the IR (None when there are errors) and all diagnostics."""

    program: ir.Program | None
    diagnostics: tuple[Diagnostic, ...]

    @property
    def ok(self) -> bool:
        """True when there is no error."""
        return self.program is not None


def declared_here(sym: VarSym) -> tuple[tuple[Span, str], ...]:
    """A "declared here" note, except for predeclared variables (they have no source line)."""
    if sym.span.file == "<prelude>":
        return ()
    return ((sym.span, f"'{sym.name}' declared here"),)
