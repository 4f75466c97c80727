"""Documentation cannot rot: the site builds strictly and every code block in it runs.

* ``python`` blocks of a page run in order in one namespace;
* ``console`` blocks: each ``$ robolang …`` line runs as a subprocess; the lines after it, up
  to the next ``$``, are its expected stdout+stderr, and an optional last ``[exit N]`` line
  is its expected exit code (default 0); ```` ```console approx=0.1 ```` lets every number
  differ by that fraction (PyBullet runs, which agree across CPUs only to a tolerance);
* ``toml`` blocks of the robot page are loaded as robot model files;
* ``al`` and ``aml`` blocks are checked: no errors and no warnings, unless the fence says which codes it
  expects (```` ```al errors=E301 ```` or ```` warns=W101 ````); ``file=NAME.al`` also writes the
  block to NAME.al next to the page's console commands (which run in a folder that holds a copy
  of ``programs/``);
* ``repl`` blocks are REPL transcripts: the lines after an ``al>`` / ``...`` prompt are fed to
  ``robolang repl --backend kinematic`` as piped input, and the other lines must be its output;
* ``text jog-screen`` blocks are the jog mode's screen for the default cell as it starts.
"""

from __future__ import annotations

import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import REPO

PAGES = sorted((REPO / "docs" / "pages").glob("*.md"))
DOCUMENTS = [*PAGES, REPO / "README.md"]
FENCE = re.compile(r"^ *```([\w-]*)([^\n]*)\n(.*?)^ *```", re.MULTILINE | re.DOTALL)


def _blocks(kind: str) -> list[tuple[str, int, str]]:
    return [(page, line, code) for page, line, _, code in _blocks_with_info(kind)]


def _blocks_with_info(kind: str) -> list[tuple[str, int, str, str]]:
    out = []
    for page in DOCUMENTS:
        text = page.read_text(encoding="utf-8")
        for m in FENCE.finditer(text):
            if m.group(1) == kind:
                out.append((page.name, text.count("\n", 0, m.start()) + 1, m.group(2).strip(), m.group(3)))
    return out


NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:e[-+]?\d+)?")


def _same_output(got: list[str], expected: list[str], approx: float | None) -> bool:
    """Equal lines; with ``approx``, numbers may differ by that fraction (physics across CPUs).

    A PyBullet run is bit-identical on one machine but not across CPUs (see
    docs/pages/reproducibility.md): its printed forces and times agree only to a tolerance.
    """
    got = [g.rstrip() for g in got]
    expected = [e.rstrip() for e in expected]
    if approx is None or len(got) != len(expected):
        return got == expected
    for g, e in zip(got, expected, strict=True):
        if NUMBER.sub("#", g) != NUMBER.sub("#", e):
            return False
        for a, b in zip(NUMBER.findall(g), NUMBER.findall(e), strict=True):
            x, y = float(a), float(b)
            if abs(x - y) > approx * max(abs(x), abs(y)) + 1e-9:
                return False
    return True


def _al_blocks(kinds: tuple[str, ...] = ("al", "aml")) -> list[tuple[str, int, dict[str, str], str]]:
    out = []
    for page in DOCUMENTS:
        text = page.read_text(encoding="utf-8")
        for m in FENCE.finditer(text):
            if m.group(1) in kinds:
                info_text = m.group(2) + f" lang={m.group(1)}"
                info = dict(item.split("=", 1) for item in info_text.split())
                out.append((page.name, text.count("\n", 0, m.start()) + 1, info, m.group(3)))
    return out


def _prepare_folder(page: str, folder: Path) -> None:
    """A copy of programs/ and every ``al file=…`` block of ``page``."""
    shutil.copytree(REPO / "programs", folder / "programs")
    for name, _, info, code in _al_blocks(("al", "aml", "gdp", "task")):
        if name == page and "file" in info:
            (folder / info["file"]).write_text(code, encoding="utf-8")


def test_there_are_pages() -> None:
    assert {p.name for p in PAGES} >= {"index.md", "spatial-math.md", "robots.md", "units.md",
                                       "inverse-kinematics.md", "cli.md"}


