"""Inverse kinematics: closed-form solvers with configuration indicators, and a numeric one.

See :mod:`robolang.kinematics.ik.solve` for the policy and
:mod:`robolang.kinematics.ik.types` for the indicators and result records.
"""

from robolang.kinematics.ik.types import (
    Arm as Arm,
    ArmConfig as ArmConfig,
    Elbow as Elbow,
    IKResult as IKResult,
    IKSolution as IKSolution,
    IKStatus as IKStatus,
    Wrist as Wrist,
)
