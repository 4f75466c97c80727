"""Backends the executor drives: the Backend protocol, the kinematic (no physics) backend."""
