"""Simulated geometry: the DH robot's URDF with a wrist F/T joint and a gripper; drilled blocks.

Links after the arm's ``flange``: ``palm`` on the fixed ``sensor_joint`` (PyBullet's joint
force/torque sensor goes there: it measures everything the hand touches), two fingers on
prismatic joints that open symmetrically along the palm's y axis, and a massless ``tool``
link at the fingertips' centre (the cell's tool frame, the frame ``barm`` reports). The fingers
reach exactly to the tool point, so what they hold sits where the program's frames say.
"""

from __future__ import annotations

import functools
import math
import os
from pathlib import Path

import numpy as np

from robolang.kinematics.robot import Robot
from robolang.kinematics.urdf import _f, _inertial, _shape, _vec, matrix_to_xyz_rpy, to_urdf
from robolang.spatial.types import FloatArray

#: Gripper dimensions (m), documented choices of a small parallel-jaw hand.
PALM_LENGTH = 0.025
PALM_WIDTH = 0.05
FINGER_THICKNESS = 0.008
FINGER_WIDTH = 0.02
FINGER_MASS = 0.05
PALM_MASS = 0.3
#: Joint indices of the generated model (PyBullet numbers joints in URDF order).
SENSOR_JOINT = "sensor_joint"
FINGER_JOINTS = ("finger_left_joint", "finger_right_joint")


def gripper_urdf(robot: Robot, max_opening: float) -> str:
    """URDF text: ``robot`` (its tool transform is the fingertips' centre) with the gripper."""
    tool = np.array(robot.tool_matrix)
    if not (math.isfinite(max_opening) and max_opening > 0 and np.all(np.isfinite(tool))):
        raise ValueError(f"the gripper needs a finite tool and a positive opening (got {max_opening!r})")
    offset = tool[:3, :3].T @ tool[:3, 3]
    if abs(offset[0]) > 1e-9 or abs(offset[1]) > 1e-9 or offset[2] < PALM_LENGTH + 0.01:
        raise ValueError(
            "the gripper needs the tool point on the tool's own z axis, at least "
            f"{(PALM_LENGTH + 0.01) * 1000:.0f} mm beyond the flange (tool = {{ xyz = [0, 0, length] }})")
    bare = to_urdf(robot.with_tool(np.eye(4)))
    head, _, _ = bare.rpartition('  <link name="tool">')
    finger_length = float(offset[2]) - PALM_LENGTH
    parts = [head]
    # the palm, on the sensor joint, oriented like the tool frame
    xyz, rpy = matrix_to_xyz_rpy(np.block([[tool[:3, :3], np.zeros((3, 1))], [np.zeros((1, 3)), 1.0]]))
    parts.append('  <link name="palm">\n')
    parts.append(_inertial(PALM_MASS, (0.0, 0.0, PALM_LENGTH / 2), (0.0, 0.0, 0.0), PALM_LENGTH,
                           PALM_WIDTH / 2))
    box = f'<box size="{_f(FINGER_WIDTH * 1.5)} {_f(PALM_WIDTH + max_opening)} {_f(PALM_LENGTH)}"/>'
    parts.append(_shape("visual", (0.0, 0.0, PALM_LENGTH / 2), (0.0, 0.0, 0.0), box))
    parts.append(_shape("collision", (0.0, 0.0, PALM_LENGTH / 2), (0.0, 0.0, 0.0), box))
    parts.append("  </link>\n")
    parts.append(
        f'  <joint name="{SENSOR_JOINT}" type="fixed">\n    <parent link="flange"/>\n'
        f'    <child link="palm"/>\n    <origin xyz="0 0 0" rpy="{_vec(rpy)}"/>\n  </joint>\n'
    )
    del xyz
    for name, sign in (("left", 1.0), ("right", -1.0)):
        link = f"finger_{name}"
        finger = (
            f'<box size="{_f(FINGER_WIDTH)} {_f(FINGER_THICKNESS)} {_f(finger_length)}"/>'
        )
        centre = (0.0, sign * FINGER_THICKNESS / 2, finger_length / 2)
        # collision: a capsule whose round tip ends at the tool point, so a fingertip touches a
        # surface at one point (a box's face gives four, and four springs and dampers)
        radius = FINGER_THICKNESS / 2
        capsule = f'<capsule radius="{_f(radius)}" length="{_f(finger_length - 2 * radius)}"/>'
        parts.append(f'  <link name="{link}">\n')
        parts.append(_inertial(FINGER_MASS, centre, (0.0, 0.0, 0.0), finger_length, FINGER_THICKNESS))
        parts.append(_shape("visual", centre, (0.0, 0.0, 0.0), finger))
        parts.append(_shape("collision", centre, (0.0, 0.0, 0.0), finger))
        del capsule
        parts.append("  </link>\n")
        parts.append(
            f'  <joint name="finger_{name}_joint" type="prismatic">\n    <parent link="palm"/>\n'
            f'    <child link="{link}"/>\n    <origin xyz="0 0 {_f(PALM_LENGTH)}" rpy="0 0 0"/>\n'
            f'    <axis xyz="0 {_f(sign)} 0"/>\n'
            f'    <limit lower="0" upper="{_f(max_opening / 2)}" effort="100" velocity="0.2"/>\n'
            "  </joint>\n"
        )
    parts.append('  <link name="tool">\n')
    parts.append(_inertial(0.001, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), 0.002, 0.002))
    parts.append("  </link>\n")
    parts.append(
        '  <joint name="tool_joint" type="fixed">\n    <parent link="palm"/>\n    <child link="tool"/>\n'
        f'    <origin xyz="0 0 {_f(PALM_LENGTH + finger_length)}" rpy="0 0 0"/>\n  </joint>\n'
    )
    parts.append("</robot>\n")
    return "".join(parts)


