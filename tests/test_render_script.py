"""The docs' picture script still renders (headless PyBullet TinyRenderer) a real PNG."""

import struct
import subprocess
import sys
import zlib
from pathlib import Path

from tests.conftest import REPO


def test_render_one_robot(tmp_path: Path) -> None:
    proc = subprocess.run(
        [sys.executable, str(REPO / "docs" / "scripts" / "render_robots.py"), "--out",
         str(tmp_path), "planar2"], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    data = (tmp_path / "planar2.png").read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = struct.unpack(">II", data[16:24])
    assert (width, height) == (640, 480)
    # a picture, not an empty frame: decode the (single, filter-type-0 or any) IDAT rows and
    # count the colours
    idat = data[data.index(b"IDAT") + 4 : data.index(b"IEND") - 8]
    raw = zlib.decompress(idat)
    stride = 1 + width * 3
    pixels = {raw[i * stride + 1 + 3 * x : i * stride + 4 + 3 * x]
              for i in range(0, height, 8) for x in range(0, width, 8)}
    assert len(pixels) > 20


def test_render_runs_writes_the_docs_pictures(tmp_path: Path) -> None:
    proc = subprocess.run(
        [sys.executable, str(REPO / "docs" / "scripts" / "render_runs.py"), "--out", str(tmp_path),
         "--no-video"], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    for name in ("tornillo_end.png", "peg_in_hole_end.png"):
        data = (tmp_path / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 3000
