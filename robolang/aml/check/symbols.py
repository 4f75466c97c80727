"""What the AML checker knows about the robot, SUBRs and joint selectors, and its result."""

from __future__ import annotations

from dataclasses import dataclass, field

from robolang.diagnostics import Diagnostic
from robolang.ir import nodes as ir, types as t
from robolang.source import Span


@dataclass(frozen=True, slots=True)
class JointInfo:
    """What the checker needs to know about the robot: joint kinds and the model's name."""

    robot: str
    prismatic: tuple[bool, ...]

    @property
    def dof(self) -> int:
        """Number of arm joints (the gripper is extra)."""
        return len(self.prismatic)

    @staticmethod
    def of(robot_name: str) -> JointInfo:
        """Read the joint kinds of a model from the robot library."""
        from robolang.kinematics.dh import JointType
        from robolang.kinematics.robot import robot

        arm = robot(robot_name)
        return JointInfo(arm.name, tuple(j.joint_type is JointType.PRISMATIC for j in arm.joints))


@dataclass
class SubrSym:
    """A SUBR: its parameters."""

    name: str
    uid: int
    params: tuple[str, ...]
    span: Span


@dataclass(frozen=True, slots=True)
class AmlCheckResult:
    """The IR (None when there are errors) and the diagnostics."""

    program: ir.Program | None
    diagnostics: tuple[Diagnostic, ...]


@dataclass
class Selection:
    """A checked joint selector: arm joints (1-based), or the gripper, or the whole arm."""

    joints: tuple[int, ...] = ()
    gripper: bool = False
    arm: bool = False
    spans: tuple[Span, ...] = field(default=())


def arm_device(span: Span) -> ir.Device:
    """The arm AML moves (its hand frame)."""
    return ir.Device("barm", "arm", t.FRAME, span)
