"""``robolang robots | fk | ik | urdf``: the robot models, forward and inverse kinematics, URDF (mm, deg)."""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Sequence
from typing import TYPE_CHECKING

from robolang.app.errors import EXIT_OK
from robolang.app.outputs import check_writable, write_output
from robolang.cli.common import EXIT_NO_SOLUTION, UsageError, load_robot, number, warn
from robolang.display import clean, matrix_mm

if TYPE_CHECKING:
    from robolang.kinematics.robot import Robot
    from robolang.spatial.types import FloatArray


def run(args: argparse.Namespace) -> int:
    """The command named by ``args.command``."""
    command = {"robots": _robots, "fk": _fk, "ik": _ik, "urdf": _urdf}[args.command]
    return command(args)


def _robots(args: argparse.Namespace) -> int:
    from robolang.kinematics.robot import available_robots, robot

    models = [robot(n) for n in available_robots()]
    if args.json:
        print(json.dumps([
            {"name": r.name, "title": r.title, "dof": r.dof, "joint_types": r.joint_types,
             "postures": sorted(r.postures), "ik": r.ik_solver}
            for r in models
        ], indent=2))
        return EXIT_OK
    print(f"{'name':<12} {'dof':>3}  {'joints':<7} description")
    for r in models:
        print(f"{r.name:<12} {r.dof:>3}  {r.joint_types:<7} {r.title}")
    return EXIT_OK


def _fk(args: argparse.Namespace) -> int:
    robot = load_robot(args.robot)
    q = _joint_values(robot, args.q, args.allow_out_of_range)
    shown = robot.to_display(q)
    if args.frames:
        frames = robot.fk_all(q)
        labelled = [(f"0T{i}", t) for i, t in enumerate(frames[1 : robot.dof + 1], start=1)]
        if robot.tool_or_none() is not None:
            labelled.append(("0Ttool", frames[-1]))
    else:
        labelled = [(f"0T{robot.dof}", robot.fk(q))]
    if args.json:
        doc: dict[str, object] = {
            "robot": robot.name,
            "q": [clean(v) for v in shown],
            "joint_units": [j.unit for j in robot.joints],
            "T": matrix_mm(labelled[-1][1] if not args.frames else robot.fk(q)),
            "length_unit": "mm",
        }
        if args.frames:
            doc["frames"] = {label: matrix_mm(t) for label, t in labelled}
        print(json.dumps(doc, indent=2))
        return EXIT_OK
    values = " ".join(f"{v:g}" for v in shown)
    print(f"{robot.name}  q = ({values})  [{', '.join(j.unit for j in robot.joints)}]")
    for label, t in labelled:
        print(f"{label}  (n s a p; p in mm)")
        print(_matrix_text(t))
    return EXIT_OK


def _urdf(args: argparse.Namespace) -> int:
    robot = load_robot(args.robot)
    text = robot.urdf()
    if args.output is None:
        sys.stdout.write(text)
        return EXIT_OK
    check_writable(args.output)
    write_output(args.output, text, "--output")
    print(f"wrote {args.output}", file=sys.stderr)
    return EXIT_OK


def _fmt_value(v: float, unit: str) -> str:
    return f"{v:g} {unit}"


def _joint_values(robot: Robot, texts: Sequence[str], allow_out_of_range: bool) -> FloatArray:
    if len(texts) != robot.dof:
        raise UsageError(
            f"{robot.name} has {robot.dof} joints ({robot.joint_types}), got {len(texts)} value"
            f"{'' if len(texts) == 1 else 's'}"
        )
    shown = [number(t, f"Q{i + 1}") for i, t in enumerate(texts)]
    q = robot.from_display(shown)
    for v in robot.limit_violations(q):
        joint = robot.joints[v.index]
        scale, unit = joint.display_scale, joint.unit
        message = (
            f"joint {v.index + 1} ({joint.name}) = {_fmt_value(shown[v.index], unit)} is outside "
            f"its range {v.lower * scale:g} … {v.upper * scale:g} {unit}"
        )
        if not allow_out_of_range:
            raise UsageError(message + " (use --allow-out-of-range to compute anyway)")
        warn(message)
    return q


def _matrix_text(t: FloatArray) -> str:
    m = matrix_mm(t)
    return "\n".join(
        f"  [{row[0]:10.6f} {row[1]:10.6f} {row[2]:10.6f} {row[3]:12.4f} ]" for row in m
    )


