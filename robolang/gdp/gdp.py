"""GDP, the solid modelling language: source → Lark tree → solids (see docs/pages/world-modelling.md).

A GDP file holds PL/I-style procedures and top-level statements. ``CALL SOLID(kind, <<name>>,
dimensions…)`` makes a primitive, ``CALL MERGE(<<a>>, <<b>>, union|intersection|difference)``
combines two solids into the first (the second is used up), ``TRANSLATE``, ``ROTATE`` and
``SCALE`` move one, ``COMPLEMENT`` marks one as its complement (usable only where the result is
bounded: intersected with, or subtracted from, a solid). ``CALL P(args)`` runs a procedure.
Solid names are global; what exists when the file ends is the model. Lengths are millimetres,
angles degrees (the seed's units). Every mistake is a Diagnostic (E9xx) with its place.
"""

from __future__ import annotations

import functools
import math
import operator
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from lark import Lark, Token, Tree
from lark.exceptions import UnexpectedInput

from robolang.diagnostics import Diagnostic, RobolangError, error
from robolang.frontend import did_you_mean, load_grammar, node_span, syntax_error
from robolang.gdp import solids as sd
from robolang.gdp.solids import Solid, SolidError
from robolang.source import SourceFile, Span

KEYWORDS = frozenset({"PROCEDURE", "END", "DECLARE", "CALL", "RETURN", "FLOAT", "FIXED", "INTEGER",
                      "BINARY", "DECIMAL"})
OPERATIONS = {"UNION": "union", "UNIÓN": "union", "UNION_": "union",
              "INTERSECTION": "intersection", "INTERSECCION": "intersection", "INTERSECCIÓN": "intersection",
              "DIFFERENCE": "difference", "DIFERENCIA": "difference"}
AXES = ("X", "Y", "Z")
#: Built-in procedures (upper case) and their usage, for messages.
BUILTINS = {
    "SOLID": "SOLID(kind, <<name>>, dimensions…): CUBO/CUBOID (dx, dy, dz) or CUBE (side), "
             "CYLIND (length, radius[, facets]), CONE (length, radius[, facets[, top radius]]), "
             "SPHERE (radius[, facets]), WEDGE (dx, dy, dz); mm",
    "MERGE": "MERGE(<<a>>, <<b>>, union|intersection|difference[, <<result>>])",
    "TRANSLATE": "TRANSLATE(<<a>>, dx, dy, dz) (mm)",
    "ROTATE": "ROTATE(<<a>>, X|Y|Z, angle) (degrees, about the origin)",
    "SCALE": "SCALE(<<a>>, s) or SCALE(<<a>>, sx, sy, sz)",
    "COMPLEMENT": "COMPLEMENT(<<a>>): a stands for everything but a",
}
ALIASES = {"TRASLADAR": "TRANSLATE", "TRASLACION": "TRANSLATE", "ROTAR": "ROTATE", "GIRAR": "ROTATE",
           "ESCALAR": "SCALE", "COMPLEMENTO": "COMPLEMENT", "SOLIDO": "SOLID", "UNIR": "MERGE"}
MAX_DEPTH = 100
MM = 1e-3
#: The largest argument a built-in takes (mm, degrees, a scale factor): a solid lies within 1 km
#: of the origin. Every number GDP computes must be finite (no overflow to infinity).
MAX_ARGUMENT = 1e6
#: The facets of a curved primitive: a whole number from MIN_FACETS to MAX_FACETS.
MIN_FACETS = 3
MAX_FACETS = 720
#: The thinnest a solid may be along an axis (m): 1 µm.
MIN_EXTENT = 1e-6


@functools.cache
def gdp_parser() -> Lark:
    """The LALR parser for GDP, built once per process."""
    return load_grammar("gdp", KEYWORDS, ("start",))


#: GDP's arithmetic by grammar rule (``pow`` is checked apart: it may leave the real numbers).
_ARITHMETIC: dict[str, Callable[..., float]] = {
    "neg": operator.neg, "add": operator.add, "sub": operator.sub, "mul": operator.mul,
    "div": operator.truediv,
}


