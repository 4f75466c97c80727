import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import robolang
from robolang.kinematics import pin_model
from robolang.kinematics.dh import JointType, fk_product, link_transform
from robolang.kinematics.robot import RobotModelError, available_robots, load_robot_file
from tests.helpers import assert_pose_close, joint_vectors

ROBOTS = available_robots()
DEG = math.pi / 180
MM = 1e-3


def test_shipped_models() -> None:
    assert ROBOTS == ["cylindrical", "planar2", "puma560", "rs1", "stanford"]
    types = {n: robolang.robot(n).joint_types for n in ROBOTS}
    assert types == {"cylindrical": "RPP", "planar2": "RR", "puma560": "RRRRRR",
                     "rs1": "PPPRRR", "stanford": "RRPRRR"}


def test_puma_table_is_the_seeds() -> None:
    puma = robolang.robot("puma560")
    alpha = [r.alpha / DEG for r in puma.rows]
    a = [r.a / MM for r in puma.rows]
    d = [r.d / MM for r in puma.rows]
    assert np.allclose(alpha, [-90, 0, 90, -90, 90, 0])
    assert np.allclose(a, [0, 431.8, -20.32, 0, 0, 0])
    assert np.allclose(d, [0, 149.09, 0, 433.07, 0, 56.25])
    ranges = [(j.lower / DEG, j.upper / DEG) for j in puma.joints]
    assert np.allclose(ranges, [(-160, 160), (-225, 45), (-45, 225), (-110, 170), (-100, 100),
                                (-266, 266)])
    assert np.allclose(np.array(puma.postures["figure"]) / DEG, [90, 0, 90, 0, 0, 0])
    assert all(r.offset == 0 for r in puma.rows)


def test_puma_figure_posture_pose() -> None:
    """At the figure's posture the arm is stretched along y0: p = (−d2, a2 + d4 + d6, −a3)."""
    puma = robolang.robot("puma560")
    t = puma.fk(puma.posture("figure"))
    assert np.allclose(t[:3, 3] / MM, [-149.09, 431.8 + 433.07 + 56.25, 20.32], atol=1e-9)
    assert np.allclose(t[:3, :3], [[0, -1, 0], [0, 0, 1], [-1, 0, 0]], atol=1e-12)


def test_stanford_has_a_prismatic_third_joint() -> None:
    st_arm = robolang.robot("stanford")
    assert st_arm.rows[2].joint_type is JointType.PRISMATIC
    assert math.isclose(st_arm.rows[0].d, 0.412) and math.isclose(st_arm.rows[5].d, 0.263)
    q = np.zeros(6)
    q[2] = 0.5
    # at q = 0 the arm points straight up: z = d1 + d3 + d6, y = d2
    assert np.allclose(st_arm.fk(q)[:3, 3], [0, 0.154, 0.412 + 0.5 + 0.263], atol=1e-12)
    q[2] = 0.7
    assert np.allclose(st_arm.fk(q)[:3, 3], [0, 0.154, 0.412 + 0.7 + 0.263], atol=1e-12)


def test_rs1_prismatic_axes_are_station_xyz() -> None:
    rs1 = robolang.robot("rs1")
    inch = 0.0254
    q0 = np.zeros(6)
    p0 = rs1.fk(q0)[:3, 3]
    for axis in range(3):
        q = q0.copy()
        q[axis] = 10 * inch
        step = rs1.fk(q)[:3, 3] - p0
        expected = np.zeros(3)
        expected[axis] = 10 * inch
        assert np.allclose(step, expected, atol=1e-12)
    assert np.allclose(rs1.fk(q0)[:3, 2], [0, 0, -1], atol=1e-12)  # the tool points down


def test_planar2_is_planar() -> None:
    arm = robolang.robot("planar2")
    q = np.array([0.3, 0.9])
    x = 0.4 * math.cos(0.3) + 0.4 * math.cos(1.2)
    y = 0.4 * math.sin(0.3) + 0.4 * math.sin(1.2)
    assert np.allclose(arm.fk(q)[:3, 3], [x, y, 0], atol=1e-12)


@pytest.mark.parametrize("name", ROBOTS)
@settings(max_examples=50)
@given(data=st.data())
def test_single_batch_and_product_agree(name: str, data: st.DataObject) -> None:
    arm = robolang.robot(name)
    q = data.draw(joint_vectors(arm))
    reference = fk_product(arm.rows, q)
    reference = arm.base @ reference @ arm.tool
    assert_pose_close(arm.fk(q), reference, 1e-12)  # one pose: Python floats
    assert_pose_close(arm.fk(q[None, :])[0], reference, 1e-12)  # numpy batch path
    # Pinocchio on the generated URDF (the numeric IK's model) gives the same tool pose
    assert_pose_close(arm.base @ pin_model.tool_pose(arm, q), reference, 1e-12)


