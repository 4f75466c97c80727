"""Robot model files: every value is range-checked; a bad one is a RobotModelError at its line (exit 2)."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from robolang.kinematics.robot import RobotModelError, available_robots, load_robot_file, robot

#: A two-joint model holding every kind of value; ``@name@`` marks a value the tests replace.
TEMPLATE = """\
name = "arm"
title = "A test arm"
length_unit = "mm"
angle_unit = "deg"
ik = "numeric"

[base]
xyz = [0, 0, @base_z@]
rotations = [["z", @base_turn@]]

[tool]
xyz = [0, 0, @tool_z@]

[[joint]]
name = "swing"
type = "revolute"
theta = @theta@
alpha = @alpha@
a = @a@
d = 0
offset = @offset@
range = [-90, @upper@]
max_velocity = @velocity@
max_acceleration = @acceleration@
max_jerk = @jerk@
mass = @mass@

[[joint]]
name = "slide"
type = "prismatic"
theta = 0
alpha = 0
a = 0
d = 0
range = [0, @stroke@]

[postures]
ready = [30, @ready@]
"""
#: Each marked value: its good value, the key the message names, whether it must be positive.
VALUES: dict[str, tuple[str, str, bool]] = {
    "base_z": ("100", "base.xyz", False),
    "base_turn": ("0", "base.rotations angle", False),
    "tool_z": ("100", "tool.xyz", False),
    "theta": ("0", "theta", False),
    "alpha": ("0", "alpha", False),
    "a": ("500", "a", False),
    "offset": ("0", "offset", False),
    "upper": ("90", "range", False),
    "velocity": ("90", "max_velocity", True),
    "acceleration": ("180", "max_acceleration", True),
    "jerk": ("1800", "max_jerk", True),
    "mass": ("2.0", "mass", True),
    "stroke": ("300", "range", False),
    "ready": ("100", "posture ready", False),
}


def _model(folder: Path, **values: str) -> Path:
    text = TEMPLATE
    for key, (good, _, _) in VALUES.items():
        text = text.replace(f"@{key}@", values.get(key, good))
    path = folder / "arm.toml"
    path.write_text(text, encoding="utf-8")
    return path


def _line_of(key: str) -> int:
    """Where the message points: a [[joint]]'s mistakes at the table's line, others at the key's."""
    lines = TEMPLATE.splitlines()
    n = next(i for i, line in enumerate(lines, 1) if f"@{key}@" in line)
    if key in ("base_z", "base_turn", "tool_z", "ready"):
        return n
    return max(i for i, line in enumerate(lines[:n], 1) if line == "[[joint]]")


def test_the_template_model_loads_in_si(tmp_path: Path) -> None:
    arm = load_robot_file(_model(tmp_path))
    assert arm.joint_types == "RP" and arm.joints[0].max_velocity == pytest.approx(np.pi / 2)
    assert arm.posture("ready") == pytest.approx([np.pi / 6, 0.1])
    assert arm.fk([0.0, 0.0])[:3, 3] == pytest.approx([0.5, 0.0, 0.2])


CASES = [(key, bad) for key in VALUES for bad in ("nan", "inf", "-inf", "1e400", '"x"', "true", "1e300")]
CASES += [(key, bad) for key, (_, _, positive) in VALUES.items() if positive for bad in ("0", "-1", "1e-320")]


@pytest.mark.parametrize(("key", "bad"), CASES)
def test_a_bad_value_is_an_error_at_its_line(tmp_path: Path, key: str, bad: str) -> None:
    path = _model(tmp_path, **{key: bad})
    with pytest.raises(RobotModelError) as err:
        load_robot_file(path)
    message = str(err.value)
    assert message.startswith(f"{path}:{_line_of(key)}: "), message
    assert VALUES[key][1] in message, message


