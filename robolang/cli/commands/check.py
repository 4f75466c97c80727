"""``robolang check FILE…``: syntax, names, types and dimensions; diagnostics on stderr (or JSON)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from robolang.app.errors import EXIT_OK, EXIT_PROGRAM_ERROR, EXIT_USAGE
from robolang.cli.common import load_robot


def run(args: argparse.Namespace) -> int:
    """Check every file; the worst outcome is the exit code (2 unreadable, 1 errors, 0 clean)."""
    worst = EXIT_OK
    everything: list[dict[str, object]] = []
    if args.robot is not None:
        load_robot(args.robot)  # an unknown model is a usage error before any file is read
    for name in args.files:
        checked = _checked(args, name)
        if checked is None:
            worst = EXIT_USAGE
            continue
        if args.json:
            everything.extend(d.to_json() for d in checked.diagnostics)
        else:
            _show(args, name, checked)
        if any(d.is_error for d in checked.diagnostics) and worst == EXIT_OK:
            worst = EXIT_PROGRAM_ERROR
    if args.json:
        print(json.dumps(everything, indent=2, ensure_ascii=False))
    return worst


def _checked(args: argparse.Namespace, name: str) -> Any:
    """The checked file (AL or AML), or None after a one-line error when it cannot be read."""
    path = Path(name)
    dialect = args.dialect or path.suffix.lower().lstrip(".")
    why: str | None = None
    if path.is_dir():
        why = "it is a folder"
    elif dialect not in ("al", "aml"):
        print(f"robolang: error: {name}: cannot tell the language from the extension; use .al or .aml, "
              "or --dialect", file=sys.stderr)
        return None
    else:
        try:
            if dialect == "aml":
                from robolang import aml

                return aml.check_file(path, robot=args.robot or aml.DEFAULT_ROBOT, strict=args.strict)
            from robolang.al import check_file

            return check_file(path, strict=args.strict, allow_outside=args.allow_outside)
        except FileNotFoundError:
            why = "no such file"
        except UnicodeDecodeError as exc:
            why = f"it is not UTF-8 text ({exc.reason} at byte {exc.start})"
        except OSError as exc:
            why = f"{exc.strerror or exc}"
    print(f"robolang: error: cannot read {name}: {why}", file=sys.stderr)
    return None


def _show(args: argparse.Namespace, name: str, checked: Any) -> None:
    """The diagnostics, the IR if asked for, and the file's one-line summary."""
    from robolang.diagnostics import render_all

    errors = sum(d.is_error for d in checked.diagnostics)
    warnings = len(checked.diagnostics) - errors
    if checked.diagnostics:
        print(render_all(checked.diagnostics, checked.sources), file=sys.stderr)
        print(file=sys.stderr)
    if args.ir and checked.program is not None:
        from robolang.ir.format import format_program

        print(format_program(checked.program), end="", flush=True)
    status = "ok" if not errors else f"{errors} error{'s' if errors != 1 else ''}"
    extra = f", {warnings} warning{'s' if warnings != 1 else ''}" if warnings else ""
    print(f"{name}: {status}{extra}", file=sys.stderr)