def _ring_and_outline(size: tuple[float, float, float], hole: tuple[float, float, float, float],
                      segments: int) -> tuple[list[tuple[float, float]], list[tuple[float, float]]]:
    """Points of the hole's circle and, on the same rays from its centre, of the box outline."""
    sx, sy, _ = (v / 2 for v in size)
    diameter, _, hx, hy = hole
    r = diameter / 2
    corners = [math.atan2(cy - hy, cx - hx) for cx, cy in ((sx, sy), (-sx, sy), (-sx, -sy), (sx, -sy))]
    angles = sorted({*(2 * math.pi * i / segments - math.pi for i in range(segments)), *corners})
    ring: list[tuple[float, float]] = []
    outline: list[tuple[float, float]] = []
    for a in angles:
        c, s = math.cos(a), math.sin(a)
        ring.append((hx + r * c, hy + r * s))
        tx = ((sx if c > 0 else -sx) - hx) / c if abs(c) > 1e-12 else math.inf
        ty = ((sy if s > 0 else -sy) - hy) / s if abs(s) > 1e-12 else math.inf
        t = min(tx, ty)
        outline.append((hx + t * c, hy + t * s))
    return ring, outline


def check_drilled_block(size: tuple[float, float, float], hole: tuple[float, float, float, float]) -> None:
    """ValueError unless the block's sizes are finite and positive and its hole lies inside its top.

    The cell file is checked when it is loaded (robolang.workcell.cell); this guards every other
    caller, since PyBullet crashes, rather than raises, on some meshes.
    """
    values = (*size, *hole)
    if not all(math.isfinite(v) for v in values) or min(size) <= 0 or min(hole[:2]) <= 0:
        raise ValueError(f"a drilled block needs finite positive sizes, got size {size}, hole {hole}")
    diameter, depth, hx, hy = hole
    if abs(hx) + diameter / 2 >= size[0] / 2 or abs(hy) + diameter / 2 >= size[1] / 2 or depth > size[2]:
        raise ValueError(f"the hole {hole} does not fit inside the block {size}")


