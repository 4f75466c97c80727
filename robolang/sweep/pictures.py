"""The sweep's pictures (matplotlib, Agg): the success map of a grid, the scatter or histogram of samples.

* ``success_map.png``: over one or two grid variables, each point coloured by its outcome class
  (the nominal point — the cell or the program as written — ringed). With more than two grid
  variables, or with samples at each point, or several programs, a point's colour is the share
  of its runs that were ``ok``.
* ``samples.png``: a sampled study: the first two sampled variables as a scatter coloured by
  outcome (one: a histogram stacked by outcome).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from robolang.app.errors import OutputFailure
from robolang.sweep.case import OUTCOMES
from robolang.sweep.plan import Plan, Variable

SUCCESS_MAP = "success_map.png"
SAMPLES = "samples.png"
#: The colour of each outcome class (colour-blind-safe where it matters: ok against the rest).
COLOURS = {
    "ok": "#1a9850",
    "unmet": "#fdae61",
    "aborted": "#d73027",
    "error": "#7b3294",
    "check error": "#2c7bb6",
    "invalid": "#bababa",
    "failed": "#000000",
}


def _pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def pictures(plan: Plan, rows: Sequence[Mapping[str, Any]], folder: Path, title: str) -> list[Path]:
    """Draw the pictures the sweep has (none for a sweep without numbers to put on an axis)."""
    out = []
    try:
        grid = plan.grid
        if grid:
            out.append(success_map(plan, rows, folder / SUCCESS_MAP, title))
        if plan.sampled:
            out.append(samples_plot(plan, rows, folder / SAMPLES, title))
    except OSError as exc:
        raise OutputFailure(f"cannot write the pictures in {folder}: {exc.strerror or exc}") from None
    return out


def _axis_label(v: Variable) -> str:
    return v.spec.column


def success_map(plan: Plan, rows: Sequence[Mapping[str, Any]], path: Path, title: str) -> Path:
    """The heat map of outcomes over the first one or two grid variables."""
    plt = _pyplot()
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    axes_vars = plan.grid[:2]
    xs = [axes_vars[0].spec.shown(x) for x in axes_vars[0].spec.values]
    ys = [axes_vars[1].spec.shown(y) for y in axes_vars[1].spec.values] if len(axes_vars) > 1 else [0.0]
    cells: dict[tuple[float, float], list[str]] = {}
    for r in rows:
        x = r.get(axes_vars[0].spec.column)
        y = r.get(axes_vars[1].spec.column) if len(axes_vars) > 1 else 0.0
        if isinstance(x, int | float) and isinstance(y, int | float):
            cells.setdefault((float(x), float(y)), []).append(str(r.get("outcome")))
    shared = any(len(v) > 1 for v in cells.values())
    fig, ax = plt.subplots(figsize=(max(4.5, 0.55 * len(xs) + 2.5), max(2.4, 0.5 * len(ys) + 2.0)), dpi=100)
    import numpy as np

    if shared:
        grid = np.full((len(ys), len(xs)), np.nan)
        for (x, y), kinds in cells.items():
            grid[ys.index(y), xs.index(x)] = sum(k == "ok" for k in kinds) / len(kinds)
        image = ax.imshow(grid, origin="lower", cmap="RdYlGn", vmin=0, vmax=1, aspect="auto")
        fig.colorbar(image, ax=ax, label="share of runs ok")
    else:
        present = [k for k in OUTCOMES if any(k in v for v in cells.values())] or ["ok"]
        grid = np.full((len(ys), len(xs)), np.nan)
        for (x, y), kinds in cells.items():
            if kinds[0] in present:
                grid[ys.index(y), xs.index(x)] = present.index(kinds[0])
        cmap = ListedColormap([COLOURS.get(k, "#999999") for k in present])
        ax.imshow(grid, origin="lower", cmap=cmap, vmin=-0.5, vmax=len(present) - 0.5, aspect="auto")
        counts = Counter(v[0] for v in cells.values())
        ax.legend(
            handles=[Patch(color=COLOURS.get(k, "#999999"), label=f"{k} ({counts[k]})") for k in present],
            loc="upper left",
            bbox_to_anchor=(1.01, 1.0),
            frameon=False,
            fontsize=8,
        )
    ax.set_xticks(range(len(xs)), [f"{x:g}" for x in xs], fontsize=8)
    ax.set_xlabel(_axis_label(axes_vars[0]))
    if len(axes_vars) > 1:
        ax.set_yticks(range(len(ys)), [f"{y:g}" for y in ys], fontsize=8)
        ax.set_ylabel(_axis_label(axes_vars[1]))
    else:
        ax.set_yticks([])
    ax.set_xticks(np.arange(-0.5, len(xs)), minor=True)
    ax.set_yticks(np.arange(-0.5, len(ys)), minor=True)
    ax.grid(which="minor", color="white", linewidth=0.8)
    ax.tick_params(which="minor", length=0)
    _mark_nominal(ax, axes_vars, xs, ys)
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, metadata={"Software": None})
    plt.close(fig)
    return path


def _mark_nominal(ax: Any, axes_vars: Sequence[Variable], xs: list[float], ys: list[float]) -> None:
    """Ring the nominal point (where it lies on the grid; between points, at its place)."""
    import numpy as np

    nominal = [v.nominal for v in axes_vars]
    if any(n is None for n in nominal):
        return

    def place(values: list[float], n: float) -> float | None:
        """Where ``n`` lies along the axis (an index, or between two when the axis is ordered)."""
        if n in values:
            return float(values.index(n))
        ordered = sorted(values)
        if len(values) < 2 or not ordered[0] <= n <= ordered[-1] or values not in (ordered, ordered[::-1]):
            return None
        at = float(np.interp(n, ordered, range(len(values))))
        return at if values == ordered else len(values) - 1 - at

    px = place(xs, float(nominal[0]))  # type: ignore[arg-type]
    py = place(ys, float(nominal[1])) if len(axes_vars) > 1 else 0.0  # type: ignore[arg-type]
    if px is None or py is None:
        return
    ax.plot(
        [px],
        [py],
        marker="o",
        markersize=14,
        markerfacecolor="none",
        markeredgecolor="white",
        markeredgewidth=2.5,
    )
    ax.plot(
        [px],
        [py],
        marker="o",
        markersize=14,
        markerfacecolor="none",
        markeredgecolor="black",
        markeredgewidth=1.0,
        label="nominal",
    )


def samples_plot(plan: Plan, rows: Sequence[Mapping[str, Any]], path: Path, title: str) -> Path:
    """A scatter of the first two sampled variables by outcome (one variable: a stacked histogram)."""
    plt = _pyplot()
    sampled = plan.sampled
    fig, ax = plt.subplots(figsize=(6, 4), dpi=100)
    kinds = [k for k in OUTCOMES if any(r.get("outcome") == k for r in rows)]
    first = sampled[0].spec.column
    if len(sampled) >= 2:
        second = sampled[1].spec.column
        for k in kinds:
            pts = [
                (r[first], r[second])
                for r in rows
                if r.get("outcome") == k
                and isinstance(r.get(first), float)
                and isinstance(r.get(second), float)
            ]
            ax.scatter(
                [p[0] for p in pts],
                [p[1] for p in pts],
                s=14,
                color=COLOURS.get(k, "#999999"),
                label=f"{k} ({len(pts)})",
            )
        ax.set_ylabel(second)
        nominal = (sampled[0].nominal, sampled[1].nominal)
        if None not in nominal:
            ax.plot([nominal[0]], [nominal[1]], marker="+", markersize=14, color="black", label="nominal")
    else:
        data = [
            [r[first] for r in rows if r.get("outcome") == k and isinstance(r.get(first), float)]
            for k in kinds
        ]
        ax.hist(
            data,
            bins=20,
            stacked=True,
            color=[COLOURS.get(k, "#999999") for k in kinds],
            label=[f"{k} ({len(d)})" for k, d in zip(kinds, data, strict=True)],
        )
        ax.set_ylabel("runs")
        if sampled[0].nominal is not None:
            ax.axvline(sampled[0].nominal, color="black", linewidth=1, linestyle="--", label="nominal")
    ax.set_xlabel(first)
    ax.legend(fontsize=8, frameon=False)
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, metadata={"Software": None})
    plt.close(fig)
    return path
