"""Robot models: a DH table read from a TOML data file, with joints, limits, postures, tool.

A model file (``robolang/kinematics/models/*.toml``) writes its numbers in the units of its
source (``length_unit``, ``angle_unit``); :func:`load_robot` converts them to SI once.
``Robot.fk`` is ``base · ⁰T_n · tool``; base and tool are the identity in the shipped models,
so it is the seed's ⁰T_n (a workcell places the base and mounts a tool).
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np

from robolang import units
from robolang.kinematics.dh import DHRow, JointType, fk_batch, fk_one
from robolang.kinematics.ik.types import ArmConfig, IKResult
from robolang.resources import models_dir
from robolang.spatial.homogeneous import homogeneous
from robolang.spatial.rotation import rot_axis
from robolang.spatial.types import FloatArray
from robolang.spatial.validate import require_rigid_transform
from robolang.tomlfile import (
    ANGLE,
    COORDINATE,
    Place,
    Range,
    checked,
    header_line,
    number_list,
    read_toml,
    table_lines,
    text_value,
    unknown_keys,
)

Matrix4 = tuple[tuple[float, float, float, float], ...]
_IDENTITY: Matrix4 = ((1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 1.0, 0.0),
                      (0.0, 0.0, 0.0, 1.0))


#: A joint's stop deceleration when its model file gives none: this many times its planning
#: acceleration (no shipped model has a datasheet figure; industrial arms brake at about two to
#: three times the acceleration they plan with, category-1 stop).
STOP_ACCELERATION_FACTOR = 2.5
#: A joint's stop jerk when its model file gives none: the stop deceleration reached in this
#: time (s) from zero, so that braking is nearly v²/(2·a_stop); at least the planning jerk.
STOP_JERK_TIME = 0.01


class RobotModelError(ValueError):
    """A robot model file (or name) is wrong; ``str()`` is a one-line message with file:line."""


@dataclass(frozen=True, slots=True)
class Joint:
    """A joint's name, type and limits, in SI (rad or m; per second, …)."""

    name: str
    joint_type: JointType
    lower: float
    upper: float
    max_velocity: float
    max_acceleration: float
    max_jerk: float
    mass: float
    #: Braking (STOP, a tripped monitor, ABORT, an error, Ctrl-C): the deceleration and jerk the
    #: controller stops with, above the planning limits (see :data:`STOP_ACCELERATION_FACTOR`).
    stop_acceleration: float = math.nan
    stop_jerk: float = math.nan

    def __post_init__(self) -> None:
        # a Joint made without stop limits (in code) gets the documented defaults
        if math.isnan(self.stop_acceleration):
            object.__setattr__(self, "stop_acceleration", STOP_ACCELERATION_FACTOR * self.max_acceleration)
        if math.isnan(self.stop_jerk):
            object.__setattr__(self, "stop_jerk",
                               max(self.stop_acceleration / STOP_JERK_TIME, self.max_jerk))

    @property
    def unit(self) -> str:
        """The unit this joint's value is shown in on the CLI: ``deg`` or ``mm``."""
        return "deg" if self.joint_type is JointType.REVOLUTE else "mm"

    @property
    def display_scale(self) -> float:
        """SI value × display_scale = value in :attr:`unit`."""
        return 180.0 / math.pi if self.joint_type is JointType.REVOLUTE else 1000.0


@dataclass(frozen=True, slots=True)
class LimitViolation:
    """Joint ``index`` (0-based) at ``value`` lies outside ``[lower, upper]`` (SI)."""

    index: int
    value: float
    lower: float
    upper: float

    @property
    def excess(self) -> float:
        """How far outside the range (SI, positive)."""
        return self.lower - self.value if self.value < self.lower else self.value - self.upper


#: Modules imported on first use (the IK solvers are not needed to load a model): by name.
_LAZY: dict[str, Any] = {}


def _ik_module() -> Any:
    """:mod:`robolang.kinematics.ik.solve`, imported once.

    (An import statement in every call costs more than a PUMA pose's validation.)
    """
    from robolang.kinematics.ik import solve

    _LAZY["ik"] = solve
    return solve


def _matrix4(t: FloatArray) -> Matrix4:
    rows = [(float(r[0]), float(r[1]), float(r[2]), float(r[3])) for r in np.asarray(t, float)]
    return tuple(rows)


