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
    for declare in (_check, _run, _repl, _model, _synth, _replay, _sweep, _lsp, _robots, _fk, _ik,
                    _urdf):
        declare(sub)
    return parser


def _command(sub: Any, name: str, text: str) -> argparse.ArgumentParser:
    """The parser of the command ``name`` (``args.command`` is then ``name``)."""
    p: argparse.ArgumentParser = sub.add_parser(name, help=text)
    p.set_defaults(command=name)
    return p


def _switch(p: argparse.ArgumentParser, option: str, text: str) -> None:
    """An on/off option (``--json``, ``--quiet``…): absent is off."""
    p.add_argument(option, action="store_true", help=text)


def _robot_model(p: argparse.ArgumentParser) -> None:
    """The positional robot of ``fk``, ``ik`` and ``urdf``."""
    p.add_argument("robot", help="model name or a model .toml file")


def _dialect(p: argparse.ArgumentParser, default: str | None = None,
             text: str = "the language (default: from the extension)") -> None:
    """Which language a program file is in."""
    p.add_argument("--dialect", choices=("al", "aml"), default=default, help=text)


def _workcell(p: argparse.ArgumentParser, backend_help: str) -> None:
    """Where ``run`` and ``repl`` simulate: the cell, its robot, the backend and its window."""
    p.add_argument("--cell", help=CELL_HELP)
    p.add_argument("--robot", help="replace the cell's first arm by this robot model")
    p.add_argument("--backend", choices=("kinematic", "bullet"), default="bullet", help=backend_help)
    _switch(p, "--gui", "bullet: open PyBullet's window (needs a display)")


def _limits(p: argparse.ArgumentParser, what: str) -> None:
    """The simulated-time limit and the PROMPT answers of ``run`` and ``repl``."""
    p.add_argument("--max-sim-time", type=positive_float, default=3600.0, metavar="S",
                   help=f"stop {what} after S seconds of simulated time (default 3600)")
    p.add_argument("--answer", action="append", metavar="TEXT",
                   help="the operator's answer to a PROMPT (repeat for several)")


def _check(sub: Any) -> None:
    p = _command(sub, "check", "check programs: syntax, names, types and dimensions")
    p.add_argument("files", nargs="+", metavar="FILE", help=".al or .aml program files")
    _switch(p, "--strict",
            "every variable must be declared (no declaring by first assignment)")
    _switch(p, "--json", "print the diagnostics as a JSON list")
    _switch(p, "--ir", "print the checked intermediate representation")
    _dialect(p)
    _switch(p, "--allow-outside",
            "let REQUIRE reach files outside the program's folder")
    p.add_argument("--robot", help="AML: the robot whose joints the program moves (default rs1)")


def _run(sub: Any) -> None:
    p = _command(sub, "run", "run a program on a simulated workcell")
    p.add_argument("file", metavar="FILE", help=".al or .aml program file, or a .task file")
    _workcell(p, "bullet (PyBullet physics: contacts, grasping, the wrist sensor; the default) or "
                 "kinematic (exact tracking, scripted forces)")
    p.add_argument("--without", action="append", metavar="BODY",
                   help="run the cell without a body, or without a block's hole (NAME.hole)")
    _dialect(p)
    p.add_argument("--report", metavar="OUT.json", help="write the run report (JSON, mm and degrees)")
    p.add_argument("--save", metavar="RUN.rrd",
                   help="write a rerun recording of the run (view it with: rerun RUN.rrd)")
    p.add_argument("--snapshot", metavar="OUT.png", help="bullet: a picture of the final scene")
    p.add_argument("--video", metavar="OUT.gif", help="bullet: an animated GIF of the run")
    p.add_argument("--fps", type=positive_float, default=10.0, help="frames per simulated second of --video")
    p.add_argument("--camera", nargs=3, type=float, metavar=("YAW", "PITCH", "DISTANCE"),
                   help="the pictures' camera: yaw and pitch (deg), distance (mm) from the cell's centre")
    p.add_argument("--trajectory", metavar="OUT.csv", help="write the arms' joint log (for robolang replay)")
    _switch(p, "--trace", "print each executed statement with the sim time")
    _switch(p, "--quiet", "no progress line on a terminal")
    p.add_argument("--tick-hz", type=positive_float, default=240.0, metavar="HZ",
                   help="control tick rate (default 240)")
    _limits(p, "a run")


def _repl(sub: Any) -> None:
    p = _command(sub, "repl", "interactive AL/AML: statements run at once; jog, teach and replay")
    p.add_argument("script", metavar="SCRIPT", nargs="?",
                   help="run this file as REPL input (meta commands allowed) instead of the terminal")
    _dialect(p, "al", "the language (default al)")
    _workcell(p, "bullet (PyBullet physics; the default) or kinematic (exact tracking)")
    p.add_argument("--record", metavar="FILE.rrd", help="record the session from the start (rerun)")
    _switch(p, "--keep-going",
            "a script goes on after an entry fails (exit code: the first failure's)")
    p.add_argument("--pace", type=float, metavar="X",
                   help="simulated seconds per wall second (default 1 on a terminal, 0 = as fast as "
                        "possible for piped input)")
    _limits(p, "one input")


