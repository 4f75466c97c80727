"""AML motion: joint selectors, MOVE and DMOVE of joints, the gripper or the arm's frame."""

from __future__ import annotations

from typing import TYPE_CHECKING

from robolang.aml import nodes as n
from robolang.aml.check.symbols import Selection, arm_device
from robolang.aml.prelude import ARM_NAMES, DEG, GRIPPER_NAMES, RS1_JOINT_NAMES
from robolang.checking import decimal_comma
from robolang.frontend import with_article
from robolang.ir import nodes as ir, types as t
from robolang.source import NO_SPAN
from robolang.units import INCH, LENGTH

if TYPE_CHECKING:
    from robolang.aml.check.checker import AmlChecker


def selection(chk: AmlChecker, node: n.Expr) -> Selection:
    """A joint selector: a joint number, a joint or gripper name, ARM, or an aggregate of them."""
    items = node.items if isinstance(node, n.Aggregate) else (node,)
    sel = Selection()
    joints: list[int] = []
    for item in items:
        if isinstance(item, n.Number):
            if not item.value.is_integer() or not 1 <= item.value <= chk.info.dof:
                chk.error(
                    "E601",
                    f"the {chk.info.robot} has joints 1 to {chk.info.dof}, not {item.text}",
                    item.span,
                    hint="the gripper is GRIPPER (or PINZA)",
                )
                continue
            joints.append(int(item.value))
        elif isinstance(item, n.Name) and item.name.lower() in GRIPPER_NAMES:
            sel.gripper = True
        elif (
            isinstance(item, n.Name) and item.name.lower() in ARM_NAMES and not isinstance(node, n.Aggregate)
        ):
            sel.arm = True
        elif isinstance(item, n.Name) and chk.info.robot == "rs1" and item.name.lower() in RS1_JOINT_NAMES:
            joints.append(RS1_JOINT_NAMES[item.name.lower()])
        elif isinstance(item, n.Name) and item.name.upper().startswith("J") and item.name[1:].isdigit():
            number = int(item.name[1:])
            if 1 <= number <= chk.info.dof:
                joints.append(number)
            else:
                chk.error("E601", f"the {chk.info.robot} has joints J1 to J{chk.info.dof}", item.span)
        else:
            chk.error(
                "E602",
                "a joint selector is a joint number, a joint name, GRIPPER, ARM, or an "
                "aggregate of joint numbers",
                getattr(item, "span", NO_SPAN),
                hint="for example MOVE(<1, 4>, <10, 20>) or MOVE(GRIPPER, 2.5)",
            )
    if len(set(joints)) != len(joints):
        chk.error("E602", "a joint appears twice in the selector", node.span)
    sel.joints = tuple(joints)
    if isinstance(node, n.Aggregate) and not node.items:
        chk.error("E602", "the joint selector is empty", node.span, hint="name at least one joint: <1>")
    if sel.gripper and joints:
        chk.error(
            "E602",
            "move the gripper in its own MOVE",
            node.span,
            hint="MOVE(GRIPPER, opening); then MOVE(joints, goals)",
        )
    return sel


def move(chk: AmlChecker, call: n.Call, relative: bool) -> list[ir.Stmt]:
    """``MOVE(selector, goals[, profile or monitors])``; DMOVE moves by the goals (``relative``)."""
    if not chk.arity(call):
        return []
    errors_before = sum(d.is_error for d in chk.diagnostics)
    sel = chk.selection(call.args[0])
    if sum(d.is_error for d in chk.diagnostics) > errors_before:
        return []  # one mistake in the selector: no second error about the goals
    third = _third(chk, call, sel)
    if third is None:
        return []
    guards, profile = third
    if sel.arm:
        return _move_arm(chk, call, relative, guards, profile)
    if sel.gripper:
        return _move_gripper(chk, call, relative, guards)
    if not sel.joints:
        return []
    prelude: list[ir.Stmt] = []
    raw = _goal_values(chk, call.args[1], len(sel.joints), call, prelude)
    if not raw:
        return []
    values = []
    for j, v in zip(sel.joints, raw, strict=True):
        prismatic = chk.info.prismatic[j - 1]
        unit = ir.Const(INCH if prismatic else DEG, t.TRUTH, "inches" if prismatic else "deg", v.span)
        values.append(ir.Apply("mul", (v, unit), t.TRUTH, v.span))
    target = ir.JointTarget(sel.joints, tuple(values), relative, call.span)
    motion = ir.Move(arm_device(call.span), target, guards=guards, profile=profile, span=call.span)
    return [*prelude, ir.MoveStmt(motion, call.span)]


