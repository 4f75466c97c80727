"""The AML checker: names, arity, joint numbers and literal shapes; turns AML nodes into the IR.

AML is dynamically typed, so most values get the IR's dynamic type and arithmetic becomes
``aml.*`` operations that work element-wise on aggregates at run time. What can be known
statically is checked here: names (with "did you mean"), the arity of routines and SUBRs, joint
numbers and names against the robot, the shapes of literal goals, sensor names, and frames
written ``<<x, y, z>, EULERROT(<a, b, c>)>``. Joint values become SI in the IR (inches and
degrees are multiplied out per joint), so the executor sees the same motions as for AL.

The :class:`AmlChecker` (``checker``) holds names, statements and expressions; joint
selectors and MOVE are in ``motion``, routines with a value in ``routines``.
"""

from __future__ import annotations

from robolang.aml.check.checker import AmlChecker as AmlChecker, check_program as check_program
from robolang.aml.check.symbols import (
    AmlCheckResult as AmlCheckResult,
    JointInfo as JointInfo,
    SubrSym as SubrSym,
)