def _target_from_args(args: argparse.Namespace) -> FloatArray:
    import numpy as np

    from robolang.spatial.homogeneous import homogeneous
    from robolang.spatial.representations import euler_zyz_to_rot, rpy_to_rot
    from robolang.spatial.validate import require_rigid_transform

    if args.matrix is not None:
        values = [number(t, f"--matrix value {i + 1}") for i, t in enumerate(args.matrix)]
        t = np.array(values).reshape(4, 4)
        t[:3, 3] /= 1000.0
        _bounded_position(t[:3, 3], "--matrix")
        try:
            return require_rigid_transform(t)
        except ValueError as exc:
            raise UsageError(f"--matrix: {exc}") from None
    spec = args.pose if args.pose is not None else args.euler
    flag = "--pose" if args.pose is not None else "--euler"
    x, y, z, a, b, c = (number(t, f"{flag} value {i + 1}") for i, t in enumerate(spec))
    angles = (math.radians(a), math.radians(b), math.radians(c))
    rot = rpy_to_rot(*angles) if args.pose is not None else euler_zyz_to_rot(*angles)
    _bounded_position((x / 1000.0, y / 1000.0, z / 1000.0), flag)
    if max(abs(a), abs(b), abs(c)) > _MAX_ANGLE_DEG:
        raise UsageError(f"{flag}: angles must be within ±{_MAX_ANGLE_DEG:g} deg")
    return homogeneous(rot, (x / 1000.0, y / 1000.0, z / 1000.0))


#: The farthest target position ``ik`` takes (m): far beyond any arm, well inside float range.
_MAX_POSITION_M = 1e6
#: The largest angle ``ik --pose/--euler`` takes (deg); beyond it a double holds no fraction of a degree.
_MAX_ANGLE_DEG = 1e9


def _bounded_position(p: Sequence[float] | FloatArray, flag: str) -> None:
    if max(abs(float(v)) for v in p) > _MAX_POSITION_M:
        raise UsageError(f"{flag}: the position must be within ±{_MAX_POSITION_M * 1000:g} mm")


def _config_json(cfg: object) -> dict[str, str | None]:
    return {
        key: (None if getattr(cfg, key) is None else getattr(cfg, key).value)
        for key in ("arm", "elbow", "wrist")
    }


def _ik(args: argparse.Namespace) -> int:
    import numpy as np

    from robolang.kinematics.ik import ArmConfig, IKStatus

    robot = load_robot(args.robot)
    target = _target_from_args(args)
    config = None
    if args.config is not None:
        try:
            config = ArmConfig.parse(args.config)
        except ValueError as exc:
            raise UsageError(f"--config: {exc}") from None
    near = None
    if args.near is not None:
        near = _joint_values(robot, args.near, allow_out_of_range=True)
    try:
        result = robot.ik(target, config=config, near=near, position_only=args.position_only)
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    chosen = result.q
    listed: list[tuple[FloatArray, object, bool]] = []
    if args.all:
        listed = [(s.q, s.config, s.within_limits) for s in result.solutions]
    elif chosen is not None:
        listed = [(chosen, result.config, True)]
    has_solution = chosen is not None
    if args.json:
        doc = {
            "robot": robot.name,
            "status": result.status.value,
            "message": result.message,
            "solutions": [
                {"q": [clean(v) for v in robot.to_display(q)], "config": _config_json(cfg),
                 "within_limits": bool(inside),
                 "chosen": chosen is not None and bool(np.allclose(q, chosen))}
                for q, cfg, inside in listed
            ],
            "joint_units": [j.unit for j in robot.joints],
            "angle_unit": "deg",
            "length_unit": "mm",
        }
        print(json.dumps(doc, indent=2))
    else:
        status = result.status.value + (f": {result.message}" if result.message else "")
        print(f"{robot.name}  {status}")
        units = ", ".join(j.unit for j in robot.joints)
        for q, cfg, inside in listed:
            mark = "*" if chosen is not None and np.allclose(q, chosen) else " "
            values = " ".join(f"{v:9.4f}" for v in robot.to_display(q))
            limits = "" if inside else "  (outside the joint limits)"
            print(f" {mark} q = ({values})  [{units}]  {cfg}{limits}")
    if result.status is IKStatus.NOT_CONVERGED or not has_solution:
        return EXIT_NO_SOLUTION
    return EXIT_OK
