"""Running the IR: evaluating expressions (and, later, executing statements on a robot)."""
