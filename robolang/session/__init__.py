"""Interactive sessions: inputs checked and run one at a time against a live workcell (the REPL's engine)."""
