"""Robot models: a DH table read from a TOML data file, with joints, limits, postures, tool.

A model file (``robolang/kinematics/models/*.toml``) writes its numbers in the units of its
source (``length_unit``, ``angle_unit``); :func:`load_robot` converts them to SI once.
``Robot.fk`` is ``base · ⁰T_n · tool``; base and tool are the identity in the shipped models,
so it is the seed's ⁰T_n (a workcell places the base and mounts a tool).
"""

from __future__ import annotations

import difflib
import math
import re
import tomllib
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np

from robolang import units
from robolang.kinematics.dh import DHRow, JointType, fk_batch
from robolang.kinematics.ik.types import ArmConfig, IKResult
from robolang.resources import models_dir
from robolang.spatial.homogeneous import homogeneous
from robolang.spatial.rotation import rot_axis
from robolang.spatial.types import FloatArray
from robolang.spatial.validate import require_rigid_transform

Matrix4 = tuple[tuple[float, float, float, float], ...]
_IDENTITY: Matrix4 = ((1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 1.0, 0.0),
                      (0.0, 0.0, 0.0, 1.0))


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

        ``q`` of shape (n,) gives a (4, 4) array (computed by Pinocchio on the generated
        URDF); shape (N, n) gives (N, 4, 4) (vectorised numpy DH product). The two paths
        agree to 1e-12 (a test).
        """
        qa = np.asarray(q, dtype=np.float64)
        self._check_q(qa)
        if qa.ndim == 2:
            return fk_batch(self.rows, qa, self.base_or_none(), self.tool_or_none())
        from robolang.kinematics import pin_model  # heavy import, only when first needed

        t = pin_model.tool_pose(self, qa)
        base = self.base_or_none()
        return t if base is None else np.asarray(base @ t, dtype=np.float64)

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
        from robolang.kinematics.ik.solve import solve

        near_q = None if near is None else np.asarray(list(near) if not isinstance(
            near, np.ndarray) else near, dtype=np.float64)
        return solve(self, target, config, near_q, position_only)

    def ik_all(self, target: FloatArray) -> Any:
        """Every closed-form solution.

        For one pose (4, 4): a list of :class:`IKSolution` (each with ``within_limits``).
        For N poses (N, 4, 4): ``(q, valid)`` arrays of shapes (N, S, n) and (N, S),
        vectorised (S = 8 for the PUMA); ``valid`` = exists and within the joint limits.
        """
        from robolang.kinematics.ik.solve import solve_all, solve_all_batch

        t = np.asarray(target, dtype=np.float64)
        if t.ndim == 3:
            return solve_all_batch(self, t)
        return solve_all(self, t)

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


def _table_lines(text: str, header: str) -> list[int]:
    pattern = re.compile(rf"^[ \t]*\[\[[ \t]*{re.escape(header)}[ \t]*\]\]", re.MULTILINE)
    return [text.count("\n", 0, m.start()) + 1 for m in pattern.finditer(text)]


def load_robot_file(path: Path) -> Robot:
    """Read and validate a robot model file; errors name the file and line."""
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise RobotModelError(f"{path}: cannot read robot model: {exc.strerror}") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        line = getattr(exc, "lineno", None)
        where = f"{path}:{line}" if line else str(path)
        raise RobotModelError(f"{where}: invalid TOML: {exc.msg if hasattr(exc, 'msg') else exc}") from None
    return _robot_from_data(data, path, _table_lines(text, "joint"))


def _number(value: object, where: str, what: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise RobotModelError(f"{where}: {what} must be a number, got {value!r}")
    return float(value)


def _robot_from_data(data: dict[str, Any], path: Path, joint_lines: list[int]) -> Robot:
    where_file = str(path)
    try:
        length = units.unit(str(data.get("length_unit", "m")))
        angle = units.unit(str(data.get("angle_unit", "rad")))
    except ValueError as exc:
        raise RobotModelError(f"{where_file}: {exc}") from None
    if length.dim != units.LENGTH or angle.dim != units.ANGLE:
        raise RobotModelError(f"{where_file}: length_unit/angle_unit have the wrong dimension")
    rows_data = data.get("joint")
    if not isinstance(rows_data, list) or not rows_data:
        raise RobotModelError(f"{where_file}: a robot needs at least one [[joint]] table")
    rows: list[DHRow] = []
    joints: list[Joint] = []
    for i, jd in enumerate(rows_data):
        line = joint_lines[i] if i < len(joint_lines) else None
        where = f"{where_file}:{line}" if line else where_file
        where = f"{where}: joint {i + 1}"
        for key in ("type", "theta", "alpha", "a", "d", "range"):
            if key not in jd:
                raise RobotModelError(f"{where}: missing {key!r}")
        try:
            jtype = JointType(str(jd["type"]).lower())
        except ValueError:
            raise RobotModelError(
                f"{where}: type must be 'revolute' or 'prismatic', got {jd['type']!r}"
            ) from None
        var = angle.scale if jtype is JointType.REVOLUTE else length.scale
        rng = jd["range"]
        if not isinstance(rng, list) or len(rng) != 2:
            raise RobotModelError(f"{where}: range must be [lower, upper]")
        lo, hi = (_number(v, where, "range") * var for v in rng)
        if lo >= hi:
            raise RobotModelError(f"{where}: range lower bound must be below the upper bound")
        rows.append(
            DHRow(
                joint_type=jtype,
                theta=_number(jd["theta"], where, "theta") * angle.scale,
                d=_number(jd["d"], where, "d") * length.scale,
                a=_number(jd["a"], where, "a") * length.scale,
                alpha=_number(jd["alpha"], where, "alpha") * angle.scale,
                offset=_number(jd.get("offset", 0), where, "offset") * var,
            )
        )
        joints.append(
            Joint(
                name=str(jd.get("name", f"joint{i + 1}")),
                joint_type=jtype,
                lower=lo,
                upper=hi,
                max_velocity=_number(jd.get("max_velocity", 1.0), where, "max_velocity") * var,
                max_acceleration=_number(jd.get("max_acceleration", 2.0), where, "max_acceleration")
                * var,
                max_jerk=_number(jd.get("max_jerk", 20.0), where, "max_jerk") * var,
                mass=_number(jd.get("mass", 1.0), where, "mass"),
            )
        )
    scales = [angle.scale if j.joint_type is JointType.REVOLUTE else length.scale for j in joints]
    postures: dict[str, tuple[float, ...]] = {}
    if all(r.is_revolute for r in rows):
        postures["figure"] = tuple(r.theta for r in rows)
        # for a revolute row the table's θ is the figure's joint value; the variable is q
    for pname, values in dict(data.get("postures", {})).items():
        if not isinstance(values, list) or len(values) != len(rows):
            raise RobotModelError(
                f"{where_file}: posture {pname!r} needs {len(rows)} values, got {values!r}"
            )
        postures[str(pname)] = tuple(
            _number(v, where_file, f"posture {pname}") * s for v, s in zip(values, scales, strict=True)
        )
    postures.setdefault("zero", tuple(0.0 for _ in rows))
    return Robot(
        name=str(data.get("name", path.stem)),
        title=str(data.get("title", path.stem)),
        rows=tuple(rows),
        joints=tuple(joints),
        postures=postures,
        ik_solver=str(data.get("ik", "numeric")),
        base_matrix=_matrix4(placement(data.get("base"), length, angle, where_file, "base")),
        tool_matrix=_matrix4(placement(data.get("tool"), length, angle, where_file, "tool")),
        source=str(path),
    )


def placement(
    spec: object, length: units.Unit, angle: units.Unit, where: str, what: str
) -> FloatArray:
    """Read ``{xyz = [...], rotations = [["y", 90], ...]}``.

    Translate, then rotate about the moving frame's own axes in order (post-multiplied).
    """
    if spec is None:
        return np.eye(4)
    if not isinstance(spec, dict):
        raise RobotModelError(f"{where}: {what} must be a table with xyz and rotations")
    xyz = spec.get("xyz", [0, 0, 0])
    if not isinstance(xyz, list) or len(xyz) != 3:
        raise RobotModelError(f"{where}: {what}.xyz must have 3 numbers")
    r = np.eye(3)
    axes = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}
    for step in spec.get("rotations", []):
        if not (isinstance(step, list) and len(step) == 2 and str(step[0]).lower() in axes):
            raise RobotModelError(f"{where}: {what}.rotations entries look like [\"z\", 90]")
        r = r @ rot_axis(axes[str(step[0]).lower()], _number(step[1], where, what) * angle.scale)
    return homogeneous(r, [_number(v, where, what) * length.scale for v in xyz])
