"""Run one fuzz case in a fresh folder and classify it: ok, expected-failure or BUG (with why).

A BUG is anything a user must never see: exit 70 or "internal error", a Python traceback, a
signal, a hang (timeout), an exit code robolang does not document, a failure without a message,
a ``--report`` file missing or not strict JSON (NaN and Infinity are not JSON).
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import re
import shlex
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from types import FrameType

from tests.fuzz.mutate import REPO, Case

OK = "ok"
EXPECTED = "expected-failure"
BUG = "BUG"
#: 0 ok, 1 check errors, 2 bad argument or input file, 3 run-time error / no IK solution,
#: 74 an output file could not be written (docs/pages/cli.md)
DOCUMENTED_EXITS = (0, 1, 2, 3, 74)


@dataclass(frozen=True)
class Outcome:
    """What one case did and how it is classified."""

    case: Case
    argv: tuple[str, ...]  # the real arguments (the folder filled in)
    returncode: int | None  # None: it timed out
    stdout: str
    stderr: str
    seconds: float
    verdict: str  # OK, EXPECTED or BUG
    why: str  # for a BUG: the reason ("exit 70", "traceback", "timeout", ...)

    @property
    def command(self) -> str:
        """A shell line that reproduces the case from the case's folder."""
        return shlex.join(["python", "-m", "robolang", *self.argv])

    def signature(self) -> str:
        """The BUG's kind without what varies between cases (paths, numbers): for grouping."""
        return signature(self)


class _Timeout(BaseException):
    """The in-process case ran out of time."""


def _fill(argv: tuple[str, ...], folder: Path) -> tuple[str, ...]:
    return tuple(a.replace("{dir}", str(folder)) for a in argv)


def write_files(case: Case, folder: Path) -> None:
    """The case's files, written into ``folder``."""
    for rel, data in case.files:
        path = folder / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        if rel.endswith("/keep"):  # a folder the case needs (a folder where a file is expected)
            continue
        path.write_bytes(data)


def _in_process(argv: tuple[str, ...], timeout: float) -> tuple[int | None, str, str]:
    from robolang.cli import main

    out, err = io.StringIO(), io.StringIO()
    alarm = hasattr(signal, "SIGALRM") and _main_thread()

    def expire(_signum: int, _frame: FrameType | None) -> None:
        raise _Timeout

    previous = signal.signal(signal.SIGALRM, expire) if alarm else None
    if alarm:
        signal.setitimer(signal.ITIMER_REAL, timeout)
    code: int | None
    debug = os.environ.get("ROBOLANG_DEBUG")
    os.environ["ROBOLANG_DEBUG"] = "1"  # an internal error prints its traceback: where the bug is
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = main(list(argv))
    except _Timeout:
        code = None
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else 1
        err.write(f"\n[harness] SystemExit({exc.code!r}) escaped robolang.cli.main\n")
    except BaseException as exc:  # an escaped exception is what a user would see as a traceback
        import traceback

        code = 1
        err.write("".join(traceback.format_exception(exc)))
    finally:
        if alarm:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, previous)
        if debug is None:
            os.environ.pop("ROBOLANG_DEBUG", None)
        else:
            os.environ["ROBOLANG_DEBUG"] = debug
    return code, out.getvalue(), err.getvalue()


def _main_thread() -> bool:
    import threading

    return threading.current_thread() is threading.main_thread()


