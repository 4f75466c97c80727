"""The generated URDF describes the same arm as the DH table, in Pinocchio and in PyBullet."""

import xml.etree.ElementTree as ET
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pinocchio as pin
import pybullet as pb
import pytest

import robolang
from robolang.kinematics.dh import fk_batch
from robolang.kinematics.robot import available_robots

ROBOTS = available_robots()


def _random_q(arm: robolang.kinematics.robot.Robot, count: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return arm.lower + rng.random((count, arm.dof)) * (arm.upper - arm.lower)


@pytest.mark.parametrize("name", ROBOTS)
def test_urdf_structure(name: str) -> None:
    arm = robolang.robot(name)
    root = ET.fromstring(arm.urdf())
    links = [e.get("name") for e in root.findall("link")]
    assert links == ["base_link", *[f"link{i}" for i in range(1, arm.dof + 1)], "flange", "tool"]
    joints = root.findall("joint")
    kinds = [j.get("type") for j in joints]
    assert kinds[: arm.dof] == ["revolute" if r.is_revolute else "prismatic" for r in arm.rows]
    assert kinds[arm.dof :] == ["fixed", "fixed"]
    for j, spec in zip(joints, arm.joints, strict=False):
        limit = j.find("limit")
        assert limit is not None
        assert float(limit.get("lower", "nan")) == pytest.approx(spec.lower, abs=1e-15)
        assert float(limit.get("upper", "nan")) == pytest.approx(spec.upper, abs=1e-15)


@pytest.mark.parametrize("name", ROBOTS)
def test_pinocchio_agrees_with_dh(name: str) -> None:
    arm = robolang.robot(name)
    model = pin.buildModelFromXML(arm.urdf())
    assert model.nq == arm.dof
    assert np.allclose(model.lowerPositionLimit, arm.lower)
    data = model.createData()
    flange = model.getFrameId("flange")
    qs = _random_q(arm, 300, seed=3)
    dh = fk_batch(arm.rows, qs)
    worst = 0.0
    for q, t in zip(qs, dh, strict=True):
        pin.framesForwardKinematics(model, data, q)
        worst = max(worst, float(np.max(np.abs(data.oMf[flange].homogeneous - t))))
    assert worst < 1e-9


@pytest.fixture(scope="module")
def bullet() -> Iterator[int]:
    client = pb.connect(pb.DIRECT)
    yield client
    pb.disconnect(client)


def _matrix(pos: tuple[float, ...], quat: tuple[float, ...]) -> np.ndarray:
    x, y, z, w = quat
    t = np.eye(4)
    t[:3, :3] = [
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ]
    t[:3, 3] = pos
    return t


@pytest.mark.parametrize("name", ROBOTS)
def test_pybullet_agrees_with_dh(name: str, bullet: int, tmp_path: Path) -> None:
    arm = robolang.robot(name)
    path = tmp_path / f"{name}.urdf"
    path.write_text(arm.urdf(), encoding="utf-8")
    body = pb.loadURDF(str(path), useFixedBase=True, flags=pb.URDF_USE_INERTIA_FROM_FILE,
                       physicsClientId=bullet)
    names = [pb.getJointInfo(body, j, physicsClientId=bullet)[12].decode()
             for j in range(pb.getNumJoints(body, physicsClientId=bullet))]
    flange = names.index("flange")
    qs = _random_q(arm, 100, seed=5)
    dh = fk_batch(arm.rows, qs)
    worst = 0.0
    for q, t in zip(qs, dh, strict=True):
        for j, v in enumerate(q):
            pb.resetJointState(body, j, float(v), physicsClientId=bullet)
        ls = pb.getLinkState(body, flange, computeForwardKinematics=1, physicsClientId=bullet)
        # link frame = COM frame · inverse(local inertial frame): indices 0-3 are double
        # precision, unlike the float32 world link frame at indices 4-5
        t_link = _matrix(ls[0], ls[1]) @ np.linalg.inv(_matrix(ls[2], ls[3]))
        worst = max(worst, float(np.max(np.abs(t_link - t))))
    assert worst < 1e-9
    # and PyBullet kept the URDF inertias (they are physically valid)
    for j in range(arm.dof):
        dyn = pb.getDynamicsInfo(body, j, physicsClientId=bullet)
        assert all(v > 0 for v in dyn[2])
