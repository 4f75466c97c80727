"""Playing a joint log back on the simulated arms (``robolang replay``): guided programming's playback.

The arms first move, jerk-limited, from where the cell starts them to the log's first sample;
then every control tick commands the log's joints interpolated linearly in time. Values outside
a joint's range stop the replay with a message naming the file's row.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from robolang.backends.protocol import Backend
from robolang.motion import trajectory as traj_mod
from robolang.recording.protocol import ArmSample, Recorder
from robolang.recording.trajectory_csv import JointLog, TrajectoryError
from robolang.runtime.executor import RunEvent, RunResult
from robolang.workcell.cell import Cell


def replay(log: JointLog, cell: Cell, world: Backend, path: Path, tick_hz: float = 240.0,
           recorder: Recorder | None = None) -> RunResult:
    """Play ``log`` back on ``world``; the result reads like a run's (no statements)."""
    for arm, q in log.joints.items():
        robot = cell.arms[arm].robot
        bad = np.argwhere((q < robot.lower - 1e-9) | (q > robot.upper + 1e-9))
        if len(bad):
            row, joint = (int(v) for v in bad[0])
            raise TrajectoryError(f"{path}:{row + 2}: {arm} joint {joint + 1} is outside its range")
    dt = 1.0 / tick_hz
    decimation = max(1, round(tick_hz / 60.0))
    ticks = 0
    # move to the start of the log
    lead = {arm: traj_mod.plan(np.array([world.joint_positions(arm), q[0]]),
                                 traj_mod.limits_of(cell.arms[arm].robot))
            for arm, q in log.joints.items()}
    lead_time = max(t.duration for t in lead.values())
    for arm, opening in log.grippers.items():
        world.command_gripper(arm, float(opening[0]))
    steps = math.ceil(lead_time / dt - 1e-9)
    for k in range(1, steps + 1):
        for arm, t in lead.items():
            world.command(arm, t.position(k * dt))
        world.step(dt)
        ticks += 1
    # then the log, on the control-tick grid of its own times (so samples land where it has them)
    offset = ticks * dt
    first, last = round(float(log.times[0]) / dt), round(float(log.times[-1]) / dt)
    sent: dict[str, np.ndarray] = {}
    for tick in range(first, last + 1):
        t_log = tick * dt
        for arm, q in log.joints.items():
            sent[arm] = np.array([np.interp(t_log, log.times, q[:, j]) for j in range(q.shape[1])])
            world.command(arm, sent[arm])
            world.command_gripper(arm, float(np.interp(t_log, log.times, log.grippers[arm])))
        world.step(dt)
        ticks += 1
        if recorder is not None and tick % decimation == 0:
            arms = {a: ArmSample(world.joint_positions(a), sent[a], world.wrench(a), world.gripper(a)[0])
                    for a in log.joints}
            recorder.sample(t_log + offset, ticks, arms, world.object_poses())
    sim_time = ticks * dt
    arms_out = {}
    for name, spec in cell.arms.items():
        q = world.joint_positions(name)
        arms_out[name] = {"joints": q, "robot": spec.robot, "tool_frame": spec.robot.fk(q),
                          "gripper": world.gripper(name)[0], "peak_wrench": world.peak_wrench(name)}
    event = RunEvent(round(sim_time, 6), str(path), 0, "print",
                     f"replayed {len(log.times)} samples over {float(log.times[-1] - log.times[0]):.3f} s")
    return RunResult("ok", "", 0, sim_time, 0, [event], [], arms_out, dict(world.object_poses()))
