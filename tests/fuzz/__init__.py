"""Seeded mutation fuzzing of robolang's inputs: programs, cells, trajectories, arguments."""
