"""Reading a recording back (for tests and notebooks), through rerun's own ``.rrd`` reader.

``read(path)`` gives a :class:`Recording`: its entity paths, any series entity as arrays over
``sim_time`` (e.g. ``/series/barm/q_actual``), and any text log as ``(time, text)`` pairs.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from robolang.spatial.types import FloatArray


@dataclass
class Recording:
    """The chunks of one ``.rrd`` file, grouped by entity path."""

    path: Path
    chunks: dict[str, list[object]] = field(default_factory=dict)

    @property
    def entities(self) -> list[str]:
        """Every entity path in the recording."""
        return sorted(self.chunks)

    def _rows(self, entity: str, column: str) -> tuple[list[int], list[object]]:
        import pyarrow as pa

        times: list[int] = []
        values: list[object] = []
        for chunk in self.chunks.get(entity, []):
            batch = chunk.to_record_batch()  # type: ignore[attr-defined]
            if column not in batch.schema.names or "sim_time" not in batch.schema.names:
                continue
            times += batch.column("sim_time").cast(pa.int64()).to_pylist()
            values += batch.column(column).to_pylist()
        order = sorted(range(len(times)), key=times.__getitem__)
        return [times[i] for i in order], [values[i] for i in order]

    def series(self, entity: str) -> tuple[FloatArray, FloatArray]:
        """``(t, values)``: seconds of sim time (N,) and the scalars (N, k) of a series entity."""
        times, values = self._rows(entity, "Scalars:scalars")
        return np.array(times, dtype=float) / 1e9, np.array(values, dtype=float)

    def texts(self, entity: str) -> list[tuple[float, str]]:
        """``(t, text)`` of a text-log entity, in time order."""
        times, values = self._rows(entity, "TextLog:text")
        return [(t / 1e9, str(v[0] if isinstance(v, list) else v))
                for t, v in zip(times, values, strict=True)]


def read(path: str | Path) -> Recording:
    """Open a recording written by ``robolang run --save``."""
    import rerun as rr

    reader = rr.chunk.RrdReader(str(path))
    out = Recording(Path(path))
    for chunk in reader.stream().to_chunks():
        out.chunks.setdefault(str(chunk.entity_path), []).append(chunk)
    return out
