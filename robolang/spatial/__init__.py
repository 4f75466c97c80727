"""Spatial math of the seed's first part: rotations, homogeneous transforms, representations.

A leaf library: numpy only, SI (radians, metres), no knowledge of robots or languages.
Matrices are plain ``numpy`` arrays: 3x3 rotations ``R`` and 4x4 homogeneous transforms ``T``
whose columns are the seed's ``n s a p`` (``x̄ ȳ z̄ p̄``).
"""

from robolang.spatial.homogeneous import (
    apply as apply,
    global_scaling as global_scaling,
    homogeneous as homogeneous,
    local_scaling as local_scaling,
    perspective as perspective,
    rigid_inverse as rigid_inverse,
    t_rot_x as t_rot_x,
    t_rot_y as t_rot_y,
    t_rot_z as t_rot_z,
    translation as translation,
)
from robolang.spatial.representations import (
    cylindrical_to_position as cylindrical_to_position,
    euler_zyz_to_rot as euler_zyz_to_rot,
    nsa_to_transform as nsa_to_transform,
    position_to_cylindrical as position_to_cylindrical,
    position_to_spherical as position_to_spherical,
    rot_to_euler_zyz as rot_to_euler_zyz,
    rot_to_rpy as rot_to_rpy,
    rpy_to_rot as rpy_to_rot,
    spherical_to_position as spherical_to_position,
    transform_to_nsa as transform_to_nsa,
)
from robolang.spatial.rotation import (
    Axes as Axes,
    axis_angle as axis_angle,
    compose_rotations as compose_rotations,
    quaternion_xyzw as quaternion_xyzw,
    rot_axis as rot_axis,
    rot_x as rot_x,
    rot_y as rot_y,
    rot_z as rot_z,
    rotate_about_fixed as rotate_about_fixed,
    rotate_about_moving as rotate_about_moving,
    slerp as slerp,
)
from robolang.spatial.validate import (
    is_rigid_transform as is_rigid_transform,
    is_rotation as is_rotation,
    require_rigid_transform as require_rigid_transform,
    require_rotation as require_rotation,
)
