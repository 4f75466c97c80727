"""The PyBullet backend: the cell's arms, hands, bodies and contacts in a physics simulation.

Settings follow the measured notes (docs/pages/simulation.md): 240 Hz steps, 50 solver
iterations, no sub-steps (they break the force sensor), soft contacts on the fingers and on
bodies that ask for them, and the wrist sensor tared once at the start with the hand still.

* **Arms** are the DH models' URDFs (with :mod:`robolang.backends.bullet_model`'s gripper),
  position-controlled to the executor's set-points with the joints' own speed limits.
* **Wrist sensor**: PyBullet's reaction wrench on the fixed joint between flange and palm,
  tared, turned into what the environment exerts on the hand, in the station frame, torque
  about the tool point (the :class:`~robolang.backends.protocol.Backend` convention).
* **Fingers** close under a force limit and stop on what they meet. A grasped body is held by
  friction; because friction alone lets a body creep in a fast move, a *grasp assist* fixes it
  to the palm — but only while both fingers touch the body with a normal force above
  :data:`GRASP_FORCE` and the hand is not opening. Opening the hand releases it at once.
* **Collisions**: any contact of an arm link (not the palm or fingers) with another body is an
  unexpected collision, reported by :meth:`BulletBackend.collisions`.
"""

from __future__ import annotations

import tempfile
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from robolang.backends.bullet_model import (
    FINGER_JOINTS,
    SENSOR_JOINT,
    block_with_hole_mesh,
    convex_parts,
    gripper_urdf,
    pieces_obj,
)
from robolang.backends.quiet import quiet_stdout
from robolang.spatial.rotation import quaternion_xyzw
from robolang.spatial.types import FloatArray
from robolang.workcell import thread as thread_model
from robolang.workcell.cell import ArmSpec, Body, Cell, CellError

with quiet_stdout():  # pybullet's import leaves a C-level banner that would reach stdout/stderr
    import pybullet as p

#: The physics rate (Hz) and step; a control tick is a whole number of steps (app.running checks).
PHYSICS_HZ = 240
TIME_STEP = 1.0 / PHYSICS_HZ
SOLVER_ITERATIONS = 50
#: Finger closing force (N) and finger contact stiffness/damping (soft, per the notes).
GRIP_FORCE = 20.0
FINGER_STIFFNESS = 1.0e4
FINGER_DAMPING = 50.0
FINGER_FRICTION = 1.5
#: Normal force (N) each finger must press with before the grasp assist holds the body.
GRASP_FORCE = 2.0
#: The wrist sensor's low-pass filter (a first-order filter, as real F/T sensors have): without
#: it a soft contact held at the edge of penetration chatters on and off from step to step.
SENSOR_TIME_CONSTANT = 0.01
#: Joint motor force limits (N·m or N): strong enough to track, like a position-controlled arm.
ARM_FORCE = 2000.0
POSITION_GAIN = 0.3
VELOCITY_GAIN = 1.0


def _pose(t: FloatArray) -> tuple[list[float], list[float]]:
    """(position, quaternion xyzw) of a 4x4."""
    m = np.asarray(t, dtype=float)
    return [float(v) for v in m[:3, 3]], quaternion_xyzw(m[:3, :3])


def _matrix(position: object, quaternion: object) -> FloatArray:
    m = np.eye(4)
    m[:3, :3] = np.array(p.getMatrixFromQuaternion(quaternion)).reshape(3, 3)
    m[:3, 3] = np.asarray(position, dtype=float)
    return m


@dataclass(frozen=True)
class Camera:
    """Where a picture is taken from: target point (m), distance (m), yaw and pitch (degrees)."""

    target: tuple[float, float, float]
    distance: float
    yaw: float = 35.0
    pitch: float = -30.0


