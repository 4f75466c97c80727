"""Re-typing the IR once a plain SCALAR or VECTOR variable's open dimension has been fixed."""

from __future__ import annotations

import dataclasses
from typing import TypeVar

from robolang.ir import nodes as ir, types as t

_T = TypeVar("_T")

_NOT_RETYPED = frozenset({"span", "type", "result"})
_LEAVES = (ir.Const, ir.Global, ir.Device, ir.CurrentLocation, str, float, int, bool, type(None))
_RETYPED_FIELDS: dict[type, tuple[str, ...]] = {}


def retype(node: _T, types: dict[int, t.Type]) -> _T:
    """``node`` with every reference to a variable in ``types`` carrying that (final) type."""
    if isinstance(node, _LEAVES):
        return node
    if isinstance(node, ir.Var):
        ty = types.get(node.uid)
        return node if ty is None or ty == node.type else dataclasses.replace(node, type=ty)
    if isinstance(node, tuple):
        items = tuple(retype(x, types) for x in node)
        return node if all(a is b for a, b in zip(items, node, strict=True)) else items  # type: ignore[return-value]
    cls = type(node)
    names = _RETYPED_FIELDS.get(cls)
    if names is None:
        if not dataclasses.is_dataclass(node):
            return node
        names = tuple(f.name for f in dataclasses.fields(node) if f.name not in _NOT_RETYPED)
        _RETYPED_FIELDS[cls] = names
    changes: dict[str, object] = {}
    for name in names:
        value = getattr(node, name)
        new = retype(value, types)
        if new is not value:
            changes[name] = new
    if isinstance(node, ir.Element):
        array_t = types.get(node.array.uid)
        if isinstance(array_t, t.ArrayType) and array_t.element != node.type:
            changes["type"] = array_t.element
    return dataclasses.replace(node, **changes) if changes else node  # type: ignore[type-var]
