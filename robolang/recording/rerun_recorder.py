"""Recording a run to a rerun ``.rrd`` file: the cell's geometry, the arms' motion, series and logs.

Entity paths and timelines (fixed, so that tools and tests can rely on them):

* timelines ``sim_time`` (simulated seconds) and ``step`` (control ticks);
* ``/<arm>/…`` — the arm's URDF geometry (rerun's URDF loader), its links named ``<arm>_link1``…
  as transform frames; ``/tf`` carries the joints' transforms over time, ``/tf_static`` their
  origins, and the arm's base placement attaches ``<arm>_base_link`` to the world;
* ``/cell/<body>`` — the cell's bodies (boxes, cylinders, spheres, drilled blocks as meshes),
  moving ones with their poses over time; ``/cell/table``;
* ``/series/<arm>/q_actual``, ``/series/<arm>/q_commanded`` (SI: rad or m per joint),
  ``/series/<arm>/wrench`` (N, N·m: what the environment exerts on the hand, station frame),
  ``/series/<arm>/gripper`` (m);
* ``/monitors/<name>`` — what each armed monitor watches, with its limits: an AL condition
  ``a > b`` (or <, ≥, ≤) as (a, b), an AML monitor as (reading, low, high), in SI or the AML
  sensor's unit; ``<name>`` is the monitor's label or ``line<N>``, an AML sensor's name;
* ``/log/program`` — every executed statement (``file:line  text``), ``/log/print`` — PRINT and
  PROMPT, ``/log/monitors`` — monitor trips, ``/log/diagnostics`` — errors, with the ABORT
  (level ERROR), warnings and the physics' ``slip`` and ``moving`` events (WARN), and the arms'
  ``stop`` events, an arm braked to rest (INFO).

Samples are buffered and sent in columns (``send_columns``) when the recording closes, so
recording costs little per tick. The recording is closed (flushed, complete) however the run
ends: normally, by ABORT, by a run-time error or by a signal.
"""

from __future__ import annotations

import errno
import re
import tempfile
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from robolang.recording.protocol import ArmSample, Event
from robolang.spatial.types import FloatArray
from robolang.workcell.cell import ArmSpec, Cell

#: The text-log level of the events logged to ``/log/diagnostics`` (the others: ERROR).
LEVELS = {"stop": "INFO", "note": "INFO", "warning": "WARN", "slip": "WARN", "moving": "WARN"}


def _prefixed_urdf(xml: str, arm: str) -> str:
    """The URDF with its robot, links and joints renamed ``<arm>_…`` (frame names are global)."""
    xml = re.sub(r'<robot name="[^"]*"', f'<robot name="{arm}"', xml, count=1)
    xml = re.sub(r'(<(?:link|joint) name=")([^"]+)"', lambda m: f'{m.group(1)}{arm}_{m.group(2)}"', xml)
    return re.sub(r'(<(?:parent|child) link=")([^"]+)"', lambda m: f'{m.group(1)}{arm}_{m.group(2)}"', xml)


def arm_urdf(spec: ArmSpec) -> str:
    """The arm as the simulation builds it (with the gripper when the tool allows one)."""
    from robolang.backends.bullet_model import gripper_urdf
    from robolang.kinematics.urdf import to_urdf

    try:
        return gripper_urdf(spec.robot, spec.hand_range[1])
    except ValueError:
        return to_urdf(spec.robot)


