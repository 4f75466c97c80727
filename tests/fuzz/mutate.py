"""A deterministic, seeded mutator over robolang's shipped inputs: every case is a command and its files.

Each case is built from ``random.Random(f"{seed}:{kind}:{index}")``, so one case can be rebuilt from
its seed, kind and index alone, whatever else was generated. A :class:`Case` names the robolang
arguments (``{dir}`` stands for the case's own fresh folder), the files to write there first, and how
to run it (in-process through ``robolang.cli.main`` or as a subprocess with a timeout).
"""

from __future__ import annotations

import random
import re
import subprocess
import sys
import tempfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
PROGRAMS = REPO / "programs"

#: Numbers that found bugs before: zero, signs, the ends of the float range, overflow to inf, NaN,
#: integers too long for a float, a Spanish decimal comma.
EXTREMES = ("0", "-1", "1e308", "-1e308", "1e999", "1e-308", "nan", "inf", "-inf", "9" * 400,
            "1e3,0", "0.0", "-0", "1e-320", "4e9", "-1e999", "1E+308", "0.000")
#: What a value of a cell file can become: extreme floats, wrong types, wrong list lengths.
TOML_VALUES = ("nan", "inf", "-inf", "-1", "0", "1e308", "-1e308", "1e400", "1e-320", '"text"', "true",
               "[]", "[1]", "[0]", "{}", "[1, 2, 3, 4, 5]", '["red", "green", "blue"]', "[nan, 0, 0]",
               "[inf, 0, 0]", "[[1, 2], [3]]", '{ xyz = "here" }', "1" + "0" * 400, '""')
#: Mesh and GDP paths that leave the cell's folder or are not files.
OUTSIDE_PATHS = ('"../../../../etc/passwd"', '"/etc/passwd"', '"/dev/zero"', '"../outside.gdp"',
                 '"/proc/self/status"', '"."', '"missing.obj"', '"/"', '"\\u0000.gdp"')
#: Unit words, swapped for one another (a length where a time is wanted, ...).
UNIT_WORDS = ("seconds", "inches", "deg", "lbs", "ounces", "cm", "mm", "rad", "sec", "oz", "grad")
NUMBER = re.compile(r"(?<![\w.])\d+(?:\.\d+)?(?:[eE][-+]?\d+)?(?![\w.])")
DECIMAL = re.compile(r"(?<![\w.])(\d+)\.(\d+)(?![\w.])")
TOKEN = re.compile(r"[A-Za-z_][\w]*|\d+(?:\.\d+)?|[^\w\s]")
IDENT = re.compile(r"(?<![\w])[a-z_][a-z_0-9]{2,}(?![\w])", re.IGNORECASE)

Files = tuple[tuple[str, bytes], ...]


@dataclass(frozen=True)
class Case:
    """One fuzz case: run ``robolang ARGV`` in a fresh folder holding ``files``."""

    kind: str  # al, aml, task, gdp, cell, csv, cli, run-al, run-aml, run-task
    label: str  # what was done, for the report: "al transfer.al: replace-number, delete-line"
    argv: tuple[str, ...]  # robolang's arguments; "{dir}" is replaced by the case's folder
    files: Files = ()  # (path relative to the folder, content) written before the run
    mode: str = "inprocess"  # "inprocess" (robolang.cli.main) or "subprocess" (python -m robolang)
    timeout: float = 30.0
    report: str | None = None  # the --report file (relative) when the case asks for one
    expect: tuple[int, ...] = field(default=())  # regression cases: the allowed exit codes


# ------------------------------------------------------------------------------ the inputs


def _rel(path: Path) -> str:
    return path.relative_to(REPO).as_posix()


@cache
def sources(kind: str) -> tuple[Path, ...]:
    """The shipped input files of one kind (al, aml, task, gdp, cell)."""
    patterns = {
        "al": ("al/**/*.al",), "aml": ("aml/**/*.aml",), "task": ("task/*.task",),
        "gdp": ("gdp/*.gdp", "cells/*.gdp"), "cell": ("cells/*.toml",),
    }[kind]
    found = sorted({p for pattern in patterns for p in PROGRAMS.glob(pattern)})
    return tuple(found)


def _text(path: Path) -> str:
    return path.read_text(encoding="utf-8")


#: The cell each shipped program runs in (the others use the language's default cell).
PROGRAM_CELLS = {"tornillo.al": "tornillo", "peg_in_hole.aml": "peg_in_hole", "mesa.al": "tornillo",
                 "bloque.al": "tornillo", "barrido.al": "tornillo"}


