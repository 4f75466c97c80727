"""Task decomposition: a goal state's relations → which object must rest on which → a move sequence.

The relations of a STATE become *support goals* (object X rests, with its face f down, on
object Y, on its face g). Contradictory or unsatisfiable goals are diagnostics that say which
relation fails and why. The sub-tasks are then found by breadth-first search over the
symbolic states (what rests on what): an object can be moved when nothing rests on it, onto
the table or onto an object with nothing on it — the classic blocks world, so the plan found
has the fewest moves.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Mapping
from dataclasses import dataclass

from robolang.diagnostics import Diagnostic, error
from robolang.frontend import did_you_mean
from robolang.source import Span
from robolang.spatial.types import FloatArray
from robolang.task.language import Name, Relation, State
from robolang.task.world import Obj, World


@dataclass(frozen=True)
class SupportGoal:
    """X rests on Y (X's face ``x_face`` down, on Y's face ``y_face``; None: any)."""

    obj: str
    support: str
    x_face: str | None
    y_face: str | None
    relation: Relation


@dataclass(frozen=True)
class Move:
    """One sub-task: move ``obj`` onto ``support`` (for ``goal``, or out of the way)."""

    obj: str
    support: str
    goal: SupportGoal | None


class GoalError(Exception):
    """The goal cannot be reached: its diagnostics say which relation and why."""

    def __init__(self, diagnostics: list[Diagnostic]) -> None:
        super().__init__("; ".join(d.message for d in diagnostics))
        self.diagnostics = diagnostics


def _feature(world: World, name: Name) -> tuple[Obj, str | None]:
    owner = world.face_owner(name.text)
    if owner is not None:
        return owner[0], owner[1].name
    obj = world.obj(name.text)
    if obj is not None:
        return obj, None
    raise GoalError([error("E922", f"there is no object or face '{name.text}' in this world", name.span,
                           hint=did_you_mean(name.text, world.names()))])


def _facing(world: World, obj: Obj, face: str | None, poses: Mapping[str, FloatArray]) -> str:
    """"down" (the object's bottom now), "up", "side", or "any" for a bare object name."""
    if face is None:
        return "any"
    bottom = world.bottom(obj, poses[obj.name])
    if bottom is not None and bottom.face.name == face:
        return "down"
    if face in [w.face.name for w in world.faces_facing(obj, poses[obj.name], up=True)]:
        return "up"
    return "side"


def _which_rests(world: World, x: Obj, xf: str | None, y: Obj, yf: str | None, rel: Relation,
                 poses: Mapping[str, FloatArray]) -> tuple[Obj, str | None, Obj, str | None]:
    """Order a contact so that the first object rests on the second (AGAINST is symmetric)."""
    dx, dy = _facing(world, x, xf, poses), _facing(world, y, yf, poses)
    for d, f, o, span in ((dx, xf, x, rel.left.span), (dy, yf, y, rel.right.span)):
        if d == "side":
            raise GoalError([error("E925", f"{f} faces sideways now: resting on it (or on a side face) "
                                   f"would mean turning {o.solid_name} over, which is not planned", span)])
    if dx == dy and dx in ("up", "down"):
        raise GoalError([error("E925", f"{xf} and {yf} both face {dx}: they cannot touch without turning one "
                               "of them over, which is not planned", rel.span)])
    if not y.movable or dx == "down" or dy == "up" or (dx == "any" and dy == "any" and x.movable):
        upper, uf, du, lower, lf, dl = x, xf, dx, y, yf, dy
    else:
        upper, uf, du, lower, lf, dl = y, yf, dy, x, xf, dx
    if not upper.movable:
        if lower.movable:
            raise GoalError([error("E924", f"{upper.solid_name} does not move, so it cannot rest on "
                                   f"{lower.solid_name}", rel.span)])
        return upper, uf, lower, lf
    if du == "up" or dl == "down":
        raise GoalError([error("E925", f"{uf or upper.solid_name} and {lf or lower.solid_name} cannot touch "
                               "without turning one of them over, which is not planned", rel.span)])
    return upper, uf, lower, lf


def support_goals(world: World, state: State, poses: Mapping[str, FloatArray]) -> list[SupportGoal]:
    """The support goals of ``state`` (see the module doc); GoalError explains bad relations."""
    goals: dict[str, SupportGoal] = {}
    problems: list[Diagnostic] = []
    for rel in state.relations:
        try:
            if rel.word in ("ALIGNED", "IN"):
                raise GoalError([error("E923", f"{rel.word} relates the features of a PLACE; a state "
                                       "describes what rests on what (AGAINST, ON)", rel.span)])
            x, xf = _feature(world, rel.left)
            y, yf = _feature(world, rel.right)
            if rel.word == "ON" and (xf is not None or yf is not None):
                raise GoalError([error("E923", "ON relates two objects; for faces write AGAINST", rel.span)])
            if x.name == y.name:
                raise GoalError([error("E924", f"{x.solid_name} cannot rest against itself", rel.span)])
            x, xf, y, yf = _which_rests(world, x, xf, y, yf, rel, poses)
            if not x.movable:
                continue  # two fixed objects: nothing to do (checked at the end like any relation)
            goal = SupportGoal(x.name, y.name, xf, yf, rel)
            old = goals.get(x.name)
            if old is not None and old.support != y.name:
                raise GoalError([error("E924", f"{x.solid_name} cannot rest on both "
                                       f"{world.objects[old.support].solid_name} and {y.solid_name}",
                                       rel.span,
                                       notes=((old.relation.span, "the other relation"),))])
            goals[x.name] = goal
        except GoalError as exc:
            problems += exc.diagnostics
    # two objects on one movable object's face; a cycle of supports
    hosts: dict[str, SupportGoal] = {}
    for g in goals.values():
        if not world.objects[g.support].movable:
            continue
        other = hosts.get(g.support)
        if other is not None:
            problems.append(error("E924", f"{world.objects[g.obj].solid_name} and "
                                  f"{world.objects[other.obj].solid_name} would both rest on "
                                  f"{world.objects[g.support].solid_name}: there is room for one",
                                  g.relation.span, notes=((other.relation.span, "the other one"),)))
        hosts[g.support] = g
    for g in goals.values():
        seen, node = [g.obj], g.support
        while node in goals:
            if node in seen:
                names = " on ".join(world.objects[n].solid_name for n in [*seen, node])
                problems.append(error("E924", f"the relations go round in a circle: {names}",
                                      g.relation.span))
                break
            seen.append(node)
            node = goals[node].support
        else:
            continue
        break
    if problems:
        raise GoalError(problems)
    return list(goals.values())


def current_supports(world: World, poses: Mapping[str, FloatArray]) -> dict[str, str]:
    """What every movable object rests on at ``poses`` (objects resting on nothing are left out)."""
    out = {}
    for name, obj in world.objects.items():
        if obj.movable:
            found = world.support(name, poses)
            if found is not None:
                out[name] = found[0]
    return out


def plan_moves(world: World, start: Mapping[str, str], goals: list[SupportGoal], span: Span) -> list[Move]:
    """The shortest sequence of moves from the supports ``start`` to ``goals`` (breadth first)."""
    movable = sorted(n for n, o in world.objects.items() if o.movable)
    fixed = sorted(n for n, o in world.objects.items() if not o.movable)
    missing = [n for n in movable if n not in start]
    if missing:
        raise GoalError([error("E926", f"{world.objects[missing[0]].solid_name} rests on nothing the world "
                               "knows (it is in the air or off the modelled objects)", span)])
    want = {g.obj: g.support for g in goals}
    by_obj = {g.obj: g for g in goals}

    def done(state: dict[str, str]) -> bool:
        return all(state[o] == s for o, s in want.items())

    first = dict(start)
    queue: deque[tuple[dict[str, str], list[tuple[str, str]]]] = deque([(first, [])])
    seen = {tuple(sorted(first.items()))}
    while queue:
        state, path = queue.popleft()
        if done(state):
            return [Move(o, s, by_obj.get(o) if want.get(o) == s else None) for o, s in path]
        if len(path) >= 2 * len(movable) + 2:
            continue
        clear = [o for o in movable if o not in state.values()]
        for obj in clear:
            targets = [t for t in movable if t in clear and t != obj] + fixed
            if obj in want and want[obj] in fixed:  # put it where the goal wants it first
                targets.sort(key=lambda t: t != want[obj])
            for target in targets:
                if state[obj] == target:
                    continue
                nxt = dict(state)
                nxt[obj] = target
                key = tuple(sorted(nxt.items()))
                if key not in seen:
                    seen.add(key)
                    queue.append((nxt, [*path, (obj, target)]))
    raise GoalError([error("E926", "no sequence of moves reaches the goal", span)])