@dataclass(frozen=True)
class Robot:
    """A serial arm described by a DH table. All values SI; see the module docstring."""

    name: str
    title: str
    rows: tuple[DHRow, ...]
    joints: tuple[Joint, ...]
    postures: Mapping[str, tuple[float, ...]]
    ik_solver: str
    base_matrix: Matrix4 = _IDENTITY
    tool_matrix: Matrix4 = _IDENTITY
    source: str = ""
    _cache: dict[str, Any] = field(default_factory=dict, compare=False, repr=False)

    # --- description -------------------------------------------------------------------
    @property
    def dof(self) -> int:
        """Number of joints."""
        return len(self.rows)

    @property
    def base(self) -> FloatArray:
        """World (station) ← frame 0, 4x4."""
        return np.array(self.base_matrix)

    @property
    def tool(self) -> FloatArray:
        """Frame n (flange) ← tool frame, 4x4."""
        return np.array(self.tool_matrix)

    @property
    def lower(self) -> FloatArray:
        """Lower joint limits (SI), shape (n,)."""
        return np.array([j.lower for j in self.joints])

    @property
    def upper(self) -> FloatArray:
        """Upper joint limits (SI), shape (n,)."""
        return np.array([j.upper for j in self.joints])

    @property
    def revolute(self) -> FloatArray:
        """Boolean mask of revolute joints, shape (n,)."""
        return np.array([r.is_revolute for r in self.rows])

    @property
    def joint_types(self) -> str:
        """The joint types as a string such as ``RRPRRR``."""
        return "".join("R" if r.is_revolute else "P" for r in self.rows)

    def posture(self, name: str) -> FloatArray:
        """A named posture (``zero``, ``ready``, ``park``, …) in SI."""
        try:
            return np.array(self.postures[name])
        except KeyError:
            known = ", ".join(sorted(self.postures))
            raise KeyError(f"{self.name} has no posture {name!r} (known: {known})") from None

    def with_tool(self, tool: FloatArray) -> Robot:
        """The same robot with another flange ← tool transform."""
        return replace(self, tool_matrix=_matrix4(require_rigid_transform(tool)), _cache={})

    def with_base(self, base: FloatArray) -> Robot:
        """The same robot placed elsewhere (world ← frame 0)."""
        return replace(self, base_matrix=_matrix4(require_rigid_transform(base)), _cache={})

    # --- joint values ------------------------------------------------------------------
    def limit_violations(self, q: FloatArray, tol: float = 1e-9) -> list[LimitViolation]:
        """The joints of ``q`` (shape (n,)) that lie outside their ranges."""
        out = []
        for i, (j, v) in enumerate(zip(self.joints, np.asarray(q, float), strict=True)):
            if v < j.lower - tol or v > j.upper + tol:
                out.append(LimitViolation(i, float(v), j.lower, j.upper))
        return out

    def to_display(self, q: FloatArray) -> FloatArray:
        """Joint values in the CLI's units (degrees, millimetres)."""
        scale = np.array([j.display_scale for j in self.joints], dtype=np.float64)
        return np.asarray(q, dtype=np.float64) * scale

    def from_display(self, values: Iterable[float]) -> FloatArray:
        """Joint values from the CLI's units (degrees, millimetres) to SI."""
        scale = np.array([j.display_scale for j in self.joints], dtype=np.float64)
        return np.asarray(list(values), dtype=np.float64) / scale

    def _check_q(self, q: FloatArray) -> None:
        if q.shape[-1:] != (self.dof,) or q.ndim not in (1, 2):
            raise ValueError(
                f"{self.name} has {self.dof} joints: q must have shape ({self.dof},) or "
                f"(N, {self.dof}), got {q.shape}"
            )
        # the sum is NaN/inf whenever an entry is (and is cheaper than np.isfinite for one q)
        if not math.isfinite(float(q.sum())):
            raise ValueError("joint values must be finite numbers")

    # --- kinematics --------------------------------------------------------------------
    def fk(self, q: FloatArray | Iterable[float]) -> FloatArray:
        """Tool frame in the world, ``base · ⁰T_n · tool``.

        ``q`` of shape (n,) gives a (4, 4) array (the DH product on Python floats); shape
        (N, n) gives (N, 4, 4) (vectorised numpy DH product). Both agree with Pinocchio on the
        generated URDF to 1e-12 (a test); Pinocchio itself is imported only by the numeric IK,
        so that a run on an arm with a closed form does not pay for its import.
        """
        qa = np.asarray(q, dtype=np.float64)
        self._check_q(qa)
        if qa.ndim == 2:
            return fk_batch(self.rows, qa, self.base_or_none(), self.tool_or_none())
        return fk_one(self.rows, qa, self.base_or_none(), self.tool_or_none())

    def fk_all(self, q: FloatArray | Iterable[float]) -> FloatArray:
        """Every intermediate frame: ``base · ⁰T_i`` for i = 0 … n, then the tool frame.

        Shape (n + 2, 4, 4) for q of shape (n,), (N, n + 2, 4, 4) for (N, n).
        """
        qa = np.asarray(q, dtype=np.float64)
        self._check_q(qa)
        single = qa.ndim == 1
        frames = fk_batch(
            self.rows, np.atleast_2d(qa), self.base_or_none(), self.tool_or_none(), True
        )
        return np.asarray(frames[0] if single else frames, dtype=np.float64)

    # --- inverse kinematics ------------------------------------------------------------
    def ik(self, target: FloatArray, config: ArmConfig | None = None,
           near: FloatArray | Iterable[float] | None = None,
           position_only: bool = False) -> IKResult:
        """Joint values that put the tool at ``target`` (world ← tool, 4x4).

        ``config`` requests indicators (e.g. ``ArmConfig.parse("LEFTY,ABOVE,NOFLIP")``);
        ``near`` is the current configuration (default: the ``ready`` posture); the
        nearest valid solution is chosen (see :mod:`robolang.kinematics.ik.solve`).
        ``position_only`` ignores the orientation (for arms with fewer than 6 joints it
        is usually what you want). Never raises for an unreachable pose: the result's
        ``status`` and ``message`` say why there is no solution. Raises ``ValueError``
        for malformed arguments.
        """
        near_q = None if near is None else np.asarray(list(near) if not isinstance(
            near, np.ndarray) else near, dtype=np.float64)
        result: IKResult = (_LAZY.get("ik") or _ik_module()).solve(self, target, config, near_q,
                                                                    position_only)
        return result

    def ik_all(self, target: FloatArray) -> Any:
        """Every closed-form solution.

        For one pose (4, 4): a list of :class:`IKSolution` (each with ``within_limits``).
        For N poses (N, 4, 4): ``(q, valid)`` arrays of shapes (N, S, n) and (N, S),
        vectorised (S = 8 for the PUMA); ``valid`` = exists and within the joint limits.
        """
        ik = _LAZY.get("ik") or _ik_module()
        t = np.asarray(target, dtype=np.float64)
        if t.ndim == 3:
            return ik.solve_all_batch(self, t)
        return ik.solve_all(self, t)

    def config_of(self, q: FloatArray | Iterable[float]) -> ArmConfig:
        """The configuration indicators (ARM, ELBOW, WRIST) of joint values ``q``."""
        from robolang.kinematics.ik.solve import config_of

        return config_of(self, np.asarray(q, dtype=np.float64))

    def urdf(self) -> str:
        """URDF text of this robot (see :mod:`robolang.kinematics.urdf`)."""
        from robolang.kinematics.urdf import to_urdf

        return to_urdf(self)

    def base_or_none(self) -> FloatArray | None:
        """The base transform, or ``None`` when it is the identity (nothing to apply)."""
        return None if self.base_matrix == _IDENTITY else self.base

    def tool_or_none(self) -> FloatArray | None:
        """The tool transform, or ``None`` when it is the identity (nothing to apply)."""
        return None if self.tool_matrix == _IDENTITY else self.tool