def block_with_hole_mesh(size: tuple[float, float, float], hole: tuple[float, float, float, float],
                         segments: int = 24) -> tuple[list[list[float]], list[int]]:
    """A closed triangle mesh of a box (centred at the origin) with a blind vertical hole (its look).

    Hand-written (no mesh library is installed): the top face is the ring between the hole's
    circle and the box outline, seen from the hole's centre (the outline is star-shaped from
    any interior point), so each circle vertex pairs with the outline point on the same ray.
    """
    check_drilled_block(size, hole)
    sz = size[2] / 2
    _, depth, hx, hy = hole
    ring, outline = _ring_and_outline(size, hole, segments)
    n = len(ring)
    top, bottom, floor = sz, -sz, sz - depth
    verts: list[list[float]] = []

    def add(x: float, y: float, z: float) -> int:
        verts.append([x, y, z])
        return len(verts) - 1

    ring_top = [add(x, y, top) for x, y in ring]
    ring_floor = [add(x, y, floor) for x, y in ring]
    out_top = [add(x, y, top) for x, y in outline]
    out_bottom = [add(x, y, bottom) for x, y in outline]
    centre_floor = add(hx, hy, floor)
    centre_bottom = add(hx, hy, bottom)
    tris: list[int] = []
    for i in range(n):
        j = (i + 1) % n
        tris += [ring_top[i], out_top[i], out_top[j], ring_top[i], out_top[j], ring_top[j]]  # top ring
        tris += [out_top[i], out_bottom[i], out_bottom[j], out_top[i], out_bottom[j], out_top[j]]  # sides
        # the hole's wall
        tris += [ring_top[i], ring_top[j], ring_floor[j], ring_top[i], ring_floor[j], ring_floor[i]]
        tris += [centre_floor, ring_floor[j], ring_floor[i]]  # hole bottom
        tris += [centre_bottom, out_bottom[i], out_bottom[j]]  # block bottom
    return verts, tris


def _cache_folder() -> Path:
    """Where convex decompositions are kept: the user's private cache, never a shared temp path.

    A file planted at a predictable path in /tmp would become a body's collision shape; where
    there is no private cache folder, each process decomposes into a folder of its own.
    """
    from robolang.resources import private_cache_dir

    private = private_cache_dir()
    if private is not None:
        folder = private / "vhacd"
        try:
            folder.mkdir(mode=0o700, exist_ok=True)
            return folder
        except OSError:
            pass
    return _process_folder()


@functools.cache
def _process_folder() -> Path:
    import atexit
    import shutil
    import tempfile

    folder = Path(tempfile.mkdtemp(prefix="robolang-vhacd-"))
    atexit.register(shutil.rmtree, folder, ignore_errors=True)
    return folder


def _key(*arrays: np.ndarray) -> str:
    import hashlib

    h = hashlib.sha256()
    for a in arrays:
        h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()[:20]


def pieces_obj(pieces: list[FloatArray]) -> Path:
    """An .obj with one object per convex piece (its points): PyBullet collides each as its hull."""
    folder = _cache_folder()
    out = folder / f"pieces-{_key(*pieces)}.obj"
    if not out.is_file():
        lines: list[str] = []
        base = 1
        for k, pts in enumerate(pieces):
            lines.append(f"o piece{k}")
            lines += [f"v {x:.12g} {y:.12g} {z:.12g}" for x, y, z in np.asarray(pts)]
            n = len(pts)
            # PyBullet needs faces to read a shape; a fan over the points is enough: each object
            # becomes the convex hull of its vertices
            lines += [f"f {base} {base + i} {base + i + 1}" for i in range(1, n - 1)]
            base += n
        tmp = folder / f"{out.stem}.{os.getpid()}.tmp"
        tmp.write_text("\n".join(lines) + "\n", encoding="utf-8")
        tmp.replace(out)
    return out