@dataclass(frozen=True)
class Model:
    """What a GDP file builds: its solids by name (in the order made) and its procedures."""

    solids: dict[str, Solid]
    procedures: tuple[str, ...] = ()
    sources: dict[str, SourceFile] = field(default_factory=dict)

    def solid(self, name: str) -> Solid:
        """The solid ``name`` (case-insensitive); KeyError naming those there are."""
        for key, s in self.solids.items():
            if key.lower() == name.lower():
                return s
        raise KeyError(f"no solid <<{name}>> (the model has: {', '.join(self.solids) or 'none'})")


@dataclass
class _Proc:
    name: str
    params: list[str]
    body: list[Tree[Token]]
    span: Span


class _Fail(Exception):
    def __init__(self, diagnostic: Diagnostic) -> None:
        self.diagnostic = diagnostic


@dataclass(frozen=True)
class _SolidArg:
    name: str
    span: Span


@dataclass(frozen=True)
class _Word:
    """A bare name given as an argument: a variable's value, or a kind / operation / axis word."""

    name: str
    value: float | None
    span: Span
    declared: bool = False  # DECLAREd (or a parameter) but without a value
    hint: str | None = None

class _Interpreter:
    def __init__(self, source: SourceFile) -> None:
        self.source = source
        self.solids: dict[str, Solid] = {}
        self.complemented: set[str] = set()
        self.procs: dict[str, _Proc] = {}
        self.depth = 0

    # ---- places ----------------------------------------------------------------------
    def span(self, node: Tree[Token] | Token) -> Span:
        return node_span(self.source, node)

    def fail(self, code: str, message: str, span: Span, hint: str | None = None) -> _Fail:
        return _Fail(error(code, message, span, hint))

    # ---- program ---------------------------------------------------------------------
    def run(self, tree: Tree[Token]) -> None:
        items = list(tree.children)
        for item in items:  # procedures may be called before they are defined
            if isinstance(item, Tree) and item.data == "procedure":
                self.define(item)
        env: dict[str, float] = {}
        for item in items:
            if isinstance(item, Tree) and item.data != "procedure":
                self.stmt(item, env)

    def define(self, node: Tree[Token]) -> None:
        name_tok = node.children[0]
        assert isinstance(name_tok, Token)
        params: list[str] = []
        body: list[Tree[Token]] = []
        end_name: Token | None = None
        for child in node.children[1:]:
            if isinstance(child, Tree) and child.data == "params":
                params = [str(t) for t in child.children if isinstance(t, Token) and t.type == "NAME"]
            elif isinstance(child, Tree):
                body.append(child)
            elif isinstance(child, Token) and child.type == "NAME":
                end_name = child
        key = str(name_tok).upper()
        if end_name is not None and str(end_name).upper() != key:
            raise self.fail("E909", f"END {end_name} closes the procedure {name_tok}", self.span(end_name),
                            hint=f"write END {name_tok};")
        if key in self.procs:
            raise self.fail("E909", f"the procedure {name_tok} is defined twice", self.span(name_tok))
        if key in BUILTINS or key in ALIASES:
            raise self.fail("E909", f"{name_tok} is a built-in procedure of GDP; choose another name",
                            self.span(name_tok))
        self.procs[key] = _Proc(str(name_tok), params, body, self.span(name_tok))

    def stmt(self, node: Tree[Token], env: dict[str, float]) -> bool:
        """Run one statement; False when it was RETURN."""
        kind = node.data
        if kind in ("declare", "empty"):
            for child in node.children:
                if isinstance(child, Tree) and child.data == "decl_name":
                    env.setdefault(str(child.children[0]).lower(), math.nan)
            return True
        if kind == "assign":
            name, value = node.children
            env[str(name).lower()] = self.number(value, env)
            return True
        if kind == "return_stmt":
            return False
        if kind == "call":
            self.call(node, env)
            return True
        raise AssertionError(kind)

    # ---- expressions -------------------------------------------------------------------
    def number(self, node: Tree[Token] | Token, env: dict[str, float]) -> float:
        if isinstance(node, Token):  # pragma: no cover - the grammar wraps atoms
            return float(node)
        kind = node.data
        if kind == "number":
            return self.literal(node)
        if kind == "name":
            return self.name_value(node.children[0], env)
        if kind == "string":
            raise self.fail("E904", "a string is not a number", self.span(node))
        if kind == "solid_ref":
            raise self.fail("E904", "a solid is not a number here", self.span(node))
        args = [self.number(c, env) for c in node.children if isinstance(c, Tree)]
        try:
            if kind in _ARITHMETIC:
                return self.finite(_ARITHMETIC[kind](*args), node)
            if kind == "pow":
                power = args[0] ** args[1]
                if isinstance(power, complex):  # a negative number to a fractional power
                    raise self.fail("E904", f"cannot compute this: ({args[0]:g}) ** {args[1]:g} is not "
                                    "a real number", self.span(node))
                return self.finite(float(power), node)
        except (ZeroDivisionError, OverflowError) as exc:
            raise self.fail("E904", f"cannot compute this: {exc}", self.span(node)) from None
        if len(args) == 1:  # unary plus
            return args[0]
        raise AssertionError(kind)

    def literal(self, node: Tree[Token]) -> float:
        """A number as written (E904 when it is too large for a float)."""
        text = str(node.children[0])
        value = float(text)
        if not math.isfinite(value):
            shown = text if len(text) <= 20 else f"{text[:12]}… ({len(text)} characters)"
            raise self.fail("E904", f"the number {shown} is too large", self.span(node),
                            hint=f"a built-in's arguments are at most {MAX_ARGUMENT:.0f} in size")
        return value

    def name_value(self, tok: Tree[Token] | Token, env: dict[str, float]) -> float:
        """The value of a name (E901 when it is unknown or has no value yet)."""
        key = str(tok).lower()
        if key not in env:
            hint = did_you_mean(str(tok), env) or "a procedure's parameters and DECLAREd names are known"
            raise self.fail("E901", f"unknown name '{tok}'", self.span(tok), hint)
        value = env[key]
        if math.isnan(value):
            valued = [k for k, v in env.items() if not math.isnan(v)]
            raise self.fail("E901", f"'{tok}' is declared but has no value", self.span(tok),
                            hint=did_you_mean(str(tok), valued) or f"give it one: {tok} = …;")
        return value

    def finite(self, value: float, node: Tree[Token]) -> float:
        """``value`` when it is finite; an E904 where it was computed otherwise."""
        if not math.isfinite(value):
            raise self.fail("E904", "cannot compute this: the result is too large (it overflows)",
                            self.span(node))
        return value

    def argument(self, node: Tree[Token], env: dict[str, float]) -> float | _SolidArg | _Word:
        if node.data == "solid_ref":
            tok = node.children[0]
            return _SolidArg(str(tok), self.span(node))
        if node.data == "name":
            tok = node.children[0]
            key = str(tok).lower()
            value = env.get(key)
            valued = [k for k, v in env.items() if not math.isnan(v)]
            return _Word(str(tok), None if value is None or math.isnan(value) else value, self.span(tok),
                         declared=value is not None and math.isnan(value),
                         hint=did_you_mean(str(tok), valued))
        return self.number(node, env)

    # ---- calls ---------------------------------------------------------------------------
    def call(self, node: Tree[Token], env: dict[str, float]) -> None:
        name_tok = node.children[1]
        assert isinstance(name_tok, Token)
        args = [self.argument(c, env) for c in node.children[2:] if isinstance(c, Tree)]
        key = str(name_tok).upper()
        key = ALIASES.get(key, key)
        span = self.span(node)
        if key in self.procs:
            self.user_call(self.procs[key], args, span)
            return
        handler: Callable[[list[Any], Span], None] | None = {
            "SOLID": self.b_solid, "MERGE": self.b_merge, "TRANSLATE": self.b_translate,
            "ROTATE": self.b_rotate, "SCALE": self.b_scale, "COMPLEMENT": self.b_complement,
        }.get(key)
        if handler is None:
            known = [*BUILTINS, *(p.name for p in self.procs.values())]
            raise self.fail("E902", f"unknown procedure '{name_tok}'", self.span(name_tok),
                            did_you_mean(str(name_tok), known))
        try:
            handler(args, span)
        except SolidError as exc:
            raise self.fail("E906", str(exc), span) from None

    def user_call(self, proc: _Proc, args: list[Any], span: Span) -> None:
        if len(args) != len(proc.params):
            raise self.fail("E903", f"{proc.name} takes {len(proc.params)} argument(s), not {len(args)}",
                            span, hint=f"{proc.name}({', '.join(proc.params)})")
        values: dict[str, float] = {}
        for param, arg in zip(proc.params, args, strict=True):
            values[param.lower()] = self.as_number(arg, f"{proc.name}'s {param}")
        self.depth += 1
        if self.depth > MAX_DEPTH:
            raise self.fail("E908", f"procedures call one another more than {MAX_DEPTH} deep", span)
        try:
            for stmt in proc.body:
                if not self.stmt(stmt, values):
                    break
        finally:
            self.depth -= 1

    # ---- argument checks -------------------------------------------------------------------
    def as_number(self, arg: Any, what: str) -> float:
        if isinstance(arg, float | int):
            return float(arg)
        if isinstance(arg, _Word) and arg.value is not None:
            return arg.value
        return self._not_a_number(arg, what)

    def bounded(self, arg: Any, what: str, span: Span) -> float:
        """A built-in's number argument: at most :data:`MAX_ARGUMENT` in size."""
        value = self.as_number(arg, what)
        if not abs(value) <= MAX_ARGUMENT:
            raise self.fail("E904", f"{what} must be at most {MAX_ARGUMENT:.0f} in size, not {value:g}",
                            getattr(arg, "span", span),
                            hint="GDP's lengths are millimetres: a solid lies within 1 km of the origin")
        return value

    def _not_a_number(self, arg: Any, what: str) -> float:
        if isinstance(arg, _Word) and arg.declared:
            raise self.fail("E901", f"'{arg.name}' is declared but has no value ({what} must be a number)",
                            arg.span, arg.hint)
        if isinstance(arg, _Word):
            raise self.fail("E901", f"unknown name '{arg.name}' ({what} must be a number)", arg.span,
                            arg.hint)
        raise self.fail("E904", f"{what} must be a number, not a solid", arg.span)

    def as_solid(self, arg: Any, what: str, must_exist: bool = True) -> str:
        if not isinstance(arg, _SolidArg):
            span = getattr(arg, "span", self.source.end_span())
            shown = arg.name if isinstance(arg, _Word) else arg
            raise self.fail("E904", f"{what} must be a solid written <<name>>, not {shown}", span,
                            hint=f"write <<{shown}>>" if isinstance(arg, _Word) else None)
        if must_exist and arg.name not in self.solids:
            hint = did_you_mean(arg.name, self.solids) or (
                f"the model has: {', '.join('<<' + n + '>>' for n in self.solids)}" if self.solids
                else "make it first with CALL SOLID(…)")
            raise self.fail("E905", f"there is no solid <<{arg.name}>>", arg.span, hint)
        return arg.name

    def word(self, arg: Any, table: Sequence[str] | dict[str, str], what: str) -> str:
        if isinstance(arg, _Word) and arg.name.upper() in table:
            found = arg.name.upper()
            return table[found] if isinstance(table, dict) else found
        shown = arg.name if isinstance(arg, _Word) else getattr(arg, "name", arg)
        choices = sorted(set(table.values()) if isinstance(table, dict) else table)
        raise self.fail("E904", f"{what} must be one of {', '.join(choices)}, not {shown}",
                        getattr(arg, "span", self.source.end_span()))

    def arity(self, args: list[Any], low: int, high: int, name: str, span: Span) -> None:
        if not low <= len(args) <= high:
            want = str(low) if low == high else f"{low} to {high}"
            raise self.fail("E903", f"{name} takes {want} arguments, not {len(args)}", span, BUILTINS[name])

    # ---- built-ins -------------------------------------------------------------------------
    def b_solid(self, args: list[Any], span: Span) -> None:
        self.arity(args, 3, 6, "SOLID", span)
        kind_word = args[0]
        if not (isinstance(kind_word, _Word) and kind_word.name.upper() in sd.KINDS):
            shown = getattr(kind_word, "name", kind_word)
            raise self.fail("E904", f"unknown kind of solid {shown}", getattr(kind_word, "span", span),
                            hint="CUBO (CUBOID, CUBE), CYLIND, CONE, SPHERE or WEDGE")
        kind = sd.KINDS[kind_word.name.upper()]
        name = self.as_solid(args[1], "SOLID's second argument", must_exist=False)
        dims = [self.bounded(a, f"dimension {i + 1}", span) for i, a in enumerate(args[2:])]
        cube = kind_word.name.upper() == "CUBE" and len(dims) == 1
        counts = {"cuboid": (3, 3), "cylinder": (2, 3), "cone": (2, 4), "sphere": (1, 2), "wedge": (3, 3)}
        lo, hi = (1, 1) if cube else counts[kind]
        if not lo <= len(dims) <= hi:
            want = str(lo) if lo == hi else f"{lo} to {hi}"
            raise self.fail("E903", f"a {kind} takes {want} dimensions, not {len(dims)}", span,
                            BUILTINS["SOLID"])
        if kind == "cuboid":
            d = dims * 3 if cube else dims
            solid = sd.cuboid(name, d[0] * MM, d[1] * MM, d[2] * MM)
        elif kind == "cylinder":
            solid = sd.cylinder(name, dims[0] * MM, dims[1] * MM, self.facets(dims, 2, args, span))
        elif kind == "cone":
            top = dims[3] * MM if len(dims) > 3 else 0.0
            solid = sd.cone(name, dims[0] * MM, dims[1] * MM, top, self.facets(dims, 2, args, span))
        elif kind == "sphere":
            solid = sd.sphere(name, dims[0] * MM, self.facets(dims, 1, args, span))
        else:
            solid = sd.wedge(name, dims[0] * MM, dims[1] * MM, dims[2] * MM)
        self.solids.pop(name, None)
        self.complemented.discard(name)
        self.solids[name] = self.sane(solid, name, span)

    def facets(self, dims: list[float], index: int, args: list[Any], span: Span) -> int:
        if len(dims) <= index:
            return sd.DEFAULT_FACETS
        n = dims[index]
        if not (MIN_FACETS <= n <= MAX_FACETS and n == int(n)):
            raise self.fail("E904", f"the number of facets must be a whole number from {MIN_FACETS} to "
                            f"{MAX_FACETS}, not {n:g}", getattr(args[index + 2], "span", span))
        return int(n)

    def b_merge(self, args: list[Any], span: Span) -> None:
        self.arity(args, 3, 4, "MERGE", span)
        a = self.as_solid(args[0], "MERGE's first argument")
        b = self.as_solid(args[1], "MERGE's second argument")
        op = self.word(args[2], OPERATIONS, "the combination")
        result = self.as_solid(args[3], "MERGE's result", must_exist=False) if len(args) == 4 else a
        if a == b:
            raise self.fail("E904", f"MERGE combines two different solids, not <<{a}>> with itself", span)
        ca, cb = a in self.complemented, b in self.complemented
        sa, sb = self.solids[a], self.solids[b]
        if (ca and cb) or (op == "union" and (ca or cb)):
            raise self.fail("E907", "the result would be unbounded (the complement of a solid is "
                            "everything outside it)", span,
                            hint="a complement can be intersected with a solid, or subtracted from one")
        if cb:  # a ∩ ¬b = a − b ; a − ¬b = a ∩ b
            op = {"intersection": "difference", "difference": "intersection"}[op]
        elif ca:  # ¬a ∩ b = b − a ; ¬a − b is unbounded
            if op == "difference":
                raise self.fail("E907", "the result would be unbounded", span)
            sa, sb, op = sb, sa, "difference"
        out = sa.combined(sb, op)
        if out.is_empty:
            raise self.fail("E906", f"the {op} of <<{a}>> and <<{b}>> is empty (they do not overlap)", span)
        out = self.sane(out, result, span)
        del self.solids[b]
        self.complemented.discard(b)
        self.complemented.discard(a)
        self.solids.pop(a, None)
        self.solids[result] = out

    def b_translate(self, args: list[Any], span: Span) -> None:
        self.arity(args, 4, 4, "TRANSLATE", span)
        a = self.as_solid(args[0], "TRANSLATE's first argument")
        d = [self.bounded(x, "a displacement", span) * MM for x in args[1:]]
        self.solids[a] = self.sane(self.solids[a].translated(d), a, span)

    def b_rotate(self, args: list[Any], span: Span) -> None:
        self.arity(args, 3, 3, "ROTATE", span)
        a = self.as_solid(args[0], "ROTATE's first argument")
        axis = self.word(args[1], AXES, "the axis")
        self.solids[a] = self.sane(self.solids[a].rotated(axis, self.bounded(args[2], "the angle", span)), a,
                                   span)

    def b_scale(self, args: list[Any], span: Span) -> None:
        if len(args) not in (2, 4):
            raise self.fail("E903", f"SCALE takes 2 or 4 arguments, not {len(args)}", span, BUILTINS["SCALE"])
        a = self.as_solid(args[0], "SCALE's first argument")
        s = [self.bounded(x, "a scale factor", span) for x in args[1:]]
        self.solids[a] = self.sane(self.solids[a].scaled(s * 3 if len(s) == 1 else s), a, span)

    def sane(self, solid: Solid, name: str, span: Span) -> Solid:
        """``solid`` when its volume, area and bounds are finite and it lies within 1 km of the origin."""
        lo, hi = solid.bounds()
        limit = MAX_ARGUMENT * MM
        if solid.is_empty or not (math.isfinite(solid.volume) and solid.volume > 0
                                  and math.isfinite(solid.surface_area)):
            raise self.fail("E906", f"<<{name}>> would have no volume", span)
        if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi))
                and float(np.max(np.abs(np.concatenate([lo, hi])))) <= limit):
            raise self.fail("E906", f"<<{name}>> would reach beyond {MAX_ARGUMENT:.0f} mm from the origin",
                            span)
        if float(np.min(hi - lo)) < MIN_EXTENT:
            raise self.fail("E906", f"<<{name}>> would be thinner than {MIN_EXTENT / MM:g} mm", span)
        return solid

    def b_complement(self, args: list[Any], span: Span) -> None:
        self.arity(args, 1, 1, "COMPLEMENT", span)
        a = self.as_solid(args[0], "COMPLEMENT's argument")
        self.complemented ^= {a}


