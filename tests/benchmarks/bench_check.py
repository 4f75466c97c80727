"""Front-end benchmark for issue #19 (not run by CI): parse + check speed against bare Lark.

Run: ``.venv/bin/python tests/benchmarks/bench_check.py [--quick]`` (``--quick`` leaves out the
100k-line points of the scaling fit and the 1M-token point).

Generated programs, both styles of the issue:

* dense: 10k lines of ``p ← FRAME(ROT(Z, …), VECTOR(…)*inches) * TRANS(ROT(X, …), zhat*inches);``
  (41 tokens a line);
* short: ``x ← 0;`` then 10k lines of ``x ← x + 1;`` (6 tokens a line);
* AML: the same two styles in AML (``p = <…> + <…> * 2;``, ``x = x + 1;``), reported beside.

Each figure is printed next to its target; the script exits 1 when one is missed by more than
:data:`SLACK`. "check / bare Lark" divides the time of :func:`robolang.al.check_text` (parse,
nodes, checker) by the time Lark takes only to parse the same text into a tree with the same
options (``propagate_positions``, the keyword callback), measured in the same run, both with
the garbage collector paused as the front end pauses it. Times are the best of a few runs
(this VM's speed wanders by ±40 %; see timing.py) and the load average is printed with them.
"""

from __future__ import annotations

import gc
import math
import os
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

from timing import best_and_median_seconds  # sibling module: run as a script

from robolang import aml
from robolang.al import check_text
from robolang.al.parser import al_parser, fast_parser
from robolang.aml.parser import aml_parser

REPO = Path(__file__).resolve().parents[2]

#: How far a figure may miss its target before the script fails (20 %).
SLACK = 0.20

TOKENS_PER_SECOND = 100_000  # parse + check, both styles
SHORT_10K_SECONDS = 0.6  # 10k lines of x ← x + 1
RATIO = 1.2  # check / bare Lark parse
PROCESS_SECONDS = 0.4  # robolang check of a small file, a fresh process
EXPONENT = 1.0  # time ∝ lines^exponent from 1k to 100k lines


def dense_al(lines: int) -> str:
    """``lines`` lines of frame arithmetic, 41 tokens each."""
    return "".join(
        f"p{i % 50} ← FRAME(ROT(Z, {i % 90}*deg), VECTOR({i % 7}, 20, 30)*inches)"
        f" * TRANS(ROT(X, 90*deg), zhat*inches);\n"
        for i in range(lines)
    )


def short_al(lines: int) -> str:
    """``x ← 0;`` and ``lines - 1`` increments."""
    return "x ← 0;\n" + "x ← x + 1;\n" * (lines - 1)


def dense_aml(lines: int) -> str:
    """AML aggregates and arithmetic, about as dense as :func:`dense_al`."""
    return "".join(
        f"p{i % 50} = <{i % 7}, 20, 30> + <0, 0, 0.75> * 2 - <1, {i % 9}, 1> * SQRT(4);\n"
        for i in range(lines)
    )


def short_aml(lines: int) -> str:
    """``x = 0;`` and ``lines - 1`` increments."""
    return "x = 0;\n" + "x = x + 1;\n" * (lines - 1)


def tokens_of(text: str, dialect: str = "al") -> int:
    """The number of tokens the parser sees in ``text``."""
    parser = al_parser() if dialect == "al" else aml_parser()
    return sum(1 for _ in parser.lex(text))


def _paused(fn: Callable[[], object]) -> Callable[[], object]:
    def run() -> object:
        gc.disable()
        try:
            return fn()
        finally:
            gc.enable()

    return run


def _best(fn: Callable[[], object], repeats: int) -> float:
    best, _ = best_and_median_seconds(fn, repeats=repeats)
    return best


class Report:
    """Rows of "what, target, measured, verdict"; failed when a figure misses by more than SLACK."""

    def __init__(self) -> None:
        self.failed: list[str] = []

    def row(self, what: str, target: str, measured: str, ok: bool | None) -> None:
        verdict = "" if ok is None else ("ok" if ok else "MISSED")
        if ok is False:
            self.failed.append(what)
        sys.stdout.write(f"{what:<48} {target:>16} {measured:>22}  {verdict}\n")

    def at_least(self, what: str, target: float, measured: float, unit: str, fmt: str = ",.0f") -> None:
        ok = measured >= target * (1 - SLACK)
        self.row(what, f">= {target:{fmt}} {unit}", f"{measured:{fmt}} {unit}", ok)

    def at_most(self, what: str, target: float, measured: float, unit: str, fmt: str = ".2f") -> None:
        ok = measured <= target * (1 + SLACK)
        self.row(what, f"<= {target:{fmt}} {unit}", f"{measured:{fmt}} {unit}", ok)


def _load() -> str:
    one, five, fifteen = os.getloadavg()
    return f"load average {one:.2f} {five:.2f} {fifteen:.2f}"