def _siblings(path: Path, exclude: str) -> Files:
    """The other files of a program's folder (REQUIRE reaches them), as written beside the mutant."""
    out = []
    for other in sorted(path.parent.iterdir()):
        if other.is_file() and other.name != exclude and other.suffix in (".al", ".aml", ".gdp"):
            out.append((other.name, other.read_bytes()))
    return tuple(out)


def trajectory_csv(folder: Path | None = None) -> bytes:
    """A joint log of transfer.al in the default cell, written by ``robolang run --trajectory``."""
    return _trajectory_csv(str(folder) if folder is not None else "")


@cache
def _trajectory_csv(folder: str) -> bytes:
    with tempfile.TemporaryDirectory(prefix="robolang-fuzz-csv-", dir=folder or None) as tmp:
        out = Path(tmp) / "t.csv"
        subprocess.run(
            [sys.executable, "-m", "robolang", "run", str(PROGRAMS / "al" / "transfer.al"), "--backend",
             "kinematic", "--trajectory", str(out)],
            check=True, capture_output=True, timeout=120, cwd=tmp,
        )
        return out.read_bytes()


# ------------------------------------------------------------------------------ text mutations


def _spans(pattern: re.Pattern[str], text: str) -> list[tuple[int, int]]:
    return [m.span() for m in pattern.finditer(text)]


def _replace_at(text: str, start: int, end: int, new: str) -> str:
    return text[:start] + new + text[end:]


def replace_number(rng: random.Random, text: str) -> str:
    spans = _spans(NUMBER, text)
    if not spans:
        return insert_line(rng, text, rng.choice(EXTREMES))
    start, end = rng.choice(spans)
    return _replace_at(text, start, end, rng.choice(EXTREMES))


def replace_all_numbers(rng: random.Random, text: str) -> str:
    value = rng.choice(EXTREMES)
    return NUMBER.sub(value, text)


def _tokens(text: str) -> list[tuple[int, int]]:
    return _spans(TOKEN, text)


def delete_token(rng: random.Random, text: str) -> str:
    spans = _tokens(text)
    if not spans:
        return text
    start, end = rng.choice(spans)
    return _replace_at(text, start, end, "")


def duplicate_token(rng: random.Random, text: str) -> str:
    spans = _tokens(text)
    if not spans:
        return text
    start, end = rng.choice(spans)
    return _replace_at(text, start, end, text[start:end] + " " + text[start:end])


def swap_tokens(rng: random.Random, text: str) -> str:
    spans = _tokens(text)
    if len(spans) < 2:
        return text
    a, b = sorted(rng.sample(spans, 2))
    return text[:a[0]] + text[b[0]:b[1]] + text[a[1]:b[0]] + text[a[0]:a[1]] + text[b[1]:]


def _lines(text: str) -> list[str]:
    return text.splitlines(keepends=True) or [""]


def delete_line(rng: random.Random, text: str) -> str:
    lines = _lines(text)
    del lines[rng.randrange(len(lines))]
    return "".join(lines)


def duplicate_line(rng: random.Random, text: str) -> str:
    lines = _lines(text)
    i = rng.randrange(len(lines))
    lines.insert(i, lines[i] if lines[i].endswith("\n") else lines[i] + "\n")
    return "".join(lines)


def swap_lines(rng: random.Random, text: str) -> str:
    lines = _lines(text)
    if len(lines) < 2:
        return text
    i, j = rng.sample(range(len(lines)), 2)
    lines[i], lines[j] = lines[j], lines[i]
    return "".join(lines)


def insert_line(rng: random.Random, text: str, line: str) -> str:
    lines = _lines(text)
    i = rng.randrange(len(lines) + 1)
    lines.insert(i, line + "\n")
    if i > 0 and not lines[i - 1].endswith("\n"):
        lines[i - 1] += "\n"
    return "".join(lines)


def truncate(rng: random.Random, text: str) -> str:
    return text[: rng.randrange(len(text) + 1)]


def long_identifier(rng: random.Random, text: str) -> str:
    spans = _spans(IDENT, text)
    name = "a" * 40_000 + rng.choice(("", "b", "_1"))
    if not spans:
        return insert_line(rng, text, name)
    start, end = rng.choice(spans)
    if rng.random() < 0.5:  # every occurrence: the program may still check
        word = text[start:end]
        return re.sub(rf"(?<![\w]){re.escape(word)}(?![\w])", name, text)
    return _replace_at(text, start, end, name)


def nul_byte(rng: random.Random, text: str) -> str:
    i = rng.randrange(len(text) + 1)
    return text[:i] + "\x00" + text[i:]