@pytest.mark.parametrize(("old", "new", "words"), [
    ('name = "slide"', 'name = "swing"', ":28: joint 2: joint 1 is called 'swing' too"),
    ("ready = [30, 100]", "ready = [120, 100]", ":38: posture 'ready': joint 1 (swing) = 120 lies outside"),
    ("ready = [30, 100]", "ready = [30]", ":38: posture 'ready' needs 2 values"),
    ('ik = "numeric"', 'ik = "pumma"', ":5: ik must be one of numeric, puma560"),
    ('name = "arm"', 'name = "a<b>"', ":1: name 'a<b>' is not a model name"),
    ('name = "arm"', "name = 7", ":1: name must be a string, got 7"),
    ('length_unit = "mm"', 'length_unit = "s"', ":3: length_unit 's' is not a unit of length"),
    ('length_unit = "mm"', 'length_unit = "parsecs"', ":3: length_unit:"),
    ('type = "prismatic"', 'type = 3', ":28: joint 2: type must be a string"),
    ("range = [0, 300]", "range = [0, 300, 400]", ":28: joint 2: range must be [lower, upper]"),
    ("max_jerk = 1800", "max_jerk = 1800\nmax_jrek = 1", ":14: joint 1: a [[joint]] has no key 'max_jrek'"),
    ('ik = "numeric"', 'ik = "numeric"\nwrist = 1', ":6: a robot model has no key 'wrist'"),
    ('xyz = [0, 0, 100]\nrotations', 'xyz = [0, 0]\nrotations', ":8: base.xyz must have 3 numbers"),
    ('rotations = [["z", 0]]', 'rotations = [["q", 0]]', ':9: base.rotations entries look like ["z", 90]'),
    ('rotations = [["z", 0]]', 'rotations = "z"', ":9: base.rotations is a list"),
    ('rotations = [["z", 0]]', 'rotations = [["z", 0]]\nturn = 1', ":10: base has no key 'turn'"),
    ("[postures]\nready = [30, 100]\n", "[other]\n", ":37: a robot model has no key 'other'"),
])
def test_bad_model_files(tmp_path: Path, old: str, new: str, words: str) -> None:
    path = _model(tmp_path)
    text = path.read_text(encoding="utf-8")
    assert old in text
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    with pytest.raises(RobotModelError, match=re.escape(f"{path}{words}")):
        load_robot_file(path)


def test_postures_must_be_a_table(tmp_path: Path) -> None:
    path = _model(tmp_path)
    text = path.read_text(encoding="utf-8").replace("[postures]\nready = [30, 100]\n", "")
    path.write_text("postures = 5\n" + text, encoding="utf-8")
    with pytest.raises(RobotModelError, match=re.escape(f"{path}:1: [postures] is a table")):
        load_robot_file(path)


def test_invalid_utf8_and_unreadable_files(tmp_path: Path) -> None:
    path = tmp_path / "arm.toml"
    path.write_bytes(b'name = "arm"\ntitle = "\xff"\n')
    with pytest.raises(RobotModelError, match=r"arm\.toml:2: the robot model is not UTF-8 text"):
        load_robot_file(path)
    with pytest.raises(RobotModelError, match="no such robot model"):
        load_robot_file(tmp_path / "none.toml")


def test_the_shipped_models_pass() -> None:
    assert all(robot(name).dof >= 2 for name in available_robots())


@pytest.mark.parametrize(("key", "bad"), [("a", "nan"), ("tool_z", "inf"), ("velocity", "-1")])
def test_fk_of_a_bad_model_file_is_exit_2(tmp_path: Path, key: str, bad: str) -> None:
    path = _model(tmp_path, **{key: bad})
    proc = subprocess.run([sys.executable, "-m", "robolang", "fk", str(path), "0", "0"], capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 2, proc.stderr
    assert f"{path}:{_line_of(key)}: " in proc.stderr and VALUES[key][1] in proc.stderr
    assert "Traceback" not in proc.stderr and "internal error" not in proc.stderr
