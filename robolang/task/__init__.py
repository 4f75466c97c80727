"""Task-level programming: world states as relations, task statements, and synthesis of AL programs."""
