"""The fast path of the AL and AML parsers: Lark's LALR tables driven without building a tree.

Lark builds the lexer and the parse table from ``grammars/<name>.lark`` (the single source of
the syntax); :func:`extract` writes them down as plain data, which the package ships as
``robolang/grammar_tables/<name>.json`` so that a fresh process neither builds the table nor
reads Lark's pickle. :class:`FastParser` lexes with Lark's own combined regular expression and
runs the LALR automaton itself, calling the dialect transformer's rule methods as each rule is
reduced (Lark's ``transformer=`` option cannot pass positions). Each rule method receives the
same children a Lark tree would have given it and, in place of Lark's ``meta``, the rule's
:class:`~robolang.source.Span` (None for an empty rule), computed as ``propagate_positions``
does: from the first to the last positioned part, punctuation included.

The fast path only ever succeeds: on any syntax error, on a diagnostic raised by a rule method
and on very deep nesting it raises :class:`FastPathFailed`, and the caller parses again with
Lark, whose exception the syntax-error catalogue explains. Diagnostics are therefore Lark's.
A table whose grammar hash or Lark version does not match is not used: the tables are then
extracted from the Lark parser at run time (the test ``tests/al/test_fast_parser.py`` fails
first, saying how to regenerate them: ``python -m robolang.al.parser`` and
``python -m robolang.aml.parser``).
"""

from __future__ import annotations

import hashlib
import itertools
import json
import re
import types
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import lark
from lark import Lark, Token, Tree

from robolang.resources import grammar_path, parse_table_path
from robolang.source import Span

#: The layout of the table files; bump it when :func:`extract` changes what it writes.
FORMAT = 1

#: The LALR stack depth above which the fast path gives way to Lark's: the tree path's
#: recursion then decides, as before, whether the program is nested too deeply (E190).
MAX_STACK = 500

_IMPORT = re.compile(r"^%import\s+\.(\w+)", re.MULTILINE)


class FastPathFailed(Exception):
    """The fast path cannot parse this text; parse it with Lark (which explains the error)."""


def grammar_hash(name: str) -> str:
    """The SHA-256 of grammar ``name`` and of the grammars it imports (in import order)."""
    digest = hashlib.sha256()
    todo, seen = [name], set()
    while todo:
        current = todo.pop(0)
        if current in seen:
            continue
        seen.add(current)
        text = grammar_path(current).read_text(encoding="utf-8")
        digest.update(current.encode() + b"\0" + text.encode("utf-8") + b"\0")
        todo.extend(_IMPORT.findall(text))
    return digest.hexdigest()


def extract(parser: Lark, name: str) -> dict[str, Any]:
    """The lexer and the LALR table of ``parser`` (built from grammar ``name``) as JSON-able data."""
    frontend = parser.parser
    lexer = frontend.lexer
    scanner = lexer.scanner
    if len(scanner._mres) != 1 or set(lexer.callback) != {"NAME"}:
        raise ValueError(f"grammar {name}: the fast path needs one lexer expression and only NAME's callback")
    lalr = frontend.parser.parser
    table = lalr.parse_table
    rules = list(lalr.callbacks)
    index = {rule: i for i, rule in enumerate(rules)}
    # Lark numbers its states in an order that depends on string hashing; renumbered in the
    # order a walk from the start states (by name) meets them, over symbols in sorted order, the
    # same grammar always gives the same file.
    number: dict[Any, int] = {}
    todo = [table.start_states[start] for start in sorted(table.start_states)]
    while todo:
        state = todo.pop(0)
        if state in number:
            continue
        number[state] = len(number)
        for symbol in sorted(table.states[state]):
            action, arg = table.states[state][symbol]
            if action.name == "Shift" and arg not in number:
                todo.append(arg)
    for state in table.states:  # states no walk reaches (none in an LALR table) keep a number
        number.setdefault(state, len(number))
    states: list[dict[str, int]] = [{} for _ in range(len(number))]
    for state, actions in table.states.items():
        for symbol in sorted(actions):
            action, arg = actions[symbol]
            states[number[state]][symbol] = number[arg] if action.name == "Shift" else ~index[arg]
    out_rules = []
    for rule in rules:
        keep_all = rule.options.keep_all_tokens
        include = [
            (i, not sym.is_term and sym.name.startswith("_"))
            for i, sym in enumerate(rule.expansion)
            if keep_all or not (sym.is_term and sym.filter_out)
        ]
        filtered = len(include) < len(rule.expansion) or any(expand for _, expand in include)
        out_rules.append({
            "origin": rule.origin.name,
            "callback": rule.alias or rule.options.template_source or rule.origin.name,
            "size": len(rule.expansion),
            "expand1": bool(rule.options.expand1 and not rule.alias),
            "include": [[i, expand] for i, expand in include] if filtered else None,
        })
    terminals = {sym.name for rule in rules for sym in rule.expansion if sym.is_term}
    kept = {
        sym.name
        for rule in rules
        for sym in rule.expansion
        if sym.is_term and (rule.options.keep_all_tokens or not sym.filter_out)
    }
    mre = scanner._mres[0]
    return {
        "format": FORMAT,
        "grammar": name,
        "grammar_sha256": grammar_hash(name),
        "lark": lark.__version__,
        "lexer": {
            "pattern": mre.pattern,
            "flags": mre.flags,
            "ignore": sorted(lexer.ignore_types),
            "newline": sorted(str(t) for t in lexer.newline_types),
        },
        "start": {
            start: [number[table.start_states[start]], number[table.end_states[start]]]
            for start in sorted(table.start_states)
        },
        "rules": out_rules,
        "dropped": sorted(terminals - kept),
        "states": states,
    }