# ------------------------------------------------------------------------------ loading


def available_robots() -> list[str]:
    """Names of the shipped robot models."""
    return sorted(p.stem for p in models_dir().glob("*.toml"))


@cache
def _load_shipped(name: str) -> Robot:
    return load_robot_file(models_dir() / f"{name}.toml")


def robot(name: str) -> Robot:
    """A shipped model by name, or a model file path ending in ``.toml``.

    Shipped: ``puma560``, ``stanford``, ``rs1``, ``cylindrical``, ``planar2``.

    Raises :class:`RobotModelError` for an unknown name, suggesting close ones.
    """
    if name.endswith(".toml"):
        return load_robot_file(Path(name))
    known = available_robots()
    key = name.lower()
    if key not in known:
        close = difflib.get_close_matches(key, known, n=3, cutoff=0.5)
        hint = f"; did you mean {' or '.join(close)}?" if close else ""
        raise RobotModelError(f"unknown robot {name!r}{hint} (known: {', '.join(known)})")
    return _load_shipped(key)


#: The ranges of a model file's rates and masses (SI); lengths and angles: robolang.tomlfile.
RATE = Range(1e-6, 1e6, "a rate from 1e-6 to 1e6 in SI units (rad or m per second, per s², per s³)")
LINK_MASS = Range(1e-6, 1e4, "a mass from 1e-6 to 10000 kg")