def test_mkdocs_builds_without_warnings(tmp_path: Path) -> None:
    proc = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "-f",
         str(REPO / "docs" / "mkdocs.yml"), "-d", str(tmp_path / "site")],
        capture_output=True, text=True, timeout=300,
    )
    assert proc.returncode == 0, proc.stderr
    assert "WARNING" not in proc.stderr
    assert (tmp_path / "site" / "spatial-math" / "index.html").is_file()


@pytest.mark.parametrize("page", [p.name for p in DOCUMENTS if "```python" in p.read_text("utf-8")])
def test_python_blocks_run(page: str) -> None:
    namespace: dict[str, object] = {"__name__": f"docs_{page}"}
    for name, line, code in _blocks("python"):
        if name != page:
            continue
        try:
            exec(compile(code, f"{page}:{line}", "exec"), namespace)
        except Exception as exc:
            raise AssertionError(f"docs/pages/{page}:{line}: block failed: {exc!r}") from exc


CONSOLE = _blocks_with_info("console")


@pytest.mark.parametrize(("page", "line", "info", "block"), CONSOLE,
                         ids=[f"{p}:{n}" for p, n, _, _ in CONSOLE])
def test_console_blocks_match(page: str, line: int, info: str, block: str, tmp_path: Path) -> None:
    options = dict(item.split("=", 1) for item in info.split())
    approx = float(options["approx"]) if "approx" in options else None
    lines = block.splitlines()
    starts = [i for i, text in enumerate(lines) if text.startswith("$ ")]
    assert starts and starts[0] == 0, f"{page}:{line}: a console block starts with '$ '"
    _prepare_folder(page, tmp_path)
    for k, start in enumerate(starts):
        end = starts[k + 1] if k + 1 < len(starts) else len(lines)
        argv = shlex.split(lines[start][2:])
        assert argv[0] == "robolang", f"{page}:{line}: only robolang commands are run"
        expected = lines[start + 1 : end]
        code = 0
        if expected and (m := re.fullmatch(r"\[exit (\d+)\]", expected[-1])):
            code = int(m.group(1))
            expected = expected[:-1]
        proc = subprocess.run([sys.executable, "-m", "robolang", *argv[1:]],
                              capture_output=True, text=True, timeout=120, cwd=tmp_path)
        got = (proc.stdout + proc.stderr).rstrip("\n").splitlines()
        assert _same_output(got, expected, approx), (
            f"{page}:{line + 1 + start}: output of {lines[start]!r} differs:\n" + "\n".join(got)
        )
        assert proc.returncode == code, f"{page}:{line + 1 + start}: exit {proc.returncode}"


TOML = _blocks("toml")


@pytest.mark.parametrize(("page", "line", "block"), TOML, ids=[f"{p}:{n}" for p, n, _ in TOML])
def test_toml_blocks_are_valid_robot_models(page: str, line: int, block: str,
                                            tmp_path: Path) -> None:
    import robolang
    from robolang.workcell.cell import load_cell_file

    path = tmp_path / "model.toml"
    path.write_text(block, encoding="utf-8")
    if page == "simulation.md":  # the workcell format; its mesh files are made up here
        for name in re.findall(r'file = "([^"]+\.obj)"', block):
            (tmp_path / name).write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\n"
                                         "f 2 3 4\n", encoding="utf-8")
        cell = load_cell_file(path)
        assert cell.arms and cell.bodies and cell.frames
        return
    arm = robolang.robot(str(path))
    assert arm.dof >= 1


AL = _al_blocks()