@pytest.mark.parametrize("name", ROBOTS)
@settings(max_examples=50)
@given(data=st.data())
def test_fk_is_rigid(name: str, data: st.DataObject) -> None:
    arm = robolang.robot(name)
    t = arm.fk(data.draw(joint_vectors(arm)))
    r = t[:3, :3]
    assert np.allclose(r.T @ r, np.eye(3), atol=1e-12)
    assert math.isclose(np.linalg.det(r), 1.0, abs_tol=1e-12)
    assert t[3].tolist() == [0, 0, 0, 1]


@pytest.mark.parametrize("name", ROBOTS)
def test_intermediate_frames_are_the_partial_products(name: str) -> None:
    arm = robolang.robot(name)
    rng = np.random.default_rng(7)
    q = arm.lower + rng.random(arm.dof) * (arm.upper - arm.lower)
    frames = arm.fk_all(q)
    assert frames.shape == (arm.dof + 2, 4, 4)
    t = arm.base.copy()
    assert_pose_close(frames[0], t)
    for i, (row, qi) in enumerate(zip(arm.rows, q, strict=True), start=1):
        t = t @ link_transform(row, qi)
        assert_pose_close(frames[i], t, 1e-12)
    assert_pose_close(frames[-1], t @ arm.tool, 1e-12)
    batch = arm.fk_all(np.stack([q, q]))
    assert batch.shape == (2, arm.dof + 2, 4, 4)
    assert_pose_close(batch[1], frames, 1e-15)


def test_batch_shape_and_values() -> None:
    puma = robolang.robot("puma560")
    rng = np.random.default_rng(1)
    qs = puma.lower + rng.random((1000, 6)) * (puma.upper - puma.lower)
    ts = puma.fk(qs)
    assert ts.shape == (1000, 4, 4)
    for k in (0, 500, 999):
        assert_pose_close(ts[k], puma.fk(qs[k]), 1e-12)


def test_tool_and_base() -> None:
    puma = robolang.robot("puma560")
    tool = np.eye(4)
    tool[2, 3] = 0.1
    base = np.eye(4)
    base[:3, 3] = [0.5, 0, 0.4]
    arm = puma.with_tool(tool).with_base(base)
    q = puma.posture("ready")
    assert_pose_close(arm.fk(q), base @ puma.fk(q) @ tool, 1e-12)
    assert_pose_close(arm.fk(q[None])[0], base @ puma.fk(q) @ tool, 1e-12)
    assert puma.fk(q)[2, 3] != arm.fk(q)[2, 3]  # the original is unchanged


def test_bad_q_shapes() -> None:
    puma = robolang.robot("puma560")
    with pytest.raises(ValueError, match="6 joints"):
        puma.fk(np.zeros(5))
    with pytest.raises(ValueError, match="finite"):
        puma.fk(np.array([0, 0, 0, np.nan, 0, 0]))


def test_unknown_robot_suggests() -> None:
    with pytest.raises(RobotModelError, match="did you mean puma560"):
        robolang.robot("puma")
    with pytest.raises(RobotModelError, match="known: cylindrical"):
        robolang.robot("zzz")


def test_limit_violations() -> None:
    puma = robolang.robot("puma560")
    q = puma.posture("ready").copy()
    q[1] = 60 * DEG
    (v,) = puma.limit_violations(q)
    assert v.index == 1 and math.isclose(v.excess, 15 * DEG)


@pytest.mark.parametrize(("text", "message"), [
    ("name = 'x'\n", "at least one [[joint]]"),
    ("[[joint]]\ntype = 'revolute'\ntheta = 0\nalpha = 0\na = 1\nd = 0\n", ":1: joint 1: missing 'range'"),
    ("length_unit = 'm'\n\n[[joint]]\ntype = 'screw'\ntheta = 0\nalpha = 0\na = 1\nd = 0\n"
     "range = [0, 1]\n", ":3: joint 1: type must be 'revolute' or 'prismatic'"),
    ("[[joint]]\ntype = 'revolute'\ntheta = 0\nalpha = 0\na = 'x'\nd = 0\nrange = [0, 1]\n",
     "a must be a number"),
    ("[[joint\n", "invalid TOML"),
    ("[[joint]]\ntype = 'revolute'\ntheta = 0\nalpha = 0\na = 1\nd = 0\nrange = [1, 0]\n",
     "lower bound must be below"),
])
def test_bad_model_files(tmp_path: Path, text: str, message: str) -> None:
    path = tmp_path / "bad.toml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(RobotModelError) as info:
        load_robot_file(path)
    assert message in str(info.value)
    assert str(path) in str(info.value)


def test_custom_model_file(tmp_path: Path) -> None:
    path = tmp_path / "arm.toml"
    path.write_text(
        "name = 'arm'\nlength_unit = 'mm'\nangle_unit = 'deg'\n"
        "[tool]\nxyz = [0, 0, 100]\n"
        "[[joint]]\ntype = 'revolute'\ntheta = 0\nalpha = 0\na = 500\nd = 0\nrange = [-90, 90]\n",
        encoding="utf-8",
    )
    arm = robolang.robot(str(path))
    assert arm.dof == 1
    assert np.allclose(arm.fk([math.pi / 2])[:3, 3], [0, 0.5, 0.1], atol=1e-12)
