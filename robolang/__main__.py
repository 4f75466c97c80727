"""``python -m robolang`` runs the command-line interface."""

import sys

from robolang.cli import main

sys.exit(main())
