"""Result records and configuration indicators of inverse kinematics.

The indicators are the words VAL used on the real PUMA and Fu, González & Lee use in the
seed's source: ARM (RIGHTY/LEFTY), ELBOW (ABOVE/BELOW) and WRIST (NOFLIP/FLIP). Their
equations, for the PUMA's table (see docs/pages/inverse-kinematics.md):

* ARM = RIGHTY when a positive θ2 moves the wrist centre up (+z0) with joint 3 still:
  ``r = a2·c2 + a3·c23 + d4·s23 < 0``; LEFTY otherwise.
* ELBOW = ABOVE when ``ARM · sign(d4·c3 − a3·s3) = +1`` (the elbow above the line from the
  shoulder to the wrist centre); BELOW otherwise.
* WRIST = NOFLIP when sin θ5 ≥ 0 and FLIP when sin θ5 < 0 (VAL's meaning of the words: the
  flipped wrist has joint 5 negative, with joints 4 and 6 turned by 180°).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from enum import Enum
from typing import TYPE_CHECKING, Any, NamedTuple

from robolang.spatial.types import FloatArray


class Arm(Enum):
    """Shoulder indicator."""

    RIGHTY = "RIGHTY"
    LEFTY = "LEFTY"


class Elbow(Enum):
    """Elbow indicator."""

    ABOVE = "ABOVE"
    BELOW = "BELOW"


class Wrist(Enum):
    """Wrist indicator (sign of joint 5)."""

    NOFLIP = "NOFLIP"
    FLIP = "FLIP"


@dataclass(frozen=True, slots=True)
class ArmConfig:
    """A set of indicators; ``None`` means "not applicable" (in a result) or "any" (asked)."""

    arm: Arm | None = None
    elbow: Elbow | None = None
    wrist: Wrist | None = None

    def matches(self, other: ArmConfig) -> bool:
        """True if every indicator this (requested) config names is the same in ``other``."""
        return all(
            mine is None or mine == theirs
            for mine, theirs in ((self.arm, other.arm), (self.elbow, other.elbow),
                                 (self.wrist, other.wrist))
        )

    def __str__(self) -> str:
        words = [w.value for w in (self.arm, self.elbow, self.wrist) if w is not None]
        return ",".join(words) if words else "(none)"

    @staticmethod
    def parse(text: str) -> ArmConfig:
        """Parse ``"LEFTY,ABOVE,NOFLIP"`` (any order, any subset, case-insensitive)."""
        arm: Arm | None = None
        elbow: Elbow | None = None
        wrist: Wrist | None = None
        for raw in text.replace(" ", ",").split(","):
            word = raw.strip().upper()
            if not word:
                continue
            if word in Arm.__members__:
                arm = Arm[word]
            elif word in Elbow.__members__:
                elbow = Elbow[word]
            elif word in Wrist.__members__:
                wrist = Wrist[word]
            else:
                raise ValueError(
                    f"unknown configuration word {raw.strip()!r} (use RIGHTY/LEFTY, "
                    "ABOVE/BELOW, NOFLIP/FLIP)"
                )
        return ArmConfig(arm, elbow, wrist)


class IKStatus(Enum):
    """Why IK returned what it returned."""

    OK = "ok"
    UNREACHABLE = "unreachable"  # too far or too close: no solution exists
    JOINT_LIMIT = "joint_limit"  # solutions exist, none within the joint ranges
    SINGULAR = "singular"  # a solution exists at a singularity (q is a representative)
    DEGENERATE = "degenerate"  # infinitely many solutions (q is a representative)
    NOT_CONVERGED = "not_converged"  # the numeric solver did not reach the tolerance


class IKSolution(NamedTuple):
    """One solution: joint values (SI), its indicators, and whether it is within limits.

    A named tuple rather than a frozen dataclass: ``ik_all`` makes eight per pose, and a
    frozen dataclass's ``__init__`` alone cost a quarter of the 30 µs budget.
    """

    q: FloatArray
    config: ArmConfig
    within_limits: bool


@dataclass(frozen=True, slots=True)
class IKResult:
    """The answer of :meth:`Robot.ik`.

    ``q`` is the chosen solution (SI) when one exists (also for SINGULAR and DEGENERATE,
    where it is a representative), else ``None``; ``message`` explains any status but OK
    in the user's units (mm, degrees); ``solutions`` lists every candidate considered.

    A result made by :meth:`deferred` builds ``solutions`` on first access: most callers
    (a Cartesian path, a guarded move) only read ``q``, and eight records with their arrays
    cost a quarter of a PUMA pose.
    """

    status: IKStatus
    q: FloatArray | None
    config: ArmConfig | None
    message: str
    solutions: tuple[IKSolution, ...] = ()
    residual: float = 0.0
    iterations: int = 0
    _pending: Callable[[], tuple[IKSolution, ...]] | None = field(
        default=None, init=False, repr=False, compare=False)

    @property
    def success(self) -> bool:
        """True when ``q`` reaches the pose exactly and is not at a singularity."""
        return self.status is IKStatus.OK

    @staticmethod
    def deferred(status: IKStatus, q: FloatArray | None, config: ArmConfig | None, message: str,
                 solutions: Callable[[], tuple[IKSolution, ...]]) -> IKResult:
        """A result whose ``solutions`` are ``solutions()``, called on first access."""
        out = _new(IKResult)
        # the slots' own setters: the frozen class's __setattr__ refuses, object.__setattr__
        # (what the generated __init__ uses) looks each name up
        _SET_STATUS(out, status)
        _SET_Q(out, q)
        _SET_CONFIG(out, config)
        _SET_MESSAGE(out, message)
        _SET_RESIDUAL(out, 0.0)
        _SET_ITERATIONS(out, 0)
        _SET_PENDING(out, solutions)  # the slot "solutions" stays unset until asked for
        return out

    if not TYPE_CHECKING:  # hidden from mypy, which would then accept any attribute name

        def __getattr__(self, name: str) -> Any:
            # called only when a slot is unset: "solutions" of a deferred result
            make = self._pending if name == "solutions" else None
            if make is None:
                raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}")
            value = make()
            object.__setattr__(self, "solutions", value)
            object.__setattr__(self, "_pending", None)
            return value


_new = object.__new__
_SET_STATUS, _SET_Q, _SET_CONFIG, _SET_MESSAGE, _SET_RESIDUAL, _SET_ITERATIONS, _SET_PENDING = (
    IKResult.__dict__[name].__set__
    for name in ("status", "q", "config", "message", "residual", "iterations", "_pending"))
