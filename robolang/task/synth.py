"""Program synthesis: task statements → sub-tasks → grasps and paths → an ordinary AL program.

For each sub-task (a move of one object onto another, from :mod:`robolang.task.planner`):

* **where it goes**: on an object, its bottom face centred on that object's top face and turned
  like it; on the table, back where it started if that spot is free, else the nearest free
  spot;
* **the grasp** (the seed's "planificación de la sujeción"): every pair of opposite vertical
  faces the fingers fit across is a candidate, grasped through the centre of mass from above.
  A candidate is kept if the arm reaches it, above it, at the destination and above the
  destination within the joint limits, and if the open fingers clear every other object; of
  those, the largest contact area is the least uncertain, ties going to the least turn of the
  wrist. The choice and every rejection are written into the program as comments;
* **the path** (the seed's "planificación del desplazamiento"): a careful departure straight
  up, a free motion checked for collisions with the arm and the held object (OMPL when the
  straight joint path is blocked), a careful approach straight down.

The program is AL that ``robolang run`` executes unchanged; its comments say which task
statement each block came from.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from robolang import units
from robolang.al.source_text import al_pose
from robolang.diagnostics import Diagnostic, RobolangError, error
from robolang.source import Span
from robolang.spatial.rotation import rot_z
from robolang.spatial.types import FloatArray
from robolang.task import planner
from robolang.task.language import Achieve, Drive, Place, Relation, State, TaskFile
from robolang.task.motion import Path as MotionPath, PlanningError, Probe, densify, free_path
from robolang.task.world import World, WorldFace
from robolang.workcell.cell import Cell, CellError, load_cell

#: The straight departure and approach above a grasp (m).
CLEARANCE_UP = 0.06
#: How much wider than the part the fingers open (m, each side).
FINGER_CLEARANCE = 0.01
#: How much narrower than the part the fingers are told to close (m): they stop on the part.
SQUEEZE = 0.005
#: A placed part is let go this high above its support (m): it settles onto it.
DROP = 0.0005
#: Clearance the open fingers need from everything but the part they take (m).
GRASP_MARGIN = 0.003
#: How far the wrist may turn a part being screwed in before the torque must have been reached.
DRIVE_TURN = math.radians(90.0)


@dataclass(frozen=True)
class Grasp:
    """A way to hold an object: between two faces, the tool poses at pick and place, joints."""

    faces: tuple[str, str]
    width: float
    area: float
    pick: FloatArray
    place: FloatArray
    q: dict[str, FloatArray]
    com_offset: float = 0.0  # horizontal distance of the centre of mass from the grasp point (m)


@dataclass
class Synthesis:
    """The synthesised program, what was decided and why, and the goals to check at the end."""

    program: str
    decisions: list[str] = field(default_factory=list)
    goals: list[State] = field(default_factory=list)
    planning_seconds: float = 0.0
    cell: Cell | None = None
    warnings: tuple[Diagnostic, ...] = ()
    #: what PLACE statements ask for: (label, object, support, aligned faces or None)
    placements: list[tuple[str, str, str, tuple[str, str] | None]] = field(default_factory=list)


class _Synth:
    def __init__(self, task: TaskFile, cell: Cell) -> None:
        self.task = task
        self.cell = cell
        self.world = World(cell)
        self.arm = next(iter(cell.arms))
        self.spec = cell.arms[self.arm]
        self.robot = self.spec.robot
        self.poses = {n: p.copy() for n, p in self.world.start.items()}
        self.q = self.robot.posture(self.spec.start)
        self.frames: list[tuple[str, FloatArray]] = []
        self.body: list[str] = []
        self.decisions: list[str] = []
        self.seconds = 0.0
        self.span: Span = task.source.end_span()  # the statement being synthesised
        self.placements: list[tuple[str, str, str, tuple[str, str] | None]] = []
        self.probe = Probe(cell, self.arm)
        self.max_open = self.spec.hand_range[1]
        self.world.aliases = {k: v.text for k, v in task.features.items()}

    def close(self) -> None:
        self.probe.close()

    def fail(self, code: str, message: str, span: object, hint: str | None = None) -> RobolangError:
        return RobolangError([error(code, message, span, hint)])  # type: ignore[arg-type]

    # ---- statements ------------------------------------------------------------------
    def run(self) -> list[State]:
        goals: list[State] = []
        for st in self.task.statements:
            if isinstance(st, Achieve):
                goals.append(self.achieve(st))
            elif isinstance(st, Place):
                self.place(st)
            elif isinstance(st, Drive):
                self.drive(st)
        return goals

    def achieve(self, st: Achieve) -> State:
        goal = self.task.states.get(st.goal.text.lower())
        if goal is None:
            raise self.fail("E922", f"there is no STATE {st.goal.text}", st.goal.span,
                            hint="states: " + (", ".join(s.name.text for s in self.task.states.values())
                                               or "none"))
        if st.start is not None:
            start = self.task.states.get(st.start.text.lower())
            if start is None:
                raise self.fail("E922", f"there is no STATE {st.start.text}", st.start.span)
            failing = [(r, why) for r, why in check_state(self.world, start, self.poses) if why is not None]
            if failing:
                rel, why = failing[0]
                raise RobolangError([error("E926", f"the world does not start in state {start.name.text}: "
                                           f"{rel.left.text} {rel.word} {rel.right.text} does not hold "
                                           f"({why})", rel.span)])
        try:
            goals = planner.support_goals(self.world, goal, self.poses)
            moves = planner.plan_moves(self.world, planner.current_supports(self.world, self.poses), goals,
                                       st.span)
        except planner.GoalError as exc:
            raise RobolangError(exc.diagnostics) from None
        line = st.span.line
        self.body.append(f"{{ ACHIEVE {goal.name.text} ({self.task.source.name}:{line}): "
                         f"{len(moves)} move{'' if len(moves) == 1 else 's'} }}")
        self.decisions.append(f"ACHIEVE {goal.name.text}: " + (
            "; ".join(f"{self.world.label(m.obj)} onto {self.world.label(m.support)}" for m in moves)
            if moves else "already so: nothing to do"))
        for k, mv in enumerate(moves, 1):
            r = mv.goal.relation if mv.goal is not None else None
            why = (f"for ({r.left.text} {r.word} {r.right.text}) line {r.span.line}" if r is not None
                   else "out of the way")
            self.move(mv.obj, mv.support, f"move {k}: {self.world.label(mv.obj)} onto "
                      f"{self.world.label(mv.support)}, {why}",
                      mv.goal.x_face if mv.goal else None, mv.goal.y_face if mv.goal else None, None, st.span)
        return goal

    def place(self, st: Place) -> None:
        x, y = self.world.obj(st.obj.text), self.world.obj(st.support.text)
        for obj, name in ((x, st.obj), (y, st.support)):
            if obj is None:
                raise self.fail("E922", f"there is no object '{name.text}' in this world", name.span)
        assert x is not None and y is not None
        if not x.movable:
            raise self.fail("E924", f"{x.solid_name} does not move", st.obj.span)
        on_y = [n for n, s in planner.current_supports(self.world, self.poses).items() if s == y.name]
        if y.movable and on_y:
            raise self.fail("E926", f"{self.world.objects[on_y[0]].solid_name} rests on {y.solid_name}: "
                            "there is no room", st.support.span)
        above = [n for n, s in planner.current_supports(self.world, self.poses).items() if s == x.name]
        if above:
            raise self.fail("E926", f"{self.world.objects[above[0]].solid_name} rests on {x.solid_name}: "
                            "move it first", st.obj.span)
        align = None
        if st.aligned is not None:
            fa, fb = (self.world.face_owner(n.text) for n in st.aligned)
            for found, name in ((fa, st.aligned[0]), (fb, st.aligned[1])):
                if found is None:
                    raise self.fail("E922", f"there is no face '{name.text}'", name.span)
            assert fa is not None and fb is not None
            if fa[0].name != x.name or fb[0].name != y.name:
                raise self.fail("E924", f"the first feature must be {x.solid_name}'s and the second "
                                f"{y.solid_name}'s", st.span)
            align = (fa[1].name, fb[1].name)
        self.body.append(f"{{ PLACE {st.obj.text} ON {st.support.text} ({self.task.source.name}:"
                         f"{st.span.line}) }}")
        self.placements.append((f"PLACE {st.obj.text} ON {st.support.text} (line {st.span.line})", x.name,
                                y.name, align))
        title = f"place {self.world.label(x.name)} on {self.world.label(y.name)}"
        self.move(x.name, y.name, title, None, None, align, st.span)

    def drive(self, st: Drive) -> None:
        """DRIVE IN: take the part at the feature and turn it clockwise until the torque is reached."""
        from robolang.al.prelude import UNIT_NAMES
        from robolang.units import TORQUE
        from robolang.workcell.thread import inside, of_body

        x = self.world.obj(st.obj.text)
        if x is None:
            raise self.fail("E922", f"there is no object '{st.obj.text}' in this world", st.obj.span)
        at = self.world.face_owner(st.at.text)
        if at is None or at[0].name != x.name:
            raise self.fail("E922", f"'{st.at.text}' is not a face of {x.solid_name}", st.at.span)
        unit = UNIT_NAMES.get(st.unit.text.lower())
        if unit is None or unit[2] != TORQUE:
            raise self.fail("E929", f"{st.unit.text} is not a unit of torque", st.unit.span,
                            hint="IN_LBS, in_oz, newton_meters, …")
        limit = st.torque * unit[1]
        pose = self.poses[x.name]
        holes = [(b, of_body(b.pose, b.thread)) for b in self.cell.bodies if b.thread is not None]
        hole = next(((b, t) for b, t in holes if inside(t, pose)), None)
        if hole is None:
            raise self.fail("E927", f"{x.solid_name} is not in a threaded hole where DRIVE IN starts: "
                            "PLACE it in one first", st.span,
                            hint="threaded holes: " + (", ".join(b.name for b, _ in holes)
                                                       or "none in this cell"))
        part = at[1].name.rsplit("_cara", 1)[0]
        found, rejected = self.grasps(x.name, pose, part=part, turn=DRIVE_TURN)
        if not found:
            raise self.fail("E928", f"no grasp of {x.solid_name} at {part} can turn it: "
                            + ("; ".join(rejected) or f"{part} has no pair of opposite vertical faces"),
                            st.span)
        g = found[0]
        k = len([n for n, _ in self.frames if n.startswith("drive")]) + 1
        name = f"drive{k}"
        self.frames.append((name, g.pick))
        opening = g.width + 2 * FINGER_CLEARANCE
        limit_in_lb = limit / (units.unit("in").scale * units.unit("lbf").scale)
        needed = limit / hole[1].rate  # degrees past seating (the rate is N·m per degree)
        self.decisions.append(f"DRIVE IN {self.world.label(x.name)}: {_grasp_text(g)}; turn clockwise until "
                              f"|TORQUE(Z)| > {limit:.3f} N·m")
        self.body.append(f"{{ DRIVE IN {st.obj.text} AT {st.at.text} SUCH THAT TORQUE IS EQ {st.torque:g} "
                         f"{st.unit.text} USING {st.tool.text} ({self.task.source.name}:{st.span.line}) }}")
        self.body.append(f"{{ {_grasp_text(g)};\n  {st.tool.text}: the hand, turning the part with the wrist "
                         f"(at most {math.degrees(DRIVE_TURN):.0f}° per grasp; this thread needs about "
                         f"{needed:.0f}° past seating) }}")
        self.body.append(f"OPEN bhand TO {opening * 1000:.1f}*mm;")
        self.body.append(f"MOVE barm TO {name} WITH APPROACH = {CLEARANCE_UP * 1000:.0f}*Z*mm;")
        self.body.append(f"CLOSE bhand TO {(g.width - SQUEEZE) * 1000:.1f}*mm;")
        self.body.append(f"IF bhand < {(g.width - 2 * SQUEEZE) * 1000:.1f}*mm THEN "
                         f"ABORT(\"{self.world.label(x.name)} was not grasped\");")
        self.body.append(f"MOVE barm TO {name} * TRANS(ROT(Z, {math.degrees(DRIVE_TURN):.0f}*deg), nilvect) "
                         f"WITH DURATION = 8*seconds")
        self.body.append(f"     ON ABS(TORQUE(Z)) > {limit_in_lb:.4g}*in_lbs DO STOP;  "
                         "{ clockwise from above: tightening }")
        self.body.append(f"IF ABS(TORQUE(Z)) < {0.9 * limit_in_lb:.4g}*in_lbs THEN "
                         f"ABORT(\"the torque was not reached: \", ABS(TORQUE(Z)));")
        self.body.append("PRINT(\"apretado: \", ABS(TORQUE(Z)));")
        self.body.append(f"OPEN bhand TO {opening * 1000:.1f}*mm;")
        self.body.append(f"MOVE barm TO ⊗ + {CLEARANCE_UP * 1000:.0f}*Z*mm;  {{ careful departure }}")
        self.q = g.q["pick_above"]

    # ---- one move --------------------------------------------------------------------
    def destination(self, obj: str, support: str, x_face: str | None, y_face: str | None,
                    align: tuple[str, str] | None) -> list[FloatArray]:
        """Candidate poses of ``obj`` resting on ``support`` (best first)."""
        o, s = self.world.objects[obj], self.world.objects[support]
        pose = self.poses[obj]
        bottom = self.world.bottom(o, pose)
        assert bottom is not None
        b_local = o.rep.face(x_face or bottom.face.name).centroid
        tops = self.world.faces_facing(s, self.poses[support], up=True)
        top: WorldFace = next((t for t in tops if t.face.name == y_face), tops[0]) if y_face else tops[0]
        if align is not None:  # feature over feature, then down until it rests on the support
            fa = o.rep.face(align[0]).centroid
            fb = self.world.placed(s, s.rep.face(align[1]), self.poses[support]).centroid
            r = pose[:3, :3]
            m = np.eye(4)
            m[:3, :3] = r
            m[:2, 3] = fb[:2] - (r @ fa)[:2]
            return [self.drop(obj, support, m)]
        if s.movable:
            turn = _yaw(self.poses[support]) - _yaw(pose)
            r = rot_z(turn) @ pose[:3, :3]
            return [_pose(r, top.centroid + np.array([0.0, 0.0, DROP]), b_local)]
        # on a fixed object (the table): where it started, else the nearest free spot
        start = self.world.bottom(o, self.world.start[obj])
        spots = [start.centroid.copy()] if start is not None else []
        lo, hi = top.lo, top.hi
        xs = np.arange(lo[0] + 0.04, hi[0] - 0.04, 0.02)
        ys = np.arange(lo[1] + 0.04, hi[1] - 0.04, 0.02)
        grid = [np.array([x, y, top.centroid[2]]) for x in xs for y in ys]
        grid.sort(key=lambda v: float(np.linalg.norm(v[:2] - pose[:2, 3])))
        out = []
        for spot in spots + grid:
            cand = _pose(pose[:3, :3], np.array([spot[0], spot[1], top.centroid[2] + DROP]), b_local)
            if self.free_footprint(obj, cand):
                out.append(cand)
            if len(out) >= 8:
                break
        return out

    def drop(self, obj: str, support: str, pose: FloatArray) -> FloatArray:
        """``pose`` lowered until ``obj`` rests on ``support`` (exact: mesh intersection volumes)."""
        solid = self.world.solids[obj]
        other = self.world.solids[support].transformed(self.poses[support])  # type: ignore[attr-defined]
        lo_o, hi_o = solid.bounds()  # type: ignore[attr-defined]
        lo_s, hi_s = other.bounds()
        height = float(hi_o[2] - lo_o[2])
        lo, hi = float(lo_s[2]) - height, float(hi_s[2]) + height + 0.01

        def hits(z: float) -> bool:
            m = pose.copy()
            m[2, 3] = z
            placed = solid.transformed(m)  # type: ignore[attr-defined]
            return float((placed.manifold ^ other.manifold).volume()) > 1e-13

        if hits(hi):  # it would touch the support even well above it: a wrong alignment
            raise RobolangError([error("E928", f"{self.world.label(obj)} cannot be lowered onto "
                                       f"{self.world.label(support)} there", self.span)])
        for _ in range(50):  # bisection to well under a micrometre
            mid = (lo + hi) / 2
            if hits(mid):
                lo = mid
            else:
                hi = mid
        out = pose.copy()
        out[2, 3] = hi + DROP
        return out

    def free_footprint(self, obj: str, pose: FloatArray) -> bool:
        lo, hi = self.world.footprint(obj, pose)
        for name, other in self.world.objects.items():
            if name == obj or not other.movable:
                continue
            olo, ohi = self.world.footprint(name, self.poses[name])
            if np.all(lo < ohi + 0.015) and np.all(olo < hi + 0.015):
                return False
        return True

    def grasps(self, obj: str, target: FloatArray, part: str | None = None,
               turn: float = 0.0) -> tuple[list[Grasp], list[str]]:
        """Every grasp that works for moving ``obj`` to ``target``, best first; and the rejections.

        ``part`` keeps only faces of that primitive (``Cabeza``); ``turn`` (rad) is a turn of
        the tool about its axis at the target that must stay within the joint limits too.
        """
        o = self.world.objects[obj]
        pose = self.poses[obj]
        body = next(b for b in self.cell.bodies if b.name == obj)
        com = pose[:3, :3] @ np.array(body.com) + pose[:3, 3]
        faces = [self.world.placed(o, f, pose) for f in o.rep.faces.values()]
        sides = [w for w in faces if abs(w.normal[2]) < 1e-6
                 and (part is None or w.face.name.lower().startswith(part.lower() + "_"))]
        ok: list[Grasp] = []
        rejected: list[str] = []
        done: set[tuple[str, str]] = set()
        self.probe.place_objects(self.poses)  # for the finger-clearance checks of reach()
        for a in sides:
            for b in sides:
                if a.face.name >= b.face.name or float(a.normal @ b.normal) > -0.999999:
                    continue
                key = (a.face.name, b.face.name)
                if key in done:
                    continue
                done.add(key)
                if min(a.zhi, b.zhi) - max(a.zlo, b.zlo) < 0.002:
                    continue  # the two faces are not at one height: fingers cannot close across them
                width = float(a.normal @ (a.centroid - b.centroid))
                label = f"{a.face.name} / {b.face.name} ({width * 1000:.1f} mm apart)"
                if width + 2 * FINGER_CLEARANCE > self.max_open:
                    rejected.append(f"{label}: wider than the hand opens ({self.max_open * 1000:.0f} mm)")
                    continue
                y = a.normal / np.linalg.norm(a.normal)
                best: Grasp | None = None
                why = ""
                for yy in (y, -y):
                    z = np.array([0.0, 0.0, -1.0])
                    x = np.cross(yy, z)
                    pick = np.eye(4)
                    pick[:3, :3] = np.column_stack([x, yy, z])
                    middle = (a.centroid + b.centroid) / 2  # between the two faces
                    pick[:3, 3] = middle
                    place = target @ np.linalg.inv(pose) @ pick
                    found = self.reach(obj, pick, place, width, turn)
                    if isinstance(found, str):
                        why = found
                        continue
                    g = Grasp(key, width, min(a.face.area, b.face.area), pick, place, found,
                              float(np.linalg.norm((com - middle)[:2])))
                    if best is None or _turn(g, self.q) < _turn(best, self.q):
                        best = g
                if best is None:
                    rejected.append(f"{label}: {why}")
                else:
                    ok.append(best)
        ok.sort(key=lambda g: (-round(g.area, 9), _turn(g, self.q)))
        return ok, rejected

    def reach(self, obj: str, pick: FloatArray, place: FloatArray, width: float,
              turn: float = 0.0) -> dict[str, FloatArray] | str:
        """Joint values at the poses of a pick and place (and of a turn at the place), or why not."""
        up = np.eye(4)
        up[2, 3] = CLEARANCE_UP
        q = self.q
        out: dict[str, FloatArray] = {}
        opening = width + 2 * FINGER_CLEARANCE
        poses = [("pick_above", up @ pick), ("pick", pick), ("place_above", up @ place), ("place", place)]
        if turn:
            spin = np.eye(4)
            spin[:3, :3] = rot_z(turn)
            poses.append(("turned", place @ spin))
        for name, t in poses:
            res = self.robot.ik(t, near=q)
            if res.q is None or res.status.value not in ("ok",):
                return f"{name.replace('_', ' ')}: {res.message or res.status.value}"
            q = res.q
            out[name] = q
        for name in ("pick_above", "pick"):  # the probe has the objects where they are (grasps())
            hit = self.probe.collides(out[name], opening, ignore=obj, margin=GRASP_MARGIN)
            if hit is not None:
                return (f"at the {name.replace('_', ' ')}: {hit} (the open fingers need "
                        f"{FINGER_CLEARANCE * 1000:.0f} mm each side)")
        return out

    def move(self, obj: str, support: str, title: str, x_face: str | None, y_face: str | None,
             align: tuple[str, str] | None, span: Span) -> None:
        self.span = span
        o = self.world.objects[obj]
        targets = self.destination(obj, support, x_face, y_face, align)
        if not targets:
            raise self.fail("E928", f"there is no free place for {o.solid_name} on "
                            f"{self.world.objects[support].solid_name}", span)
        target, g, others, rejected = self.choose_grasp(obj, targets, span)
        k = len(self.frames) // 2 + 1
        pick_name, place_name = f"pick{k}", f"place{k}"
        # the free motion, carrying the object
        rel = np.linalg.inv(g.pick) @ self.poses[obj]
        self.probe.place_objects(self.poses)
        self.probe.hold(obj, rel)
        try:
            path: MotionPath = free_path(self.probe, g.q["pick_above"], g.q["place_above"], g.width)
        except PlanningError as exc:
            raise self.fail("E928", f"{title}: {exc}", span) from None
        finally:
            self.probe.hold(None)
        self.seconds += path.seconds
        vias = densify(list(path.waypoints))[1:-1] if path.method != "straight" else []
        via_names = []
        for j, qv in enumerate(vias, 1):
            name = f"via{k}_{j}"
            self.frames.append((name, self.robot.fk(qv)))
            via_names.append(name)
        self.frames.append((pick_name, g.pick))
        self.frames.append((place_name, g.place))
        notes = [f"rejected {r}" for r in rejected] + [
            f"also possible: {a.faces[0]} / {a.faces[1]} (contact {a.area * 1e6:.0f} mm², turns the wrist "
            f"{math.degrees(_turn(a, self.q)):.0f}°)" for a in others]
        grasp_text = _grasp_text(g)
        self.decisions.append(f"{title}: {grasp_text}; free motion {path.method}")
        self.body.append(f"{{ {title} }}")
        self.body.append(f"{{ {grasp_text}" + "".join(f";\n  {n}" for n in notes) + " }")
        self.write_pick_and_place(obj, g, pick_name, place_name, via_names, path.method)
        self.q = g.q["place_above"]
        self.poses[obj] = target

    def choose_grasp(self, obj: str, targets: list[FloatArray],
                     span: Span) -> tuple[FloatArray, Grasp, list[Grasp], list[str]]:
        """The first target with a grasp: it, the grasp, the other grasps there, and what was rejected."""
        rejected: list[str] = []
        for target in targets:
            found, rejected = self.grasps(obj, target)
            if found:
                return target, found[0], found[1:], rejected
        detail = "; ".join(rejected) or "it has no pair of opposite vertical faces"
        raise self.fail("E928", f"no grasp of {self.world.objects[obj].solid_name} works: {detail}", span)

    def write_pick_and_place(self, obj: str, g: Grasp, pick_name: str, place_name: str,
                             via_names: list[str], method: str) -> None:
        """The AL of one pick and place: open, approach, grasp (checked), carry, release, depart."""
        opening = g.width + 2 * FINGER_CLEARANCE
        self.body.append(f"OPEN bhand TO {opening * 1000:.1f}*mm;")
        self.body.append(f"MOVE barm TO {pick_name} WITH APPROACH = {CLEARANCE_UP * 1000:.0f}*Z*mm;"
                         "  { careful approach from above }")
        self.body.append(f"CLOSE bhand TO {(g.width - SQUEEZE) * 1000:.1f}*mm;")
        self.body.append(f"IF bhand < {(g.width - 2 * SQUEEZE) * 1000:.1f}*mm THEN "
                         f"ABORT(\"{self.world.label(obj)} was not grasped\");")
        via = f" VIA {', '.join(via_names)}" if via_names else ""
        self.body.append(f"MOVE barm TO {place_name}{via}")
        self.body.append(f"     WITH DEPARTURE = {CLEARANCE_UP * 1000:.0f}*Z*mm"
                         f" WITH APPROACH = {CLEARANCE_UP * 1000:.0f}*Z*mm;"
                         f"  {{ free motion: {method} }}")
        self.body.append(f"OPEN bhand TO {opening * 1000:.1f}*mm;")
        self.body.append(f"MOVE barm TO ⊗ + {CLEARANCE_UP * 1000:.0f}*Z*mm;  {{ careful departure }}")

    def program(self) -> str:
        head = [f"{{ Synthesised by robolang from {self.task.source.name} for the cell '{self.cell.name}'. "
                "Every block says which task statement it comes from. }",
                "BEGIN \"task\""]
        if self.frames:
            head.append("  FRAME " + ", ".join(n for n, _ in self.frames) + ";")
            for n, f in self.frames:
                head.append(f"  {n} ← {al_pose(f)};")
        body = ["  " + line.replace("\n", "\n  ") for line in self.body]
        return "\n".join([*head, *body, "END \"task\""]) + "\n"


def _grasp_text(g: Grasp) -> str:
    where = ("through the centre of mass" if g.com_offset < 1e-4
             else f"{g.com_offset * 1000:.1f} mm from the centre of mass")
    return (f"grasp: {g.faces[0]} / {g.faces[1]}, {g.width * 1000:.1f} mm apart, contact "
            f"{g.area * 1e6:.0f} mm² each, {where}, from above")


def _pose(r: FloatArray, bottom_at: FloatArray, b_local: FloatArray) -> FloatArray:
    m = np.eye(4)
    m[:3, :3] = r
    m[:3, 3] = bottom_at - r @ b_local
    return m


def _yaw(pose: FloatArray) -> float:
    return math.atan2(pose[1, 0], pose[0, 0])


def _turn(g: Grasp, q: FloatArray) -> float:
    return float(abs(g.q["pick"][5] - q[5]) + abs(g.q["place"][5] - g.q["pick"][5]))


def check_state(world: World, state: State,
                poses: dict[str, FloatArray]) -> list[tuple[Relation, str | None]]:
    """Each relation of ``state`` at ``poses``: None when it holds, else why not."""
    out: list[tuple[Relation, str | None]] = []
    for rel in state.relations:
        a = world.face_owner(rel.left.text)
        b = world.face_owner(rel.right.text)
        xo = a[0] if a else world.obj(rel.left.text)
        yo = b[0] if b else world.obj(rel.right.text)
        if xo is None or yo is None:
            out.append((rel, "unknown feature"))
            continue
        if a is None:  # an object: its bottom face
            wa = world.bottom(xo, poses[xo.name])
        else:
            wa = world.placed(xo, a[1], poses[xo.name])
        if b is None:  # an object: the up face the other rests on
            ups = world.faces_facing(yo, poses[yo.name], up=True)
            wb = None
            for u in ups:
                if wa is not None and world.against(wa, u) is None:
                    wb = u
            wb = wb or (ups[0] if ups else None)
        else:
            wb = world.placed(yo, b[1], poses[yo.name])
        if wa is None or wb is None:
            out.append((rel, "no such face facing the other"))
            continue
        out.append((rel, world.against(wa, wb)))
    return out


def synthesize(task: TaskFile, cell: Cell | None = None, folder: Path | None = None) -> Synthesis:
    """Synthesise the AL program of a task; RobolangError (diagnostics) when it cannot be done."""
    if cell is None:
        if task.world is None:
            raise RobolangError([error("E921", "the task names no WORLD (WORLD \"cell\";)",
                                       task.source.end_span())])
        name = task.world.text
        try:
            path = (folder or Path.cwd()) / name
            cell = load_cell(str(path) if name.endswith(".toml") and path.is_file() else name)
        except CellError as exc:
            raise RobolangError([error("E921", str(exc), task.world.span)]) from None
    s = _Synth(task, cell)
    try:
        goals = s.run()
        program = s.program()
    finally:
        s.close()
    return Synthesis(program, s.decisions, goals, s.seconds, cell, task.warnings, s.placements)


def verify(result: Synthesis, poses: dict[str, FloatArray]) -> list[tuple[str, str | None]]:
    """What the task asked for, checked on the final ``poses``: (what, None or why it fails)."""
    assert result.cell is not None
    world = World(result.cell)
    at = {**world.start, **poses}
    out: list[tuple[str, str | None]] = []
    for goal in result.goals:
        for rel, why in check_state(world, goal, at):
            out.append((f"{goal.name.text}: ({rel.left.text} {rel.word} {rel.right.text})", why))
    for label, obj, support, align in result.placements:
        found = world.support(obj, at)
        why = None
        if found is None or found[0] != support:
            why = f"{obj} rests on {found[0] if found else 'nothing'}, not on {support}"
        elif align is not None:
            a = world.placed(world.objects[obj], world.objects[obj].rep.face(align[0]), at[obj]).centroid
            other = world.objects[support]
            b = world.placed(other, other.rep.face(align[1]), at[support]).centroid
            off = float(np.linalg.norm(a[:2] - b[:2]))
            if off > 0.002:
                why = f"{align[0]} is {off * 1000:.1f} mm off the axis of {align[1]}"
        out.append((label, why))
    return out
