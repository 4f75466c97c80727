"""Finds the files robolang ships: grammars (top-level ``grammars/``) and robot models.

The repository keeps ``grammars/`` at its top level; the wheel carries the same files as
``robolang/grammars/`` (see ``[tool.hatch.build.targets.wheel.force-include]``). This is the
one function that knows both layouts.
"""

from __future__ import annotations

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