def decimal_comma(rng: random.Random, text: str) -> str:
    spans = list(DECIMAL.finditer(text))
    if not spans:
        return replace_number(rng, text)
    if rng.random() < 0.5:
        return DECIMAL.sub(r"\1,\2", text)
    m = rng.choice(spans)
    return _replace_at(text, m.start(), m.end(), f"{m.group(1)},{m.group(2)}")


def unit_swap(rng: random.Random, text: str) -> str:
    present = [u for u in UNIT_WORDS if re.search(rf"\b{u}\b", text)]
    if not present:
        return replace_number(rng, text)
    old = rng.choice(present)
    new = rng.choice([u for u in UNIT_WORDS if u != old])
    spans = [m.span() for m in re.finditer(rf"\b{old}\b", text)]
    if rng.random() < 0.5:
        return re.sub(rf"\b{old}\b", new, text)
    start, end = rng.choice(spans)
    return _replace_at(text, start, end, new)


def splice(rng: random.Random, text: str, kind: str) -> str:
    """A line from another shipped program (of the same language, or any) inserted somewhere."""
    pool = sources(kind) if kind in ("al", "aml", "task", "gdp") and rng.random() < 0.7 else (
        *sources("al"), *sources("aml"), *sources("task"), *sources("gdp"))
    donor = _lines(_text(rng.choice(pool)))
    start = rng.randrange(len(donor))
    chunk = "".join(donor[start : start + rng.choice((1, 1, 2, 5))]).rstrip("\n")
    return insert_line(rng, text, chunk)


def deep_nesting(rng: random.Random, text: str, kind: str) -> str:
    """Thousands of nested IF … THEN, BEGIN … END or parentheses, inserted as one statement."""
    n = rng.choice((300, 1000, 3000, 5000))
    shape = rng.choice(("if", "begin", "paren"))
    if kind == "al":
        inner = {"if": "IF 1 < 2 THEN " * n + 'PRINT("x");',
                 "begin": "BEGIN " * n + 'PRINT("x")' + " END" * n + ";",
                 "paren": "deep ← " + "(" * n + "1" + ")" * n + ";"}[shape]
    elif kind == "aml":
        inner = {"if": "IF 1 EQ 1 THEN " * n + "PRINT('x');",
                 "begin": "BEGIN " * n + "PRINT('x');" + " END;" * n,
                 "paren": "DEEP = " + "(" * n + "1" + ")" * n + ";"}[shape]
    elif kind == "gdp":
        inner = "CALL TRANSLATE(<<Bloque1>>, " + "(" * n + "1" + ")" * n + ", 0, 0);"
    else:  # task
        inner = "STATE Z: " + "(" * n + "Bloque1_cara1 AGAINST Mesa" + ")" * n + ";"
    return insert_line(rng, text, inner)


TextMutation = Callable[[random.Random, str], str]
TEXT_MUTATIONS: dict[str, TextMutation] = {
    "replace-number": replace_number, "replace-all-numbers": replace_all_numbers,
    "delete-token": delete_token, "duplicate-token": duplicate_token, "swap-tokens": swap_tokens,
    "delete-line": delete_line, "duplicate-line": duplicate_line, "swap-lines": swap_lines,
    "truncate": truncate, "long-identifier": long_identifier, "nul-byte": nul_byte,
    "decimal-comma": decimal_comma, "unit-swap": unit_swap,
}
#: How often each mutation is picked (numbers, the richest source of bugs, most often).
#: Deep nesting is rarer: its cases run as subprocesses (a C stack overflow must not take the fuzzer down).
WEIGHTS = {"replace-number": 12, "replace-all-numbers": 2, "delete-token": 6, "duplicate-token": 4,
           "swap-tokens": 4, "delete-line": 4, "duplicate-line": 4, "swap-lines": 2, "truncate": 4,
           "long-identifier": 2, "nul-byte": 2, "decimal-comma": 4, "unit-swap": 4, "splice": 4,
           "deep-nesting": 1, "invalid-utf8": 2}
#: Mutations that stop a file from reaching the run-time (used less for run cases).
RUN_WEIGHTS = {"replace-number": 10, "decimal-comma": 1, "unit-swap": 2, "duplicate-line": 2,
               "delete-line": 1, "splice": 1, "extreme-statement": 5}


def _pick(rng: random.Random, weights: dict[str, int]) -> str:
    names = sorted(weights)
    return rng.choices(names, weights=[weights[n] for n in names])[0]


def invalid_utf8(rng: random.Random, data: bytes) -> bytes:
    i = rng.randrange(len(data) + 1)
    return data[:i] + rng.choice((b"\xff", b"\xc3(", b"\xed\xa0\x80", b"\xf8\x88\x80\x80\x80", b"\x80")) \
        + data[i:]


