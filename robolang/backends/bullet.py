"""The PyBullet backend: the cell's arms, hands, bodies and contacts in a physics simulation.

Settings follow the measured notes (docs/pages/simulation.md): 240 Hz steps, 50 to 300 solver
iterations as the hands need them (:data:`robolang.backends.bullet_arm.SOLVER_ITERATIONS`), no sub-steps.

* **Solid contacts.** Every contact (table, bodies, arm links, fingers) is stiff unless the cell
  asks for a softer one: :data:`SOLID_STIFFNESS` per contact point, which keeps a 30 N load
  within a few tenths of a millimetre of the surface (measured per body kind in the docs). A
  drilled block collides as the exact convex pieces it can be cut into round its hole, so a
  shaft pushed against the wall meets a solid, not a shell of triangles it can slip through.
* **Arms** (:mod:`robolang.backends.bullet_arm`): joints, fingers, the friction-limited grasp,
  the gravity-compensated wrist sensor.
* **Watches** after every control tick: a contact deeper than :data:`PENETRATION_LIMIT` (one
  body inside another) and a wrist load above the sensor's rating are errors; a part that
  moves fast while nothing holds it, and a part slipping in the hand, are events. Contacts of
  arm links, hands and fingers with the cell are returned by :meth:`BulletBackend.arm_contacts`
  for the executor to judge (a guarded move may touch; an unguarded one may not).
"""

from __future__ import annotations

import math
import tempfile
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from robolang.backends.bullet_arm import FREE_ITERATIONS, SOLVER_ITERATIONS, BulletArm, matrix_of, pose_of
from robolang.backends.bullet_model import (
    block_with_hole_mesh,
    convex_parts,
    drilled_block_pieces,
    pieces_obj,
)
from robolang.backends.protocol import ArmContact, PhysicsEvent
from robolang.backends.quiet import quiet_stdout
from robolang.spatial.rotation import quaternion_xyzw
from robolang.spatial.types import FloatArray
from robolang.workcell import thread as thread_model
from robolang.workcell.cell import Body, Cell, CellError

with quiet_stdout():  # pybullet's import leaves a C-level banner that would reach stdout/stderr
    import pybullet as p

