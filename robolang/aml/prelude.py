"""AML's built-in names: joint selectors per robot, the gripper, sensors, and built-in routines.

Units follow the robot as the seed's comments read them: a prismatic joint's value is in
inches, a revolute joint's in degrees, the gripper's opening in inches. Sensor readings are in
ounces (forces) and ounce-inches (torques), AL's units. These are documented choices (see
docs/pages/aml-language.md).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from robolang.units import INCH, OUNCE_FORCE

DEG = 3.141592653589793 / 180

#: Names of the gripper as a joint (English and the seed's Spanish).
GRIPPER_NAMES = frozenset({"gripper", "pinza", "jaw", "hand", "mano"})
#: The whole arm: ``MOVE(ARM, frame)`` moves the tool to a frame through inverse kinematics.
ARM_NAMES = frozenset({"arm", "brazo"})
#: Joint names of the IBM 7565 / RS-1 in joint order (the rs1 model's joints 1–6).
RS1_JOINT_NAMES: Mapping[str, int] = {"jx": 1, "jy": 2, "jz": 3, "jyaw": 4, "jp": 5, "jr": 6}


@dataclass(frozen=True, slots=True)
class Sensor:
    """A sensor a MONITOR can watch: its reading's unit (SI scale) and what it measures."""

    name: str
    unit: str
    scale: float
    meaning: str


SENSORS: Mapping[str, Sensor] = {
    s.name.lower(): s
    for s in (
        Sensor("SLP", "oz", OUNCE_FORCE, "pinch force of the left finger"),
        Sensor("SLR", "oz", OUNCE_FORCE, "pinch force of the right finger"),
        Sensor("FX", "oz", OUNCE_FORCE, "wrist force along the tool x axis"),
        Sensor("FY", "oz", OUNCE_FORCE, "wrist force along the tool y axis"),
        Sensor("FZ", "oz", OUNCE_FORCE, "wrist force along the tool z axis"),
        Sensor("TX", "oz*in", OUNCE_FORCE * INCH, "wrist torque about the tool x axis"),
        Sensor("TY", "oz*in", OUNCE_FORCE * INCH, "wrist torque about the tool y axis"),
        Sensor("TZ", "oz*in", OUNCE_FORCE * INCH, "wrist torque about the tool z axis"),
    )
}

#: Built-in routines and the number of arguments they take (min, max).
ROUTINES: Mapping[str, tuple[int, int]] = {
    "MOVE": (2, 3),
    "DMOVE": (2, 3),
    "MONITOR": (4, 4),
    "QMONITOR": (1, 1),
    "QPOSITION": (1, 1),
    "WHERE": (0, 1),
    "SPEED": (1, 1),
    "GUIDE": (1, 1),
    "PRINT": (0, 99),
    "ABORT": (0, 99),
    "DISPLAY": (0, 99),
    "EULERROT": (1, 1),
    "DOT": (2, 2),
    "APPLY": (2, 2),
    "SQRT": (1, 1),
    "ABS": (1, 1),
    "SIN": (1, 1),
    "COS": (1, 1),
    "TAN": (1, 1),
    "ATAN2": (2, 2),
    "SIZE": (1, 1),
}

#: Routines that are statements (their value, if any, is not used).
STATEMENT_ROUTINES = frozenset({"MOVE", "DMOVE", "SPEED", "GUIDE", "PRINT", "DISPLAY", "ABORT"})