@pytest.mark.parametrize(("page", "line", "info", "code"), AL, ids=[f"{p}:{n}" for p, n, _, _ in AL])
def test_al_blocks_check(page: str, line: int, info: dict[str, str], code: str, tmp_path: Path) -> None:
    from robolang import aml
    from robolang.al import check_file
    from robolang.diagnostics import render_all

    _prepare_folder(page, tmp_path)
    lang = info["lang"]
    path = tmp_path / info.get("file", f"block_{line}.{lang}")
    path.write_text(code, encoding="utf-8")
    checked = aml.check_file(path) if lang == "aml" else check_file(path)
    errors = {d.code for d in checked.diagnostics if d.is_error}
    warnings = {d.code for d in checked.diagnostics if not d.is_error}
    shown = render_all(checked.diagnostics, checked.sources)
    want_errors = set(filter(None, info.get("errors", "").split(",")))
    want_warnings = set(filter(None, info.get("warns", "").split(",")))
    assert errors == want_errors, f"{page}:{line}: errors {sorted(errors)}\n{shown}"
    assert warnings == want_warnings, f"{page}:{line}: warnings {sorted(warnings)}\n{shown}"


def test_every_diagnostic_code_is_documented() -> None:
    used: set[str] = set()
    for module in (REPO / "robolang").rglob("*.py"):
        used |= set(re.findall(r'"([EW]\d{3})"', module.read_text(encoding="utf-8")))
    documented: set[str] = set()
    for name in ("al-diagnostics.md", "aml-language.md", "execution.md", "world-modelling.md",
                 "task-level.md"):
        page = (REPO / "docs" / "pages" / name).read_text(encoding="utf-8")
        documented |= set(re.findall(r"^\| `([EW]\d{3})` \|", page, re.MULTILINE))
    assert used - documented == set(), "codes without a row in al-diagnostics.md"
    assert documented - used == set(), "documented codes that nothing emits"


REPL = _blocks("repl")


@pytest.mark.parametrize(("page", "line", "block"), REPL, ids=[f"{p}:{n}" for p, n, _ in REPL])
def test_repl_transcripts_match(page: str, line: int, block: str, tmp_path: Path) -> None:
    prompt = re.compile(r"^(al|aml)> |^\.\.\. ")
    inputs = [prompt.sub("", text) for text in block.splitlines() if prompt.match(text)]
    expected = [text for text in block.splitlines() if not prompt.match(text)]
    _prepare_folder(page, tmp_path)
    argv = ["repl", "--backend", "kinematic", "--keep-going"]
    proc = subprocess.run([sys.executable, "-m", "robolang", *argv], input="\n".join(inputs) + "\n",
                          capture_output=True, text=True, timeout=120, cwd=tmp_path)
    got = (proc.stdout + proc.stderr).rstrip("\n").splitlines()
    assert [g.rstrip() for g in got] == [e.rstrip() for e in expected], f"{page}:{line}: transcript differs"


def test_jog_screens_match() -> None:
    from robolang.repl.show import jog_status
    from robolang.session.session import Session

    screens = []
    for page in DOCUMENTS:
        text = page.read_text(encoding="utf-8")
        for m in FENCE.finditer(text):
            if m.group(1) == "text" and "jog-screen" in m.group(2):
                screens.append("\n".join(x.strip() for x in m.group(3).splitlines()))
    assert screens, "the REPL page shows the jog screen"
    session = Session("al", "default", "kinematic")
    try:
        shown = "\n".join(x.strip() for x in jog_status(session, session.jog, "").splitlines())
    finally:
        session.close()
    assert all(screen == shown for screen in screens)


MODELS = _al_blocks(("gdp", "task"))


@pytest.mark.parametrize(("page", "line", "info", "code"), MODELS, ids=[f"{p}:{n}" for p, n, _, _ in MODELS])
def test_gdp_and_task_blocks(page: str, line: int, info: dict[str, str], code: str) -> None:
    from robolang.diagnostics import RobolangError
    from robolang.source import SourceFile

    if info["lang"] == "task":
        from robolang.task.language import parse

        task = parse(SourceFile(f"{page}:{line}", code))
        assert task.world is not None and task.statements
        return
    from robolang.gdp.gdp import build

    want = set(filter(None, info.get("errors", "").split(",")))
    try:
        model = build(SourceFile(f"{page}:{line}", code))
    except RobolangError as exc:
        assert {d.code for d in exc.diagnostics} == want, f"{page}:{line}: {exc}"
        return
    assert not want and model.solids
