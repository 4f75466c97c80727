"""The affixment tree: which frame variables follow which (a frame, or an arm), at what relation.

A pure data structure: the executor computes world values through it. A link says
``world(child) = world(parent) · relation``; ``rigid`` links also work backwards (assigning
the child moves the parent). Parents are slots of frame variables or arm names.
"""

from __future__ import annotations

from dataclasses import dataclass

from robolang.runtime.values import Slot
from robolang.spatial.types import FloatArray

Key = tuple[int, int, tuple[int, ...]]


@dataclass(frozen=True, slots=True)
class Link:
    """``child`` follows ``parent`` (a slot, or an arm name) at ``relation`` (parent ← child)."""

    child: Slot
    parent: Slot | str
    relation: FloatArray
    rigid: bool

    @property
    def parent_label(self) -> str:
        """The parent as the program writes it."""
        return self.parent if isinstance(self.parent, str) else self.parent.label


class FrameTree:
    """Links keyed by the child's slot key (see :class:`~robolang.runtime.values.Slot`)."""

    def __init__(self) -> None:
        self.links: dict[Key, Link] = {}

    def __bool__(self) -> bool:
        return bool(self.links)

    def link_of(self, slot: Slot) -> Link | None:
        """The link that places ``slot``, if it is affixed."""
        return self.links.get(slot.key) if self.links else None

    def would_cycle(self, child: Slot, parent: Slot | str) -> bool:
        """True if affixing ``child`` to ``parent`` would make a frame follow itself."""
        node: Slot | str = parent
        while isinstance(node, Slot):
            if node.key == child.key:
                return True
            link = self.links.get(node.key)
            if link is None:
                return False
            node = link.parent
        return False

    def affix(self, link: Link) -> None:
        """Add (or replace) the link of ``link.child``."""
        self.links[link.child.key] = link

    def unfix(self, child: Slot) -> Link | None:
        """Remove the link of ``child``; returns it (None if there was none)."""
        return self.links.pop(child.key, None)

    def root(self, slot: Slot) -> tuple[Slot | str, list[Link]]:
        """The frame or arm at the top of ``slot``'s chain and the links from it down to ``slot``."""
        chain: list[Link] = []
        node: Slot | str = slot
        while isinstance(node, Slot):
            link = self.links.get(node.key)
            if link is None:
                break
            chain.append(link)
            node = link.parent
        chain.reverse()
        return node, chain
