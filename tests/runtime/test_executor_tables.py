"""The executor's statement table covers exactly the IR's statement classes."""

import inspect
import typing

from robolang.ir import nodes as ir
from robolang.runtime import executor
from robolang.runtime.executor.dispatch import HANDLERS


def test_every_statement_class_has_a_handler_and_nothing_else_does() -> None:
    statement_classes = set(typing.get_args(ir.Stmt))
    assert statement_classes  # ir.Stmt is a union of classes
    assert set(HANDLERS) == statement_classes


def test_handlers_are_generator_functions_of_the_executor_the_statement_and_its_names() -> None:
    for kind, handler in HANDLERS.items():
        assert inspect.isgeneratorfunction(handler), kind.__name__
        assert list(inspect.signature(handler).parameters)[:1] == ["ex"], kind.__name__
        assert len(inspect.signature(handler).parameters) == 3, kind.__name__


def test_enable_and_disable_share_one_handler() -> None:
    assert HANDLERS[ir.Enable] is HANDLERS[ir.Disable]


def test_the_package_keeps_the_public_names_of_the_old_module() -> None:
    for name in ("Executor", "RunOptions", "RunEvent", "RunResult", "StepResult", "RECURSION_LIMIT",
                 "DEPROACH_DISTANCE", "FORCE_ADMITTANCE", "CENTER_TIMEOUT"):
        assert hasattr(executor, name), name
    assert executor.RunOptions().tick_hz == 240.0


def test_a_move_plans_from_values_without_a_backend() -> None:
    import numpy as np

    import robolang
    from robolang.motion import trajectory as traj_mod
    from robolang.runtime.executor.planning import MoveRequest, plan
    from robolang.source import NO_SPAN

    robot = robolang.robot("puma560")
    q0 = np.zeros(robot.dof)
    goal = q0.copy()
    goal[0] = 0.5
    limits = traj_mod.limits_of(robot, 1.0)
    fastest = plan(MoveRequest("barm", robot, q0, limits, NO_SPAN, 1.0, NO_SPAN, joint_goal=goal), 3600.0)
    assert np.allclose(fastest.end, goal) and fastest.duration > 0
    slower = plan(MoveRequest("barm", robot, q0, limits, NO_SPAN, 2.0, NO_SPAN, joint_goal=goal), 3600.0)
    assert abs(slower.duration - 2 * fastest.duration) < 1e-6