def extreme_statement(rng: random.Random, text: str, kind: str) -> str:
    """A statement with an extreme number where the run-time meets it: PAUSE, DURATION, SPEED, ..."""
    x = rng.choice(EXTREMES)
    if kind == "al":
        stmt = rng.choice((
            f"PAUSE {x}*seconds;", f"MOVE barm TO bpark WITH DURATION = {x}*seconds;",
            f"MOVE barm TO bpark WITH DEPARTURE = {x}*zhat*inches;",
            f"MOVE barm TO ⊗ + {x}*zhat*inches;", f"OPEN bhand TO {x}*inches;",
            f"CASE {x} OF BEGIN PRINT(\"a\"); PRINT(\"b\"); END;", f"SPEED_FACTOR ← {x};",
            f"MOVE barm TO bpark WITH SPEED_FACTOR = {x};", f"PRINT({x});",
            f"MOVE barm TO FRAME(ROT(zhat, {x}*deg), VECTOR({x}, 0, 0)*inches);",
            f"FOR fz ← 1 STEP {x} UNTIL 3 DO PRINT(fz);",
        ))
        lines = _lines(text)
        # after the first BEGIN line, so that the statement is inside the program
        at = next((i + 1 for i, line in enumerate(lines) if line.lstrip().upper().startswith("BEGIN")), 0)
        lines.insert(at, stmt + "\n")
        return "".join(lines)
    stmt = rng.choice((f"SPEED({x});", f"MOVE(1, {x});", f"DMOVE(<1, 2>, <{x}, 0>);", f"MOVE(GRIPPER, {x});",
                       f"DISPLAY({x});", f"MOVE(<1,2,3>, <{x}, {x}, {x}>);"))
    return insert_line(rng, text, stmt)


def mutate_program(rng: random.Random, data: bytes, kind: str, weights: dict[str, int]) -> tuple[bytes, str]:
    """Apply one to three mutations; returns the new bytes and the mutations' names."""
    text = data.decode("utf-8")
    done: list[str] = []
    raw: bytes | None = None
    for _ in range(rng.choice((1, 1, 1, 2, 3))):
        name = _pick(rng, weights)
        done.append(name)
        if name == "invalid-utf8":
            raw = invalid_utf8(rng, (text if raw is None else raw.decode("utf-8", "surrogateescape"))
                               .encode("utf-8", "surrogateescape"))
            text = raw.decode("utf-8", "surrogateescape")
            continue
        if name == "splice":
            text = splice(rng, text, kind)
        elif name == "deep-nesting":
            text = deep_nesting(rng, text, kind)
        elif name == "extreme-statement":
            text = extreme_statement(rng, text, kind)
        else:
            text = TEXT_MUTATIONS[name](rng, text)
    return text.encode("utf-8", "surrogateescape"), ", ".join(done)


# ------------------------------------------------------------------------------ cases


def _quick(kind: str) -> tuple[Path, ...]:
    """The shipped files of a kind, without the tasks with a wall (their planning takes seconds)."""
    return tuple(s for s in sources(kind) if not (kind == "task" and "muro" in s.name))


def _rng(seed: int, kind: str, index: int) -> random.Random:
    return random.Random(f"{seed}:{kind}:{index}")


def front_end_case(seed: int, index: int) -> Case:
    """Check (AL, AML), model (GDP) or synth (task) of a mutated shipped file, in-process."""
    rng = _rng(seed, "front", index)
    kind = rng.choices(("al", "aml", "gdp", "task"), weights=(5, 3, 2, 1))[0]
    source = rng.choice(_quick(kind))
    data, done = mutate_program(rng, source.read_bytes(), kind, WEIGHTS)
    name = source.name
    files = (*_siblings(source, name), (name, data))
    if kind in ("al", "aml"):
        extra = rng.choice(((), (), ("--json",), ("--ir",), ("--strict",)))
        argv: tuple[str, ...] = ("check", f"{{dir}}/{name}", *extra)
    elif kind == "gdp":
        argv = ("model", f"{{dir}}/{name}", *rng.choice(((), ("--json",), ("--faces",))))
    else:
        argv = ("synth", f"{{dir}}/{name}", "-o", "{dir}/out.al")
    deep = "deep-nesting" in done
    # deep nesting may overflow the C stack: a subprocess, so that a crash is seen, not suffered
    return Case(kind, f"{_rel(source)}: {done}", argv, files,
                mode="subprocess" if deep else "inprocess", timeout=60.0 if kind == "task" else 30.0)


