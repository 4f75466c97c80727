"""The interactive REPL: terminal UI, piped scripts, jog mode, AL and AML highlighting."""
