"""Regenerate the robot pictures of the docs with PyBullet's TinyRenderer (headless)."""

from __future__ import annotations

import argparse
import math
import struct
import sys
import tempfile
import time
import zlib
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pybullet as p
from numpy.typing import NDArray

import robolang
from robolang.kinematics.robot import Robot

REPO_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_OUT = REPO_ROOT / "docs" / "images"

Image = NDArray[np.uint8]
Vec = NDArray[np.float64]

WIDTH, HEIGHT = 640, 480
FOV = 40.0  # vertical field of view, degrees
FILL = 0.82  # fraction of the picture the arm's silhouette should span
BACKGROUND = (1.0, 1.0, 1.0)  # TinyRenderer clears to white; the floor covers the rest

# Link colours: base dark grey, then a cycle of readable, distinct colours.
BASE_RGBA = (0.25, 0.25, 0.28, 1.0)
LINK_RGBA = (
    (0.93, 0.55, 0.14, 1.0),  # orange
    (0.20, 0.45, 0.80, 1.0),  # blue
    (0.95, 0.80, 0.20, 1.0),  # yellow
    (0.30, 0.68, 0.35, 1.0),  # green
    (0.75, 0.30, 0.60, 1.0),  # purple
    (0.55, 0.80, 0.90, 1.0),  # light blue
)
FLOOR_RGBA = (0.82, 0.82, 0.84, 1.0)

# Camera direction per robot: azimuth (deg, about world z, 0 = camera on +x) and elevation (deg).
VIEWS: dict[str, tuple[float, float]] = {
    "cylindrical": (-35.0, 22.0),
    "planar2": (-70.0, 55.0),
    "puma560": (-60.0, 20.0),
    "rs1": (-50.0, 25.0),
    "stanford": (-60.0, 22.0),
}
DEFAULT_VIEW = (-55.0, 22.0)


# ----------------------------------------------------------------------------------------- PNG
def write_png(path: Path, rgb: Image) -> None:
    """Write an (H, W, 3) uint8 array as an 8-bit RGB PNG (numpy + zlib + struct only)."""
    height, width, _ = rgb.shape
    raw = np.zeros((height, width * 3 + 1), dtype=np.uint8)  # filter byte 0 (None) per row
    raw[:, 1:] = rgb.reshape(height, width * 3)

    def chunk(tag: bytes, data: bytes) -> bytes:
        body = tag + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    png = (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", header)
        + chunk(b"IDAT", zlib.compress(raw.tobytes(), 9))
        + chunk(b"IEND", b"")
    )
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(png)


