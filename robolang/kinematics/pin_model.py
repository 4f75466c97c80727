"""Pinocchio adapter: builds a model from the robot's generated URDF and evaluates it.

The only module of the kinematics library that imports ``pinocchio``. Each robot gets its
model built once (cached on the Robot) and one ``Data`` workspace per thread; every call
runs its own forward kinematics, so no result depends on an earlier call.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
import pinocchio as pin

from robolang.spatial.types import FloatArray

if TYPE_CHECKING:
    from robolang.kinematics.robot import Robot


@dataclass(frozen=True)
class PinModel:
    """A Pinocchio model of a robot and the ids of its flange and tool frames."""

    model: Any
    flange_id: int
    tool_id: int
    local: threading.local

    def data(self) -> Any:
        """Return the Data workspace of the calling thread."""
        d = getattr(self.local, "data", None)
        if d is None:
            d = self.model.createData()
            self.local.data = d
        return d


def model_of(robot: Robot) -> PinModel:
    """The (cached) Pinocchio model of ``robot``; its root is DH frame 0 (base excluded)."""
    cached = robot._cache.get("pin")
    if cached is None:
        model = pin.buildModelFromXML(robot.urdf())
        cached = PinModel(model, model.getFrameId("flange"), model.getFrameId("tool"), threading.local())
        robot._cache["pin"] = cached
    return cached


def tool_pose(robot: Robot, q: FloatArray) -> FloatArray:
    """⁰T_n · tool for one configuration, as a new 4x4 array."""
    pm = model_of(robot)
    data = pm.data()
    pin.forwardKinematics(pm.model, data, q)
    pin.updateFramePlacement(pm.model, data, pm.tool_id)
    # .homogeneous is a fresh array that owns its data (not a view into Data)
    return np.asarray(data.oMf[pm.tool_id].homogeneous, dtype=np.float64)