class BulletBackend:
    """A :class:`~robolang.backends.protocol.Backend` on PyBullet (see the module docstring)."""

    exact = False

    def __init__(self, cell: Cell, gui: bool = False) -> None:
        self.cell = cell
        with quiet_stdout():
            self.client = p.connect(p.GUI if gui else p.DIRECT)
        c = self.client
        p.resetSimulation(physicsClientId=c)
        p.setGravity(0, 0, -9.81, physicsClientId=c)
        p.setPhysicsEngineParameter(fixedTimeStep=TIME_STEP, numSolverIterations=SOLVER_ITERATIONS,
                                    numSubSteps=0, deterministicOverlappingPairs=1, physicsClientId=c)
        self.names: dict[int, str] = {}
        self.bodies: dict[str, int] = {}
        self.dynamic: dict[str, int] = {}
        self._com: dict[str, FloatArray] = {}  # GDP bodies: the centre of mass in the solid's frame
        self.threads: list[tuple[int, thread_model.Thread]] = []  # threaded holes (body uid, thread)
        self.engaged: dict[tuple[int, int], thread_model.Engagement] = {}
        if cell.table_height is not None:
            self._table(cell.table_height)
        for body in cell.bodies:
            try:
                with quiet_stdout():  # PyBullet's own warnings; the failure is reported below
                    self._add_body(body)
            except p.error as exc:  # e.g. a mesh file PyBullet cannot read
                self.close()
                raise CellError(f"{cell.source}:{body.line}: body {body.name}: PyBullet cannot build it "
                                f"({exc})") from None
        self.arms: dict[str, _Arm] = {}
        # PyBullet reads a URDF only while loading it: the files live just that long, so that a
        # run killed later leaves nothing behind in the temp folder
        with tempfile.TemporaryDirectory(prefix="robolang-bullet-") as folder:
            for name, spec in cell.arms.items():
                try:
                    self.arms[name] = _Arm(self, spec, Path(folder) / f"{name}.urdf")
                except ValueError as exc:
                    self.close()
                    raise CellError(f"{cell.source}: arm {name}: {exc}") from None
        self.time = 0.0
        for _ in range(int(0.25 / TIME_STEP)):  # settle bodies and the hand, then tare
            self._step_once()
        for arm in self.arms.values():
            arm.tare()

    # ---- world ----------------------------------------------------------------------------
    def _table(self, height: float) -> None:
        c = self.client
        half = [2.0, 2.0, 0.05]
        shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=c)
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=[0.55, 0.45, 0.35, 1],
                                  physicsClientId=c)
        uid = p.createMultiBody(0, shape, vis, [0.0, 0.0, height - half[2]], physicsClientId=c)
        k, damping = self.cell.table_contact
        p.changeDynamics(uid, -1, lateralFriction=0.8, contactStiffness=k, contactDamping=damping,
                         physicsClientId=c)
        self.names[uid] = "table"
        self.bodies["table"] = uid

    def _add_body(self, body: Body) -> None:
        c = self.client
        sx, sy, sz = body.size
        if body.shape == "box":
            col = p.createCollisionShape(p.GEOM_BOX, halfExtents=[sx / 2, sy / 2, sz / 2], physicsClientId=c)
            vis = p.createVisualShape(p.GEOM_BOX, halfExtents=[sx / 2, sy / 2, sz / 2], rgbaColor=body.color,
                                      physicsClientId=c)
        elif body.shape == "cylinder" and body.head is not None:
            hd, hl = body.head
            at = [[0.0, 0.0, 0.0], [0.0, 0.0, sz / 2 + hl / 2]]
            col = p.createCollisionShapeArray([p.GEOM_CYLINDER] * 2, radii=[sx / 2, hd / 2], lengths=[sz, hl],
                                              collisionFramePositions=at, physicsClientId=c)
            vis = p.createVisualShapeArray([p.GEOM_CYLINDER] * 2, radii=[sx / 2, hd / 2], lengths=[sz, hl],
                                           visualFramePositions=at, rgbaColors=[body.color] * 2,
                                           physicsClientId=c)
        elif body.shape == "cylinder":
            col = p.createCollisionShape(p.GEOM_CYLINDER, radius=sx / 2, height=sz, physicsClientId=c)
            vis = p.createVisualShape(p.GEOM_CYLINDER, radius=sx / 2, length=sz, rgbaColor=body.color,
                                      physicsClientId=c)
        elif body.shape == "mesh":
            assert body.mesh is not None
            scale = [sx, sx, sx]
            # static meshes may be concave; a moving body collides as its convex hull
            flags = p.GEOM_FORCE_CONCAVE_TRIMESH if body.mass == 0 and body.concave else 0
            col = p.createCollisionShape(p.GEOM_MESH, fileName=body.mesh, meshScale=scale, flags=flags,
                                         physicsClientId=c)
            vis = p.createVisualShape(p.GEOM_MESH, fileName=body.mesh, meshScale=scale,
                                      rgbaColor=body.color, physicsClientId=c)
        elif body.shape == "gdp":
            self._add_gdp_body(body)
            return
        elif body.shape == "sphere":
            col = p.createCollisionShape(p.GEOM_SPHERE, radius=sx / 2, physicsClientId=c)
            vis = p.createVisualShape(p.GEOM_SPHERE, radius=sx / 2, rgbaColor=body.color, physicsClientId=c)
        else:
            assert body.hole is not None
            self._add_drilled_block(body)
            return
        pos, orn = _pose(body.pose)
        uid = p.createMultiBody(body.mass, col, vis, pos, orn, physicsClientId=c)
        self._contact(uid, body)
        self.names[uid] = body.name
        self.bodies[body.name] = uid
        if body.mass > 0:
            self.dynamic[body.name] = uid

    def _add_gdp_body(self, body: Body) -> None:
        """A body modelled in GDP: its exact mesh to look at, and to collide with.

        A static one collides as its exact triangles; a moving one as convex pieces (Bullet's
        moving meshes must be convex): the solid's own when it is convex or a union of
        primitives, else V-HACD's approximation. The PyBullet body's frame is the centre of
        mass; object_poses reports the solid's own frame.
        """
        c = self.client
        verts, tris, _, _ = body.solid.mesh()
        com = np.array(body.com)
        local = (verts - com).tolist()
        indices = tris.reshape(-1).tolist()
        vis = p.createVisualShape(p.GEOM_MESH, vertices=local, indices=indices, rgbaColor=body.color,
                                  physicsClientId=c)
        pieces = body.solid.convex_pieces()
        if body.mass == 0 and pieces is None:
            col = p.createCollisionShape(p.GEOM_MESH, vertices=local, indices=indices,
                                         flags=p.GEOM_FORCE_CONCAVE_TRIMESH, physicsClientId=c)
        else:
            if pieces is None:  # after a difference or intersection: V-HACD's approximate parts
                col = p.createCollisionShape(p.GEOM_MESH, fileName=str(convex_parts(verts - com, tris)),
                                             physicsClientId=c)
            else:  # exact: the solid's convex pieces, each collides as its hull
                obj = pieces_obj([pc - com for pc in pieces])
                col = p.createCollisionShape(p.GEOM_MESH, fileName=str(obj), physicsClientId=c)
        at = body.pose.copy()
        at[:3, 3] = body.pose[:3, :3] @ com + body.pose[:3, 3]
        pos, orn = _pose(at)
        uid = p.createMultiBody(body.mass, col, vis, pos, orn, physicsClientId=c)
        if body.inertia is not None:
            # the inertia about the centre of mass, from the exact mesh (the products of inertia
            # are left out: PyBullet takes a diagonal; they vanish for symmetric parts)
            p.changeDynamics(uid, -1, localInertiaDiagonal=list(body.inertia), physicsClientId=c)
        # meshes collide with a rounding margin; Bullet's default (~1 mm) would hold a part
        # visibly above the table (measured: 0.95 mm; with 0.1 mm, 0.05 mm like a box)
        p.changeDynamics(uid, -1, collisionMargin=1e-4, physicsClientId=c)
        self._contact(uid, body)
        self.names[uid] = body.name
        self.bodies[body.name] = uid
        if body.mass > 0:
            self.dynamic[body.name] = uid
            self._com[body.name] = com
        if body.thread is not None:
            self.threads.append((uid, thread_model.of_body(body.pose, body.thread)))

    def _contact(self, uid: int, body: Body) -> None:
        """A body's friction and, when the cell gives them, its soft-contact stiffness and damping."""
        c = self.client
        p.changeDynamics(uid, -1, lateralFriction=body.friction, physicsClientId=c)
        if body.stiffness is not None:
            p.changeDynamics(uid, -1, contactStiffness=body.stiffness,
                             contactDamping=body.damping if body.damping is not None else 100.0,
                             physicsClientId=c)

    def _add_drilled_block(self, body: Body) -> None:
        """A static block with a hole: its triangle mesh, for collision and for the look."""
        assert body.hole is not None
        c = self.client
        pos, orn = _pose(body.pose)
        verts, tris = block_with_hole_mesh(body.size, body.hole)
        vis = p.createVisualShape(p.GEOM_MESH, vertices=verts, indices=tris, rgbaColor=body.color,
                                  physicsClientId=c)
        # one static concave triangle mesh (measured on tornillo.al: faster than the union of 28
        # convex pieces it can be cut into, 0.8 s against 1.45 s of stepping)
        shapes = [p.createCollisionShape(p.GEOM_MESH, vertices=verts, indices=tris,
                                         flags=p.GEOM_FORCE_CONCAVE_TRIMESH, physicsClientId=c)]
        for k, col in enumerate(shapes):
            uid = p.createMultiBody(0, col, vis if k == 0 else -1, pos, orn, physicsClientId=c)
            self._contact(uid, body)
            self.names[uid] = body.name
            if k == 0:
                self.bodies[body.name] = uid

    # ---- protocol -------------------------------------------------------------------------
    def joint_positions(self, arm: str) -> FloatArray:
        """Measured joint values."""
        return self.arms[arm].positions()

    def command(self, arm: str, q: FloatArray) -> None:
        """Position set-point for the next steps."""
        self.arms[arm].command(np.asarray(q, dtype=float))

    def command_gripper(self, arm: str, opening: float) -> None:
        """Fingers towards ``opening`` under the grip force."""
        self.arms[arm].command_gripper(opening)

    def gripper(self, arm: str) -> tuple[float, bool]:
        """Opening (m) and whether the fingers still move."""
        return self.arms[arm].gripper()

    def finger_positions(self, arm: str) -> tuple[float, float]:
        """The finger joints' values (each finger's distance from the centre line)."""
        a = self.arms[arm]
        left, right = p.getJointStates(a.uid, a.fingers, physicsClientId=self.client)
        return float(left[0]), float(right[0])

    def step(self, dt: float) -> None:
        """Advance by ``dt`` (a whole number of physics steps)."""
        for _ in range(max(1, round(dt / TIME_STEP))):
            self._step_once()

    def _step_once(self) -> None:
        if self.threads:
            self._thread_torques()
        p.stepSimulation(physicsClientId=self.client)
        self.time += TIME_STEP
        for arm in self.arms.values():
            arm.after_step()

    def _thread_torques(self) -> None:
        """Each threaded hole's torque on the bolt in it (see robolang.workcell.thread)."""
        c = self.client
        poses = self.object_poses()
        holder = {arm.grasp[1]: arm for arm in self.arms.values() if arm.grasp is not None}
        for hole_uid, thr in self.threads:
            for name, uid in self.dynamic.items():
                pose = poses[name]
                key = (hole_uid, uid)
                if not thread_model.inside(thr, pose):
                    self.engaged.pop(key, None)
                    continue
                state = self.engaged.get(key)
                if state is None:
                    y = thread_model.yaw(pose)
                    state = self.engaged[key] = thread_model.Engagement(y, y)
                contacts = p.getContactPoints(uid, hole_uid, physicsClientId=c)
                seated = any(abs(cp[7][2]) > 0.9 for cp in contacts)  # on a face across the axis
                torque = thread_model.update(thr, state, pose, seated)
                arm = holder.get(uid)
                if arm is not None:
                    # measured: PyBullet passes a torque applied to a body held by a fixed constraint
                    # on to nothing (neither the holding link nor the wrist sensor sees it), so the
                    # thread's torque goes to the hand that holds the bolt, which the rigid grasp
                    # makes the same thing
                    p.applyExternalTorque(arm.uid, arm.sensor, thread_model.torque_vector(torque).tolist(),
                                          p.WORLD_FRAME, physicsClientId=c)
                else:  # self-locking: a bolt let go does not unwind
                    lin, ang = p.getBaseVelocity(uid, physicsClientId=c)
                    p.resetBaseVelocity(uid, lin, [ang[0], ang[1], 0.0], physicsClientId=c)

    def wrench(self, arm: str) -> FloatArray:
        """Tared wrist wrench: environment on hand, station frame, torque about the tool point."""
        return self.arms[arm].wrench()

    def pinch(self, arm: str) -> tuple[float, float]:
        """Normal force each finger presses on bodies with (N)."""
        return self.arms[arm].pinch()

    def attach(self, arm: str, name: str, relation: FloatArray) -> None:
        """Affixment is the program's bookkeeping; the physics holds what the hand grasps."""

    def detach(self, name: str) -> None:
        """See :meth:`attach`."""

    def place_body(self, name: str, pose: FloatArray) -> None:
        """Put movable body ``name`` at ``pose`` at once (a GDP body's: of its solid's frame), at rest."""
        at = pose
        com = self._com.get(name)
        if com is not None:
            at = pose.copy()
            at[:3, 3] = pose[:3, :3] @ com + pose[:3, 3]
        p.resetBasePositionAndOrientation(self.dynamic[name], at[:3, 3].tolist(), quaternion_xyzw(at[:3, :3]),
                                          physicsClientId=self.client)

    def object_poses(self) -> Mapping[str, FloatArray]:
        """Poses of the cell's movable bodies (a GDP body's: of its solid's frame, not its COM)."""
        out = {}
        for name, uid in self.dynamic.items():
            m = _matrix(*p.getBasePositionAndOrientation(uid, physicsClientId=self.client))
            com = self._com.get(name)
            if com is not None:
                m[:3, 3] -= m[:3, :3] @ com
            out[name] = m
        return out

    def collisions(self) -> list[tuple[str, str]]:
        """Unexpected contacts: (arm link, other body) pairs touching after the last step."""
        out = []
        for arm in self.arms.values():
            out += arm.collisions()
        return out

    def render(self, width: int, height: int, camera: Camera | None = None) -> np.ndarray:
        """The scene as an RGB image (h, w, 3) from ``camera``, rendered headless (TinyRenderer)."""
        cam = camera or self.default_camera()
        c = self.client
        view = p.computeViewMatrixFromYawPitchRoll(
            cameraTargetPosition=list(cam.target), distance=cam.distance, yaw=cam.yaw, pitch=cam.pitch,
            roll=0, upAxisIndex=2)
        proj = p.computeProjectionMatrixFOV(fov=45, aspect=width / height, nearVal=0.02, farVal=20)
        w, h, rgba, _, _ = p.getCameraImage(width, height, view, proj, renderer=p.ER_TINY_RENDERER,
                                            physicsClientId=c)
        return np.asarray(rgba, dtype=np.uint8).reshape(h, w, 4)[:, :, :3].copy()

    def default_camera(self) -> Camera:
        """A camera that sees the whole cell: the arms' bases and the bodies, from the front left."""
        points = [b.pose[:3, 3] for b in self.cell.bodies]
        for name, arm in self.arms.items():
            points += list(arm.robot.fk_all(self.joint_positions(name))[:, :3, 3])
        pts = np.array(points)
        low, high = pts.min(axis=0), pts.max(axis=0)
        centre = (low + high) / 2
        size = max(0.5, float(np.linalg.norm(high - low)))
        target = (float(centre[0]), float(centre[1]), float(centre[2]))
        return Camera(target, 1.25 * size, yaw=40.0, pitch=-25.0)

    def close(self) -> None:
        """Disconnect from the physics server."""
        if self.client is not None and self.client >= 0:
            try:
                p.disconnect(physicsClientId=self.client)
            except p.error:
                pass
            self.client = -1