# ------------------------------------------------------------------------------------ geometry
def quat_from_matrix(rot: NDArray[np.float64]) -> tuple[float, float, float, float]:
    """Quaternion (x, y, z, w) of a 3x3 rotation matrix (Shepperd's method)."""
    m = rot
    trace = m[0, 0] + m[1, 1] + m[2, 2]
    if trace > 0.0:
        s = 2.0 * math.sqrt(1.0 + trace)
        w, x, y, z = 0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        w, x, y, z = (m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s
    elif m[1, 1] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        w, x, y, z = (m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s
    else:
        s = 2.0 * math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        w, x, y, z = (m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s
    return float(x), float(y), float(z), float(w)


@dataclass(frozen=True)
class Style:
    """What to draw besides the robot's own URDF geometry."""

    rams: bool = True  # rods showing the travel of prismatic joints
    axes: bool = True  # x/y/z triads at frame 0 and at the tool frame


@dataclass
class Scene:
    """A robot loaded into a PyBullet client, with the ids the camera fit should frame."""

    client: int
    robot: int
    fit_ids: list[int]
    lo: Vec
    hi: Vec


def load_robot(client: int, arm: Robot, q: Vec, tmpdir: Path) -> int:
    """Load ``arm`` from its URDF at posture ``q``, colour its links, return the body id."""
    urdf_path = tmpdir / f"{arm.name}.urdf"
    urdf_path.write_text(arm.urdf())
    base = np.asarray(arm.base, dtype=float)
    body = int(
        p.loadURDF(
            str(urdf_path),
            basePosition=base[:3, 3].tolist(),
            baseOrientation=quat_from_matrix(base[:3, :3]),
            useFixedBase=True,
            flags=p.URDF_USE_INERTIA_FROM_FILE,
            physicsClientId=client,
        )
    )
    for j, value in enumerate(q):
        p.resetJointState(body, j, float(value), physicsClientId=client)
    p.changeVisualShape(body, -1, rgbaColor=BASE_RGBA, physicsClientId=client)
    # Joint-only links are drawn as spheres at their origin; several of them coincide at a spherical
    # wrist and would z-fight in different colours, so a sphere at the place of an earlier one takes its
    # colour.
    spheres: list[tuple[Vec, tuple[float, float, float, float]]] = []
    shapes = p.getVisualShapeData(body, physicsClientId=client)
    for link in range(p.getNumJoints(body, physicsClientId=client)):
        rgba = LINK_RGBA[link % len(LINK_RGBA)]
        kinds = [s[2] for s in shapes if s[1] == link]
        if kinds == [p.GEOM_SPHERE]:
            centre = np.array(
                p.getLinkState(body, link, computeForwardKinematics=True, physicsClientId=client)[4]
            )
            same = [c for pos, c in spheres if np.linalg.norm(pos - centre) < 1e-6]
            rgba = same[0] if same else rgba
            spheres.append((centre, rgba))
        p.changeVisualShape(body, link, rgbaColor=rgba, physicsClientId=client)
    return body


def add_rams(client: int, body: int, q: Vec) -> tuple[list[int], list[Vec]]:
    """Draw the travel of each prismatic joint as a rod in the colour of the link it moves.

    The URDF gives a prismatic link only a sphere at its (moving) origin, so without these rods a
    Cartesian or cylindrical arm shows as floating spheres.
    """
    ids: list[int] = []
    points: list[Vec] = []
    for j, value in enumerate(q):
        info = p.getJointInfo(body, j, physicsClientId=client)
        if info[2] != p.JOINT_PRISMATIC or abs(float(value)) < 1e-6:
            continue
        state = p.getLinkState(body, j, computeForwardKinematics=True, physicsClientId=client)
        end = np.array(state[4])
        rot = np.array(p.getMatrixFromQuaternion(state[5], physicsClientId=client)).reshape(3, 3)
        start = end - rot @ np.array(info[13]) * float(value)
        ids.append(add_rod(client, start, end, 0.025, LINK_RGBA[j % len(LINK_RGBA)]))
        points += [start, end]
    return ids, points


def add_rod(client: int, start: Vec, end: Vec, radius: float, rgba: Sequence[float]) -> int:
    """A visual-only cylinder from ``start`` to ``end``."""
    axis = end - start
    length = float(np.linalg.norm(axis))
    z = axis / length
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    rot = np.column_stack([x, np.cross(z, x), z])
    shape = p.createVisualShape(
        p.GEOM_CYLINDER, radius=radius, length=length, rgbaColor=list(rgba), physicsClientId=client
    )
    return int(
        p.createMultiBody(
            baseMass=0.0,
            baseVisualShapeIndex=shape,
            basePosition=((start + end) / 2.0).tolist(),
            baseOrientation=quat_from_matrix(rot),
            physicsClientId=client,
        )
    )


def body_aabb(client: int, body: int) -> tuple[Vec, Vec]:
    """Axis-aligned bounds of all links of ``body`` (world frame)."""
    los, his = [], []
    for link in range(-1, p.getNumJoints(body, physicsClientId=client)):
        lo, hi = p.getAABB(body, link, physicsClientId=client)
        los.append(lo)
        his.append(hi)
    return np.min(np.array(los), axis=0), np.max(np.array(his), axis=0)


def add_box(
    client: int,
    half: Sequence[float],
    pos: Sequence[float],
    rgba: Sequence[float],
    orn: Sequence[float] = (0.0, 0.0, 0.0, 1.0),
) -> int:
    """A visual-only box multibody (no collision, no mass)."""
    shape = p.createVisualShape(
        p.GEOM_BOX, halfExtents=list(half), rgbaColor=list(rgba), physicsClientId=client
    )
    return int(
        p.createMultiBody(
            baseMass=0.0,
            baseVisualShapeIndex=shape,
            basePosition=list(pos),
            baseOrientation=list(orn),
            physicsClientId=client,
        )
    )


def add_triad(client: int, frame: NDArray[np.float64], length: float) -> list[int]:
    """Draw a frame's x, y, z axes as thin red, green, blue boxes (debug lines are not rendered)."""
    thick = max(length * 0.035, 0.002)
    rot, origin = frame[:3, :3], frame[:3, 3]
    orn = quat_from_matrix(rot)
    ids = []
    for axis, rgba in enumerate(((0.9, 0.1, 0.1, 1.0), (0.1, 0.75, 0.1, 1.0), (0.1, 0.2, 0.95, 1.0))):
        half = [thick, thick, thick]
        half[axis] = length / 2.0
        centre = origin + rot[:, axis] * (length / 2.0)
        ids.append(add_box(client, half, centre.tolist(), rgba, orn))
    return ids


def build_scene(arm: Robot, q: Vec, tmpdir: Path, style: Style) -> Scene:
    """A fresh DIRECT client with ``arm`` at posture ``q``, prismatic rams, axes triads and a floor."""
    client = int(p.connect(p.DIRECT))
    body = load_robot(client, arm, q, tmpdir)
    fit_ids = [body]
    points = list(body_aabb(client, body))
    if style.rams:
        ids, ends = add_rams(client, body, q)
        fit_ids += ids
        points += ends
    lo = np.min(points, axis=0)
    hi = np.max(points, axis=0)
    if style.axes:
        length = 0.18 * float(np.max(hi - lo))
        frames = np.asarray(arm.fk_all(np.asarray(q, dtype=float)), dtype=float)
        for index in (0, len(frames) - 1):  # frame 0 and the tool frame
            fit_ids += add_triad(client, frames[index], length)
            ends = frames[index][:3, 3][:, None] + frames[index][:3, :3] * length
            lo = np.minimum(lo, ends.min(axis=1))  # keep the axes above the floor
    # Floor: a thin light grey slab under the lowest point (or at z = 0 if the arm is above it).
    size = float(np.max(hi - lo))
    floor_z = min(0.0, float(lo[2])) - 0.002
    centre = (lo + hi) / 2.0
    add_box(client, [size * 6.0, size * 6.0, 0.005], [centre[0], centre[1], floor_z - 0.005], FLOOR_RGBA)
    return Scene(client, body, fit_ids, lo, hi)


# -------------------------------------------------------------------------------------- camera
@dataclass
class Camera:
    """A look-at camera given by target, distance, azimuth and elevation."""

    target: Vec
    distance: float
    azimuth: float
    elevation: float

    def basis(self) -> tuple[Vec, Vec, Vec]:
        """Eye position and the camera's right and up unit vectors."""
        az, el = math.radians(self.azimuth), math.radians(self.elevation)
        back = np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])
        eye = self.target + self.distance * back
        right = np.cross(-back, np.array([0.0, 0.0, 1.0]))
        right /= np.linalg.norm(right)
        up = np.cross(right, -back)
        return eye, right, up


def render(scene: Scene, cam: Camera, width: int, height: int) -> tuple[Image, NDArray[np.int32]]:
    """Render RGB and the segmentation mask with TinyRenderer."""
    eye, _, up = cam.basis()
    view = p.computeViewMatrix(eye.tolist(), cam.target.tolist(), up.tolist(), physicsClientId=scene.client)
    near = max(cam.distance * 0.05, 0.01)
    proj = p.computeProjectionMatrixFOV(
        FOV, width / height, near, cam.distance * 10.0, physicsClientId=scene.client
    )
    light = (np.array([0.0, 0.0, 1.0]) * 2.0 + (eye - cam.target) / cam.distance).tolist()
    _, _, rgba, _, seg = p.getCameraImage(
        width,
        height,
        view,
        proj,
        renderer=p.ER_TINY_RENDERER,
        shadow=1,
        lightDirection=light,
        lightAmbientCoeff=0.55,
        lightDiffuseCoeff=0.5,
        lightSpecularCoeff=0.05,
        physicsClientId=scene.client,
    )
    rgb = np.reshape(np.asarray(rgba, dtype=np.uint8), (height, width, 4))[:, :, :3].copy()
    mask = np.reshape(np.asarray(seg, dtype=np.int32), (height, width))
    return rgb, mask


def fit_camera(
    scene: Scene, azimuth: float, elevation: float, fill: float = FILL, aspect: float = WIDTH / HEIGHT
) -> Camera:
    """Aim the camera so the silhouette of ``scene.fit_ids`` is centred and spans ``fill``."""
    lo, hi = scene.lo, scene.hi
    radius = max(float(np.linalg.norm(hi - lo)) / 2.0, 0.05)
    cam = Camera((lo + hi) / 2.0, radius / math.tan(math.radians(FOV / 2.0)) * 1.1, azimuth, elevation)
    h = 240
    w = round(h * aspect)
    tan_half = math.tan(math.radians(FOV / 2.0))
    for _ in range(6):
        _, mask = render(scene, cam, w, h)
        hit = np.isin(mask, scene.fit_ids)
        if not hit.any():
            cam.distance *= 2.0
            continue
        rows, cols = np.nonzero(hit)
        y0, y1, x0, x1 = rows.min(), rows.max() + 1, cols.min(), cols.max() + 1
        dx = ((x0 + x1) / 2.0 - w / 2.0) / (w / 2.0)  # NDC offset of the silhouette's centre
        dy = ((y0 + y1) / 2.0 - h / 2.0) / (h / 2.0)
        _, right, up = cam.basis()
        half_h = cam.distance * tan_half
        cam.target = cam.target + right * dx * half_h * aspect - up * dy * half_h
        touching = x0 == 0 or y0 == 0 or x1 == w or y1 == h
        scale = max((x1 - x0) / (w * fill), (y1 - y0) / (h * fill))
        if touching:
            scale = max(scale, 1.3)
        if abs(scale - 1.0) < 0.02 and abs(dx) < 0.02 and abs(dy) < 0.02:
            break
        cam.distance *= scale
    return cam


# ---------------------------------------------------------------------------------- pictures
def render_robot(name: str, out: Path, tmpdir: Path, style: Style) -> Path:
    """Render robot ``name`` in its ``ready`` posture to ``out/<name>.png``."""
    arm = robolang.robot(name)
    q = arm.posture("ready") if "ready" in arm.postures else arm.posture("zero")
    scene = build_scene(arm, q, tmpdir, style)
    try:
        azimuth, elevation = VIEWS.get(name, DEFAULT_VIEW)
        cam = fit_camera(scene, azimuth, elevation)
        rgb, _ = render(scene, cam, WIDTH, HEIGHT)
    finally:
        p.disconnect(scene.client)
    path = out / f"{name}.png"
    write_png(path, rgb)
    return path


def render_tour(out: Path, tmpdir: Path, style: Style) -> Path:
    """The PUMA 560 at its named postures, side by side at a common scale."""
    arm = robolang.robot("puma560")
    names = [n for n in ("zero", "ready", "park", "figure") if n in arm.postures]
    panel_w, panel_h = 400, 420
    azimuth, elevation = VIEWS["puma560"]
    scenes = [build_scene(arm, arm.posture(n), tmpdir, style) for n in names]
    try:
        cams = [fit_camera(s, azimuth, elevation, fill=0.85, aspect=panel_w / panel_h) for s in scenes]
        distance = max(c.distance for c in cams)
        panels = []
        for scene, cam in zip(scenes, cams, strict=True):
            cam.distance = distance
            rgb, _ = render(scene, cam, panel_w, panel_h)
            panels.append(rgb)
    finally:
        for scene in scenes:
            p.disconnect(scene.client)
    gap = np.full((panel_h, 6, 3), 255, dtype=np.uint8)
    strip = [panels[0]]
    for panel in panels[1:]:
        strip += [gap, panel]
    path = out / "puma560_tour.png"
    write_png(path, np.concatenate(strip, axis=1))
    return path


def main(argv: Sequence[str] | None = None) -> int:
    """Render every robot model and the README tour picture."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument(
        "--out", type=Path, default=DEFAULT_OUT, help=f"output directory (default {DEFAULT_OUT})"
    )
    parser.add_argument("--no-rams", action="store_true", help="do not draw the travel of prismatic joints")
    parser.add_argument("--no-axes", action="store_true", help="do not draw frame 0 and tool frame axes")
    parser.add_argument("robots", nargs="*", help="robot names (default: all, plus the PUMA tour)")
    args = parser.parse_args(argv)
    out: Path = args.out
    names: list[str] = list(args.robots) or list(robolang.robots())
    unknown = sorted(set(names) - set(robolang.robots()))
    if unknown:
        parser.error(f"unknown robot(s): {', '.join(unknown)}")
    style = Style(rams=not args.no_rams, axes=not args.no_axes)
    start = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="robolang-render-") as tmp:
        tmpdir = Path(tmp)
        for name in names:
            print(f"wrote {render_robot(name, out, tmpdir, style)}")  # noqa: T201
        if not args.robots:
            print(f"wrote {render_tour(out, tmpdir, style)}")  # noqa: T201
    print(f"done in {time.perf_counter() - start:.1f} s")  # noqa: T201
    return 0


if __name__ == "__main__":
    sys.exit(main())
