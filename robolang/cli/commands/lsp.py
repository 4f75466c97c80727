"""``robolang lsp [--tcp PORT] [--cell C]``: the language server for editors (see docs/pages/editors.md)."""

from __future__ import annotations

import argparse

from robolang.app.errors import EXIT_OK, EXIT_USAGE


def run(args: argparse.Namespace) -> int:
    """Serve LSP on stdio (or a TCP port of localhost) until the client shuts the server down."""
    import sys

    from robolang.lsp.server import serve

    if args.tcp is not None and not 0 < args.tcp < 65536:
        print(f"robolang: error: --tcp {args.tcp}: a port is a number from 1 to 65535", file=sys.stderr)
        return EXIT_USAGE
    if args.cell is not None:
        from robolang.lsp.cells import load_info

        try:
            load_info(args.cell, None)
        except (ValueError, OSError) as exc:
            print(f"robolang: error: --cell {args.cell}: {exc}", file=sys.stderr)
            return EXIT_USAGE
    try:
        serve(args.tcp, args.cell)
    except OSError as exc:  # the port is taken, or not ours to listen on
        print(f"robolang: error: cannot listen on port {args.tcp}: {exc.strerror or exc}", file=sys.stderr)
        return EXIT_USAGE
    return EXIT_OK