def run_case(seed: int, index: int) -> Case:
    """Robolang run of a mutated AL/AML program (or task) on the kinematic backend, as a subprocess."""
    rng = _rng(seed, "run", index)
    kind = rng.choices(("al", "aml", "task"), weights=(6, 3, 1))[0]
    source = rng.choice(_quick(kind))
    weights = {k: v for k, v in RUN_WEIGHTS.items() if kind != "task" or k != "extreme-statement"}
    data, done = mutate_program(rng, source.read_bytes(), kind, weights)
    name = source.name
    files = (*_siblings(source, name), (name, data))
    argv = ["run", f"{{dir}}/{name}", "--backend", "kinematic", "--max-sim-time", "20",
            "--report", "{dir}/r.json"]
    if name in PROGRAM_CELLS:
        argv += ["--cell", PROGRAM_CELLS[name]]
    if rng.random() < 0.05:
        argv[3] = "bullet"
    return Case(f"run-{kind}", f"{_rel(source)}: {done}", tuple(argv), files, mode="subprocess",
                timeout=120.0, report="r.json")


# --- cells

#: A short program per cell (by the cell's arm names), run after loading the mutated cell.
CELL_PROGRAM_AL = b'BEGIN\n  MOVE barm TO bpark;\n  OPEN bhand TO 1*inches;\n  PAUSE 0.5*seconds;\nEND\n'
CELL_PROGRAM_AML = b"MOVE(<1, 2>, <10, 10>);\nMOVE(GRIPPER, 0.5);\n"
TOML_ASSIGN = re.compile(r"^(\s*)([A-Za-z_][\w.]*)(\s*=\s*)(.+?)(\s*(?:#.*)?)$")


def _toml_assignments(lines: list[str]) -> list[int]:
    return [i for i, line in enumerate(lines) if TOML_ASSIGN.match(line.rstrip("\n"))]


def mutate_cell(rng: random.Random, text: str) -> tuple[str, str]:
    """One to three mutations of a cell file's text; returns the text and their names."""
    done: list[str] = []
    for _ in range(rng.choice((1, 1, 2, 3))):
        lines = _lines(text)
        assigns = _toml_assignments(lines)
        op = rng.choices(
            ("number", "value", "list-length", "duplicate-name", "duplicate-block", "path", "inline-number",
             "head", "hole-at", "color", "delete-line", "duplicate-line", "truncate", "nul-byte"),
            weights=(6, 5, 3, 2, 1, 2, 3, 1, 1, 1, 2, 1, 1, 1))[0]
        done.append(op)
        if op == "number":
            spans = [m.span() for m in NUMBER.finditer(text) if not _in_comment(text, m.start())]
            if spans:
                start, end = rng.choice(spans)
                text = _replace_at(text, start, end, rng.choice(TOML_VALUES[:9]))
        elif op == "inline-number":  # every number of one line (a whole xyz, a whole size)
            if assigns:
                i = rng.choice(assigns)
                lines[i] = NUMBER.sub(rng.choice(("nan", "inf", "-1", "0", "1e308")), lines[i])
                text = "".join(lines)
        elif op == "value" and assigns:
            i = rng.choice(assigns)
            m = TOML_ASSIGN.match(lines[i].rstrip("\n"))
            assert m is not None
            lines[i] = f"{m.group(1)}{m.group(2)}{m.group(3)}{rng.choice(TOML_VALUES)}{m.group(5)}\n"
            text = "".join(lines)
        elif op == "list-length":
            lists = list(re.finditer(r"\[([^\[\]\n]*)\]", text))
            lists = [m for m in lists if not _in_comment(text, m.start()) and "," in m.group(1)]
            if lists:
                m = rng.choice(lists)
                items = m.group(1).split(",")
                items = items[:-1] if rng.random() < 0.5 else [*items, items[-1]]
                text = _replace_at(text, m.start(1), m.end(1), ",".join(items))
        elif op == "duplicate-name":
            names = re.findall(r'^name = "([^"]+)"', text, re.MULTILINE)
            spans = [m.span(1) for m in re.finditer(r'^name = "([^"]+)"', text, re.MULTILINE)]
            if len(spans) >= 2:
                start, end = rng.choice(spans[1:])
                text = _replace_at(text, start, end, rng.choice(names))
        elif op == "duplicate-block":
            blocks = [m.start() for m in re.finditer(r"^\[\[", text, re.MULTILINE)]
            if blocks:
                k = rng.randrange(len(blocks))
                end = blocks[k + 1] if k + 1 < len(blocks) else len(text)
                block = text[blocks[k]:end]
                text = text[:end] + block + text[end:]
        elif op == "path":
            paths = re.finditer(r'^(?:file|mesh|collision)\s*=\s*("[^"]*")', text, re.MULTILINE)
            spans = [m.span(1) for m in paths]
            new = rng.choice(OUTSIDE_PATHS)
            if spans:
                start, end = rng.choice(spans)
                text = _replace_at(text, start, end, new)
            else:  # a mesh body that points outside
                text += (f'\n[[body]]\nname = "fuzzmesh"\nshape = "mesh"\nfile = {new}\n'
                         "at = { xyz = [1, 1, 1] }\n")
        elif op == "head":
            value = rng.choice(("-1", "nan", "0", "inf", "1e308", '"x"'))
            text += (f'\n[[body]]\nname = "fuzzbolt"\nshape = "cylinder"\nsize = [0.5, 1.0]\n'
                     f"head = {{ diameter = {value}, length = 0.5 }}\nat = {{ xyz = [1, 1, 0.5] }}\n")
        elif op == "hole-at":
            value = rng.choice(("[0]", "[nan, 0]", "[0, 0, 0]", "[inf, inf]", '["a", "b"]', "[]"))
            text += (f'\n[[body]]\nname = "fuzzblock"\nshape = "block_with_hole"\nsize = [3, 3, 3]\n'
                     f"hole = {{ diameter = 0.6, depth = 1.5, at = {value} }}\n"
                     "at = { xyz = [2, 2, 1.5] }\n")
        elif op == "color":
            spans = [m.span(1) for m in re.finditer(r"^color\s*=\s*(\[[^\]]*\])", text, re.MULTILINE)]
            value = rng.choice(('["red", "green", "blue"]', "[nan, 0, 0]", "[2, -1, 0]", "[1]", '"red"'))
            if spans:
                start, end = rng.choice(spans)
                text = _replace_at(text, start, end, value)
        elif op == "delete-line":
            text = delete_line(rng, text)
        elif op == "duplicate-line":
            text = duplicate_line(rng, text)
        elif op == "truncate":
            text = truncate(rng, text)
        elif op == "nul-byte":
            text = nul_byte(rng, text)
    return text, ", ".join(done)


