"""robolang: an interpreter for the robot languages AL and AML on real kinematics.

The public Python API works in SI units (m, rad, s, N). Heavy libraries (pinocchio,
pybullet, rerun) are imported only when a feature needs them.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

__version__ = "0.1.0"

if TYPE_CHECKING:
    from robolang.kinematics.robot import Robot


def robot(name: str) -> Robot:
    """A robot model by name, or by the path of a model file ending in ``.toml``.

    Shipped models: ``puma560``, ``stanford``, ``rs1``, ``cylindrical``, ``planar2``.
    """
    from robolang.kinematics.robot import robot as _robot

    return _robot(name)


def robots() -> list[str]:
    """Names of the shipped robot models."""
    from robolang.kinematics.robot import available_robots

    return available_robots()


__all__ = ["__version__", "robot", "robots"]
