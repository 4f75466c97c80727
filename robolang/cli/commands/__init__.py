"""The commands of ``robolang``, one module each (kinematics: robots, fk, ik, urdf)."""