def _al_check(text: str) -> Callable[[], object]:
    def run() -> object:
        result = check_text(text, "generated.al")
        assert result.ok, result.diagnostics[:3]
        return result

    return run


def _aml_check(text: str) -> Callable[[], object]:
    def run() -> object:
        result = aml.check_text(text, "generated.aml")
        assert result.ok, result.diagnostics[:3]
        return result

    return run


def throughput(report: Report) -> None:
    """Tokens per second at 10k lines, and check against bare Lark on the same file."""
    for style, make in (("dense", dense_al), ("short", short_al)):
        text = make(10_000)
        n_tokens = tokens_of(text)
        repeats = 3 if style == "dense" else 7
        check = _best(_al_check(text), repeats)
        bare = _best(_paused(lambda text=text: al_parser().parse(text, start="start")), repeats)
        report.at_least(f"AL {style} 10k lines ({n_tokens:,} tokens)", TOKENS_PER_SECOND, n_tokens / check,
                        "tok/s")
        if style == "short":
            report.at_most("AL short 10k lines, parse + check", SHORT_10K_SECONDS, check, "s")
        report.at_most(f"AL {style}: check / bare Lark parse ({bare:.2f} s)", RATIO, check / bare, "x")
    for style, make in (("dense", dense_aml), ("short", short_aml)):
        text = make(10_000)
        n_tokens = tokens_of(text, "aml")
        check = _best(_aml_check(text), 3)
        bare = _best(_paused(lambda text=text: aml_parser().parse(text, start="start")), 3)
        report.at_least(f"AML {style} 10k lines ({n_tokens:,} tokens)", TOKENS_PER_SECOND, n_tokens / check,
                        "tok/s")
        report.at_most(f"AML {style}: check / bare Lark parse ({bare:.2f} s)", RATIO, check / bare, "x")


def scaling(report: Report, quick: bool) -> None:
    """The exponent of time against program size, and one program of 1M tokens."""
    sizes = (1_000, 10_000) if quick else (1_000, 10_000, 100_000)
    for style, make in (("dense", dense_al), ("short", short_al)):
        times = []
        for lines in sizes:
            text = make(lines)
            times.append(_best(_al_check(text), 3 if lines <= 10_000 else 1))
        exponent = _fit(sizes, times)
        shown = " / ".join(f"{t:.2f}" for t in times)
        report.at_most(f"AL {style}: exponent over {'/'.join(f'{s // 1000}k' for s in sizes)} lines",
                       EXPONENT, exponent, "", ".2f")
        sys.stdout.write(f"{'':<48} {'':>16} {shown:>22} s\n")
    if quick:
        return
    lines = 1_000_000 // 41 + 1
    text = dense_al(lines)
    n_tokens = tokens_of(text)
    t0 = time.perf_counter()
    _al_check(text)()
    elapsed = time.perf_counter() - t0
    report.at_least(f"AL dense, 1M tokens ({n_tokens:,}, one run)", TOKENS_PER_SECOND, n_tokens / elapsed,
                    "tok/s")


def _fit(sizes: tuple[int, ...], times: list[float]) -> float:
    """The least-squares slope of log(time) against log(size)."""
    xs = [math.log(s) for s in sizes]
    ys = [math.log(t) for t in times]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys, strict=True)) / sum((x - mx) ** 2 for x in xs)


def process(report: Report) -> None:
    """``robolang check`` of a small file in a fresh process, and the parts of it this module owns."""
    small = REPO / "programs" / "al" / "bolt_insertion.al"
    cmd = [sys.executable, "-m", "robolang", "check", str(small)]
    subprocess.run(cmd, check=True, capture_output=True)  # warm the file cache
    best, median = best_and_median_seconds(lambda: subprocess.run(cmd, check=True, capture_output=True), 7)
    report.at_most(f"robolang check {small.name} (process, median {median:.2f})", PROCESS_SECONDS, best, "s")
    code = ("import time; t = time.perf_counter(); from pathlib import Path; "
            "from robolang.al import check_file; "
            f"check_file(Path({str(small)!r})); print(time.perf_counter() - t)")
    inner = [
        float(subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True).stdout)
        for _ in range(5)
    ]
    report.row("  of which import + check_file in the process", "", f"{min(inner):.3f} s", None)


def main() -> int:
    """Print the table; 1 when a target is missed by more than the slack."""
    quick = "--quick" in sys.argv[1:]
    sys.stdout.write(f"bench_check: {_load()}; slack {SLACK:.0%}; best of repeated runs\n")
    al_parser(), aml_parser(), fast_parser()
    report = Report()
    sys.stdout.write(f"{'what':<48} {'target':>16} {'measured':>22}\n")
    throughput(report)
    scaling(report, quick)
    process(report)
    sys.stdout.write(f"bench_check: {_load()}\n")
    if report.failed:
        sys.stdout.write("missed: " + "; ".join(report.failed) + "\n")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
