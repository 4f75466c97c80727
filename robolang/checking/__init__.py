"""What AL's and AML's checkers share: diagnostic collection, variables and scopes, decimal commas.

Each dialect keeps its own checker (AL is statically typed with dimensions, AML dynamically
typed); both collect diagnostics through :class:`Reporter`, keep variables as :class:`VarSym`
in :class:`Scope` levels, and report the seed's decimal comma (``1,5``) with the same E102.
"""

from __future__ import annotations

from robolang.checking.commas import (
    decimal_comma as decimal_comma,
    first_decimal_comma as first_decimal_comma,
)
from robolang.checking.reporter import Reporter as Reporter
from robolang.checking.symbols import Scope as Scope, VarSym as VarSym