#: How GDP syntax errors name the tokens they expected.
_READABLE = {"SEMICOLON": "';'", "RPAR": "')'", "LPAR": "'('", "COMMA": "','", "NAME": "a name",
             "NUMBER": "a number", "END": "END", "COLON": "':'"}


def _syntax(exc: UnexpectedInput, source: SourceFile) -> Diagnostic:
    return syntax_error(exc, source, "E900", _READABLE, 5,
                        lambda ch: "GDP comments are /* … */" if ch in "{-" else None,
                        "is an END or a ';' missing?")


def parse_tree(source: SourceFile) -> Tree[Token]:
    """The Lark tree of a GDP file; raises RobolangError with one E900 diagnostic."""
    try:
        return gdp_parser().parse(source.text, start="start")
    except UnexpectedInput as exc:
        raise RobolangError([_syntax(exc, source)]) from None


def build(source: SourceFile) -> Model:
    """Run a GDP program; raises RobolangError (its diagnostics) on the first mistake."""
    tree = parse_tree(source)
    interp = _Interpreter(source)
    try:
        interp.run(tree)
    except _Fail as exc:
        raise RobolangError([exc.diagnostic]) from None
    leftover = sorted(interp.complemented)
    if leftover:
        raise RobolangError([error("E907", f"<<{leftover[0]}>> is still a complement at the end: an "
                                   "unbounded solid cannot be part of the world", source.end_span())])
    return Model(dict(interp.solids), tuple(p.name for p in interp.procs.values()), {source.name: source})


def build_file(path: str | Path) -> Model:
    """Read and run a GDP file; raises OSError if unreadable, RobolangError for mistakes in it."""
    return build(SourceFile.read(Path(path), str(path)))


def build_text(text: str, name: str = "<gdp>") -> Model:
    """Run GDP source given as a string."""
    return build(SourceFile(name, text))