def convex_parts(verts: FloatArray, tris: np.ndarray) -> Path:
    """A V-HACD convex decomposition of a closed mesh, as an .obj PyBullet loads as one compound.

    Cached by the mesh's bytes in the user's cache folder: V-HACD takes a second or two per part,
    and a cell is loaded by every run.
    """
    key = _key(np.asarray(verts, dtype=np.float64), np.asarray(tris, dtype=np.int64))
    folder = _cache_folder()
    out = folder / f"{key}.obj"
    if out.is_file():
        return out
    source = folder / f"{key}.in.obj"
    from robolang.gdp.solids import obj_text

    source.write_text(obj_text(verts, tris), encoding="utf-8")
    log = folder / f"{key}.log"
    from robolang.backends.quiet import quiet_stdout

    with quiet_stdout():  # V-HACD prints its progress from C
        import pybullet as pb

        tmp = folder / f"{key}.{os.getpid()}.obj"
        pb.vhacd(str(source), str(tmp), str(log), resolution=200000, concavity=0.0005, maxNumVerticesPerCH=64)
    tmp.replace(out)  # atomic: two processes may decompose at once
    source.unlink(missing_ok=True)
    return out


#: Sides of the polygon a drilled hole collides as. It is circumscribed about the hole's circle, so
#: a shaft meets the wall at the hole's true radius (the flats) and has a little more room at the
#: corners (16 sides: 2 % of the radius, 0.15 mm for the seed's 0.6 in hole).
HOLE_SIDES = 16
#: A blind hole's floor this close to the block's bottom (m) is a through hole: a slab under a
#: micrometre thick is no solid Bullet can collide with.
BLIND_MIN = 1e-6


def drilled_block_pieces(size: tuple[float, float, float], hole: tuple[float, float, float, float],
                         sides: int = HOLE_SIDES) -> list[FloatArray]:
    """An exact convex decomposition of a block with a blind vertical hole: each piece's corners.

    Bullet collides a moving body with a static triangle mesh face by face, so a shaft pushed
    sideways into a wall can end up inside it, where the faces push it further in. Convex pieces
    are solid. Piece *i* is the part of the block between the rays from the hole's centre
    through polygon corners *i* and *i+1*, beyond that polygon side: the intersection of a wedge,
    the box and a half-plane, so convex (its corners: the side's two ends, where the rays leave the
    box, and the box corners between the rays). Below a blind hole's floor, one more piece: the
    polygon's prism. Hand-written: no solid-geometry library cuts a solid into convex pieces
    exactly (V-HACD approximates).
    """
    check_drilled_block(size, hole)
    if sides < 8 or sides % 4:
        # a flat must face each axis, or a corner of the polygon can stick out of the box
        raise ValueError(f"a drilled hole's polygon needs a multiple of 4 sides, at least 8 (got {sides})")
    sx, sy, sz = (v / 2 for v in size)
    diameter, depth, hx, hy = hole
    r = diameter / 2 / math.cos(math.pi / sides)
    box = [(sx, sy), (-sx, sy), (-sx, -sy), (sx, -sy)]

    def exit_point(a: float) -> tuple[float, float]:
        c, s = math.cos(a), math.sin(a)
        tx = ((sx if c > 0 else -sx) - hx) / c if abs(c) > 1e-12 else math.inf
        ty = ((sy if s > 0 else -sy) - hy) / s if abs(s) > 1e-12 else math.inf
        t = min(tx, ty)
        return hx + t * c, hy + t * s

    angles = [2 * math.pi * (i + 0.5) / sides for i in range(sides)]  # a flat faces each axis
    corners = [(hx + r * math.cos(a), hy + r * math.sin(a)) for a in angles]
    pieces: list[FloatArray] = []
    for i in range(sides):
        a0, a1 = angles[i], angles[(i + 1) % sides] + (2 * math.pi if i == sides - 1 else 0.0)
        plan = [corners[i], corners[(i + 1) % sides], exit_point(a1), exit_point(a0)]
        for cx, cy in box:
            a = math.atan2(cy - hy, cx - hx) % (2 * math.pi)
            if a < a0:
                a += 2 * math.pi
            if a0 < a < a1:
                plan.append((cx, cy))
        pieces.append(np.array([(x, y, z) for x, y in plan for z in (-sz, sz)]))
    floor = sz - depth
    if floor > -sz + BLIND_MIN:
        pieces.append(np.array([(x, y, z) for x, y in corners for z in (-sz, floor)]))
    return pieces