def _model(sub: Any) -> None:
    p = _command(sub, "model", "build a GDP solid model: volumes, faces, edges (mm)")
    p.add_argument("file", metavar="FILE.gdp", help="GDP file")
    _switch(p, "--faces", "list every face: normal, centroid, area")
    _switch(p, "--json", "JSON output (field names say their unit)")
    p.add_argument("--obj", metavar="DIR", help="write each solid's mesh to DIR/NAME.obj (mm)")


def _synth(sub: Any) -> None:
    p = _command(sub, "synth", "synthesise the AL program of a task-level file (.task)")
    p.add_argument("file", metavar="FILE.task", help="task file: WORLD, STATEs, ACHIEVE / PLACE")
    p.add_argument("-o", "--output", metavar="OUT.al", help="write the program there (default: stdout)")
    p.add_argument("--cell", help="use this cell instead of the task's WORLD")


def _replay(sub: Any) -> None:
    p = _command(sub, "replay", "play a joint log (run --trajectory) back on the simulated arms")
    p.add_argument("file", metavar="FILE.csv", help="a joint log written by robolang run --trajectory")
    p.add_argument("--cell", default="default", help="the workcell it was recorded in (default: default)")
    p.add_argument("--backend", choices=("kinematic", "bullet"), default="bullet")
    p.add_argument("--save", metavar="RUN.rrd", help="write a rerun recording of the replay")
    p.add_argument("--trajectory", metavar="OUT.csv", help="write the replay's own joint log")
    p.add_argument("--report", metavar="OUT.json", help="write the report")


def _sweep(sub: Any) -> None:
    p = _command(sub, "sweep", "run a program many times over cell and program variations (Dask)")
    p.add_argument("file", metavar="FILE", nargs="?",
                   help=".al, .aml or .task program, or a sweep file (.toml) that says the whole study")
    p.add_argument("--cell", help=CELL_HELP + "; a task's WORLD by default")
    # the study's options default to None: with a sweep file, those given here override the file's
    p.add_argument("--backend", choices=("kinematic", "bullet"), default=None,
                   help="the backend of every run (default bullet)")
    p.add_argument("--vary", action="append", metavar="NAME=SPEC",
                   help="a cell path (bloque.at.x, tornillo.mass) or a program constant and its values: "
                        "FROM:TO:STEP, a list A,B,C, or normal(MEAN, SD) / uniform(LO, HI) with --samples "
                        "(user units: -3mm:3mm:1mm; coordinates are offsets from the cell's)")
    p.add_argument("--set", action="append", metavar="NAME=VALUE",
                   help="a program constant fixed for every run (a top-level variable the program assigns)")
    p.add_argument("--samples", type=int, metavar="N",
                   help="Monte Carlo: N draws of the distributions at each grid point")
    p.add_argument("--seed", type=int, default=None, help="the random seed of --samples (default 0)")
    p.add_argument("--programs", metavar="GLOB", help="run every program matching GLOB (e.g. students/*.al)")
    p.add_argument("--measure", action="append", metavar="FIELD",
                   help="a report figure to tabulate (e.g. objects.tornillo.position_mm.z, sim_time_s, "
                        "final.peak_force_N, arms.barm.joints.0, print.1 (the first PRINT's number), "
                        "printed)")
    p.add_argument("--require", action="append", metavar="FIELD=LOW:HIGH",
                   help="an ok run whose FIELD is outside LOW..HIGH is 'unmet' "
                        "(e.g. objects.tornillo.position_mm.z=62mm:65mm)")
    p.add_argument("--workers", type=int, metavar="K", help="local worker processes (default: one per core)")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="send the runs to this Dask scheduler (tcp://host:8786) instead of a local cluster")
    p.add_argument("--out", metavar="DIR",
                   help="write results.parquet, results.csv and the pictures here (default: STEM-sweep)")
    _switch(p, "--resume", "continue the sweep in --out without redoing its finished runs")
    _switch(p, "--quiet", "no progress bar")
    _switch(p, "--json", "print the summary as JSON")
    _dialect(p)
    p.add_argument("--max-sim-time", type=positive_float, default=None, metavar="S",
                   help="stop each run after S seconds of simulated time (default 3600)")


def _lsp(sub: Any) -> None:
    p = _command(sub, "lsp", "the language server for editors (LSP over stdio)")
    p.add_argument("--tcp", type=int, metavar="PORT", help="listen on this TCP port of localhost instead")
    p.add_argument("--cell", help="the cell whose frames files are checked against, unless a file names one")


def _robots(sub: Any) -> None:
    p = _command(sub, "robots", "list the robot models")
    _switch(p, "--json", "print JSON")


def _fk(sub: Any) -> None:
    p = _command(sub, "fk", "forward kinematics: print 0Tn for joint values Q1..Qn")
    _robot_model(p)
    p.add_argument("q", nargs="*", metavar="Q", help="joint values (deg; mm for prismatic)")
    _switch(p, "--frames", "print every 0Ti")
    _switch(p, "--json", "print JSON")
    _switch(p, "--allow-out-of-range",
            "warn instead of failing on values outside the joint ranges")


def _ik(sub: Any) -> None:
    p = _command(sub, "ik", "inverse kinematics: joint values for a tool pose (mm, deg)")
    _robot_model(p)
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
    _switch(p, "--all", "list every solution")
    _switch(p, "--position-only", "ignore the orientation")
    _switch(p, "--json", "print JSON")


def _urdf(sub: Any) -> None:
    p = _command(sub, "urdf", "print the URDF generated from the DH table")
    _robot_model(p)
    p.add_argument("-o", "--output", help="write to this file instead of stdout")
