"""AL checker benchmark (not run by CI). Run: ``.venv/bin/python tests/benchmarks/bench_check.py``.

Targets: checking a generated 10,000-line program ≤ 1 s (parse + check, parser already built);
``robolang check`` on a small file ≤ 0.4 s wall (a fresh process, parse table cached on disk).
Prints medians (7 repeats of the check, 5 of the process).
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from timing import median_seconds  # sibling module: run as a script

from robolang.al import check_text
from robolang.al.parser import al_parser

REPO = Path(__file__).resolve().parents[2]

_CHUNK = """\
FOR i ← 1 STEP 1 UNTIL 3 DO
  BEGIN
    p{k} ← FRAME(ROT(zhat, 10*i*deg), VECTOR(20 + i, 10, 1)*inches);
    MOVE barm TO p{k} * TRANS(ROT(xhat, 180*deg), 2*zhat*inches)
         VIA ⊗ + 3*zhat*inches WHERE DURATION = 1*seconds
         WITH APPROACH = 2*zhat*inches WITH DURATION = 3*seconds
         ON FORCE(zhat) > 10*ounces DO STOP barm;
    IF |POS(p{k}) - VECTOR(20, 10, 1)*inches| > 4*inches THEN PRINT("far: ", p{k});
    d{k} ← SQRT(XCOMP(POS(p{k}))^2 + YCOMP(POS(p{k}))^2);
  END;
"""


def generated_program(lines: int) -> str:
    """A program of about ``lines`` lines of typical AL (frames, moves with clauses, loops)."""
    head = "BEGIN \"generated\"\n  SCALAR i;\n"
    per_chunk = _CHUNK.count("\n")
    body = "".join(_CHUNK.format(k=k) for k in range(lines // per_chunk))
    return head + body + "END\n"


def replicated_program(lines: int) -> str:
    """programs/al/bolt_insertion.al (comments, blank lines, declarations) repeated as blocks."""
    one = (REPO / "programs" / "al" / "bolt_insertion.al").read_text(encoding="utf-8").rstrip().rstrip(";")
    copies = max(1, lines // one.count("\n"))
    return "BEGIN\n" + ";\n".join([one] * copies) + "\nEND\n"


def _time_check(label: str, text: str) -> None:
    result = check_text(text, "generated.al")
    assert result.ok, result.diagnostics[:3]
    n_lines = text.count("\n")
    n_tokens = sum(1 for _ in al_parser().lex(text))
    t = median_seconds(lambda: check_text(text, "generated.al"))
    print(f"check {label}: {n_lines} lines, {n_tokens} tokens: {t:.3f} s "  # noqa: T201
          f"({n_lines / t:,.0f} lines/s, {n_tokens / t:,.0f} tokens/s)")


def main() -> None:
    al_parser()
    _time_check("generated dense program", generated_program(10_000))
    _time_check("bolt_insertion.al replicated", replicated_program(10_000))

    small = REPO / "programs" / "al" / "bolt_insertion.al"
    cmd = [sys.executable, "-m", "robolang", "check", str(small)]
    subprocess.run(cmd, check=True, capture_output=True)  # warm the on-disk parse table cache
    wall = median_seconds(lambda: subprocess.run(cmd, check=True, capture_output=True), repeats=5)
    print(f"robolang check {small.name} (fresh process): {wall:.3f} s")  # noqa: T201


if __name__ == "__main__":
    main()