def _in_comment(text: str, pos: int) -> bool:
    line_start = text.rfind("\n", 0, pos) + 1
    return "#" in text[line_start:pos]


def _cell_support() -> Files:
    """The files beside the shipped cells (GDP models) that the mutated cell may refer to."""
    folder = PROGRAMS / "cells"
    return tuple((p.name, p.read_bytes()) for p in sorted(folder.glob("*.gdp")))


def cell_case(seed: int, index: int) -> Case:
    """Robolang run of a short program in a mutated cell file, as a subprocess."""
    rng = _rng(seed, "cell", index)
    source = rng.choice(sources("cell"))
    text, done = mutate_cell(rng, _text(source))
    data = text.encode("utf-8")
    if rng.random() < 0.08:
        data = invalid_utf8(rng, data)
        done += ", invalid-utf8"
    aml = "rs1" in _text(source) and "robot = \"rs1\"" in _text(source)
    program = ("p.aml", CELL_PROGRAM_AML) if aml else ("p.al", CELL_PROGRAM_AL)
    backend = "bullet" if rng.random() < 0.2 else "kinematic"
    argv = ("run", f"{{dir}}/{program[0]}", "--cell", f"{{dir}}/{source.name}", "--backend", backend,
            "--max-sim-time", "20")
    files = (*_cell_support(), (source.name, data), program)
    return Case("cell", f"{_rel(source)}: {done}", argv, files, mode="subprocess", timeout=120.0)


# --- trajectories


