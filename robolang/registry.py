"""A table filled by a decorator: ``@Registrar(table)(key, …)`` stores the function under each key."""

from __future__ import annotations

from collections.abc import Callable
from typing import Generic, TypeVar

_K = TypeVar("_K")
_V = TypeVar("_V")


class Registrar(Generic[_K, _V]):
    """Fills ``table``; ``what`` names its entries in the message of a key registered twice."""

    def __init__(self, table: dict[_K, _V], what: str = "entries") -> None:
        self.table = table
        self.what = what

    def __call__(self, *keys: _K) -> Callable[[_V], _V]:
        """A decorator that stores the decorated function under every key (twice is a bug: an assertion)."""

        def register(fn: _V) -> _V:
            for key in keys:
                assert key not in self.table, f"two {self.what} for {getattr(key, '__name__', key)}"
                self.table[key] = fn
            return fn

        return register