def load_robot_file(path: Path) -> Robot:
    """Read and validate a robot model file; errors name the file, the line and the value."""
    text, data = read_toml(path, "robot model", RobotModelError)
    return _robot_from_data(data, Place(str(path), tuple(text.splitlines())), table_lines(text, "joint"))


#: The keys of a model file and of its [[joint]] tables.
MODEL_KEYS = ("name", "title", "length_unit", "angle_unit", "ik", "base", "tool", "joint", "postures")
JOINT_KEYS = ("name", "type", "theta", "alpha", "a", "d", "offset", "range", "max_velocity",
              "max_acceleration", "max_jerk", "stop_acceleration", "stop_jerk", "mass")
#: The ``ik`` key's values (robolang.kinematics.ik.closed_form; ``numeric`` for any arm).
IK_SOLVERS = ("numeric", "puma560", "stanford", "cartesian", "cylindrical", "planar2")
_NAME = r"[A-Za-z0-9_][A-Za-z0-9_.+-]*"


def file_units(data: Mapping[str, Any], place: Place,
               error: type[ValueError]) -> tuple[units.Unit, units.Unit]:
    """The file's ``length_unit`` and ``angle_unit`` (m and rad when left out)."""
    out = []
    for key, default, dim in (("length_unit", "m", units.LENGTH), ("angle_unit", "rad", units.ANGLE)):
        name = text_value(data.get(key, default), place.at(key), key, error=error)
        try:
            u = units.unit(name)
        except ValueError as exc:
            raise error(f"{place.at(key)}: {key}: {exc}") from None
        if u.dim != dim or not math.isfinite(u.scale) or u.scale <= 0:
            kind = "length" if dim == units.LENGTH else "angle"
            raise error(f"{place.at(key)}: {key} {name!r} is not a unit of {kind}")
        out.append(u)
    return out[0], out[1]


def _robot_from_data(data: dict[str, Any], place: Place, joint_lines: list[int]) -> Robot:
    unknown_keys(data, MODEL_KEYS, place, "a robot model", error=RobotModelError)
    length, angle = file_units(data, place, RobotModelError)
    rows_data = data.get("joint")
    if not isinstance(rows_data, list) or not rows_data:
        raise RobotModelError(f"{place.at('joint')}: a robot needs at least one [[joint]] table")
    # a joint's mistakes name the joint's table (its [[joint]] line) and the key
    joint_places = [place.table(joint_lines[i] if i < len(joint_lines) else 0, f"joint {i + 1}", by_key=False)
                    for i in range(len(rows_data))]
    read = [_joint(i, jd, jp, length, angle) for i, (jd, jp) in enumerate(zip(rows_data, joint_places,
                                                                                strict=True))]
    rows = [row for row, _ in read]
    joints = [joint for _, joint in read]
    _unique_joint_names(joints, place, joint_lines)
    ik = text_value(data.get("ik", "numeric"), place.at("ik"), "ik", error=RobotModelError)
    if ik not in IK_SOLVERS:
        raise RobotModelError(f"{place.at('ik')}: ik must be one of {', '.join(IK_SOLVERS)}, got {ik!r}")
    stem = Path(place.file).stem
    return Robot(
        name=text_value(data.get("name", stem), place.at("name"), "name", _NAME,
                        "a model name (letters, digits, _ . + -)", error=RobotModelError),
        title=text_value(data.get("title", stem), place.at("title"), "title", error=RobotModelError),
        rows=tuple(rows),
        joints=tuple(joints),
        postures=_postures(data, place, rows, joints, length, angle),
        ik_solver=ik,
        base_matrix=_matrix4(placement(data.get("base"), length, angle, _table_place(place, "base"), "base")),
        tool_matrix=_matrix4(placement(data.get("tool"), length, angle, _table_place(place, "tool"), "tool")),
        source=place.file,
    )


