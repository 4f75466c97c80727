"""The language server: AL, AML, task and GDP diagnostics, hover, navigation and completion over LSP."""
