"""Motion planning: joint trajectories (ruckig) and straight-line Cartesian paths; no language."""