def _joint(i: int, jd: object, jp: Place, length: units.Unit, angle: units.Unit) -> tuple[DHRow, Joint]:
    """Joint ``i`` (0-based) of a model file: its DH row and its limits, in SI."""
    if not isinstance(jd, dict):
        raise RobotModelError(f"{jp.at()}: a [[joint]] is a table, got {jd!r}")
    for key in ("type", "theta", "alpha", "a", "d", "range"):
        if key not in jd:
            raise RobotModelError(f"{jp.at()}: missing {key!r}")
    unknown_keys(jd, JOINT_KEYS, jp, "a [[joint]]", error=RobotModelError)
    kind = text_value(jd["type"], jp.at(), "type", error=RobotModelError)
    try:
        jtype = JointType(kind.lower())
    except ValueError:
        raise RobotModelError(f"{jp.at()}: type must be 'revolute' or 'prismatic', "
                              f"got {jd['type']!r}") from None
    var, var_range = (angle, ANGLE) if jtype is JointType.REVOLUTE else (length, COORDINATE)

    def num(key: str, rng: Range, scale: float, unit: str, default: object = None) -> float:
        return checked(jd.get(key, default), jp.at(), key, rng, scale, unit, error=RobotModelError)

    bounds = number_list(jd["range"], 2, f"{jp.at()}: range must be [lower, upper]", error=RobotModelError)
    lo, hi = (checked(v, jp.at(), "range", var_range, var.scale, var.name, error=RobotModelError)
              for v in bounds)
    if lo >= hi:
        raise RobotModelError(f"{jp.at()}: range lower bound must be below the upper bound")
    row = DHRow(
        joint_type=jtype,
        theta=num("theta", ANGLE, angle.scale, angle.name),
        d=num("d", COORDINATE, length.scale, length.name),
        a=num("a", COORDINATE, length.scale, length.name),
        alpha=num("alpha", ANGLE, angle.scale, angle.name),
        offset=num("offset", var_range, var.scale, var.name, 0),
    )
    per_s = f"{var.name}/s"
    acceleration = num("max_acceleration", RATE, var.scale, per_s + "²", 2.0)
    jerk = num("max_jerk", RATE, var.scale, per_s + "³", 20.0)
    stop_acceleration = (num("stop_acceleration", RATE, var.scale, per_s + "²")
                         if "stop_acceleration" in jd else STOP_ACCELERATION_FACTOR * acceleration)
    stop_jerk = (num("stop_jerk", RATE, var.scale, per_s + "³") if "stop_jerk" in jd
                 else max(stop_acceleration / STOP_JERK_TIME, jerk))
    # braking is at least as hard as planned motion (a stop must not take longer than a plan's)
    for key, stop_value, plan_value, plan_key, unit in (
            ("stop_acceleration", stop_acceleration, acceleration, "max_acceleration", per_s + "²"),
            ("stop_jerk", stop_jerk, jerk, "max_jerk", per_s + "³")):
        if stop_value < plan_value * (1 - 1e-12):
            raise RobotModelError(f"{jp.at()}: {key} must be at least {plan_key} "
                                  f"({stop_value / var.scale:g} < {plan_value / var.scale:g} {unit})")
    joint = Joint(
        name=text_value(jd.get("name", f"joint{i + 1}"), jp.at(), "name", error=RobotModelError),
        joint_type=jtype,
        lower=lo,
        upper=hi,
        max_velocity=num("max_velocity", RATE, var.scale, per_s, 1.0),
        max_acceleration=acceleration,
        max_jerk=jerk,
        mass=num("mass", LINK_MASS, 1.0, "kg", 1.0),
        stop_acceleration=stop_acceleration,
        stop_jerk=stop_jerk,
    )
    return row, joint


def _unique_joint_names(joints: list[Joint], place: Place, joint_lines: list[int]) -> None:
    seen: dict[str, int] = {}
    for k, j in enumerate(joints):
        if j.name in seen:
            raise RobotModelError(f"{place.table(joint_lines[k] if k < len(joint_lines) else 0).at()}: "
                                  f"joint {k + 1}: joint {seen[j.name] + 1} is called {j.name!r} too")
        seen[j.name] = k