class _Arm:
    """One arm in the simulation: joints, gripper, wrist sensor, grasp assist."""

    def __init__(self, world: BulletBackend, spec: ArmSpec, urdf_path: Path) -> None:
        self.world = world
        self.spec = spec
        self.robot = spec.robot
        c = world.client
        hi = spec.hand_range[1]
        urdf_path.write_text(gripper_urdf(self.robot, hi), encoding="utf-8")
        pos, orn = _pose(self.robot.base)
        self.uid = p.loadURDF(str(urdf_path), pos, orn, useFixedBase=True,
                              flags=p.URDF_USE_INERTIA_FROM_FILE, physicsClientId=c)
        world.names[self.uid] = spec.name
        index = {p.getJointInfo(self.uid, j, physicsClientId=c)[1].decode(): j
                 for j in range(p.getNumJoints(self.uid, physicsClientId=c))}
        self.link_names = {j: p.getJointInfo(self.uid, j, physicsClientId=c)[12].decode()
                           for j in range(p.getNumJoints(self.uid, physicsClientId=c))}
        self.joints = [index[f"joint{i + 1}"] for i in range(self.robot.dof)]
        self.sensor = index[SENSOR_JOINT]
        self.fingers = [index[n] for n in FINGER_JOINTS]
        self.tool_link = index["tool_joint"]
        self.hand_links = {self.sensor, *self.fingers, self.tool_link}
        p.enableJointForceTorqueSensor(self.uid, self.sensor, True, physicsClientId=c)
        for f in self.fingers:
            p.changeDynamics(self.uid, f, lateralFriction=FINGER_FRICTION, contactStiffness=FINGER_STIFFNESS,
                             contactDamping=FINGER_DAMPING, physicsClientId=c)
        q0 = self.robot.posture(spec.start)
        for j, v in zip(self.joints, q0, strict=True):
            p.resetJointState(self.uid, j, float(v), physicsClientId=c)
        self.target = q0.copy()
        self.grip_target = hi
        for f in self.fingers:
            p.resetJointState(self.uid, f, hi / 2, physicsClientId=c)
        self.forces = [ARM_FORCE] * self.robot.dof
        self.velocity = [j.max_velocity for j in self.robot.joints]
        self._apply()
        self._tare = np.zeros(6)
        self._filtered = np.zeros(6)
        self._last_opening = hi
        self._history: list[float] = []
        self.grasp: tuple[int, int] | None = None  # (constraint, body)

    def _apply(self) -> None:
        self._apply_arm()
        self._apply_fingers()

    def _apply_arm(self) -> None:
        c = self.world.client
        p.setJointMotorControlArray(self.uid, self.joints, p.POSITION_CONTROL,
                                    targetPositions=[float(v) for v in self.target],
                                    forces=self.forces, positionGains=[POSITION_GAIN] * len(self.joints),
                                    velocityGains=[VELOCITY_GAIN] * len(self.joints), physicsClientId=c)

    def _apply_fingers(self) -> None:
        c = self.world.client
        half = self.grip_target / 2
        p.setJointMotorControlArray(self.uid, self.fingers, p.POSITION_CONTROL,
                                    targetPositions=[half, half], forces=[GRIP_FORCE, GRIP_FORCE],
                                    positionGains=[0.05, 0.05], physicsClientId=c)

    def positions(self) -> FloatArray:
        states = p.getJointStates(self.uid, self.joints, physicsClientId=self.world.client)
        return np.array([s[0] for s in states])

    def command(self, q: FloatArray) -> None:
        self.target = q
        self._apply_arm()

    def command_gripper(self, opening: float) -> None:
        lo, hi = self.spec.hand_range
        self.grip_target = min(max(opening, lo), hi)
        if self.grasp is not None and self.grip_target > self._last_opening + 1e-4:
            self._release()
        self._history.clear()
        self._apply_fingers()

    def opening(self) -> float:
        states = p.getJointStates(self.uid, self.fingers, physicsClientId=self.world.client)
        return float(states[0][0] + states[1][0])

    def gripper(self) -> tuple[float, bool]:
        now = self.opening()
        at_goal = abs(now - self.grip_target) < 2e-4
        # stopped on something: over the last 50 ms the fingers moved less than 0.2 mm
        window = self._history[-12:]
        stalled = len(window) == 12 and max(window) - min(window) < 2e-4
        return now, not (at_goal or stalled)

    def after_step(self) -> None:
        alpha = TIME_STEP / (SENSOR_TIME_CONSTANT + TIME_STEP)
        self._filtered += alpha * (self._raw_wrench() - self._tare - self._filtered)
        now = self.opening()
        self._history.append(now)
        del self._history[:-24]
        self._last_opening = now
        self._grasp_assist()

    def _finger_contacts(self) -> list[dict[int, float]]:
        c = self.world.client
        out = []
        for f in self.fingers:
            by_body: dict[int, float] = {}
            for cp in p.getContactPoints(bodyA=self.uid, linkIndexA=f, physicsClientId=c):
                if cp[2] != self.uid and cp[9] > 0:
                    by_body[cp[2]] = by_body.get(cp[2], 0.0) + cp[9]
            out.append(by_body)
        return out

    def _grasp_assist(self) -> None:
        if self.grasp is not None or self.grip_target > self._last_opening - 1e-4:
            return  # holding already, or the hand is not closing on anything
        left, right = self._finger_contacts()
        for body in set(left) & set(right):
            if body in self.world.dynamic.values() and left[body] > GRASP_FORCE and right[body] > GRASP_FORCE:
                c = self.world.client
                # constraint frames are relative to the links' centres of mass (getLinkState [0], [1])
                palm = p.getLinkState(self.uid, self.sensor, computeForwardKinematics=1, physicsClientId=c)
                palm_t = _matrix(palm[0], palm[1])
                obj_t = _matrix(*p.getBasePositionAndOrientation(body, physicsClientId=c))
                rel = np.linalg.inv(palm_t) @ obj_t
                pos, orn = _pose(rel)
                cid = p.createConstraint(self.uid, self.sensor, body, -1, p.JOINT_FIXED, [0, 0, 0],
                                         pos, [0, 0, 0], orn, physicsClientId=c)
                p.changeConstraint(cid, maxForce=200.0, physicsClientId=c)
                self.grasp = (cid, body)
                return

    def _release(self) -> None:
        if self.grasp is not None:
            p.removeConstraint(self.grasp[0], physicsClientId=self.world.client)
            self.grasp = None

    def _raw_wrench(self) -> FloatArray:
        state = p.getJointState(self.uid, self.sensor, physicsClientId=self.world.client)
        return np.array(state[2], dtype=float)

    def tare(self) -> None:
        self._tare = self._raw_wrench()
        self._filtered = np.zeros(6)

    def wrench(self) -> FloatArray:
        c = self.world.client
        raw = self._filtered
        palm = p.getLinkState(self.uid, self.sensor, computeForwardKinematics=1, physicsClientId=c)
        # the reaction is what the flange exerts on the hand, in the palm (child link) frame;
        # with the hand at rest, the environment exerts the opposite
        r = np.array(p.getMatrixFromQuaternion(palm[5])).reshape(3, 3)
        force = -(r @ raw[:3])
        moment = -(r @ raw[3:])
        tool = p.getLinkState(self.uid, self.tool_link, computeForwardKinematics=1, physicsClientId=c)
        lx, ly, lz = (a - b for a, b in zip(palm[4], tool[4], strict=True))
        fx, fy, fz = force
        # the moment about the tool point: M_palm + lever × F (written out: np.cross costs ~50 µs)
        shifted = moment + np.array([ly * fz - lz * fy, lz * fx - lx * fz, lx * fy - ly * fx])
        return np.concatenate([force, shifted])

    def pinch(self) -> tuple[float, float]:
        left, right = self._finger_contacts()
        return sum(left.values()), sum(right.values())

    def collisions(self) -> list[tuple[str, str]]:
        c = self.world.client
        out = []
        for cp in p.getContactPoints(bodyA=self.uid, physicsClientId=c):
            link, other = cp[3], cp[2]
            if link in self.hand_links or other == self.uid or cp[9] <= 0:
                continue
            if self.grasp is not None and other == self.grasp[1]:
                continue
            name = "base" if link < 0 else self.link_names.get(link, str(link))
            out.append((f"{self.spec.name}.{name}", self.world.names.get(other, str(other))))
        return sorted(set(out))