def _third(
    chk: AmlChecker, call: n.Call, sel: Selection
) -> tuple[tuple[ir.Expr, ...], ir.MotionProfile | None] | None:
    """The monitors or the speed profile of a MOVE's third argument; None when it is wrong."""
    name = call.name.upper()
    goal_node = call.args[1]
    third = call.args[2] if len(call.args) > 2 else None
    if third is None:
        return (), None
    items3 = [chk.expr(i) for i in third.items] if isinstance(third, n.Aggregate) else []
    if len(items3) == 3 and not any(_monitor_like(chk, v) for v in items3):
        s, a, d = items3
        if sel.gripper:
            chk.error(
                "E604",
                "the gripper takes no speed profile",
                third.span,
                hint="give the profile to a MOVE of arm joints",
            )
            return None
        return (), ir.MotionProfile(s, a, d, third.span)
    if isinstance(third, n.Number):
        comma = decimal_comma(goal_node, third)
        if comma is not None:
            chk.diagnostics.append(comma)
        else:
            chk.error(
                "E604",
                f"the third argument of {name} is <speed, acceleration, deceleration> or a monitor",
                third.span,
            )
        return None
    items = third.items if isinstance(third, n.Aggregate) else (third,)
    guards = tuple(items3) if items3 else tuple(chk.expr(i) for i in items)
    for g, node in zip(guards, items, strict=True):
        if not isinstance(g.type, t.MonitorType | t.DynamicType | t.ErrorType):
            chk.error(
                "E604",
                f"{name} stops on monitors; this is {with_article(str(g.type))}",
                node.span,
                hint="make one with MONITOR(<sensors>, type, low, high)",
            )
    return guards, None


def _move_arm(
    chk: AmlChecker,
    call: n.Call,
    relative: bool,
    guards: tuple[ir.Expr, ...],
    profile: ir.MotionProfile | None,
) -> list[ir.Stmt]:
    """``MOVE(ARM, frame)``: the hand to a frame."""
    if relative:
        chk.error(
            "E603",
            "DMOVE moves joints; move the arm relative to where it is with "
            "MOVE(ARM, DOT(WHERE(ARM), offset))",
            call.args[0].span,
        )
        return []
    goal_node = call.args[1]
    goal = chk.expr(goal_node)
    if not isinstance(goal.type, t.FrameType | t.TransType | t.DynamicType | t.ErrorType):
        chk.error(
            "E603",
            f"MOVE(ARM, …) needs a frame, not {with_article(str(goal.type))}",
            goal_node.span,
            hint="a frame is <<x, y, z>, EULERROT(<a, b, c>)>",
        )
    target = ir.FrameTarget(goal, goal_node.span)
    motion = ir.Move(arm_device(call.span), target, guards=guards, profile=profile, span=call.span)
    return [ir.MoveStmt(motion, call.span)]


def _move_gripper(
    chk: AmlChecker, call: n.Call, relative: bool, guards: tuple[ir.Expr, ...]
) -> list[ir.Stmt]:
    """``MOVE(GRIPPER, opening)``: the opening in inches."""
    goal_node = call.args[1]
    width = _goal_values(chk, goal_node, 1, call)
    if not width:
        return []
    value = ir.Apply(
        "mul",
        (width[0], ir.Const(INCH, t.ScalarType(LENGTH), "inches", width[0].span)),
        t.ScalarType(LENGTH),
        goal_node.span,
    )
    hand = ir.Device("bhand", "hand", t.ScalarType(LENGTH), call.span)
    return [ir.Hand("move_by" if relative else "move", hand, value, guards, call.span)]


def _monitor_like(chk: AmlChecker, value: ir.Expr) -> bool:
    """A monitor, or a variable that has been given one."""
    return isinstance(value.type, t.MonitorType) or (
        isinstance(value, ir.Var) and value.uid in chk.monitor_vars
    )


def _goal_values(
    chk: AmlChecker, node: n.Expr, count: int, call: n.Call, prelude: list[ir.Stmt] | None = None
) -> list[ir.Expr]:
    """The goal of each selected joint (AML units): items of a literal, or of a value at run time.

    A computed goal is evaluated once, into a temporary variable (``prelude`` receives its
    declaration and assignment), and the joints take its items.
    """
    if isinstance(node, n.Aggregate):
        if len(node.items) != count:
            chk.error(
                "E605",
                f"{call.name.upper()} selects {count} joint(s) but gives {len(node.items)} goal(s)",
                node.span,
            )
            return []
        return [chk.expr(i) for i in node.items]
    value = chk.expr(node)
    if count == 1:
        return [value]
    if prelude is not None and not isinstance(value, ir.Var):
        owner = chk.current.uid if chk.current is not None else 0
        temp = ir.Var(f"goal@{node.span.line}:{node.span.column}", chk.uid(), t.DYNAMIC, owner, node.span)
        prelude += [ir.Declare(temp, (), node.span), ir.Assign(temp, value, node.span)]
        value = temp
    return [
        ir.Apply("aml.item", (value, ir.Const(float(i), t.TRUTH, str(i), node.span)), t.DYNAMIC, node.span)
        for i in range(1, count + 1)
    ]
