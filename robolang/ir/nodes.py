"""IR nodes: frozen dataclasses with resolved names, types and every node's source span.

Expressions are a handful of shapes: constants, globals (predeclared non-scalar values such as
``nilrot`` or ``station``), devices (arms and hands), variables, array elements, ``⊗``, and
:class:`Apply` — every operator and built-in function as a named operation whose operand types
the checker has already verified (``"pose_mul_pose"``, ``"sin"``, ``"force"`` …), so the
executor dispatches on ``Apply.fn`` without re-deciding types. Statements are structured
(no gotos). Both AL and AML lower to these nodes.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from robolang.ir.types import Type
from robolang.source import NO_SPAN, Span

# ---- expressions --------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Const:
    """A scalar or string constant in SI (``label`` records how it was written, e.g. a unit name)."""

    value: float | str
    type: Type
    label: str = ""
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Global:
    """A predeclared non-scalar constant (nilrot, nilvect, niltrans, xhat, station, bpark, …)."""

    name: str
    type: Type
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Device:
    """A device: ``kind`` is ``"arm"`` (its value is the arm's frame) or ``"hand"`` (finger opening)."""

    name: str
    kind: str
    type: Type
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Var:
    """A variable; ``uid`` is unique in the program.

    ``owner`` is the uid of the procedure whose activation holds it (0 for program level).
    """

    name: str
    uid: int
    type: Type
    owner: int = 0
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Element:
    """An array element ``array[indices]``."""

    array: Var
    indices: tuple[Expr, ...]
    type: Type
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class CurrentLocation:
    """``⊗``: the moved frame's location at the start of the enclosing motion."""

    type: Type
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Apply:
    """A typed operation or built-in function applied to arguments."""

    fn: str
    args: tuple[Expr, ...]
    type: Type
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class CallValue:
    """A call of a procedure that returns a value."""

    proc: int
    name: str
    args: tuple[Expr, ...]
    type: Type
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Aggregate:
    """An AML aggregate literal ``<a, b, c>`` (elements evaluated left to right)."""

    items: tuple[Expr, ...]
    type: Type
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Conditional:
    """``IF c THEN a ELSE b`` as a value (only the chosen branch is evaluated)."""

    condition: Expr
    then: Expr
    else_: Expr
    type: Type
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


Expr = Const | Global | Device | Var | Element | CurrentLocation | Apply | CallValue | Aggregate | Conditional

# ---- motion -------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class FrameTarget:
    """A Cartesian destination: a FRAME/TRANS expression for the moved frame."""

    pose: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class JointTarget:
    """A joint-space destination: values for joints (1-based), absolute or relative (AML DMOVE)."""

    joints: tuple[int, ...]
    values: tuple[Expr, ...]
    relative: bool = False
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class ViaPoint:
    """An intermediate frame passed through, with optional segment duration / velocity."""

    pose: Expr
    duration: Expr | None = None
    velocity: Expr | None = None
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Deproach:
    """An approach or departure: a distance vector, a unit direction (default distance), or a frame."""

    value: Expr
    kind: str  # "offset" | "direction" | "frame"
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class DurationSpec:
    """``DURATION = t`` (``exactly``), ``>= t`` (``at_least``) or ``<= t`` (``at_most``)."""

    relation: str
    value: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class ForceSpec:
    """``FORCE(axis) = f`` or ``TORQUE(axis) = m``: force control along ``axis``."""

    kind: str  # "force" | "torque"
    axis: Expr
    value: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Monitor:
    """A condition monitor: while active, when ``condition`` becomes true, run ``action``."""

    uid: int
    label: str | None
    condition: Expr
    action: tuple[Stmt, ...]
    deferred: bool = False
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class MotionProfile:
    """AML's ``<speed, acceleration, deceleration>``, in the moved joints' units per second (s²)."""

    speed: Expr
    acceleration: Expr
    deceleration: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Move:
    """One motion of ``subject`` (an arm, or a frame affixed to one)."""

    subject: Expr
    target: FrameTarget | JointTarget
    via: tuple[ViaPoint, ...] = ()
    approach: Deproach | None = None
    departure: Deproach | None = None
    directly: bool = False
    duration: DurationSpec | None = None
    speed_factor: Expr | None = None
    force_frame: Expr | None = None
    force_frame_mode: str | None = None  # "world" | "hand"
    forces: tuple[ForceSpec, ...] = ()
    stiffness: tuple[Expr, ...] = ()
    config: tuple[str, ...] = ()  # e.g. ("LEFTY", "ABOVE", "NOFLIP"); extension for the PUMA
    path: str = "joint"  # "joint" | "straight" (extension)
    monitors: tuple[Monitor, ...] = ()
    guards: tuple[Expr, ...] = ()  # AML monitor values: the motion stops when one trips
    profile: MotionProfile | None = None
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


# ---- statements ---------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Declare:
    """Allocate a variable (arrays get their bounds)."""

    var: Var
    bounds: tuple[tuple[Expr, Expr], ...] = ()
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Assign:
    """``target ← value``."""

    target: Var | Element
    value: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Block:
    """A sequence with its own variables; ``name`` is the BEGIN name, if any."""

    body: tuple[Stmt, ...]
    name: str | None = None
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class If:
    """Two-way branch."""

    condition: Expr
    then: tuple[Stmt, ...]
    else_: tuple[Stmt, ...] = ()
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class While:
    """Pre-tested loop."""

    condition: Expr
    body: tuple[Stmt, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class DoUntil:
    """Post-tested loop."""

    body: tuple[Stmt, ...]
    condition: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class For:
    """Counting loop ``var ← start STEP step UNTIL until`` (inclusive, ALGOL semantics)."""

    var: Var
    start: Expr
    step: Expr
    until: Expr
    body: tuple[Stmt, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class CaseArm:
    """The statements run when the selector equals one of ``labels``."""

    labels: tuple[int, ...]
    body: tuple[Stmt, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Case:
    """Multi-way branch on an integer selector; no arm matching is a run-time error."""

    selector: Expr
    arms: tuple[CaseArm, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Cobegin:
    """Branches that run concurrently; the statement ends when all have ended."""

    branches: tuple[tuple[Stmt, ...], ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class MoveStmt:
    """A motion statement."""

    move: Move
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Hand:
    """``open`` / ``close`` a hand (optionally to an opening), or ``move`` it to an opening (AML)."""

    op: str
    hand: Device
    width: Expr | None = None
    guards: tuple[Expr, ...] = ()  # AML monitor values: the fingers stop when one trips
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Center:
    """Close the hand on an object while the arm complies, centring the hand on it."""

    arm: Device
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Stop:
    """Stop the motion of ``arm`` (all motions if None); in a monitor it ends that MOVE."""

    arm: Device | None = None
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Affix:
    """Attach ``child`` to ``parent`` at ``at`` (or at their current relation)."""

    child: Var | Element
    parent: Var | Element | Device
    at: Expr | None = None
    rigid: bool = False
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Unfix:
    """Detach ``child`` from ``parent``."""

    child: Var | Element
    parent: Var | Element | Device
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class ArmMonitor:
    """Arm (start watching) a stand-alone monitor: active, unless deferred, until its block ends."""

    monitor: Monitor
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Enable:
    """Enable a labelled monitor."""

    monitor: int
    label: str
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Disable:
    """Disable a labelled monitor."""

    monitor: int
    label: str
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Signal:
    """Increment an event."""

    event: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Wait:
    """Wait until an event is positive, then decrement it."""

    event: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Pause:
    """Let simulated time pass."""

    duration: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Abort:
    """Stop everything and end the program with a message."""

    items: tuple[Expr, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Print:
    """Print strings and values."""

    items: tuple[Expr, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Prompt:
    """Print and wait for the operator."""

    items: tuple[Expr, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class CallProc:
    """Call a procedure as a statement (REFERENCE arguments are variables or elements)."""

    proc: int
    name: str
    args: tuple[Expr, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Effect:
    """A built-in with a side effect on the cell: ``speed`` (AML SPEED), ``guide`` (GUIDE)."""

    fn: str
    args: tuple[Expr, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Return:
    """Return from the current procedure (with a value for typed procedures)."""

    value: Expr | None = None
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


Stmt = (
    Declare
    | Assign
    | Block
    | If
    | While
    | DoUntil
    | For
    | Case
    | Cobegin
    | MoveStmt
    | Hand
    | Center
    | Stop
    | Affix
    | Unfix
    | ArmMonitor
    | Enable
    | Disable
    | Signal
    | Wait
    | Pause
    | Abort
    | Print
    | Prompt
    | CallProc
    | Effect
    | Return
)

# ---- program ------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Param:
    """A formal parameter: the variable that holds it, and whether it is passed by reference."""

    var: Var
    by_reference: bool = False


@dataclass(frozen=True, slots=True)
class Procedure:
    """A procedure; ``result`` is None for a proper procedure."""

    uid: int
    name: str
    params: tuple[Param, ...]
    result: Type | None
    body: tuple[Stmt, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Program:
    """A checked program: top-level statements, procedures, and the files it was read from."""

    dialect: str
    body: tuple[Stmt, ...]
    procedures: tuple[Procedure, ...] = ()
    files: tuple[str, ...] = ()
    span: Span = field(default=NO_SPAN, compare=False, repr=False)