def mutate_csv(rng: random.Random, text: str) -> tuple[str, str]:
    """Bad times (1e308, nan, going back), bad values, a broken header or row."""
    lines = text.splitlines(keepends=True)
    header, rows = lines[0], lines[1:]
    done: list[str] = []
    for _ in range(rng.choice((1, 1, 2))):
        op = rng.choice(("time", "time", "non-monotonic", "value", "header", "short-row", "long-row",
                         "truncate", "only-header", "empty", "duplicate-row", "nul-byte", "decimal-comma"))
        done.append(op)
        if not rows and op not in ("header", "empty"):
            continue
        k = rng.randrange(len(rows)) if rows else 0
        if op == "time":
            cells = rows[k].split(",")
            cells[0] = rng.choice(("1e308", "nan", "inf", "-1", "-inf", "1e999", "", "x", "9" * 400))
            rows[k] = ",".join(cells)
        elif op == "non-monotonic" and len(rows) > 2:
            j = rng.randrange(len(rows))
            rows[k], rows[j] = rows[j], rows[k]
        elif op == "value":
            cells = rows[k].rstrip("\n").split(",")
            c = rng.randrange(1, len(cells))
            cells[c] = rng.choice(("nan", "inf", "1e308", "-1e308", "", "x", "1e999", "9" * 400))
            rows[k] = ",".join(cells) + "\n"
        elif op == "header":
            names = header.rstrip("\n").split(",")
            c = rng.randrange(len(names))
            names[c] = rng.choice(("", "zarm.q1_rad", names[c] + "x", "t_s", names[max(c - 1, 0)],
                                   "a" * 40_000))
            if rng.random() < 0.3:
                del names[c]
            header = ",".join(names) + "\n"
        elif op == "short-row":
            cells = rows[k].rstrip("\n").split(",")
            rows[k] = ",".join(cells[: rng.randrange(len(cells))]) + "\n"
        elif op == "long-row":
            rows[k] = rows[k].rstrip("\n") + ",0,0\n"
        elif op == "truncate":
            rows = rows[: rng.randrange(len(rows))]
            if rows and rng.random() < 0.5:
                rows[-1] = rows[-1][: rng.randrange(len(rows[-1]))]
        elif op == "only-header":
            rows = []
        elif op == "empty":
            header, rows = "", []
        elif op == "duplicate-row":
            rows.insert(k, rows[k])
        elif op == "nul-byte":
            rows[k] = nul_byte(rng, rows[k])
        elif op == "decimal-comma":
            rows[k] = rows[k].replace(".", ",", 1)
    return header + "".join(rows), ", ".join(done)


def csv_case(seed: int, index: int, csv: bytes) -> Case:
    """Robolang replay of a mutated joint log (default cell), as a subprocess."""
    rng = _rng(seed, "csv", index)
    text, done = mutate_csv(rng, csv.decode("utf-8"))
    backend = "bullet" if rng.random() < 0.1 else "kinematic"
    argv = ("replay", "{dir}/t.csv", "--backend", backend, "--report", "{dir}/r.json")
    return Case("csv", f"transfer.al's trajectory: {done}", argv, (("t.csv", text.encode("utf-8")),),
                mode="subprocess", timeout=120.0, report="r.json")


# --- command-line arguments

BAD_NUMBERS = ("nan", "inf", "-inf", "1e308", "-1e308", "1e999", "abc", "", "1e-308", "9" * 400, "1,5",
               "0x10", "--", "1e3,0", "−5")
GOOD_Q = ("0", "-45", "180", "0", "45", "0")
GOOD_POSE = ("400", "100", "300", "180", "0", "0")
GOOD_MATRIX = ("1", "0", "0", "400", "0", "-1", "0", "100", "0", "0", "-1", "300", "0", "0", "0", "1")
UNWRITABLE = ("/proc/x", "/proc/nope/x", "/nonexistent-folder/x", "{dir}", "{dir}/")


def _with_bad(rng: random.Random, values: Sequence[str]) -> list[str]:
    out = list(values)
    for _ in range(rng.choice((1, 1, 2))):
        out[rng.randrange(len(out))] = rng.choice(BAD_NUMBERS)
    return out


