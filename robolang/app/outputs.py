"""Output files: the options that name them, tried before any work, and writing them safely."""

from __future__ import annotations

import contextlib
import json
from pathlib import Path

from robolang.app.errors import BadInput, OutputFailure

#: Output options of ``run`` and ``replay`` and the kind of file each writes.
OUTPUT_SUFFIXES = {"snapshot": ".png", "video": ".gif", "save": ".rrd", "report": ".json",
                   "trajectory": ".csv"}


def check_output(option: str, value: str) -> None:
    """``--option value`` names a file of its kind that can be written: tried at once (BadInput)."""
    suffix = OUTPUT_SUFFIXES[option]
    flag = f"--{option}"
    if not value.lower().endswith(suffix):
        raise BadInput(f"{flag} writes a {suffix} file, not {value}")
    folder = Path(value).resolve().parent
    if not folder.is_dir():
        raise BadInput(f"{flag} {value}: the folder {folder} does not exist")
    if Path(value).is_dir():
        raise BadInput(f"{flag} {value}: it is a folder")
    why = _unwritable(Path(value))
    if why is not None:
        raise BadInput(f"{flag} {value}: cannot write there ({why})")


def check_writable(path: str) -> None:
    """``path`` can be written (tried at once, nothing left behind); else BadInput saying why."""
    why = _unwritable(Path(path))
    if why is not None:
        raise BadInput(f"cannot write {path}: {why}")


def _unwritable(target: Path) -> str | None:
    """Why ``target`` cannot be written, or None: opened for appending, removed if it is new."""
    existed = target.exists()
    try:
        with target.open("ab"):
            pass
    except OSError as exc:
        return str(exc.strerror or exc)
    if not existed:
        with contextlib.suppress(OSError):
            target.unlink()
    return None


def check_outputs(outputs: dict[str, str | None]) -> None:
    """:func:`check_output` for every option given (name → file or None)."""
    for option, value in outputs.items():
        if value:
            check_output(option, value)


def write_output(path: str, text: str, option: str | None = None) -> None:
    """Write a text output file; a failure removes what was half written (OutputFailure)."""
    target = Path(path)
    try:
        target.write_text(text, encoding="utf-8")
    except OSError as exc:
        with contextlib.suppress(OSError):
            if target.is_file():
                target.unlink()
        what = f"{option} {path}" if option else path
        raise OutputFailure(f"cannot write {what}: {exc.strerror or exc}") from None


def strict_json(doc: object) -> str:
    """``doc`` as strict JSON (RFC 8259: no NaN or Infinity, which strict readers reject)."""
    return json.dumps(doc, indent=2, ensure_ascii=False, allow_nan=False) + "\n"
