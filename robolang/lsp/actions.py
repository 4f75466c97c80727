"""Code actions for diagnostics that have one certain fix.

* E102 and the task files' W920, the seed's decimal comma: ``2,5`` → ``2.5``;
* W101, a ``;`` before WITH, VIA or the DO of an ON clause: drop it;
* a "did you mean" hint (E202, E205, E210, E403 …, or W202's message): one action per name offered.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import Any

from lsprotocol import types as lsp

_DID_YOU_MEAN = re.compile(r"did you mean (.+?)\?")
_WRITE = re.compile(r"^write (\S+)$")
_WORD = re.compile(r"[A-Za-z_][A-Za-z_0-9]*")


def _hint(d: lsp.Diagnostic) -> str:
    data: Any = d.data
    if isinstance(data, dict) and isinstance(data.get("hint"), str):
        return str(data["hint"])
    found = re.search(r"\nhint: (.*)$", d.message)
    return found.group(1) if found else ""


def names_offered(text: str) -> list[str]:
    """The names a "did you mean 'a' or 'b'?" offers (quoted or bare)."""
    m = _DID_YOU_MEAN.search(text)
    if m is None:
        return []
    return [part.strip().strip("'\"") for part in m.group(1).split(" or ") if part.strip()]


def fixes(
    uri: str, diagnostics: list[lsp.Diagnostic], text_of: Callable[[lsp.Range], str]
) -> list[lsp.CodeAction]:
    """The quick fixes for the diagnostics the client sent for a range (``text_of``: a range's text).

    A name is offered only where the diagnostic covers one word (the misspelt name itself).
    """
    out: list[lsp.CodeAction] = []
    for d in diagnostics:
        if d.source not in (None, "robolang"):
            continue
        code = str(d.code) if d.code is not None else ""
        hint = _hint(d)
        if code in ("E102", "W920") and (m := _WRITE.match(hint)):
            out.append(_edit(uri, d, f"Write {m.group(1)}", m.group(1), preferred=True))
        elif code == "W101":
            out.append(_edit(uri, d, "Drop this ';'", "", preferred=True))
        elif _WORD.fullmatch(text_of(d.range)):
            for name in names_offered(hint) or names_offered(d.message.split("\n")[0]):
                out.append(_edit(uri, d, f"Change to '{name}'", name, preferred=False))
    return out


def _edit(uri: str, d: lsp.Diagnostic, title: str, new_text: str, preferred: bool) -> lsp.CodeAction:
    return lsp.CodeAction(
        title=title,
        kind=lsp.CodeActionKind.QuickFix,
        diagnostics=[d],
        is_preferred=preferred,
        edit=lsp.WorkspaceEdit(changes={uri: [lsp.TextEdit(d.range, new_text)]}),
    )
