"""AL's scopes: the prelude, look-up, declaration, and the typo index of variable names."""

from __future__ import annotations

from collections.abc import Iterator, Sequence

from robolang.al import nodes as n
from robolang.al.check.symbols import AlScope, ConstSym, DeviceSym, Symbol, UnitSym
from robolang.al.prelude import CONSTANTS, DEVICES, UNIT_NAMES, VARIABLES
from robolang.checking import Scope, VarSym
from robolang.ir import types as t
from robolang.source import Span

#: The longest variable name kept in the typo check's deletion index (see ``_index_name``).
_INDEXED_LENGTH = 32


def prelude(uids: Iterator[int], predeclared: Sequence[str]) -> AlScope:
    """The outermost scope: units, constants, devices, predeclared variables, the cell's frames."""
    scope: AlScope = Scope("prelude")
    for key, (name, scale, dim) in UNIT_NAMES.items():
        scope.names[key] = UnitSym(name if key == name.lower() else key, scale, dim)
    for key, const in CONSTANTS.items():
        scope.names[key] = ConstSym(const)
    for key, info in DEVICES.items():
        scope.names[key] = DeviceSym(info)
    for key, ty in VARIABLES.items():
        scope.names[key] = VarSym(key.upper(), next(uids), ty, Span("<prelude>", 0, 0, 0, 0))
    for name in predeclared:  # the workcell's named frames: FRAME variables set by the cell
        scope.names[name.lower()] = VarSym(name, next(uids), t.FRAME, Span("<cell>", 0, 0, 0, 0))
    return scope


class ScopeStack:
    """The scopes open at a point of the program, innermost last, and the names seen so far."""

    def __init__(self, outermost: AlScope) -> None:
        self.scopes: list[AlScope] = [outermost]
        self.fresh: set[str] = set()  # names declared by the current REPL input
        self._typo_index: dict[str, set[str]] = {}
        self._long_names: dict[int, set[str]] = {}  # names too long for the index, by length
        self._pending: list[str] = []  # names not yet in the index
        self._stripped: dict[str, str] = {}  # each indexed name without its digits

    def lookup(self, key: str) -> Symbol | None:
        """The innermost symbol named ``key`` (lower case), or None."""
        for scope in reversed(self.scopes):
            sym = scope.names.get(key)
            if sym is not None:
                return sym
        return None

    def visible_names(self) -> list[str]:
        """Every name in scope, sorted."""
        names: set[str] = set()
        for scope in self.scopes:
            names.update(scope.names)
        return sorted(names)

    def names_of(self, cls: type | tuple[type, ...]) -> list[str]:
        """The names of the symbols of class ``cls`` in scope (outermost first)."""
        return [k for sc in self.scopes for k, v in sc.names.items() if isinstance(v, cls)]

    def implicit_scope(self) -> AlScope:
        """Where a variable declared by assignment lives: the program, session or procedure."""
        for scope in reversed(self.scopes):
            if scope.kind in ("program", "session", "procedure"):
                return scope
        return self.scopes[-1]

    def declare(self, scope: AlScope, ident: n.Ident, sym: Symbol) -> Symbol | None:
        """Declare ``sym`` in ``scope``; returns the symbol it clashes with instead, if any."""
        old = scope.names.get(ident.key)
        if scope.kind == "session" and ident.key not in self.fresh:
            old = None  # at the REPL a new declaration replaces the old one (a fresh variable)
        self.fresh.add(ident.key)
        if old is not None and not isinstance(old, UnitSym | ConstSym | DeviceSym):
            return old
        scope.names[ident.key] = sym
        if isinstance(sym, VarSym):
            self.index_name(ident.key)
        return None

    def index_name(self, key: str) -> None:
        """Remember a variable name for the typo check of later implicit declarations.

        The name waits in a list until a typo check needs the index (:meth:`typo_of`), so a
        program that declares but never assigns a new variable builds none. Names up to
        :data:`_INDEXED_LENGTH` characters go into the deletion index; a longer name would
        cost memory quadratic in its length there (a 40 KB name: 1.6 GB), so it is kept by
        length and compared directly (:func:`_one_edit_apart`).
        """
        self._pending.append(key)

    def _index_pending(self) -> None:
        for key in self._pending:
            if key in self._stripped:
                continue
            self._stripped[key] = _strip_digits(key)
            if len(key) > _INDEXED_LENGTH:
                self._long_names.setdefault(len(key), set()).add(key)
                continue
            for variant in _deletions(key):
                self._typo_index.setdefault(variant, set()).add(key)
        self._pending.clear()

    def typo_of(self, key: str) -> str | None:
        """A known variable one edit away from ``key`` (names that differ only in digits excepted).

        A deletion index keeps this O(len) per name; comparing with every variable (difflib)
        made big programs quadratic. The digit-free spelling of each indexed name is kept, so
        that ``value_12`` against its many neighbours ``value_13``, ``value_1`` … costs a
        look-up each (building it for every candidate was most of the checker's time on
        programs of many numbered variables).
        """
        if len(key) < 4:
            return None
        self._index_pending()
        found: set[str] = set()
        if len(key) >= _INDEXED_LENGTH:
            for length in (len(key) - 1, len(key), len(key) + 1):
                found |= {o for o in self._long_names.get(length, ()) if _one_edit_apart(o, key)}
        if len(key) <= _INDEXED_LENGTH + 1:
            for variant in _deletions(key):
                found |= self._typo_index.get(variant, set())
        found.discard(key)
        if not found:
            return None
        plain = _strip_digits(key)
        stripped = self._stripped
        close = [other for other in found if stripped[other] != plain]
        return min(close) if close else None


def soft(key: str, sym: Symbol) -> bool:
    """Predeclared names an implicit variable may hide (with a warning): units and X/Y/Z."""
    if isinstance(sym, UnitSym):
        return True
    return isinstance(sym, ConstSym) and key in ("x", "y", "z")


def _one_edit_apart(a: str, b: str) -> bool:
    """``a`` and ``b`` are equal but for one substituted, inserted or deleted character: O(len)."""
    if len(a) > len(b):
        a, b = b, a
    if len(b) - len(a) > 1:
        return False
    i = 0
    while i < len(a) and a[i] == b[i]:
        i += 1
    return a[i + 1 :] == b[i + 1 :] if len(a) == len(b) else a[i:] == b[i + 1 :]


def _deletions(word: str) -> set[str]:
    """``word`` and every string made by deleting one of its characters."""
    return {word} | {word[:i] + word[i + 1 :] for i in range(len(word))}


def _strip_digits(word: str) -> str:
    return "".join(c for c in word if not c.isdigit())
