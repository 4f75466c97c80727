"""Program constants: ``--set NAME=VALUE`` and ``--vary NAME=…`` for a top-level variable of the program.

The semantics: NAME is a SCALAR variable of the program's top level (the statements of the
outermost block, not inside a procedure, a loop or a branch). The value replaces the
right-hand side of the program's first top-level assignment to NAME (``empuje ← 10*onzas;``):
the program is checked as written, then that one assignment assigns the value instead (later
assignments to NAME still happen). The value's dimension must be the variable's (a distance
takes ``mm`` or ``in``, a force ``N`` or ``oz``, a plain SCALAR a plain number). A NAME the
program has no such variable for is a usage error that lists the program's top-level names.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, replace

from robolang import units
from robolang.app.errors import BadInput
from robolang.ir import nodes as ir
from robolang.ir.types import ScalarType, dim_text


class ConstantError(BadInput):
    """A program constant the program does not have (or of another dimension): one line, exit 2."""


def top_level(body: tuple[ir.Stmt, ...]) -> Iterator[ir.Stmt]:
    """The program's top-level statements: inside its outermost blocks, not inside anything else."""
    for stmt in body:
        if isinstance(stmt, ir.Block):
            yield from top_level(stmt.body)
        else:
            yield stmt


def top_names(program: ir.Program) -> list[str]:
    """The names the program declares or assigns at its top level, in order, once each."""
    names: dict[str, str] = {}
    for stmt in top_level(program.body):
        var = (
            stmt.var if isinstance(stmt, ir.Declare) else stmt.target if isinstance(stmt, ir.Assign) else None
        )
        if isinstance(var, ir.Var) and var.owner == 0:
            names.setdefault(var.name.lower(), var.name)
    return list(names.values())


def _first_assignment(program: ir.Program, name: str) -> ir.Assign | None:
    for stmt in top_level(program.body):
        if (
            isinstance(stmt, ir.Assign)
            and isinstance(stmt.target, ir.Var)
            and stmt.target.owner == 0
            and stmt.target.name.lower() == name.lower()
        ):
            return stmt
    return None


@dataclass(frozen=True)
class Constant:
    """A program constant the sweep sets: its name, its dimension and the program's own value (SI).

    ``nominal`` is None when the program computes it (anything but a plain constant).
    """

    name: str
    dim: units.Dim
    nominal: float | None


def resolve_constant(program: ir.Program, name: str, dim: units.Dim, option: str, source: str) -> Constant:
    """The constant ``name`` of ``program`` for a value of dimension ``dim`` (ConstantError otherwise)."""
    assignment = _first_assignment(program, name)
    if assignment is None:
        names = top_names(program)
        declared = name.lower() in (n.lower() for n in names)
        why = (
            "declares it but never assigns it at its top level"
            if declared
            else "has no top-level variable of that name"
        )
        raise ConstantError(f"{option}: {source} {why} (its top-level names: {', '.join(names) or 'none'})")
    var_type = assignment.target.type
    if not isinstance(var_type, ScalarType):
        raise ConstantError(f"{option}: {name} is a {var_type} in {source}; only a SCALAR can be set")
    if var_type.dim is not None and var_type.dim != dim:
        raise ConstantError(
            f"{option}: {name} is a {dim_text(var_type.dim)} in {source}, the value is a {dim_text(dim)}"
        )
    nominal = constant_value(assignment.value)
    return Constant(name, var_type.dim if var_type.dim is not None else dim, nominal)


_ARITHMETIC: dict[str, Callable[[float, float], float | None]] = {
    "mul": lambda a, b: a * b,
    "div": lambda a, b: a / b if b else None,
    "add": lambda a, b: a + b,
    "sub": lambda a, b: a - b,
}


def constant_value(expr: ir.Expr) -> float | None:
    """The SI value of a constant scalar expression (``2*pulgadas``, ``-3*mm/2``), else None."""
    if isinstance(expr, ir.Const):
        return float(expr.value) if isinstance(expr.value, int | float) else None
    if isinstance(expr, ir.Apply) and expr.fn in _ARITHMETIC and len(expr.args) == 2:
        a, b = (constant_value(arg) for arg in expr.args)
        return None if a is None or b is None else _ARITHMETIC[expr.fn](a, b)
    if isinstance(expr, ir.Apply) and expr.fn == "neg" and len(expr.args) == 1:
        a = constant_value(expr.args[0])
        return None if a is None else -a
    return None


def set_constants(program: ir.Program, values: Mapping[str, tuple[float, units.Dim]]) -> ir.Program:
    """``program`` with the first top-level assignment to each name assigning its SI value instead.

    ``values``: name → (SI value, its dimension); a name the program cannot take is a ConstantError.
    """
    for name, (_, dim) in values.items():
        resolve_constant(program, name, dim, f"--set {name}", "the program")
    todo = {k.lower(): v for k, (v, _) in values.items()}

    def edit(body: tuple[ir.Stmt, ...]) -> tuple[ir.Stmt, ...]:
        out: list[ir.Stmt] = []
        for stmt in body:
            if isinstance(stmt, ir.Block):
                stmt = replace(stmt, body=edit(stmt.body))
            elif isinstance(stmt, ir.Assign) and isinstance(stmt.target, ir.Var) and stmt.target.owner == 0:
                key = stmt.target.name.lower()
                if key in todo:
                    const = ir.Const(todo.pop(key), stmt.target.type, "--set", stmt.value.span)
                    stmt = replace(stmt, value=const)
            out.append(stmt)
        return tuple(out)

    return replace(program, body=edit(program.body))


@dataclass(frozen=True)
class SetConstants:
    """The application layer's ``edit`` of a run: :func:`set_constants` with these values (picklable)."""

    values: tuple[tuple[str, float, units.Dim], ...]

    def __call__(self, program: ir.Program) -> ir.Program:
        """The program with the values set."""
        return set_constants(program, {n: (v, d) for n, v, d in self.values}) if self.values else program