def _postures(data: dict[str, Any], place: Place, rows: list[DHRow], joints: list[Joint],
              length: units.Unit, angle: units.Unit) -> dict[str, tuple[float, ...]]:
    """The model's named postures (SI): ``figure`` (all-revolute arms), the file's, then ``zero``."""
    scales = [(angle, ANGLE) if j.joint_type is JointType.REVOLUTE else (length, COORDINATE) for j in joints]
    postures: dict[str, tuple[float, ...]] = {}
    if all(r.is_revolute for r in rows):
        postures["figure"] = tuple(r.theta for r in rows)
        # for a revolute row the table's θ is the figure's joint value; the variable is q
    raw_postures = data.get("postures", {})
    pp = place.table(header_line(place, "postures"))
    if not isinstance(raw_postures, dict):
        raise RobotModelError(f"{place.at('postures')}: [postures] is a table of name = [joint values]")
    for pname, values in raw_postures.items():
        if not isinstance(values, list) or len(values) != len(rows):
            raise RobotModelError(
                f"{pp.at(pname)}: posture {pname!r} needs {len(rows)} values, got {values!r}"
            )
        postures[str(pname)] = tuple(
            checked(v, pp.at(pname), f"posture {pname}", rng, u.scale, u.name, error=RobotModelError)
            for v, (u, rng) in zip(values, scales, strict=True)
        )
        for k, (v, joint) in enumerate(zip(postures[str(pname)], joints, strict=True)):
            if not joint.lower - 1e-9 <= v <= joint.upper + 1e-9:
                raise RobotModelError(f"{pp.at(pname)}: posture {pname!r}: joint {k + 1} ({joint.name}) "
                                      f"= {values[k]!r} lies outside its range")
    postures.setdefault("zero", tuple(0.0 for _ in rows))
    return postures


def _table_place(place: Place, key: str) -> str | Place:
    """Where a placement is written: its ``[key]`` table, or the ``key = { … }`` line."""
    line = header_line(place, key)
    return place.table(line) if line else place.at(key)


PLACEMENT_KEYS = ("xyz", "rotations")


def placement(
    spec: object, length: units.Unit, angle: units.Unit, where: str | Place, what: str,
    error: type[ValueError] | None = None,
) -> FloatArray:
    """Read ``{xyz = [...], rotations = [["y", 90], ...]}``.

    Translate, then rotate about the moving frame's own axes in order (post-multiplied).
    Coordinates lie within ±1000 m, angles within ±3600°; ``error`` (default
    :class:`RobotModelError`) is raised for anything else.
    """
    err = error or RobotModelError
    here = where.at() if isinstance(where, Place) else where
    at_xyz = where.at("xyz") if isinstance(where, Place) else where
    at_rot = where.at("rotations") if isinstance(where, Place) else where
    if spec is None:
        return np.eye(4)
    if not isinstance(spec, dict):
        raise err(f"{here}: {what} must be a table with xyz and rotations, got {spec!r}")
    if isinstance(where, Place):
        unknown_keys(spec, PLACEMENT_KEYS, where, what, error=err)
    else:
        for key in spec:
            if key not in PLACEMENT_KEYS:
                raise err(f"{here}: {what} has no key {key!r} (it has xyz and rotations)")
    xyz = number_list(spec.get("xyz", [0, 0, 0]), 3, f"{at_xyz}: {what}.xyz must have 3 numbers", error=err)
    p = [checked(v, at_xyz, f"{what}.xyz", COORDINATE, length.scale, length.name, error=err) for v in xyz]
    r = np.eye(3)
    axes = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}
    steps = spec.get("rotations", [])
    if not isinstance(steps, list):
        raise err(f"{at_rot}: {what}.rotations is a list like [[\"z\", 90], [\"x\", 180]], got {steps!r}")
    for step in steps:
        if not (isinstance(step, list) and len(step) == 2 and isinstance(step[0], str)
                and step[0].lower() in axes):
            raise err(f"{at_rot}: {what}.rotations entries look like [\"z\", 90], got {step!r}")
        turn = checked(step[1], at_rot, f"{what}.rotations angle", ANGLE, angle.scale, angle.name, error=err)
        r = r @ rot_axis(axes[step[0].lower()], turn)
    return homogeneous(r, p)
