"""Hands and affixment: HAND, CENTER, AFFIX and UNFIX."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from robolang.ir import nodes as ir
from robolang.motion import trajectory as traj_mod
from robolang.runtime.errors import RuntimeFailure
from robolang.runtime.executor.arms import find_arm, find_hand_arm
from robolang.runtime.executor.dispatch import handles
from robolang.runtime.executor.evaluation import evg, read_slot, slot_of, world_of_parent, write_raw
from robolang.runtime.executor.monitors import evaluate_guards
from robolang.runtime.executor.state import Centering, Env, Gen, HandDone, Motion, MotionDone
from robolang.runtime.frames import Link
from robolang.runtime.values import Slot
from robolang.spatial import rigid_inverse

if TYPE_CHECKING:
    from robolang.runtime.executor.core import Executor


@handles(ir.Hand)
def _hand(ex: Executor, s: ir.Hand, env: Env) -> Gen:
    arm = find_hand_arm(ex, s.hand.name, s.hand.span)
    lo, hi = arm.spec.hand_range
    current, _ = ex.backend.gripper(arm.spec.name)
    if s.width is None:
        goal = hi if s.op == "open" else lo
    else:
        width = yield from evg(ex, s.width, env)
        goal = float(width) + (current if s.op == "move_by" else 0.0)
        if not lo - 1e-9 <= goal <= hi + 1e-9:
            raise RuntimeFailure(
                "E701",
                f"{s.hand.name} opens from {lo * 1e3:g} to {hi * 1e3:g} mm; "
                f"{goal * 1e3:.1f} mm is outside",
                s.width.span,
            )
    guards = yield from evaluate_guards(ex, s.guards, env)
    ex.backend.command_gripper(arm.spec.name, goal)
    wait = HandDone(arm.spec.name, guards)
    if not ex.backend.gripper(arm.spec.name)[1]:
        return  # already there
    ex.hands_moving[arm.spec.name] = wait
    yield wait


@handles(ir.Center)
def _center(ex: Executor, s: ir.Center, env: Env) -> Gen:
    # close the hand; on a physical backend the arm yields along the fingers' axis meanwhile
    # (see compliance.center_step); on the exact kinematic one there is nothing to centre on
    spec = (
        find_arm(ex, s.arm.name, s.arm.span).spec
        if s.arm.kind == "arm"
        else find_hand_arm(ex, s.arm.name, s.arm.span).spec
    )
    ex.backend.command_gripper(spec.name, spec.hand_range[0])
    wait = HandDone(spec.name, [])
    ex.hands_moving[spec.name] = wait
    state = ex.arms[spec.name]
    if not ex.backend.exact and state.motion is None:
        # the arm complies sideways while the fingers close, so both end up touching
        q = ex.backend.joint_positions(spec.name)
        robot = spec.robot
        hold = traj_mod.stationary(q)
        centring = Centering(robot, robot.fk(q), q, started=ex.t)
        motion = Motion(spec.name, hold, ex.t, s.span, [], [], centering=centring)
        motion.limits = traj_mod.limits_of(robot, 1.0)
        state.motion = motion
        ex.motions.append(motion)
        yield wait
        yield MotionDone(motion)  # the arm may still be centring after the fingers stop
        return
    yield wait


@handles(ir.Affix)
def _affix(ex: Executor, s: ir.Affix, env: Env) -> Gen:
    child = yield from slot_of(ex, s.child, env)
    if isinstance(s.parent, ir.Device):
        find_arm(ex, s.parent.name, s.parent.span)
        parent: Slot | str = s.parent.name
    else:
        parent = yield from slot_of(ex, s.parent, env)
        if parent.key == child.key or ex.tree.would_cycle(child, parent):
            raise RuntimeFailure(
                "E714", f"affixing {child.label} to {parent.label} would make it follow itself", s.span
            )
    parent_world = world_of_parent(ex, parent, s.span)
    if s.at is not None:
        rel = yield from evg(ex, s.at, env)
    else:
        rel = rigid_inverse(parent_world) @ read_slot(ex, child, s.child.span)
    ex.tree.affix(Link(child, parent, np.array(rel, dtype=float), s.rigid))
    root, chain = ex.tree.root(child)
    if isinstance(root, str):
        total = np.eye(4)
        for link in chain:
            total = total @ link.relation
        ex.backend.attach(root, child.label, total)


@handles(ir.Unfix)
def _unfix(ex: Executor, s: ir.Unfix, env: Env) -> Gen:
    child = yield from slot_of(ex, s.child, env)
    link = ex.tree.link_of(child)
    if isinstance(s.parent, ir.Device):
        parent_label = s.parent.name
    else:
        parent_slot = yield from slot_of(ex, s.parent, env)
        parent_label = parent_slot.label
    if link is None or link.parent_label.lower() != parent_label.lower():
        raise RuntimeFailure("E714", f"{child.label} is not affixed to {parent_label}", s.span)
    world = read_slot(ex, child, s.span)
    ex.tree.unfix(child)
    write_raw(ex, child, world)
    ex.backend.detach(child.label)
