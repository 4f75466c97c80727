"""Kinematics library: DH robot models, forward kinematics, URDF; knows no language.

SI units throughout (m, rad). Pinocchio is imported only when a single-configuration FK
(or the numeric IK) first needs it.
"""
