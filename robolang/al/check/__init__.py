"""The AL checker: names, scopes, types and dimensions; turns the node tree into IR.

It collects every diagnostic it can (an expression that already failed gets the error type,
which fits anywhere, so one mistake does not cascade) and returns the IR only when there is
no error. Scoping follows ALGOL: declarations are visible in their whole block (procedures and
monitor labels too, so they may be used before the line that declares them); a variable may
also be introduced by its first assignment, as the seed's snippets do — it then lives at
program (or procedure) level, and ``strict`` makes that an error.

The :class:`Checker` (``checker``) keeps the state and dispatches each statement through the
table of ``dispatch`` to a handler in ``statements``, ``assignments``, ``procedures``,
``events``, ``devices`` or ``moves``; expressions are in ``exprs``, calls and built-in
functions in ``builtins``, declarations in ``declarations`` and ``scopes``.
"""

from __future__ import annotations

from robolang.al.check.checker import Checker as Checker, check_program as check_program
from robolang.al.check.symbols import (
    CheckResult as CheckResult,
    ConstSym as ConstSym,
    DeviceSym as DeviceSym,
    LabelSym as LabelSym,
    ProcSym as ProcSym,
    Symbol as Symbol,
    UnitSym as UnitSym,
)
from robolang.checking import (
    Scope as Scope,
    VarSym as VarSym,
    decimal_comma as decimal_comma,
    first_decimal_comma as first_decimal_comma,
)