class RerunRecorder:
    """A :class:`Recorder` writing a rerun ``.rrd`` file (see the module docstring)."""

    def __init__(self, path: Path, cell: Cell, name: str) -> None:
        import rerun as rr

        self._rr = rr
        self.path = path
        self.cell = cell
        self.rec = rr.RecordingStream("robolang", recording_id=f"{name}@{cell.name}")
        try:
            self.rec.save(str(path))
        except RuntimeError as exc:  # rerun's own error for a file it cannot write (disk full …)
            raise OSError(errno.EIO, f"rerun could not write the recording ({exc})", str(path)) from None
        self.rec.set_log_time_enabled(False)
        self.rec.log("/", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        self._times: list[float] = []
        self._steps: list[int] = []
        self._arms: dict[str, list[ArmSample]] = {a: [] for a in cell.arms}
        self._objects: dict[str, list[FloatArray]] = {}
        self._monitor_rows: dict[str, tuple[list[float], list[list[float]]]] = {}
        self._trees: dict[str, object] = {}
        self._closed = False
        # the arms' URDF files are read while they are logged; a run killed later leaves none behind
        with tempfile.TemporaryDirectory(prefix="robolang-rrd-") as folder:
            for name_, spec in cell.arms.items():
                self._log_arm(name_, spec, Path(folder))
        self._log_cell()

    def _log_arm(self, name: str, spec: ArmSpec, folder: Path) -> None:
        rr = self._rr
        urdf = folder / f"{name}.urdf"
        urdf.write_text(_prefixed_urdf(arm_urdf(spec), name), encoding="utf-8")
        tree = rr.urdf.UrdfTree.from_file_path(str(urdf))
        tree.log_urdf_to_recording(self.rec)
        self._trees[name] = tree
        base = spec.robot.base
        self.rec.log(f"/{name}/placement", rr.Transform3D(
            translation=base[:3, 3], mat3x3=base[:3, :3], parent_frame="tf#/",
            child_frame=f"{name}_base_link"), static=True)
        joint_names = [f"q{i + 1}" for i in range(spec.robot.dof)]
        for series in ("q_actual", "q_commanded"):
            self.rec.log(f"/series/{name}/{series}", rr.SeriesLines(names=joint_names), static=True)
        self.rec.log(f"/series/{name}/wrench", rr.SeriesLines(names=["Fx", "Fy", "Fz", "Tx", "Ty", "Tz"]),
                     static=True)

    def _log_cell(self) -> None:
        rr = self._rr
        if self.cell.table_height is not None:
            self.rec.log("/cell/table", rr.Boxes3D(centers=[[0.0, 0.0, self.cell.table_height - 0.005]],
                                                  half_sizes=[[1.0, 1.0, 0.005]],
                                                  colors=[[140, 115, 90]]), static=True)
        for body in self.cell.bodies:
            path = f"/cell/{body.name}"
            color = [int(255 * c) for c in body.color[:3]]
            sx, sy, sz = body.size
            if body.shape == "box":
                shape = rr.Boxes3D(half_sizes=[[sx / 2, sy / 2, sz / 2]], colors=[color])
            elif body.shape == "sphere":
                shape = rr.Ellipsoids3D(half_sizes=[[sx / 2] * 3], colors=[color])
            elif body.shape == "cylinder":
                lengths, radii, centres = [sz], [sx / 2], [[0.0, 0.0, 0.0]]
                if body.head is not None:
                    lengths.append(body.head[1])
                    radii.append(body.head[0] / 2)
                    centres.append([0.0, 0.0, sz / 2 + body.head[1] / 2])
                shape = rr.Cylinders3D(lengths=lengths, radii=radii, centers=centres, colors=[color])
            elif body.shape == "block_with_hole" and body.hole is not None:
                from robolang.backends.bullet_model import block_with_hole_mesh

                verts, tris = block_with_hole_mesh(body.size, body.hole)
                shape = rr.Mesh3D(vertex_positions=verts, triangle_indices=np.array(tris).reshape(-1, 3),
                                  albedo_factor=color)
            elif body.shape == "gdp" and body.solid is not None:
                verts, tris, _, _ = body.solid.mesh()  # the solid's frame: where the pose puts it
                shape = rr.Mesh3D(vertex_positions=verts, triangle_indices=tris, albedo_factor=color)
            else:
                shape = rr.TextDocument(f"mesh body from {body.mesh}")
            self.rec.log(path, shape, static=True)
            if body.mass == 0:
                self.rec.log(path, rr.Transform3D(translation=body.pose[:3, 3], mat3x3=body.pose[:3, :3]),
                             static=True)

    # ---- Recorder -------------------------------------------------------------------------
    def sample(self, t: float, step: int, arms: Mapping[str, ArmSample],
               objects: Mapping[str, FloatArray]) -> None:
        """Buffer one sample."""
        self._times.append(t)
        self._steps.append(step)
        for name, s in arms.items():
            self._arms[name].append(s)
        for name, pose in objects.items():
            self._objects.setdefault(name, []).append(np.asarray(pose, dtype=float))

    def monitors(self, t: float, values: Mapping[str, tuple[float, ...]]) -> None:
        """Buffer watched values (each monitor has its own times: it watches only while armed)."""
        for name, v in values.items():
            times, rows = self._monitor_rows.setdefault(name, ([], []))
            times.append(t)
            rows.append(list(v))

    def event(self, event: Event) -> None:
        """Log an event at its time."""
        rr = self._rr
        self.rec.set_time("sim_time", duration=event.t_s)
        where = f"{event.file}:{event.line}"
        if event.kind == "trace":
            self.rec.log("/log/program", rr.TextLog(f"{where}  {event.text}", level=rr.TextLogLevel.INFO))
        elif event.kind in ("print", "prompt"):
            self.rec.log("/log/print", rr.TextLog(event.text, level=rr.TextLogLevel.INFO))
        elif event.kind == "monitor":
            self.rec.log("/log/monitors", rr.TextLog(f"{where}  {event.text}", level=rr.TextLogLevel.WARN))
        else:
            level = LEVELS.get(event.kind, "ERROR")
            self.rec.log("/log/diagnostics", rr.TextLog(f"{where}  {event.kind}: {event.text}",
                                                        level=getattr(rr.TextLogLevel, level)))

    def close(self) -> None:
        """Send the buffered columns, flush and close the file."""
        if self._closed:
            return
        self._closed = True
        try:
            try:
                self._send_columns()
            finally:
                self.rec.flush()
                self.rec.disconnect()
        except RuntimeError as exc:  # rerun's own error for a file it cannot write (disk full …)
            raise OSError(errno.EIO, f"rerun could not write the recording ({exc})", str(self.path)) from None

    def _send_columns(self) -> None:
        rr = self._rr
        if not self._times:
            return
        t = np.array(self._times)
        indexes = [rr.TimeColumn("sim_time", duration=t), rr.TimeColumn("step", sequence=self._steps)]
        for name, samples in self._arms.items():
            if len(samples) != len(t):
                continue
            q = np.array([s.joints for s in samples])
            cmd = np.array([s.commanded for s in samples])
            self.rec.send_columns(f"/series/{name}/q_actual", indexes=indexes,
                                  columns=rr.Scalars.columns(scalars=q))
            self.rec.send_columns(f"/series/{name}/q_commanded", indexes=indexes,
                                  columns=rr.Scalars.columns(scalars=cmd))
            self.rec.send_columns(f"/series/{name}/wrench", indexes=indexes,
                                  columns=rr.Scalars.columns(scalars=np.array([s.wrench for s in samples])))
            self.rec.send_columns(f"/series/{name}/gripper", indexes=indexes,
                                  columns=rr.Scalars.columns(scalars=np.array([s.gripper for s in samples])))
            tree = self._trees[name]
            for i in range(q.shape[1]):
                joint = tree.get_joint_by_name(f"{name}_joint{i + 1}")  # type: ignore[attr-defined]
                columns = joint.compute_transform_columns(q[:, i])
                self.rec.send_columns("/tf", indexes=indexes, columns=columns)
            opening = np.array([s.gripper for s in samples]) / 2
            for finger in ("finger_left_joint", "finger_right_joint"):
                try:
                    joint = tree.get_joint_by_name(f"{name}_{finger}")  # type: ignore[attr-defined]
                except (KeyError, ValueError):
                    break
                if joint is None:
                    break
                columns = joint.compute_transform_columns(opening)
                self.rec.send_columns("/tf", indexes=indexes, columns=columns)
        for name, (times, rows) in self._monitor_rows.items():
            entity = f"/monitors/{name}"
            labels = ["value", "threshold"] if len(rows[0]) == 2 else ["value", "low", "high"]
            self.rec.log(entity, rr.SeriesLines(names=labels), static=True)
            self.rec.send_columns(entity, indexes=[rr.TimeColumn("sim_time", duration=times)],
                                  columns=rr.Scalars.columns(scalars=np.array(rows, dtype=float)))
        for name, poses in self._objects.items():
            if len(poses) != len(t):
                continue
            p = np.array(poses)
            columns = rr.Transform3D.columns(translation=p[:, :3, 3], mat3x3=p[:, :3, :3])
            self.rec.send_columns(f"/cell/{name}", indexes=indexes, columns=columns)
