"""``robolang model FILE.gdp``: a GDP model's solids — volumes, faces, edges, bounds (mm), OBJ meshes."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

from robolang.app.errors import EXIT_OK, EXIT_PROGRAM_ERROR
from robolang.app.outputs import write_output
from robolang.cli.common import UsageError

if TYPE_CHECKING:
    from robolang.gdp.solids import Solid
    from robolang.source import SourceFile


def run(args: argparse.Namespace) -> int:
    """Build the model; print its solids (or JSON); write each solid's OBJ under ``--obj DIR``."""
    from robolang.diagnostics import RobolangError, render_all
    from robolang.gdp.gdp import build

    source = _read(args.file)
    if args.obj is not None and not Path(args.obj).is_dir():
        raise UsageError(f"--obj {args.obj}: no such folder")
    try:
        model = build(source)
    except RobolangError as exc:
        print(render_all(exc.diagnostics, {source.name: source}), file=sys.stderr)
        print(f"{args.file}: {len(exc.diagnostics)} error; no model", file=sys.stderr)
        return EXIT_PROGRAM_ERROR
    doc: dict[str, Any] = {"file": args.file, "length_unit": "mm", "solids": []}
    lines: list[str] = []
    for name, solid in model.solids.items():
        doc["solids"].append(_solid(args, name, solid, lines))
    if args.json:
        print(json.dumps(doc, indent=2, ensure_ascii=False))
        return EXIT_OK
    procs = f"; procedures: {', '.join(model.procedures)}" if model.procedures else ""
    count = len(model.solids)
    print(f"{args.file}: {count} solid{'' if count == 1 else 's'}{procs}")
    for line in lines:
        print(line)
    return EXIT_OK


def _read(name: str) -> SourceFile:
    from robolang.source import SourceFile

    path = Path(name)
    if path.is_dir():
        raise UsageError(f"cannot read {name}: it is a folder")
    try:
        return SourceFile.read(path, name)
    except FileNotFoundError:
        raise UsageError(f"cannot read {name}: no such file") from None
    except UnicodeDecodeError as exc:
        raise UsageError(f"cannot read {name}: it is not UTF-8 text ({exc.reason})") from None
    except OSError as exc:
        raise UsageError(f"cannot read {name}: {exc.strerror or exc}") from None


def _solid(args: argparse.Namespace, name: str, solid: Solid, lines: list[str]) -> dict[str, Any]:
    """One solid's JSON entry; its text lines are appended to ``lines``."""
    from robolang.gdp.brep import brep
    from robolang.gdp.solids import obj_text

    rep = brep(solid, name)
    lo, hi = (v * 1000 for v in solid.bounds())
    entry: dict[str, Any] = {
        "name": name, "volume_mm3": round(solid.volume * 1e9, 4),
        "surface_area_mm2": round(solid.surface_area * 1e6, 4),
        "bounds_mm": [[round(float(v), 4) for v in lo], [round(float(v), 4) for v in hi]],
        "faces": len(rep.faces), "edges": len(rep.edges), "vertices": len(rep.vertices),
    }
    lines.append(f"<<{name}>>  volume {solid.volume * 1e9:.1f} mm³, "
                 f"area {solid.surface_area * 1e6:.1f} mm², "
                 f"{len(rep.faces)} faces, {len(rep.edges)} edges, {len(rep.vertices)} vertices; "
                 f"x {lo[0]:.1f}…{hi[0]:.1f} y {lo[1]:.1f}…{hi[1]:.1f} z {lo[2]:.1f}…{hi[2]:.1f} mm")
    if args.faces:
        entry["face_list"] = [_face(rep, face, lines) for face in rep.faces.values()]
    if args.obj is not None:
        out = Path(args.obj) / f"{name}.obj"
        verts, tris, _, _ = solid.mesh()
        comment = f"{name} from {args.file} (robolang model), millimetres"
        write_output(str(out), obj_text(verts * 1000, tris, comment), "--obj")
        entry["obj"] = str(out)
    return entry


def _num(v: float, digits: int) -> str:
    text = f"{v:.{digits}f}"
    return text[1:] if text.startswith("-") and float(text) == 0 else text


def _face(rep: Any, face: Any, lines: list[str]) -> dict[str, Any]:
    """One face's JSON entry and its text line."""
    n, c = face.normal, face.centroid * 1000
    merged = f" (with {', '.join(face.merged)})" if face.merged else ""
    lines.append(f"  {face.name:<16} normal ({', '.join(_num(v, 3) for v in n)})  "
                 f"centroid ({', '.join(_num(v, 2) for v in c)}) mm  "
                 f"area {face.area * 1e6:.2f} mm²{merged}")
    return {"name": face.name, "normal": [round(float(v), 6) for v in n],
            "centroid_mm": [round(float(v), 4) for v in c], "area_mm2": round(face.area * 1e6, 4),
            "adjacent": rep.adjacent(face.name), "merged": list(face.merged)}