#: The physics rate (Hz) and step; a control tick is a whole number of steps.
PHYSICS_HZ = 240
TIME_STEP = 1.0 / PHYSICS_HZ
#: Contact stiffness (N/m per contact point) and damping (N·s/m) of solid contacts. Bullet puts
#: two bodies' stiffnesses in series, so a single point of contact between two solids yields
#: 1 × 10⁵ N/m: 0.3 mm under 30 N; a face on a face (four points) 0.08 mm.
SOLID_STIFFNESS = 2.0e5
SOLID_DAMPING = 100.0
#: One body this far inside another (m) is a physically impossible state: a run-time error.
PENETRATION_LIMIT = 0.002
#: A finger's pad may be pressed this far into what it squeezes (m): Bullet's iterative solver
#: lets a light part squeezed between two driven fingers sink in (measured on the seed's bolt at
#: 20 N per finger: 0.3 mm at GRIP_ITERATIONS, 2-6 mm at 50 iterations), about what the rubber
#: pads of a real gripper deform by.
PAD_PENETRATION_LIMIT = 0.004
#: A part nothing holds, moving faster than this (m/s), is an event of the report (thrown or dropped).
FAST_PART_SPEED = 0.25
#: The collision margin of convex pieces and meshes (m): Bullet's default (~1 mm) would hold a
#: part visibly above what it rests on (measured: 0.95 mm; with 0.1 mm, 0.05 mm like a box).
MESH_MARGIN = 1e-4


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
    physics_hz = PHYSICS_HZ
    #: solid contacts: the fingertips on the table, several points of 10⁵ N/m each
    contact_stiffness = 8.0e5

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
        self.solid_contact = (SOLID_STIFFNESS, SOLID_DAMPING)
        self._iterations = SOLVER_ITERATIONS  # what the solver runs now (see _step_once)
        self._events: list[PhysicsEvent] = []
        self._moving: set[int] = set()  # bodies reported as moving fast, until they are at rest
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
        self.arms: dict[str, BulletArm] = {}
        # PyBullet reads a URDF only while loading it: the files live just that long, so that a
        # run killed later leaves nothing behind in the temp folder
        with tempfile.TemporaryDirectory(prefix="robolang-bullet-") as folder:
            for name, spec in cell.arms.items():
                try:
                    self.arms[name] = BulletArm(self, spec, Path(folder) / f"{name}.urdf")
                except ValueError as exc:
                    self.close()
                    raise CellError(f"{cell.source}: arm {name}: {exc}") from None
        self.time = 0.0
        for _ in range(int(0.25 / TIME_STEP)):  # settle bodies and the hand
            self._step_once()
        self._events.clear()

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
        pos, orn = pose_of(body.pose)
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
        pos, orn = pose_of(at)
        uid = p.createMultiBody(body.mass, col, vis, pos, orn, physicsClientId=c)
        if body.inertia is not None:
            # the inertia about the centre of mass, from the exact mesh (the products of inertia
            # are left out: PyBullet takes a diagonal; they vanish for symmetric parts)
            p.changeDynamics(uid, -1, localInertiaDiagonal=list(body.inertia), physicsClientId=c)
        # meshes collide with a rounding margin; Bullet's default (~1 mm) would hold a part
        # visibly above the table (measured: 0.95 mm; with 0.1 mm, 0.05 mm like a box)
        p.changeDynamics(uid, -1, collisionMargin=MESH_MARGIN, physicsClientId=c)
        self._contact(uid, body)
        self.names[uid] = body.name
        self.bodies[body.name] = uid
        if body.mass > 0:
            self.dynamic[body.name] = uid
            self._com[body.name] = com
        if body.thread is not None:
            self.threads.append((uid, thread_model.of_body(body.pose, body.thread)))

    def _contact(self, uid: int, body: Body) -> None:
        """A body's friction and contact: solid, or as soft as the cell asks."""
        k, damping = SOLID_STIFFNESS, SOLID_DAMPING
        if body.stiffness is not None:
            k = body.stiffness
            damping = body.damping if body.damping is not None else 100.0
        p.changeDynamics(uid, -1, lateralFriction=body.friction, contactStiffness=k, contactDamping=damping,
                         physicsClientId=self.client)

    def _add_drilled_block(self, body: Body) -> None:
        """A static block with a hole: its look, and the exact convex pieces it collides as."""
        assert body.hole is not None
        c = self.client
        pos, orn = pose_of(body.pose)
        verts, tris = block_with_hole_mesh(body.size, body.hole)
        vis = p.createVisualShape(p.GEOM_MESH, vertices=verts, indices=tris, rgbaColor=body.color,
                                  physicsClientId=c)
        obj = pieces_obj(drilled_block_pieces(body.size, body.hole))
        col = p.createCollisionShape(p.GEOM_MESH, fileName=str(obj), physicsClientId=c)
        uid = p.createMultiBody(0, col, vis, pos, orn, physicsClientId=c)
        p.changeDynamics(uid, -1, collisionMargin=MESH_MARGIN, physicsClientId=c)
        self._contact(uid, body)
        self.names[uid] = body.name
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
        """Advance by ``dt`` (a whole number of physics steps), then watch the contacts and parts."""
        for _ in range(max(1, round(dt / TIME_STEP))):
            self._step_once()
        self._watch()

    def _step_once(self) -> None:
        if self.threads:
            self._thread_torques()
        iterations = max(arm.iterations() for arm in self.arms.values()) if self.arms else FREE_ITERATIONS
        if iterations != self._iterations:
            self._iterations = iterations
            p.setPhysicsEngineParameter(numSolverIterations=iterations, physicsClientId=self.client)
        p.stepSimulation(physicsClientId=self.client)
        self.time += TIME_STEP
        for arm in self.arms.values():
            arm.after_step(TIME_STEP)

    # ---- watches ------------------------------------------------------------------------------
    def event(self, kind: str, text: str, code: str | None = None) -> None:
        """Note an event of the physics for the executor (``code``: a run-time error that ends the run)."""
        self._events.append(PhysicsEvent(kind, text, code))

    def events(self) -> list[PhysicsEvent]:
        """The events since the last call (slips, fast parts, penetrations, overloads)."""
        out, self._events = self._events, []
        return out

    def released(self, body: int) -> None:
        """A hand let go of ``body``: watch it for being thrown."""
        self._moving.discard(body)

    def _watch(self) -> None:
        c = self.client
        deepest: dict[tuple[int, int], float] = {}
        for cp in p.getContactPoints(physicsClientId=c):
            a, b, depth = cp[1], cp[2], -cp[8]
            if depth > PENETRATION_LIMIT and a != b and depth > self._limit(a, cp[3], b, cp[4]):
                key = (min(a, b), max(a, b))
                deepest[key] = max(deepest.get(key, 0.0), depth)
        for (a, b), depth in sorted(deepest.items()):
            if a not in self.dynamic.values() and b in self.dynamic.values():
                a, b = b, a  # the movable one is inside the fixed one
            self.event("penetration", f"{self._name(a)} is {depth * 1000:.1f} mm inside {self._name(b)} "
                       f"(more than the {PENETRATION_LIMIT * 1000:.0f} mm a solid contact allows)", "E718")
        held = {arm.grasp.body for arm in self.arms.values() if arm.grasp is not None}
        for name, uid in self.dynamic.items():
            if uid in held:
                self._moving.discard(uid)
                continue
            speed = math.hypot(*p.getBaseVelocity(uid, physicsClientId=c)[0])
            if speed > FAST_PART_SPEED and uid not in self._moving:
                self._moving.add(uid)
                self.event("moving", f"{name} moves at {speed * 1000:.0f} mm/s with nothing holding it")
            elif speed < 0.2 * FAST_PART_SPEED:
                self._moving.discard(uid)
        for arm in self.arms.values():
            self._rating(arm)

    def _rating(self, arm: BulletArm) -> None:
        """A wrist load above the sensor's rating ends the run."""
        fx, fy, fz, tx, ty, tz = arm.reading()
        force, torque = arm.spec.sensor_rating
        f2, t2 = fx * fx + fy * fy + fz * fz, tx * tx + ty * ty + tz * tz
        arm.peak_squares = (max(arm.peak_squares[0], f2), max(arm.peak_squares[1], t2))
        if f2 <= force * force and t2 <= torque * torque:
            return  # within the rating along any axis (no axis reads more than the magnitude)
        w = arm.wrench()
        local = arm.in_hand_axes(w)
        f, t = float(np.max(np.abs(local[:3]))), float(np.max(np.abs(local[3:])))
        if f > force or t > torque:
            what = f"a force of {f:.0f} N (rated {force:.0f} N)" if f > force else \
                f"a torque of {t:.1f} N·m (rated {torque:.1f} N·m)"
            self.event("overload", f"{arm.spec.name}'s wrist sensor overloaded: {what}", "E719")

    def _limit(self, a: int, link_a: int, b: int, link_b: int) -> float:
        for arm in self.arms.values():
            if (a == arm.uid and link_a in arm.fingers) or (b == arm.uid and link_b in arm.fingers):
                return PAD_PENETRATION_LIMIT
        return PENETRATION_LIMIT

    def _name(self, uid: int) -> str:
        return self.names.get(uid, str(uid))

    def arm_contacts(self) -> list[ArmContact]:
        """Contacts of arm links, palms and fingers with the cell (not with the part held)."""
        out = []
        for arm in self.arms.values():
            for link, other, force, speed, approach, hand in arm.contacts():
                out.append(ArmContact(link, self._name(other), force, speed, approach, hand))
        return out

    def _thread_torques(self) -> None:
        """Each threaded hole's torque on the bolt in it (see robolang.workcell.thread)."""
        c = self.client
        poses = self.object_poses()
        holder = {arm.grasp.body: arm for arm in self.arms.values() if arm.grasp is not None}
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
                    vector = thread_model.torque_vector(torque)
                    p.applyExternalTorque(arm.uid, arm.sensor, vector.tolist(), p.WORLD_FRAME,
                                          physicsClientId=c)
                    # the wrist sensor feels it, though no contact carries it
                    arm.applied_torque = arm.applied_torque + vector
                else:  # self-locking: a bolt let go does not unwind
                    lin, ang = p.getBaseVelocity(uid, physicsClientId=c)
                    p.resetBaseVelocity(uid, lin, [ang[0], ang[1], 0.0], physicsClientId=c)

    def peak_wrench(self, arm: str) -> tuple[float, float]:
        """The largest force and torque magnitude of the (filtered) reading after a control tick."""
        f2, t2 = self.arms[arm].peak_squares
        return math.sqrt(f2), math.sqrt(t2)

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
            m = matrix_of(*p.getBasePositionAndOrientation(uid, physicsClientId=self.client))
            com = self._com.get(name)
            if com is not None:
                m[:3, 3] -= m[:3, :3] @ com
            out[name] = m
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
