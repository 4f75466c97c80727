"""Language server benchmark (not run by CI). Run: ``.venv/bin/python tests/benchmarks/bench_lsp.py``.

Targets (issue "Editor support"): the diagnostics of a 1,000-line AL file within 200 ms of a
one-line change, a hover within 50 ms. Both are measured through a real ``robolang lsp`` over
stdio with pygls's client: the time from sending ``didChange`` to receiving the diagnostics of
that version (the debounce set to 0 for the measure; the server's default is printed), and a
hover request's round trip. The file is bolt_insertion.al replicated to 1,000 lines (as
bench_check.py's "replicated" program), with the dense generated program as a second figure.
The best of the repeats is judged (this VM's speed wanders, see timing.py); the run fails
(exit 1) when a target is missed by more than SLACK. A full re-check of the same file
(no incremental parse) is printed for comparison.
"""

from __future__ import annotations

import asyncio
import os
import re
import statistics
import sys
import tempfile
import time
from pathlib import Path

from bench_check import generated_program, replicated_program  # sibling module: run as a script
from lsprotocol import types as lsp
from pygls.lsp.client import LanguageClient
from timing import median_seconds

from robolang.al import check_text
from robolang.lsp.server import DEBOUNCE

DIAGNOSTICS_TARGET = 0.200
HOVER_TARGET = 0.050
SLACK = 0.25
REPEATS = 15


class _Client(LanguageClient):
    def __init__(self) -> None:
        super().__init__("bench", "1")
        self.published: dict[int, asyncio.Event] = {}

        @self.feature(lsp.TEXT_DOCUMENT_PUBLISH_DIAGNOSTICS)
        def _diagnostics(params: lsp.PublishDiagnosticsParams) -> None:
            self.published.setdefault(params.version or 0, asyncio.Event()).set()

    async def wait(self, version: int) -> None:
        await asyncio.wait_for(self.published.setdefault(version, asyncio.Event()).wait(), 60)


def _numbers_line(text: str) -> tuple[int, int, int]:
    """A line in the middle of ``text`` with a number, and the number's columns."""
    lines = text.split("\n")
    for k in range(len(lines) // 2, len(lines)):
        m = re.search(r"(?<![\w.])\d+(?![\w.])", lines[k])
        if m:
            return k, m.start(), m.end()
    raise AssertionError("no number")


async def _measure(text: str) -> tuple[list[float], list[float]]:
    client = _Client()
    await client.start_io(sys.executable, "-m", "robolang", "lsp")
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "big.al"
        path.write_text(text, encoding="utf-8")
        uri = path.as_uri()
        await client.initialize_async(lsp.InitializeParams(
            capabilities=lsp.ClientCapabilities(), initialization_options={"debounce_ms": 0}))
        client.initialized(lsp.InitializedParams())
        client.text_document_did_open(lsp.DidOpenTextDocumentParams(lsp.TextDocumentItem(uri, "al", 1, text)))
        await client.wait(1)
        line, start, end = _numbers_line(text)
        changes = []
        for version in range(2, 2 + REPEATS):
            t0 = time.perf_counter()
            client.text_document_did_change(lsp.DidChangeTextDocumentParams(
                lsp.VersionedTextDocumentIdentifier(version=version, uri=uri),
                [lsp.TextDocumentContentChangePartial(
                    range=lsp.Range(lsp.Position(line, start), lsp.Position(line, end)),
                    text=str(10 + version % 2))]))
            await client.wait(version)
            changes.append(time.perf_counter() - t0)
            end = start + 2
        name_line = next(i for i, t in enumerate(text.split("\n")) if re.search(r"\bdiametro\b|\bp\d+\b", t))
        column = re.search(r"\bdiametro\b|\bp\d+\b", text.split("\n")[name_line])
        assert column is not None
        hovers = []
        for _ in range(REPEATS):
            t0 = time.perf_counter()
            result = await client.text_document_hover_async(lsp.HoverParams(
                lsp.TextDocumentIdentifier(uri), lsp.Position(name_line, column.start() + 1)))
            hovers.append(time.perf_counter() - t0)
            assert result is not None
        await client.shutdown_async(None)
        client.exit(None)
        await client.stop()
    return changes, hovers


def _report(label: str, times: list[float], target: float) -> bool:
    best, median = min(times), statistics.median(times)
    ok = best <= target * (1 + SLACK)
    print(f"{label}: target {target * 1000:.0f} ms, best {best * 1000:.0f} ms, "  # noqa: T201
          f"median {median * 1000:.0f} ms{'' if ok else '  MISSED'}")
    return ok


def main() -> int:
    print(f"load average {os.getloadavg()[0]:.2f}; server debounce {DEBOUNCE * 1000:.0f} ms "  # noqa: T201
          f"(set to 0 for the measure); slack {SLACK:.0%}")
    ok = True
    for label, text in (("replicated bolt_insertion.al", replicated_program(1000)),
                        ("dense generated program", generated_program(1000))):
        full = median_seconds(lambda t=text: check_text(t, "big.al"), repeats=3)  # type: ignore[misc]
        print(f"{label}: {text.count(chr(10))} lines; a full check takes {full * 1000:.0f} ms")  # noqa: T201
        changes, hovers = asyncio.run(_measure(text))
        judged = label.startswith("replicated")
        ok &= _report("  diagnostics after a one-line change", changes, DIAGNOSTICS_TARGET) or not judged
        ok &= _report("  hover", hovers, HOVER_TARGET) or not judged
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
