"""Keep pybullet's C-level banner ("pybullet build time: …") out of the program's stdout.

PyBullet's C code leaves it behind when the module is imported (it surfaces on stdout or
stderr later, past Python's streams, in the middle of a program's output). Importing pybullet
— and connecting — with the process's file descriptors 1 and 2 pointed at /dev/null, and C's
buffers flushed there, keeps it out (measured: importing outside the redirection and only
connecting inside it does not).
"""

from __future__ import annotations

import contextlib
import os
import sys
from collections.abc import Iterator


@contextlib.contextmanager
def quiet_stdout() -> Iterator[None]:
    """Silence C-level writes to stdout and stderr inside the ``with`` block.

    Both: with stdout redirected, PyBullet writes its banner to stderr instead.
    """
    sys.stdout.flush()
    sys.stderr.flush()
    saved = (os.dup(1), os.dup(2))
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        yield
        _flush_c_stdout()
    finally:
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        os.close(saved[0])
        os.close(saved[1])
        os.close(devnull)


def _flush_c_stdout() -> None:
    import ctypes

    try:
        ctypes.CDLL(None).fflush(None)
    except (OSError, AttributeError):  # no C library to call: the banner may show
        pass
