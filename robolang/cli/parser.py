"""The ``robolang`` argument parser: every command's options, declared in one place.

Options stay here (as in mkdocs), so ``robolang --help`` imports no command module and none of
the simulation stack; each command's code is in :mod:`robolang.cli.commands`.
"""

from __future__ import annotations

import argparse
from typing import Any, NoReturn

from robolang import __version__
from robolang.cli.common import UsageError, positive_float

CELL_HELP = "workcell name or .toml file (default: 'default' for AL, 'rs1' for AML)"


class Parser(argparse.ArgumentParser):
    """An argparse parser whose mistakes are UsageErrors (one line, exit 2), not SystemExit."""

    def error(self, message: str) -> NoReturn:
        """Raise the mistake as a UsageError."""
        raise UsageError(f"{message} (see '{self.prog} --help')")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``robolang`` command."""
    parser = Parser(
        prog="robolang",
        description="AL and AML robot programming on real kinematics (degrees and mm on the CLI).",
    )
    parser.add_argument("--version", action="version", version=f"robolang {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser)
    for declare in (_check, _run, _repl, _model, _synth, _replay, _robots, _fk, _ik, _urdf):
        declare(sub)
    return parser


def _workcell(p: argparse.ArgumentParser, backend_help: str) -> None:
    """Where ``run`` and ``repl`` simulate: the cell, its robot, the backend and its window."""
    p.add_argument("--cell", help=CELL_HELP)
    p.add_argument("--robot", help="replace the cell's first arm by this robot model")
    p.add_argument("--backend", choices=("kinematic", "bullet"), default="bullet", help=backend_help)
    p.add_argument("--gui", action="store_true", help="bullet: open PyBullet's window (needs a display)")


def _limits(p: argparse.ArgumentParser, what: str) -> None:
    """The simulated-time limit and the PROMPT answers of ``run`` and ``repl``."""
    p.add_argument("--max-sim-time", type=positive_float, default=3600.0, metavar="S",
                   help=f"stop {what} after S seconds of simulated time (default 3600)")
    p.add_argument("--answer", action="append", metavar="TEXT",
                   help="the operator's answer to a PROMPT (repeat for several)")


def _check(sub: Any) -> None:
    p = sub.add_parser("check", help="check programs: syntax, names, types and dimensions")
    p.add_argument("files", nargs="+", metavar="FILE", help=".al or .aml program files")
    p.add_argument("--strict", action="store_true",
                   help="every variable must be declared (no declaring by first assignment)")
    p.add_argument("--json", action="store_true", help="print the diagnostics as a JSON list")
    p.add_argument("--ir", action="store_true", help="print the checked intermediate representation")
    p.add_argument("--dialect", choices=("al", "aml"), help="the language (default: from the extension)")
    p.add_argument("--allow-outside", action="store_true",
                   help="let REQUIRE reach files outside the program's folder")
    p.add_argument("--robot", help="AML: the robot whose joints the program moves (default rs1)")
    p.set_defaults(command="check")


def _run(sub: Any) -> None:
    p = sub.add_parser("run", help="run a program on a simulated workcell")
    p.add_argument("file", metavar="FILE", help=".al or .aml program file, or a .task file")
    _workcell(p, "bullet (PyBullet physics: contacts, grasping, the wrist sensor; the default) or "
                 "kinematic (exact tracking, scripted forces)")
    p.add_argument("--without", action="append", metavar="BODY",
                   help="run the cell without a body, or without a block's hole (NAME.hole)")
    p.add_argument("--dialect", choices=("al", "aml"), help="the language (default: from the extension)")
    p.add_argument("--report", metavar="OUT.json", help="write the run report (JSON, mm and degrees)")
    p.add_argument("--save", metavar="RUN.rrd",
                   help="write a rerun recording of the run (view it with: rerun RUN.rrd)")
    p.add_argument("--snapshot", metavar="OUT.png", help="bullet: a picture of the final scene")
    p.add_argument("--video", metavar="OUT.gif", help="bullet: an animated GIF of the run")
    p.add_argument("--fps", type=positive_float, default=10.0, help="frames per simulated second of --video")
    p.add_argument("--camera", nargs=3, type=float, metavar=("YAW", "PITCH", "DISTANCE"),
                   help="the pictures' camera: yaw and pitch (deg), distance (mm) from the cell's centre")
    p.add_argument("--trajectory", metavar="OUT.csv", help="write the arms' joint log (for robolang replay)")
    p.add_argument("--trace", action="store_true", help="print each executed statement with the sim time")
    p.add_argument("--quiet", action="store_true", help="no progress line on a terminal")
    p.add_argument("--tick-hz", type=positive_float, default=240.0, metavar="HZ",
                   help="control tick rate (default 240)")
    _limits(p, "a run")
    p.set_defaults(command="run")


def _repl(sub: Any) -> None:
    p = sub.add_parser("repl", help="interactive AL/AML: statements run at once; jog, teach and replay")
    p.add_argument("script", metavar="SCRIPT", nargs="?",
                   help="run this file as REPL input (meta commands allowed) instead of the terminal")
    p.add_argument("--dialect", choices=("al", "aml"), default="al", help="the language (default al)")
    _workcell(p, "bullet (PyBullet physics; the default) or kinematic (exact tracking)")
    p.add_argument("--record", metavar="FILE.rrd", help="record the session from the start (rerun)")
    p.add_argument("--keep-going", action="store_true",
                   help="a script goes on after an entry fails (exit code: the first failure's)")
    p.add_argument("--pace", type=float, metavar="X",
                   help="simulated seconds per wall second (default 1 on a terminal, 0 = as fast as "
                        "possible for piped input)")
    _limits(p, "one input")
    p.set_defaults(command="repl")


def _model(sub: Any) -> None:
    p = sub.add_parser("model", help="build a GDP solid model: volumes, faces, edges (mm)")
    p.add_argument("file", metavar="FILE.gdp", help="GDP file")
    p.add_argument("--faces", action="store_true", help="list every face: normal, centroid, area")
    p.add_argument("--json", action="store_true", help="JSON output (field names say their unit)")
    p.add_argument("--obj", metavar="DIR", help="write each solid's mesh to DIR/NAME.obj (mm)")
    p.set_defaults(command="model")


def _synth(sub: Any) -> None:
    p = sub.add_parser("synth", help="synthesise the AL program of a task-level file (.task)")
    p.add_argument("file", metavar="FILE.task", help="task file: WORLD, STATEs, ACHIEVE / PLACE")
    p.add_argument("-o", "--output", metavar="OUT.al", help="write the program there (default: stdout)")
    p.add_argument("--cell", help="use this cell instead of the task's WORLD")
    p.set_defaults(command="synth")


def _replay(sub: Any) -> None:
    p = sub.add_parser("replay", help="play a joint log (run --trajectory) back on the simulated arms")
    p.add_argument("file", metavar="FILE.csv", help="a joint log written by robolang run --trajectory")
    p.add_argument("--cell", default="default", help="the workcell it was recorded in (default: default)")
    p.add_argument("--backend", choices=("kinematic", "bullet"), default="bullet")
    p.add_argument("--save", metavar="RUN.rrd", help="write a rerun recording of the replay")
    p.add_argument("--trajectory", metavar="OUT.csv", help="write the replay's own joint log")
    p.add_argument("--report", metavar="OUT.json", help="write the report")
    p.set_defaults(command="replay")


def _robots(sub: Any) -> None:
    p = sub.add_parser("robots", help="list the robot models")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(command="robots")


def _fk(sub: Any) -> None:
    p = sub.add_parser("fk", help="forward kinematics: print 0Tn for joint values Q1..Qn")
    p.add_argument("robot", help="model name or a model .toml file")
    p.add_argument("q", nargs="*", metavar="Q", help="joint values (deg; mm for prismatic)")
    p.add_argument("--frames", action="store_true", help="print every 0Ti")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--allow-out-of-range", action="store_true",
                   help="warn instead of failing on values outside the joint ranges")
    p.set_defaults(command="fk")


def _ik(sub: Any) -> None:
    p = sub.add_parser("ik", help="inverse kinematics: joint values for a tool pose (mm, deg)")
    p.add_argument("robot", help="model name or a model .toml file")
    target = p.add_mutually_exclusive_group(required=True)
    target.add_argument("--matrix", nargs=16, metavar="M",
                        help="the 4x4 tool pose, row-major, translation in mm")
    target.add_argument("--pose", nargs=6, metavar=("X", "Y", "Z", "ROLL", "PITCH", "YAW"),
                        help="position (mm) and roll-pitch-yaw (deg; roll about z, as the course)")
    target.add_argument("--euler", nargs=6, metavar=("X", "Y", "Z", "PHI", "THETA", "PSI"),
                        help="position (mm) and Euler ZYZ angles (deg)")
    p.add_argument("--config", help="indicators, e.g. LEFTY,ABOVE,NOFLIP (any subset)")
    p.add_argument("--near", nargs="+", metavar="Q",
                   help="the current joint values (deg; mm for prismatic): pick the nearest")
    p.add_argument("--all", action="store_true", help="list every solution")
    p.add_argument("--position-only", action="store_true", help="ignore the orientation")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(command="ik")


def _urdf(sub: Any) -> None:
    p = sub.add_parser("urdf", help="print the URDF generated from the DH table")
    p.add_argument("robot", help="model name or a model .toml file")
    p.add_argument("-o", "--output", help="write to this file instead of stdout")
    p.set_defaults(command="urdf")