def cli_case(seed: int, index: int) -> Case:
    """A bad command line: bad numbers, missing files, folders, unwritable outputs, unknown options."""
    rng = _rng(seed, "cli", index)
    al = str(PROGRAMS / "al" / "foo.al")
    gdp = str(PROGRAMS / "gdp" / "bloques.gdp")
    task = str(PROGRAMS / "task" / "bloques.task")
    bad_path = rng.choice(("{dir}/missing.al", "{dir}", "/dev/null", "/proc", "{dir}/dir.al",
                           "/etc/shadow", "", "-", "{dir}/x\udcff.al"))
    sub = rng.choice(("/proc/x", "/proc/nope/x", "/nonexistent-folder/x", "{dir}/dir", "{dir}/x"))
    choice = rng.choice(("fk", "fk-count", "ik-pose", "ik-matrix", "ik-near", "ik-euler", "ik-config",
                         "robot-file", "check-path", "model-path", "synth-out", "model-obj", "urdf-out",
                         "unknown-option", "run-output", "run-option", "run-path", "replay-path"))
    files: Files = (("dir.al/keep", b""), ("dir/keep", b""), ("bad.toml", b"name = [\n"),
                    ("x.toml", b'name = "x"\ndof = nan\n'))
    mode = "inprocess"
    report = None
    argv: list[str]
    if choice == "fk":
        argv = ["fk", rng.choice(("puma560", "rs1", "stanford")), *_with_bad(rng, GOOD_Q)]
    elif choice == "fk-count":
        argv = ["fk", "puma560", *GOOD_Q[: rng.randrange(7)], *rng.choice(((), ("1", "2")))]
    elif choice == "ik-pose":
        argv = ["ik", "puma560", "--pose", *_with_bad(rng, GOOD_POSE)]
    elif choice == "ik-euler":
        argv = ["ik", "puma560", "--euler", *_with_bad(rng, GOOD_POSE)]
    elif choice == "ik-matrix":
        values = list(GOOD_MATRIX)
        if rng.random() < 0.5:
            values = _with_bad(rng, values)
        else:  # a matrix that is not a rigid transform
            values[rng.randrange(12)] = rng.choice(("2", "0", "1e308", "-1"))
        argv = ["ik", "puma560", "--matrix", *values]
    elif choice == "ik-near":
        argv = ["ik", "puma560", "--pose", *GOOD_POSE, "--near", *_with_bad(rng, GOOD_Q)]
    elif choice == "ik-config":
        argv = ["ik", "puma560", "--pose", *GOOD_POSE, "--config",
                rng.choice(("", ",", "LEFTY,RIGHTY", "x" * 40_000, "LEFTY,,", "\x00"))]
    elif choice == "robot-file":
        model = rng.choice(("{dir}/bad.toml", "{dir}/x.toml", "{dir}/missing.toml", "{dir}", "/dev/null",
                            "nosuchrobot"))
        argv = [rng.choice(("fk", "urdf")), model]
        if argv[0] == "fk":
            argv += list(GOOD_Q)
    elif choice == "check-path":
        argv = ["check", bad_path, *rng.choice(((), ("--dialect", "al"), ("--json",)))]
    elif choice == "model-path":
        argv = ["model", bad_path.replace(".al", ".gdp")]
    elif choice == "synth-out":
        argv = ["synth", task, "-o", sub + ".al"]
    elif choice == "model-obj":
        argv = ["model", gdp, "--obj", sub]
    elif choice == "urdf-out":
        argv = ["urdf", "puma560", "-o", sub + ".urdf"]
    elif choice == "unknown-option":
        argv = [rng.choice(("check", "fk", "ik", "model", "synth", "run", "replay", "nosuchcommand")),
                rng.choice(("--frobnicate", "-x", "--json=3", "--max-sim-time"))]
    elif choice == "run-output":
        option, suffix = rng.choice((("--report", ".json"), ("--trajectory", ".csv"), ("--save", ".rrd")))
        argv = ["run", al, "--backend", "kinematic", option, sub + suffix]
        mode = "subprocess"
    elif choice == "run-option":
        argv = ["run", al, "--backend", "kinematic", "--report", "{dir}/r.json", *rng.choice((
            ("--max-sim-time", rng.choice(BAD_NUMBERS)),
            ("--tick-hz", rng.choice(("0", "1e9", "nan", "0.5"))),
            ("--camera", "nan", "0", "1"), ("--camera", "0", "0", "-1"), ("--fps", "0"),
            ("--without", "nosuchbody"), ("--cell", "nosuchcell"), ("--cell", "{dir}/bad.toml"),
            ("--cell", "{dir}"), ("--robot", "nosuchrobot"), ("--answer", "\x00"), ("--dialect", "aml"),
        ))]
        mode, report = "subprocess", "r.json"
    elif choice == "run-path":
        argv = ["run", bad_path, "--backend", "kinematic", "--max-sim-time", "5"]
        mode = "subprocess"
    else:
        cell = rng.choice(((), ("--cell", "nosuchcell"), ("--cell", "{dir}/bad.toml")))
        argv = ["replay", rng.choice(("{dir}/missing.csv", "{dir}", "/dev/null", "{dir}/bad.toml")),
                "--backend", "kinematic", *cell]
        mode = "subprocess"
    return Case("cli", f"cli {choice}", tuple(argv), files, mode=mode, timeout=60.0, report=report)


# ------------------------------------------------------------------------------ batches


def cases(seed: int, counts: dict[str, int], csv: bytes | None = None) -> list[Case]:
    """``counts`` cases of each group: front (in-process), run, cell, csv, cli."""
    out: list[Case] = []
    out += [front_end_case(seed, i) for i in range(counts.get("front", 0))]
    out += [run_case(seed, i) for i in range(counts.get("run", 0))]
    out += [cell_case(seed, i) for i in range(counts.get("cell", 0))]
    if counts.get("csv", 0):
        data = csv if csv is not None else trajectory_csv()
        out += [csv_case(seed, i, data) for i in range(counts["csv"])]
    out += [cli_case(seed, i) for i in range(counts.get("cli", 0))]
    return out
