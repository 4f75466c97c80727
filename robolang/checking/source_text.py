"""Numbers written back as AL or AML source: the one rule both dialects' source writers share.

The writers themselves sit next to the front ends that read what they write
(:mod:`robolang.al.source_text`, :mod:`robolang.aml.source_text`): they share only this number
rule, so each dialect keeps its own module and neither imports the other.
"""

from __future__ import annotations


def number(x: float) -> str:
    """A float as short as it can be while keeping 12 significant digits."""
    if abs(x) < 1e-12:
        return "0"
    return f"{x:.12g}"