def shipped_tables(name: str) -> dict[str, Any] | None:
    """The shipped tables of grammar ``name`` if they match the grammar and this Lark, else None."""
    path = parse_table_path(name)
    try:
        data: dict[str, Any] = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    fresh = (
        data.get("format") == FORMAT
        and data.get("lark") == lark.__version__
        and data.get("grammar_sha256") == grammar_hash(name)
    )
    return data if fresh else None


@dataclass(frozen=True, slots=True)
class _Rule:
    size: int
    origin: str
    callback: str
    expand1: bool
    include: tuple[tuple[int, bool], ...] | None


# How a reduced rule makes its value (see FastParser._plan): by its method (with its span or
# not) or as a Lark tree; _EXPAND1 is added for a ?rule, which stands for its only child.
_META, _PLAIN, _TREE, _EXPAND, _EXPAND1, _PASS, _WRAP = 0, 1, 2, 3, 4, 8, 9
_Kept = tuple[tuple[int, bool], ...] | None  # the parts a rule keeps: (index, spliced)
_Plan = tuple[int, str, int, str, _Kept]


class FastParser:
    """Lexes and parses with the tables of :func:`extract`, calling a transformer's rule methods."""

    def __init__(self, data: dict[str, Any], keywords: frozenset[str]) -> None:
        lex = data["lexer"]
        # A last alternative that takes any character keeps finditer from skipping what no
        # terminal matches: that character is a syntax error, and the fast path gives up.
        self._pattern = re.compile(lex["pattern"] + r"|(?P<__BAD>[\s\S])", lex["flags"])
        self._ignore = frozenset(lex["ignore"])
        self._newline = frozenset(lex["newline"])
        self._keywords = keywords
        self._start = {k: (v[0], v[1]) for k, v in data["start"].items()}
        self._rules = [
            _Rule(r["size"], r["origin"], r["callback"], r["expand1"],
                  None if r["include"] is None else tuple((i, bool(e)) for i, e in r["include"]))
            for r in data["rules"]
        ]
        self._states: list[dict[str, int]] = data["states"]
        self._dropped = frozenset(data["dropped"])
        self._plans: dict[type, list[_Plan]] = {}

    def _plan(self, cls: type) -> list[_Plan]:
        """Per rule of the table: its size, origin, how its value is made, its method, its kept parts."""
        plan = self._plans.get(cls)
        if plan is None:
            plan = []
            for rule in self._rules:
                method = getattr(cls, rule.callback, None)
                single = rule.size == 1 and rule.include is None
                if rule.origin.startswith("_"):
                    how = _WRAP if single else _EXPAND
                elif rule.expand1 and single:
                    how = _PASS
                else:
                    if method is None:
                        how = _TREE
                    elif getattr(method, "visit_wrapper", None) is not None:
                        if method.visit_wrapper.__name__ != "_vargs_meta":
                            raise TypeError(f"{cls.__name__}.{rule.callback}: only v_args(meta=True) here")
                        how = _META
                    else:
                        how = _PLAIN
                    if rule.expand1:
                        how += _EXPAND1
                plan.append((rule.size, rule.origin, how, rule.callback, rule.include))
            self._plans[cls] = plan
        return plan

    def _handlers(self, transformer: object) -> list[tuple[int, str, int, Any, _Kept]]:
        """The plan of the transformer's class with its methods bound to ``transformer``."""
        out = []
        for size, origin, how, callback, include in self._plan(type(transformer)):
            fn: Any = callback
            if how in (_META, _META + _EXPAND1):
                fn = types.MethodType(getattr(type(transformer), callback).base_func, transformer)
            elif how in (_PLAIN, _PLAIN + _EXPAND1):
                fn = getattr(transformer, callback)
            out.append((size, origin, how, fn, include))
        return out

    def parse(self, text: str, file: str, transformer: object, start: str = "start") -> Any:  # noqa: C901, PLR0912, PLR0915
        """The value the transformer makes of ``text``; raises FastPathFailed where Lark must decide.

        One loop lexes, shifts and reduces, with no call per token or per reduction but the
        rule methods. Positions travel on their own stack as ``(line, column, end_line,
        end_column)``; a token no rule keeps (punctuation) is never made into a Token, and a
        ?rule of one part (most reductions) only changes the state.
        """
        states = self._states
        handlers = self._handlers(transformer)
        start_state, end_state = self._start[start]
        state = start_state
        state_stack = [state]
        values: list[Any] = []
        places: list[tuple[int, int, int, int] | None] = []
        ignore, newline, keywords, dropped = self._ignore, self._newline, self._keywords, self._dropped
        line, line_start = 1, 0
        make_token, token_class = str.__new__, Token
        kind, value, tok, place = "", "", None, None
        try:
            for m in itertools.chain(self._pattern.finditer(text), (None,)):
                if m is None:
                    kind = "$END"
                else:
                    kind = m.lastgroup or ""
                    value = m.group()
                    pos = m.start()
                    if kind in ignore:
                        if kind in newline and "\n" in value:
                            line += value.count("\n")
                            line_start = pos + value.rindex("\n") + 1
                        continue
                    if kind == "NAME":
                        upper = value.upper()
                        if upper in keywords:
                            kind = upper
                    elif kind == "__BAD":
                        raise FastPathFailed
                    column = pos - line_start + 1
                    end_line, end_column = line, column + len(value)
                    if kind in newline and "\n" in value:
                        end_line = line + value.count("\n")
                        line_start = pos + value.rindex("\n") + 1
                        end_column = pos + len(value) - line_start + 1
                    place = (line, column, end_line, end_column)
                    if kind in dropped:
                        tok = None
                    else:
                        tok = make_token(token_class, value)
                        tok.type, tok.value, tok.start_pos, tok.end_pos = kind, value, pos, pos + len(value)
                        tok.line, tok.column = line, column
                        tok.end_line, tok.end_column = end_line, end_column
                    line = end_line
                while True:
                    action = states[state].get(kind)
                    if action is None:
                        raise FastPathFailed
                    if action >= 0:
                        if kind == "$END":
                            raise FastPathFailed
                        state = action
                        state_stack.append(state)
                        values.append(tok)
                        places.append(place)
                        break
                    # reduce: the rule's parts come off the stacks, its value goes on
                    size, origin, how, fn, include = handlers[~action]
                    if how >= _PASS:  # one part: it stands for a ?rule, or is spliced from a _rule
                        if how == _WRAP:
                            values[-1] = [values[-1]]
                        state = states[state_stack[-2]][origin]
                        if kind == "$END" and state == end_state:
                            return values[-1]
                        state_stack[-1] = state
                        continue
                    if size == 1:
                        raw = [values.pop()]
                        at = places.pop()
                        state_stack.pop()
                    elif size:
                        raw = values[-size:]
                        raw_places = places[-size:]
                        del values[-size:], places[-size:], state_stack[-size:]
                        first, last = raw_places[0], raw_places[-1]
                        if first is None:
                            first = next((p for p in raw_places if p is not None), None)
                        if last is None:
                            last = next((p for p in reversed(raw_places) if p is not None), None)
                        at = None if first is None or last is None else (first[0], first[1], last[2], last[3])
                    else:
                        raw, at = [], None
                    if include is None:
                        children = raw
                    else:
                        children = []
                        for i, expand in include:
                            if not expand:
                                children.append(raw[i])
                            elif children:
                                children.extend(raw[i])
                            else:  # a left-recursive list grows in place (as Lark's does)
                                children = raw[i]
                    if how == _EXPAND:
                        result: Any = children
                    elif how >= _EXPAND1 and len(children) == 1:
                        result = children[0]
                        if size > 1 and isinstance(result, token_class):  # a token keeps its place
                            at = next(p for v, p in zip(raw, raw_places, strict=True) if v is result)
                    elif how & 3 == _META:
                        result = fn(None if at is None else Span(file, *at), children)
                    elif how & 3 == _PLAIN:
                        result = fn(children)
                    else:
                        result = Tree(fn, children)
                    state = states[state_stack[-1]][origin]
                    if kind == "$END" and state == end_state:
                        return result
                    state_stack.append(state)
                    values.append(result)
                    places.append(at)
                if len(state_stack) > MAX_STACK:
                    raise FastPathFailed
        except FastPathFailed:
            raise
        except Exception as exc:  # a rule method's diagnostic (E132 …) or RecursionError: Lark decides
            raise FastPathFailed from exc
        raise FastPathFailed


def write_table(name: str, parser: Lark) -> Path:
    """Regenerate the shipped table of grammar ``name`` from its Lark ``parser``.

    Each front end's parser module does it for its grammar: ``python -m robolang.al.parser``
    and ``python -m robolang.aml.parser`` (this package is below the front ends).
    """
    path = parse_table_path(name)
    path.parent.mkdir(parents=True, exist_ok=True)
    data = extract(parser, name)
    path.write_text(json.dumps(data, separators=(",", ":"), ensure_ascii=False) + "\n", encoding="utf-8")
    return path
