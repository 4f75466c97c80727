"""Finds robolang's files: the ones it ships (grammars, robot models, cells) and its private cache.

The repository keeps ``grammars/`` at its top level; the wheel carries the same files as
``robolang/grammars/`` (see ``[tool.hatch.build.targets.wheel.force-include]``). This is the
one module that knows both layouts. Caches (Lark's parse tables, V-HACD's convex pieces) live
in a folder only the user can write, never at a predictable path in the shared temp folder.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

_PACKAGE_DIR = Path(__file__).resolve().parent


class ResourceNotFoundError(FileNotFoundError):
    """A shipped file is missing: an installation problem, not a user mistake."""


def grammars_dir() -> Path:
    """The folder holding the ``.lark`` grammars, for an installed wheel or a source checkout."""
    for candidate in (_PACKAGE_DIR / "grammars", _PACKAGE_DIR.parent / "grammars"):
        if candidate.is_dir():
            return candidate
    raise ResourceNotFoundError(
        f"robolang's grammars are missing (looked in {_PACKAGE_DIR / 'grammars'} and "
        f"{_PACKAGE_DIR.parent / 'grammars'}); reinstall robolang"
    )


def grammar_path(name: str) -> Path:
    """The path of grammar ``name`` (``"al"`` or ``"al.lark"``)."""
    file_name = name if name.endswith(".lark") else f"{name}.lark"
    path = grammars_dir() / file_name
    if not path.is_file():
        raise ResourceNotFoundError(f"grammar {file_name} is not installed in {path.parent}")
    return path


def models_dir() -> Path:
    """The folder of the robot model files (``*.toml``)."""
    return _PACKAGE_DIR / "kinematics" / "models"


def cells_dir() -> Path:
    """The folder of the shipped workcell files: ``programs/cells`` (``robolang/cells`` in a wheel)."""
    for candidate in (_PACKAGE_DIR / "cells", _PACKAGE_DIR.parent / "programs" / "cells"):
        if candidate.is_dir():
            return candidate
    raise ResourceNotFoundError(
        f"robolang's workcells are missing (looked in {_PACKAGE_DIR / 'cells'} and "
        f"{_PACKAGE_DIR.parent / 'programs' / 'cells'}); reinstall robolang"
    )


def private_cache_dir() -> Path | None:
    """``$XDG_CACHE_HOME/robolang`` (``~/.cache/robolang``) if only this user can write it, else None."""
    base = os.environ.get("XDG_CACHE_HOME") or ""
    try:
        folder = (Path(base) if os.path.isabs(base) else Path.home() / ".cache") / "robolang"
        folder.mkdir(mode=0o700, parents=True, exist_ok=True)
        info = folder.lstat()
    except (OSError, RuntimeError):  # no home folder, or one that cannot be written
        return None
    if not stat.S_ISDIR(info.st_mode) or not _private(info):
        return None
    return folder


def private_cache_file(file_name: str) -> Path | None:
    """A cache file in :func:`private_cache_dir`, or None where it would not be safe to read.

    None when there is no private folder, or when the file there is not a regular file of this
    user that only they can write.
    """
    folder = private_cache_dir()
    if folder is None:
        return None
    path = folder / file_name
    try:
        info = path.lstat()
    except FileNotFoundError:
        return path
    except OSError:
        return None
    return path if stat.S_ISREG(info.st_mode) and _private(info) else None


def _private(info: os.stat_result) -> bool:
    """Owned by this user and writable by nobody else (always true where there are no uids)."""
    getuid = getattr(os, "getuid", None)
    return getuid is None or (info.st_uid == getuid() and not info.st_mode & 0o022)


def parse_table_path(name: str) -> Path:
    """Where the prebuilt LALR tables of grammar ``name`` ship (see :mod:`robolang.checking.lalr`)."""
    return _PACKAGE_DIR / "grammar_tables" / f"{name}.json"
