"""One simulated arm on PyBullet: joints, fingers, the friction-limited grasp and the wrist sensor.

* **Joints** are position-controlled to the executor's set-points with the joints' speed limits.
* **Fingers** share one set-point, advanced at the cell's finger speed until a finger presses
  with :data:`GRIP_FORCE` (see :data:`FINGER_DRIVE_FORCE`).
* **Grasp.** Friction alone lets a part creep in the hand in a fast move (Bullet's friction
  is a per-contact approximation), so once the fingers have closed on a part (both press on
  it with more than :data:`GRASP_FORCE` and have stopped) a fixed constraint holds it — but
  never harder than the fingers' friction could: its force is capped, every step, at
  μ·(N_left + N_right), μ the product of the finger's and the part's friction (Bullet's own
  rule for combining them). Friction alone resists a push along the pads and a turn about the
  axis between the fingers (the fingers' shape holds the rest): when the load the constraint
  carries along the pads reaches that force, or its torque about that axis exceeds the force
  times :data:`GRASP_LEVER`, the part slips: the constraint lets go, a ``slip`` event gives the
  load and how far the part had moved, and the constraint takes hold again where the part comes
  to rest in the hand (or not at all when it fell out). While the constraint holds the part the
  fingers stay put and do not collide with it (their contacts are the hold). Opening the hand
  releases the part.
* **Wrist sensor**: the contact forces on the hand and on the part it holds, low-pass filtered
  like a real sensor: what the environment exerts on the hand, with the weight of the hand and
  of the part compensated exactly, in any orientation, with nothing to tare (see
  :meth:`BulletArm._contact_wrench`). Station frame, torque about the tool point.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from robolang.backends.bullet_model import FINGER_JOINTS, SENSOR_JOINT, gripper_urdf
from robolang.backends.quiet import quiet_stdout
from robolang.spatial.rotation import quaternion_xyzw
from robolang.spatial.types import FloatArray
from robolang.workcell.cell import ArmSpec

with quiet_stdout():
    import pybullet as p

if TYPE_CHECKING:
    from robolang.backends.bullet import BulletBackend

#: Finger closing force (N) per finger.
GRIP_FORCE = 20.0
FINGER_FRICTION = 1.5
#: Normal force (N) each finger must press with before the grasp holds the part.
GRASP_FORCE = 2.0
#: The finger drive: stiff position control (this force limit, N) of a set-point that the hand
#: advances at the cell's finger speed until a finger presses with GRIP_FORCE. Both fingers get
#: the same set-point, like a parallel gripper's rack and pinion, so what they close on ends up
#: centred between them. (Letting each finger's motor push with GRIP_FORCE instead leaves the
#: squeeze to Bullet's iterative solver, which lets a light part sink 2-6 mm into the fingers
#: and slide off-centre: measured on the seed's bolt.)
FINGER_DRIVE_FORCE = 200.0
#: The lever (m) of the fingers' friction against a turn about the axis between them: a pad's
#: friction spread over a contact 2 cm long (the finger's width) resists it with about μN · L/4.
GRASP_LEVER = 0.005
#: Steps in a row (at 240 Hz: 25 ms) the hold's load must exceed friction before the part slips.
SLIP_STEPS = 6
#: The part has come to rest in the hand again after a slip: relative speeds below these.
REGRIP_SPEED = 0.005  # m/s
REGRIP_TURN = 0.05  # rad/s
#: The wrist sensor's low-pass filter (first order, as real F/T sensors have).
SENSOR_TIME_CONSTANT = 0.01
#: Joint motor force limits (N·m or N) and gains: strong enough to track, like a position-controlled arm.
ARM_FORCE = 2000.0
POSITION_GAIN = 0.3
VELOCITY_GAIN = 1.0
#: Solver iterations per step (the backend runs the most any arm asks for, see
#: :meth:`BulletArm.iterations`): FREE_ITERATIONS while no finger touches anything,
#: SOLVER_ITERATIONS while one does or the hold has a part, GRIP_ITERATIONS while fingers squeeze
#: a part the hold has not taken yet. Measured: at 50 the squeeze of the seed's 30 g bolt between
#: the fingers does not converge — it sinks 2-6 mm and ends tilted and off-centre in the hand; at
#: 100 it sinks 0.5 mm and ends 0.45 mm off-centre; at 300 it sinks 0.3 mm and ends 0.1 mm
#: off-centre, turned 0.03°.
SOLVER_ITERATIONS = 100
FREE_ITERATIONS = 50
GRIP_ITERATIONS = 300


def pose_of(t: FloatArray) -> tuple[list[float], list[float]]:
    """(position, quaternion xyzw) of a 4x4."""
    m = np.asarray(t, dtype=float)
    return [float(v) for v in m[:3, 3]], quaternion_xyzw(m[:3, :3])


def matrix_of(position: object, quaternion: object) -> FloatArray:
    """The 4x4 of a PyBullet (position, quaternion xyzw)."""
    m = np.eye(4)
    m[:3, :3] = np.array(p.getMatrixFromQuaternion(quaternion)).reshape(3, 3)
    m[:3, 3] = np.asarray(position, dtype=float)
    return m


@dataclass
class Grasp:
    """A part in the hand: its body, the holding constraint (None while it slips) and the hold."""

    body: int
    constraint: int | None
    friction: float  # μ between finger and part
    weld: FloatArray | None = None  # palm (COM frame) ← part, where the hold took it
    cap: float = 0.0  # the constraint's force limit now (N)
    over: int = 0  # steps in a row the load has been over the hold
    pinch: tuple[float, float] = (0.0, 0.0)  # the fingers' normal forces when the hold took (N)


class BulletArm:
    """One arm in the simulation (see the module docstring)."""

    def __init__(self, sim: BulletBackend, spec: ArmSpec, urdf_path: Path) -> None:
        self.sim = sim
        self.spec = spec
        self.robot = spec.robot
        c = sim.client
        hi = spec.hand_range[1]
        urdf_path.write_text(gripper_urdf(self.robot, hi), encoding="utf-8")
        pos, orn = pose_of(self.robot.base)
        self.uid = p.loadURDF(str(urdf_path), pos, orn, useFixedBase=True,
                              flags=p.URDF_USE_INERTIA_FROM_FILE, physicsClientId=c)
        sim.names[self.uid] = spec.name
        count = p.getNumJoints(self.uid, physicsClientId=c)
        info = [p.getJointInfo(self.uid, j, physicsClientId=c) for j in range(count)]
        index = {row[1].decode(): j for j, row in enumerate(info)}
        self.link_names = {j: row[12].decode() for j, row in enumerate(info)}
        self.joints = [index[f"joint{i + 1}"] for i in range(self.robot.dof)]
        self.sensor = index[SENSOR_JOINT]
        self.fingers = [index[n] for n in FINGER_JOINTS]
        self.tool_link = index["tool_joint"]
        self.hand_links = {self.sensor, *self.fingers, self.tool_link}
        k, damping = sim.solid_contact
        for j in range(-1, count):
            p.changeDynamics(self.uid, j, contactStiffness=k, contactDamping=damping, physicsClientId=c)
        for f in self.fingers:
            p.changeDynamics(self.uid, f, lateralFriction=FINGER_FRICTION, physicsClientId=c)
        q0 = self.robot.posture(spec.start)
        for j, v in zip(self.joints, q0, strict=True):
            p.resetJointState(self.uid, j, float(v), physicsClientId=c)
        self.target = q0.copy()
        self.grip_target = hi
        for f in self.fingers:
            p.resetJointState(self.uid, f, hi / 2, physicsClientId=c)
        self.finger_set = hi / 2  # each finger's set-point: its distance from the centre line
        self._applied_set = self.finger_set
        self.forces = [ARM_FORCE] * self.robot.dof
        self._position_gains = [POSITION_GAIN] * len(self.joints)
        self._velocity_gains = [VELOCITY_GAIN] * len(self.joints)
        self._apply_arm()
        self._apply_fingers()
        self._filtered = np.zeros(6)
        #: the largest squared force and torque magnitude read after a control tick (N², N²·m²)
        self.peak_squares = (0.0, 0.0)
        #: a torque (N·m, station frame) the backend applied to the hand in this step on the part's
        #: behalf (a thread's): the environment's, though no contact carries it
        self.applied_torque = np.zeros(3)
        self._last_opening = hi
        self._history: list[float] = []
        self.grasp: Grasp | None = None
        self._contacts: list[dict[int, float]] | None = None  # per finger, by body: normal force
        self._points: tuple[Any, ...] | None = None

    # ---- joints and fingers ---------------------------------------------------------------------
    def _apply_arm(self) -> None:
        p.setJointMotorControlArray(self.uid, self.joints, p.POSITION_CONTROL,
                                    targetPositions=self.target.tolist(), forces=self.forces,
                                    positionGains=self._position_gains, velocityGains=self._velocity_gains,
                                    physicsClientId=self.sim.client)

    def _apply_fingers(self) -> None:
        # (kept 0.1 mm inside the joints' limit: a motor pushing on a limit loads the sensor)
        target = min(self.finger_set, self.spec.hand_range[1] / 2 - 1e-4)
        p.setJointMotorControlArray(self.uid, self.fingers, p.POSITION_CONTROL,
                                    targetPositions=[target] * 2, forces=[FINGER_DRIVE_FORCE] * 2,
                                    positionGains=[0.3, 0.3], physicsClientId=self.sim.client)

    def _drive_fingers(self, dt: float) -> None:
        """Advance the fingers' set-point at the finger speed; closing, stop at the grip force."""
        goal = self.grip_target / 2
        step = self.spec.finger_speed / 2 * dt  # each finger moves at half the opening's speed
        if self.grasp is not None and self.grasp.constraint is not None and goal < self.finger_set:
            return  # the hold has the part: the fingers stay where they closed on it
        if goal >= self.finger_set:
            self.finger_set = min(goal, self.finger_set + step)
        else:
            left, right = self.pinch()
            press = max(left, right)
            if press < GRIP_FORCE:
                slow = min(1.0, 1.05 - press / GRIP_FORCE)  # slow down as the squeeze builds
                self.finger_set = max(goal, self.finger_set - step * slow)
            elif press > 1.25 * GRIP_FORCE:
                self.finger_set += 0.1 * step
        if self.finger_set != self._applied_set:
            self._applied_set = self.finger_set
            self._apply_fingers()

    def positions(self) -> FloatArray:
        """Measured joint values."""
        states = p.getJointStates(self.uid, self.joints, physicsClientId=self.sim.client)
        return np.array([s[0] for s in states])

    def command(self, q: FloatArray) -> None:
        """A new joint set-point."""
        self.target = np.asarray(q, dtype=np.float64)
        self._apply_arm()

    def command_gripper(self, opening: float) -> None:
        """Fingers towards ``opening``; opening the hand lets go of what it holds."""
        lo, hi = self.spec.hand_range
        self.grip_target = min(max(opening, lo), hi)
        if self.grasp is not None and self.grip_target > self._last_opening + 1e-4:
            self.release()
        self._history.clear()
        self._apply_fingers()

    def opening(self) -> float:
        """The distance between the fingers (m)."""
        states = p.getJointStates(self.uid, self.fingers, physicsClientId=self.sim.client)
        return float(states[0][0] + states[1][0])

    def gripper(self) -> tuple[float, bool]:
        """Opening and whether the fingers still move (stopped on something: < 0.2 mm in 50 ms)."""
        now = self.opening()
        at_goal = abs(now - self.grip_target) < 2e-4
        window = self._history[-12:]
        stalled = len(window) == 12 and max(window) - min(window) < 2e-4
        return now, not (at_goal or stalled)

    # ---- after every physics step -----------------------------------------------------------------
    def after_step(self, dt: float) -> None:
        """Filter the sensor, follow the fingers, and hold, slip or re-grip the part."""
        self._contacts = None
        self._points = None
        alpha = dt / (SENSOR_TIME_CONSTANT + dt)
        now_wrench = self._contact_wrench()
        now_wrench[3:] += self.applied_torque
        self.applied_torque.fill(0.0)
        self._filtered += alpha * (now_wrench - self._filtered)
        now = self.opening()
        self._history.append(now)
        del self._history[:-24]
        self._last_opening = now
        self._drive_fingers(dt)
        if self.grasp is None:
            self._grip()
        else:
            self._hold()

    def finger_contacts(self) -> list[dict[int, float]]:
        """Per finger (left, right): the normal force it presses on each body with (N)."""
        if self._contacts is None:
            out: list[dict[int, float]] = [{}, {}]
            for cp in self.points():
                if cp[3] in self.fingers and cp[2] != self.uid and cp[9] > 0:
                    by_body = out[self.fingers.index(cp[3])]
                    by_body[cp[2]] = by_body.get(cp[2], 0.0) + cp[9]
            self._contacts = out
        return self._contacts

    def points(self) -> tuple[Any, ...]:
        """The arm's contact points after the last step (PyBullet's tuples; read once a step)."""
        if self._points is None:
            self._points = p.getContactPoints(bodyA=self.uid, physicsClientId=self.sim.client)
        return self._points

    def iterations(self) -> int:
        """How many solver iterations this arm's hand needs on the next step (see SOLVER_ITERATIONS)."""
        g = self.grasp
        if g is not None and g.constraint is not None:
            return SOLVER_ITERATIONS  # held: the hold's constraint, no finger contacts
        left, right = self.finger_contacts()
        if set(left) & set(right):
            return GRIP_ITERATIONS  # squeezing something
        return SOLVER_ITERATIONS if left or right else FREE_ITERATIONS

    def _pinched(self) -> list[int]:
        """Movable bodies both fingers press on harder than GRASP_FORCE."""
        left, right = self.finger_contacts()
        return [b for b in sorted(set(left) & set(right))
                if b in self.sim.dynamic.values() and left[b] > GRASP_FORCE and right[b] > GRASP_FORCE]

    def _grip(self) -> None:
        if self.grip_target > self._last_opening - 1e-4 or self.gripper()[1]:
            return  # the hand is not closing on anything, or its fingers are still moving
        for body in self._pinched():
            friction = FINGER_FRICTION * p.getDynamicsInfo(body, -1, physicsClientId=self.sim.client)[1]
            self.grasp = Grasp(body, None, friction)
            self._weld()
            return

    def hold_force(self) -> float:
        """The most force (N) the fingers' friction can hold the part with now."""
        assert self.grasp is not None
        if self.grasp.constraint is not None:
            normal = sum(self.grasp.pinch)  # welded: the fingers press as they did when it took
        else:
            left, right = self.finger_contacts()
            normal = left.get(self.grasp.body, 0.0) + right.get(self.grasp.body, 0.0)
        return self.grasp.friction * normal

    def _weld(self) -> None:
        """Fix the part to the palm where it is now (constraint frames are relative to the COMs)."""
        assert self.grasp is not None
        c = self.sim.client
        rel = self._relative(self.grasp.body)
        self.grasp.weld = rel
        pos, orn = pose_of(rel)
        cid = p.createConstraint(self.uid, self.sensor, self.grasp.body, -1, p.JOINT_FIXED, [0, 0, 0],
                                 pos, [0, 0, 0], orn, physicsClientId=c)
        left, right = self.finger_contacts()
        # the squeeze the drive holds (a contact's force on the step it takes can spike above it)
        self.grasp.pinch = (min(left.get(self.grasp.body, 0.0), GRIP_FORCE),
                            min(right.get(self.grasp.body, 0.0), GRIP_FORCE))
        force = self.grasp.friction * sum(self.grasp.pinch)
        p.changeConstraint(cid, maxForce=force, erp=1.0, physicsClientId=c)
        self.grasp.constraint = cid
        self.grasp.cap = force
        # while the hold has it, the fingers' contacts with the part are the hold itself: left to
        # the solver as well they would fight the constraint (the slip test would see their
        # impulses as load) and take as many solver iterations again
        self._fingers_collide(self.grasp.body, False)

    def _fingers_collide(self, body: int, on: bool) -> None:
        for f in self.fingers:
            p.setCollisionFilterPair(self.uid, body, f, -1, int(on), physicsClientId=self.sim.client)

    def _hold(self) -> None:
        """Cap the hold at what friction allows; slip beyond it; take hold again at rest."""
        g = self.grasp
        assert g is not None
        c = self.sim.client
        force = self.hold_force()
        torque = force * GRASP_LEVER
        if g.constraint is None:
            if self._at_rest_in_hand(g.body) and force > 2 * GRASP_FORCE * g.friction:
                self._weld()
            elif force <= 0 and g.body not in self._pinched():
                self.sim.event("slip", f"{self.sim.names[g.body]} fell out of {self.spec.hand}")
                self.grasp = None
            return
        if abs(force - g.cap) > 0.05 * g.cap:  # (changing a constraint each step disturbs it)
            g.cap = max(force, 1e-6)
            p.changeConstraint(g.constraint, maxForce=g.cap, physicsClientId=c)
        # the hold's load in the palm's axes (y: between the fingers). Along y the fingers hold the
        # part by their shape, and a turn about x or z presses it into a pad; friction alone
        # resists a push along the pads (x, z) and a turn about y
        fx, _, fz, _, ty, _ = p.getConstraintState(g.constraint, physicsClientId=c)
        need_f = math.hypot(fx, fz)
        need_t = abs(ty)
        over = need_f >= 0.98 * force or need_t > torque
        # a load over the hold for SLIP_STEPS steps in a row slips the part; a single step's is
        # the iterative solver's noise (the constraint and the finger contacts trading impulses)
        g.over = g.over + 1 if over else 0
        if g.over >= SLIP_STEPS:
            shift, turn = self._drift()
            p.removeConstraint(g.constraint, physicsClientId=c)
            self._fingers_collide(g.body, True)
            g.constraint = None
            what = (f"a force of {need_f:.1f} N (friction holds {force:.1f} N)" if need_f >= 0.98 * force
                    else f"a torque of {need_t:.3f} N·m (friction holds {torque:.3f} N·m)")
            self.sim.event("slip", f"{self.sim.names[g.body]} slipped in {self.spec.hand}: the hold needed "
                           f"{what}; it had moved {shift * 1000:.1f} mm and turned {math.degrees(turn):.1f}°")

    def _drift(self) -> tuple[float, float]:
        """How far (m) and by how much (rad) the part has moved in the hand since it was gripped."""
        assert self.grasp is not None and self.grasp.weld is not None
        now = self._relative(self.grasp.body)
        d = np.linalg.inv(self.grasp.weld) @ now
        cos = (float(np.trace(d[:3, :3])) - 1.0) / 2.0
        return float(np.linalg.norm(d[:3, 3])), math.acos(max(-1.0, min(1.0, cos)))

    def _relative(self, body: int) -> FloatArray:
        """The pose of ``body`` in the palm's centre-of-mass frame, now."""
        c = self.sim.client
        palm = p.getLinkState(self.uid, self.sensor, computeForwardKinematics=1, physicsClientId=c)
        part = matrix_of(*p.getBasePositionAndOrientation(body, physicsClientId=c))
        return np.asarray(np.linalg.inv(matrix_of(palm[0], palm[1])) @ part)

    def _at_rest_in_hand(self, body: int) -> bool:
        """The part moves (REGRIP_SPEED, REGRIP_TURN) no more than the palm does."""
        c = self.sim.client
        palm = p.getLinkState(self.uid, self.sensor, computeLinkVelocity=1, physicsClientId=c)
        lin, ang = p.getBaseVelocity(body, physicsClientId=c)
        dv = np.subtract(lin, palm[6])
        dw = np.subtract(ang, palm[7])
        return bool(np.linalg.norm(dv) < REGRIP_SPEED and np.linalg.norm(dw) < REGRIP_TURN)

    def release(self) -> None:
        """Let go of the part."""
        if self.grasp is not None:
            if self.grasp.constraint is not None:
                p.removeConstraint(self.grasp.constraint, physicsClientId=self.sim.client)
                self._fingers_collide(self.grasp.body, True)
            self.sim.released(self.grasp.body)
            self.grasp = None

    # ---- the wrist sensor ---------------------------------------------------------------------------
    def _contact_wrench(self) -> FloatArray:
        """What the environment exerts on the hand now: station frame, torque about the tool point.

        The sum of the contact forces on the palm, the fingers and the part held (not those
        between hand and part): the sensor's reading with the weight of the hand and of the part
        compensated exactly. (PyBullet's own joint reaction would be the raw reading; measured,
        it carries part of the fingers' weight along their joint axes as a force that is not
        there — 0.42 N with the hand turned 135°, more than the 0.2 N the compensation must
        reach — so the reading is built from the contacts instead. A real sensor shows the
        hand's inertia as it accelerates too; this one reads contacts only.)
        """
        c = self.sim.client
        tool = p.getLinkState(self.uid, self.tool_link, computeForwardKinematics=1, physicsClientId=c)
        tx, ty, tz = tool[4]
        held = self.grasp.body if self.grasp is not None else None
        points = [cp for cp in self.points()
                  if cp[3] in self.hand_links and cp[2] != self.uid and cp[2] != held]
        if held is not None:
            points += [cp for cp in p.getContactPoints(bodyA=held, physicsClientId=c) if cp[2] != self.uid]
        fx = fy = fz = mx = my = mz = 0.0
        for cp in points:
            # on body A: the normal force along the normal (from B towards A) and the friction
            n, f1, d1, f2, d2 = cp[9], cp[10], cp[11], cp[12], cp[13]
            px = n * cp[7][0] + f1 * d1[0] + f2 * d2[0]
            py = n * cp[7][1] + f1 * d1[1] + f2 * d2[1]
            pz = n * cp[7][2] + f1 * d1[2] + f2 * d2[2]
            rx, ry, rz = cp[5][0] - tx, cp[5][1] - ty, cp[5][2] - tz
            fx, fy, fz = fx + px, fy + py, fz + pz
            # the moment about the tool point, r × F written out (np.cross costs ~40 µs a call)
            mx, my, mz = mx + ry * pz - rz * py, my + rz * px - rx * pz, mz + rx * py - ry * px
        return np.array([fx, fy, fz, mx, my, mz])

    def wrench(self) -> FloatArray:
        """The reading: environment on hand, station frame, torque about the tool point (filtered)."""
        return self._filtered.copy()

    def reading(self) -> list[float]:
        """The same reading as six Python floats (for the per-step rating check)."""
        return list(self._filtered.tolist())

    def in_hand_axes(self, wrench: FloatArray) -> FloatArray:
        """A station-frame wrench in the tool's axes (for the sensor's per-axis rating)."""
        c = self.sim.client
        tool = p.getLinkState(self.uid, self.tool_link, computeForwardKinematics=1, physicsClientId=c)
        r = np.array(p.getMatrixFromQuaternion(tool[5])).reshape(3, 3)
        return np.concatenate([r.T @ wrench[:3], r.T @ wrench[3:]])

    def pinch(self) -> tuple[float, float]:
        """Normal force each finger presses with (N) (on a part the hold has: as when it took)."""
        left, right = self.finger_contacts()
        welded = self.grasp is not None and self.grasp.constraint is not None
        held = self.grasp.pinch if welded and self.grasp is not None else (0.0, 0.0)
        return sum(left.values()) + held[0], sum(right.values()) + held[1]

    # ---- contacts ----------------------------------------------------------------------------------
    def contacts(self) -> list[tuple[str, int, float, float, float, bool]]:
        """The arm's contacts with other bodies.

        Each is (link name, other body, normal force N, link speed m/s, speed into the other body
        m/s, hand link?), summed over a link's contact points (the speeds: the fastest point).
        The part the hand holds, and a part both fingers touch, are not contacts of the arm.
        """
        c = self.sim.client
        held = {self.grasp.body} if self.grasp is not None else set()
        left, right = self.finger_contacts()
        held.update(set(left) & set(right) & set(self.sim.dynamic.values()))
        velocity: dict[int, FloatArray] = {}
        out: dict[tuple[str, int], tuple[float, float, float, bool]] = {}
        for cp in self.points():
            link, other = cp[3], cp[2]
            if other == self.uid or cp[9] <= 0 or other in held:
                continue
            if link not in velocity:
                velocity[link] = (np.zeros(3) if link < 0 else np.array(
                    p.getLinkState(self.uid, link, computeLinkVelocity=1, physicsClientId=c)[6]))
            v = velocity[link]
            # the contact normal points from the other body towards this link
            into = max(0.0, -float(np.dot(v, cp[7])))
            name = f"{self.spec.name}.{'base' if link < 0 else self.link_names.get(link, str(link))}"
            force, speed, approach, hand = out.get((name, other), (0.0, 0.0, 0.0, link in self.hand_links))
            out[(name, other)] = (force + float(cp[9]), max(speed, float(np.linalg.norm(v))),
                                  max(approach, into), hand)
        return [(name, other, *values) for (name, other), values in sorted(out.items())]
