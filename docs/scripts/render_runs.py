"""Regenerate the docs' pictures of real runs: ``robolang run --snapshot/--video`` on the shipped cells.

Run from the repository root: ``.venv/bin/python docs/scripts/render_runs.py [--out docs/images]``.
It writes ``tornillo_end.png`` (the bolt in its hole after ``tornillo.al``), ``tornillo.gif``
(the whole run, 4 frames per simulated second) and ``peg_in_hole_end.png`` (the AML peg run);
and for task-level programs, synthesised and run: ``torre_end.png`` (the blocks' new tower),
``tornillo_muro_end.png`` and ``tornillo_muro.gif`` (the bolt carried round a wall, placed
and driven in).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from robolang.cli import main as robolang

REPO = Path(__file__).resolve().parents[2]

RUNS: list[tuple[str, str | None, str]] = [
    ("programs/al/tornillo.al", "tornillo", "tornillo"),
    ("programs/aml/peg_in_hole.aml", "peg_in_hole", "peg_in_hole"),
    ("programs/task/torre.task", None, "torre"),  # a task file names its own cell
    ("programs/task/tornillo_muro.task", None, "tornillo_muro"),
]
VIDEOS = ("tornillo", "tornillo_muro")


def main(argv: list[str] | None = None) -> int:
    """Render every run; 0 when all ran and produced their pictures."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", type=Path, default=REPO / "docs" / "pages" / "images")
    parser.add_argument("--no-video", action="store_true", help="only the snapshots (faster)")
    parser.add_argument("--only", action="append", metavar="NAME", help="render only these (e.g. torre)")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    for program, cell, name in RUNS:
        if args.only and name not in args.only:
            continue
        command = ["run", str(REPO / program), *(["--cell", cell] if cell else []),
                   "--snapshot", str(args.out / f"{name}_end.png")]
        if name in VIDEOS and not args.no_video:
            command += ["--video", str(args.out / f"{name}.gif"), "--fps", "4"]
        code = robolang(command)
        if code != 0:
            print(f"render_runs: {program} ended with exit code {code}", file=sys.stderr)  # noqa: T201
            return code
    return 0


if __name__ == "__main__":
    sys.exit(main())
