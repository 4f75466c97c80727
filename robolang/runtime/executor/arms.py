"""The workcell's arms and hands by name (E713), their tool poses and measured wrenches."""

from __future__ import annotations

from typing import TYPE_CHECKING

from robolang.runtime.errors import RuntimeFailure
from robolang.runtime.executor.state import ArmState
from robolang.source import Span
from robolang.spatial.types import FloatArray

if TYPE_CHECKING:
    from robolang.runtime.executor.core import Executor


def find_arm(ex: Executor, name: str, span: Span) -> ArmState:
    """The arm called ``name``; E713 if the workcell has none."""
    state = ex.arms.get(name.lower())
    if state is None:
        raise _missing(ex, "arm", name, span, list(ex.arms))
    return state


def find_hand_arm(ex: Executor, name: str, span: Span) -> ArmState:
    """The arm that carries the hand called ``name``; E713 if the workcell has none."""
    spec = ex.cell.arm_of_hand(name.lower())
    if spec is None:
        raise _missing(ex, "hand", name, span, [a.hand for a in ex.cell.arms.values()])
    return ex.arms[spec.name]


def park_arm(ex: Executor, frame: str) -> str | None:
    """The arm whose park frame is called ``frame`` (``bpark`` → ``barm``), from the cell's arms."""
    return next((name for name, spec in ex.cell.arms.items() if spec.park_frame == frame.lower()), None)


def _missing(ex: Executor, kind: str, name: str, span: Span, known: list[str]) -> RuntimeFailure:
    """E713: the workcell has no ``kind`` called ``name``; the hint lists those it has."""
    return RuntimeFailure(
        "E713", f"the workcell '{ex.cell.name}' has no {kind} {name}", span,
        hint=f"its {kind}s: {', '.join(known)}",
    )


def default_arm(ex: Executor) -> str:
    """The arm a statement means when it names none (the workcell's first)."""
    return next(iter(ex.arms))


def arm_pose(ex: Executor, name: str) -> FloatArray:
    """The tool frame of arm ``name`` where it is now."""
    robot = ex.arms[name].spec.robot
    return robot.fk(ex.backend.joint_positions(name))


def wrench_of(ex: Executor, name: str) -> FloatArray:
    """The wrench measured at arm ``name``'s wrist on this tick (read once a tick)."""
    w = ex.wrenches.get(name)
    if w is None:
        w = ex.wrenches[name] = ex.backend.wrench(name)
    return w
