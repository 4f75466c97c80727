"""The long fuzz run: ``python tests/benchmarks/fuzz.py --cases 2000 --seed 1 --out DIR``.

Builds ``--cases`` mutated inputs (tests/fuzz/mutate.py; the same mix of groups as the short run
in tests/fuzz/test_fuzz_short.py), runs them on two worker processes, prints the counts per class
and per input kind and every distinct BUG signature, saves each BUG case's files, command and
output under DIR/bugs/, and exits 1 when there is a BUG (0 otherwise).
"""

from __future__ import annotations

import argparse
import collections
import multiprocessing
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from tests.fuzz import harness, mutate

#: The share of each group in a run (the short run's proportions).
MIX = {"front": 300, "run": 20, "cell": 20, "csv": 10, "cli": 20}


def _counts(total: int) -> dict[str, int]:
    whole = sum(MIX.values())
    counts = {k: max(1, total * v // whole) for k, v in MIX.items()}
    counts["front"] += total - sum(counts.values())
    return counts


def _work(job: tuple[int, mutate.Case, str]) -> tuple[int, harness.Outcome]:
    index, case, root = job
    with tempfile.TemporaryDirectory(prefix=f"case{index:05d}-", dir=root) as folder:
        try:
            return index, harness.run_case(case, Path(folder))
        except Exception as exc:  # robolang itself cannot be imported (mid-edit): one BUG, not a dead run
            why = f"harness: {type(exc).__name__}: {exc}"
            return index, harness.Outcome(case, case.argv, 70, "", why, 0.0, harness.BUG, why[:200])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=2000)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", type=Path, required=True, help="where the BUG cases are saved")
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args(argv)
    started = time.monotonic()
    counts = _counts(args.cases)
    trajectory = mutate.trajectory_csv()
    cases = mutate.cases(args.seed, counts, trajectory)
    args.out.mkdir(parents=True, exist_ok=True)
    sys.stderr.write(f"{len(cases)} cases (seed {args.seed}): {counts}\n")
    outcomes: list[harness.Outcome | None] = [None] * len(cases)
    with tempfile.TemporaryDirectory(prefix="robolang-fuzz-") as root, \
            multiprocessing.get_context("spawn").Pool(args.workers, maxtasksperchild=100) as pool:
        jobs = [(i, c, root) for i, c in enumerate(cases)]
        for done, (i, outcome) in enumerate(pool.imap_unordered(_work, jobs), start=1):
            outcomes[i] = outcome
            if done % 100 == 0:
                sys.stderr.write(f"  {done}/{len(cases)} in {time.monotonic() - started:.0f} s\n")
    finished = [o for o in outcomes if o is not None]
    by_class = collections.Counter(o.verdict for o in finished)
    by_kind: dict[str, collections.Counter[str]] = collections.defaultdict(collections.Counter)
    for o in finished:
        by_kind[o.case.kind][o.verdict] += 1
    lines = [f"{len(finished)} cases in {time.monotonic() - started:.0f} s: "
             + ", ".join(f"{by_class[v]} {v}" for v in (harness.OK, harness.EXPECTED, harness.BUG))]
    for kind in sorted(by_kind):
        c = by_kind[kind]
        lines.append(f"  {kind:<9} {c[harness.OK]:5} ok {c[harness.EXPECTED]:5} expected-failure "
                     f"{c[harness.BUG]:5} BUG")
    report = harness.bug_report(finished, args.out / "bugs", shown=2)
    if report:
        signatures = len({o.signature() for o in finished if o.verdict == harness.BUG})
        lines += ["", f"{signatures} distinct BUG signature(s):", report]
    text = "\n".join(lines) + "\n"
    (args.out / "summary.txt").write_text(text, encoding="utf-8", errors="backslashreplace")
    sys.stdout.buffer.write(text.encode("utf-8", "backslashreplace"))
    return 1 if by_class[harness.BUG] else 0


if __name__ == "__main__":
    sys.exit(main())
