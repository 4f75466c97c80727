"""The syntax nodes AL and AML share: names, numbers, strings, the empty statement.

AML's tree reuses them (its literals and names are AL's), and the shared checking helpers (the
decimal comma) read them, so they live below both front ends.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from robolang.source import NO_SPAN, Span


@dataclass(frozen=True, slots=True)
class Ident:
    """A name as written, with its position."""

    name: str
    span: Span = field(default=NO_SPAN, compare=False, repr=False)

    @property
    def key(self) -> str:
        """The case-folded name that scopes compare."""
        return self.name.lower()


@dataclass(frozen=True, slots=True)
class Number:
    """A numeric literal."""

    value: float
    text: str = ""
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class String:
    """A string literal (the doubled quote already undone)."""

    value: str
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Name:
    """A reference to a variable, constant, unit or device."""

    name: str
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Empty:
    """An empty statement (``;;``)."""

    span: Span = field(default=NO_SPAN, compare=False, repr=False)
