"""``import robolang`` and ``robolang --help`` stay light: no pinocchio, pybullet or rerun."""

import subprocess
import sys

HEAVY = ("pinocchio", "pybullet", "rerun")


def _loaded_after(code: str) -> set[str]:
    probe = code + "\nimport sys\nprint(' '.join(sorted(sys.modules)))"
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    return set(out.stdout.split())


def test_import_robolang_is_light() -> None:
    loaded = _loaded_after("import robolang")
    assert not [m for m in loaded if m.split(".")[0] in HEAVY]


def test_cli_help_is_light() -> None:
    loaded = _loaded_after(
        "import robolang.cli as c\ntry:\n    c.main(['--help'])\nexcept SystemExit:\n    pass"
    )
    assert not [m for m in loaded if m.split(".")[0] in HEAVY]


def test_batch_fk_needs_no_pinocchio() -> None:
    loaded = _loaded_after(
        "import numpy as np, robolang\nr = robolang.robot('puma560')\nr.fk(np.zeros((3, 6)))"
    )
    assert "pinocchio" not in loaded
