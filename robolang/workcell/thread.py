"""A threaded hole's torque on a bolt screwed into it: the torque–angle model of a joint.

PyBullet has no threads. What screwing needs from one is the tightening torque: negligible
while the bolt turns in, then rising with the angle turned past the moment the head seats —
the torque–angle curve by which nutrunners are specified (the slope is the joint's
stiffness). This model gives exactly that: a bolt counts as *in* the hole when its axis is
within the hole's radius and parallel to it and its tip is below the entrance; it *seats*
when it touches the holed body on a face perpendicular to the axis (its head on the top); from
then on the thread opposes tightening (clockwise seen from above, a right-hand thread) with
``rate`` N·m per degree past the seating angle. A bolt nobody holds does not unwind: the
thread is self-locking, so its turning about the axis is stopped. The bolt's advance per turn
is not modelled (the program drives the bolt down itself, as in the seed's insertion).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robolang.spatial.types import FloatArray


@dataclass(frozen=True)
class Thread:
    """A threaded hole: its axis point and entrance height (station), radius (m), rate (N·m/°)."""

    x: float
    y: float
    top: float
    radius: float
    rate: float


@dataclass
class Engagement:
    """A bolt in a threaded hole: its unwrapped angle about the axis and where it seated."""

    angle: float
    last_yaw: float
    seated_at: float | None = None
    torque: float = 0.0


def of_body(pose: FloatArray, spec: tuple[float, float, float, float, float]) -> Thread:
    """The thread a cell body at ``pose`` declares (``Body.thread``: x, y, top in its frame, radius, rate)."""
    tx, ty, top, radius, rate = spec
    at = pose @ np.array([tx, ty, top, 1.0])
    return Thread(float(at[0]), float(at[1]), float(at[2]), radius, rate)


def inside(thread: Thread, pose: FloatArray) -> bool:
    """Whether a bolt whose frame (tip at the origin, axis z) is ``pose`` is in the hole."""
    axis = pose[:3, 2]
    tip = pose[:3, 3]
    return bool(axis[2] > 0.99 and math.hypot(tip[0] - thread.x, tip[1] - thread.y) < thread.radius
                and tip[2] < thread.top)


def yaw(pose: FloatArray) -> float:
    """The bolt's angle about the vertical (rad)."""
    return math.atan2(pose[1, 0], pose[0, 0])


def update(thread: Thread, state: Engagement, pose: FloatArray, seated_now: bool) -> float:
    """Advance ``state`` to ``pose``; returns the thread's torque on the bolt about +z (N·m)."""
    y = yaw(pose)
    step = (y - state.last_yaw + math.pi) % (2 * math.pi) - math.pi
    state.angle += step
    state.last_yaw = y
    if state.seated_at is None and seated_now:
        state.seated_at = state.angle
    if state.seated_at is None:
        state.torque = 0.0
    else:  # tightening turns the bolt clockwise from above: its angle decreases
        past = max(0.0, state.seated_at - state.angle)
        state.torque = thread.rate * math.degrees(past)
    return state.torque


def torque_vector(torque: float) -> FloatArray:
    """The thread's torque on the bolt as a station-frame vector (about the vertical)."""
    return np.array([0.0, 0.0, torque])