def _subprocess(argv: tuple[str, ...], folder: Path, timeout: float) -> tuple[int | None, str, str]:
    # ROBOLANG_DEBUG: an internal error prints its traceback, which says where the bug is
    env = {**os.environ, "PYTHONPATH": str(REPO), "PYTHONFAULTHANDLER": "1", "ROBOLANG_DEBUG": "1"}
    try:
        proc = subprocess.run([sys.executable, "-m", "robolang", *argv], capture_output=True, timeout=timeout,
                              cwd=folder, env=env, stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired as exc:
        return None, _decode(exc.stdout), _decode(exc.stderr)
    return proc.returncode, _decode(proc.stdout), _decode(proc.stderr)


def _decode(data: bytes | str | None) -> str:
    if data is None:
        return ""
    return data if isinstance(data, str) else data.decode("utf-8", "replace")


def _reject_constant(name: str) -> object:
    raise ValueError(f"{name} is not JSON")


def strict_json_error(text: str) -> str | None:
    """Why ``text`` is not strict JSON (None when it is)."""
    try:
        json.loads(text, parse_constant=_reject_constant)
    except ValueError as exc:
        return str(exc)[:200]
    return None


def _report_problem(case: Case, folder: Path, code: int | None) -> str | None:
    if case.report is None or code is None:
        return None
    path = folder / case.report
    if not path.is_file():
        return f"no --report file (exit {code})"
    why = strict_json_error(path.read_text(encoding="utf-8", errors="replace"))
    return f"--report is not strict JSON: {why}" if why else None


def classify(case: Case, code: int | None, stdout: str, stderr: str, folder: Path) -> tuple[str, str]:
    """(verdict, why) of one finished case."""
    if code is None:
        return BUG, f"timeout after {case.timeout:g} s (a hang)"
    if code < 0:
        return BUG, f"killed by signal {-code}"
    if code == 70 or "internal error" in stderr:
        return BUG, "internal error (exit 70)" if code == 70 else f"'internal error' with exit {code}"
    if "Traceback (most recent call last)" in stdout + stderr or "[harness]" in stderr:
        return BUG, f"Python traceback (exit {code})"
    if "Fatal Python error" in stderr:
        return BUG, f"fatal Python error (exit {code})"
    if code not in DOCUMENTED_EXITS:
        return BUG, f"undocumented exit code {code}"
    report = _report_problem(case, folder, code)
    if report is not None:
        return BUG, report
    # --json prints its diagnostics on stdout; ik prints "no solution" and why on stdout
    said = stderr.strip() or (("--json" in case.argv or case.argv[:1] == ("ik",)) and stdout.strip())
    if code != 0 and not said:
        return BUG, f"exit {code} without a message on stderr"
    if case.expect and code not in case.expect:
        return BUG, f"exit {code}, expected {' or '.join(map(str, case.expect))}"
    return (OK, "") if code == 0 else (EXPECTED, "")


def run_case(case: Case, folder: Path) -> Outcome:
    """Write the case's files into ``folder`` (fresh, empty), run it there and classify it."""
    folder.mkdir(parents=True, exist_ok=True)
    write_files(case, folder)
    argv = _fill(case.argv, folder)
    started = time.monotonic()
    if case.mode == "inprocess":
        previous = os.getcwd()
        os.chdir(folder)
        try:
            code, out, err = _in_process(argv, case.timeout)
        finally:
            os.chdir(previous)
    else:
        code, out, err = _subprocess(argv, folder, case.timeout)
    seconds = time.monotonic() - started
    verdict, why = classify(case, code, out, err, folder)
    return Outcome(case, argv, code, out, err, seconds, verdict, why)


# ------------------------------------------------------------------------------ reporting


def _last_traceback_line(text: str) -> str:
    lines = [line for line in text.splitlines() if line.strip()]
    for k in range(len(lines) - 1, -1, -1):
        if re.match(r"^[A-Za-z_][\w.]*(Error|Exception|Exit|Interrupt|Warning)\b", lines[k]):
            frames = [line.strip() for line in lines[:k] if line.strip().startswith('File "')]
            ours = [f for f in frames if "/robolang/" in f] or frames
            m = re.search(r'File ".*?(\w+/\w+\.py)", line \d+, in (\w+)', ours[-1]) if ours else None
            return f"{lines[k][:120]} @ {m.group(1)}:{m.group(2)}" if m else lines[k][:120]
    return lines[-1][:120] if lines else ""


def _generic(text: str) -> str:
    text = re.sub(r"(/[^\s:'\"]+)+", "PATH", text)
    text = re.sub(r"'[^']{30,}'", "'…'", text)
    text = re.sub(r"\d+(\.\d+)?([eE][-+]?\d+)?", "N", text)
    return text[:160]


def signature(outcome: Outcome) -> str:
    """Command + reason + the message's gist, without paths and numbers."""
    command = outcome.argv[0] if outcome.argv else "?"
    reason = re.sub(r"\d+(\.\d+)?", "N", outcome.why) if "exit" in outcome.why else outcome.why
    text = outcome.stderr
    if "Traceback (most recent call last)" in text:
        gist = _last_traceback_line(text)
    else:
        lines = [line for line in text.splitlines() if "internal error" in line] or \
            [line for line in text.splitlines() if line.strip()]
        gist = lines[0] if lines else ""
    return f"{command} | {reason} | {_generic(gist)}"


def save_reproduction(outcome: Outcome, folder: Path) -> Path:
    """The case's files, its command line and its output, in ``folder`` (for a bug report)."""
    folder.mkdir(parents=True, exist_ok=True)
    write_files(outcome.case, folder)
    argv = _fill(outcome.case.argv, folder)
    (folder / "command.sh").write_text(
        f"# {outcome.case.label}\n# {outcome.why}\ncd {shlex.quote(str(folder))} && "
        f"PYTHONPATH={shlex.quote(str(REPO))} {shlex.join([sys.executable, '-m', 'robolang', *argv])}\n",
        encoding="utf-8", errors="surrogateescape")  # an argument may be a file name that is not UTF-8
    (folder / "stderr.txt").write_text(outcome.stderr, encoding="utf-8", errors="replace")
    (folder / "stdout.txt").write_text(outcome.stdout[-20_000:], encoding="utf-8", errors="replace")
    return folder


def describe(outcome: Outcome, saved: Path | None = None) -> str:
    """A few lines about a BUG: what, why, how to reproduce, the start of stderr."""
    head = "\n    ".join(outcome.stderr.strip().splitlines()[-6:])[:1200]
    where = f"\n  files: {saved}" if saved else ""
    return (f"- {outcome.case.kind} {outcome.case.label}\n  why: {outcome.why}{where}\n"
            f"  command: {outcome.command}\n  stderr:\n    {head}")


def run_batch(cases: list[Case], root: Path, workers: int = 2) -> list[Outcome]:
    """Every case in its own folder under ``root``.

    Subprocess cases run on ``workers`` threads while the in-process ones run here, in the main
    thread (their timeout is a SIGALRM).
    """
    from concurrent.futures import ThreadPoolExecutor

    folders = {i: root / f"case{i:04d}" for i in range(len(cases))}
    results: dict[int, Outcome] = {}
    with ThreadPoolExecutor(max_workers=workers) as pool:
        futures = {i: pool.submit(run_case, c, folders[i])
                   for i, c in enumerate(cases) if c.mode != "inprocess"}
        for i, c in enumerate(cases):
            if c.mode == "inprocess":
                results[i] = run_case(c, folders[i])
        for i, future in futures.items():
            results[i] = future.result()
    return [results[i] for i in range(len(cases))]


def bug_report(outcomes: list[Outcome], save_to: Path | None = None, shown: int | None = None) -> str:
    """The BUG outcomes grouped by signature, each with its reproduction.

    Every BUG case's files are saved under ``save_to``; ``shown`` cases per group are described
    (all by default).
    """
    groups: dict[str, list[Outcome]] = {}
    for o in outcomes:
        if o.verdict == BUG:
            groups.setdefault(o.signature(), []).append(o)
    parts = []
    n = 0
    for sig, members in sorted(groups.items(), key=lambda kv: -len(kv[1])):
        parts.append(f"== {len(members)} × {sig}")
        for k, o in enumerate(members):
            saved = save_reproduction(o, save_to / f"bug{n:04d}") if save_to is not None else None
            n += 1
            if shown is None or k < shown:
                parts.append(describe(o, saved))
        if shown is not None and len(members) > shown:
            parts.append(f"  (and {len(members) - shown} more like it, saved too)")
    return "\n".join(parts)
