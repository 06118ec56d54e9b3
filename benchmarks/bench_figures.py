"""The draw cost of every figure of ``rr4rr reproduce``: build + savefig to PNG bytes, per figure.

Runs every study of :data:`rr4rr_pin.paper.studies.STUDIES` once, serially, on the paper's robot,
recording the data each plotting function is called with; then times, for each figure, building it
again from those data and rendering it as :func:`rr4rr_pin.paper.report.render_figures` does (PNG at
``FIGURE_DPI`` into memory). Only the drawing is timed, not the studies. The first pass is what a
fresh ``reproduce`` process pays (font and text caches cold); the best of ``--repeat`` passes is
the steady cost, as wall and as CPU time (CPU: less sensitive to the other processes of a shared
machine). The machine load (``os.getloadavg()``) is printed beside the numbers, and the number of
``matplotlib.axis.Tick`` objects each figure made (a few ms each, most of a figure's cost).

Run: python benchmarks/bench_figures.py [--repeat 3] [--cache data.pkl] [--png-dir DIR]
(``--cache``: the recorded data are pickled there on the first run and read back on the next ones,
so the studies run only once; ``--png-dir``: the rendered PNGs are written there, to look at.)
"""

from __future__ import annotations

import argparse
import os
import pickle
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import matplotlib.axis
import numpy as np
import xarray as xr

from rr4rr_pin import Robot
from rr4rr_pin.design import plots as design_plots_mod
from rr4rr_pin.paper import design_plots as paper_design_plots
from rr4rr_pin.paper import design_study, drive_plots, plots, studies
from rr4rr_pin.paper.plots import close_figure
from rr4rr_pin.paper.report import FIGURE_DPI, render_figures
from rr4rr_pin.paper.results import StudyResult

#: The modules whose public figure functions are recorded (the studies look them up at call time).
MODULES = (plots, drive_plots, design_plots_mod, paper_design_plots)

Call = tuple[str, str, tuple[Any, ...], dict[str, Any]]  # (module, function, args, kwargs)


def _load() -> str:
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def record_calls() -> list[tuple[str, Call]]:
    """Run every study once; return ``(figure name, call)`` per figure of the report, in order."""
    calls: list[Call] = []
    originals: dict[tuple[Any, str], Callable[..., Any]] = {}

    def wrap(module: Any, name: str, func: Callable[..., Any]) -> Callable[..., Any]:
        def recorder(*args: Any, **kwargs: Any) -> Any:
            fig = func(*args, **kwargs)
            calls.append((module.__name__, name, args, kwargs))
            fig._bench_call = len(calls) - 1  # which call drew this figure
            return fig

        return recorder

    targets = [(m, n) for m in MODULES for n in dir(m) if not n.startswith("_")]
    targets = [(m, n) for m, n in targets if callable(getattr(m, n)) and _draws(getattr(m, n), m)]
    targets.append((design_study, "design_figure"))  # imported by name there
    for module, name in targets:
        originals[(module, name)] = getattr(module, name)
        setattr(module, name, wrap(module, name, getattr(module, name)))
    robot = Robot()
    figures: list[tuple[str, Call]] = []
    try:
        for title, study in studies.STUDIES:
            t0 = time.perf_counter()
            result: StudyResult = study(robot)
            for fig_name, fig in result.figures.items():
                figures.append((fig_name, calls[fig._bench_call]))
                close_figure(fig)
            print(f"  study {title!r}: {time.perf_counter() - t0:.1f} s", file=sys.stderr)
    finally:
        for (module, name), func in originals.items():
            setattr(module, name, func)
    return figures


def _draws(func: Any, module: Any) -> bool:
    """Whether ``func`` is one of ``module``'s own figure functions (not its blank-figure factory)."""
    return (
        getattr(func, "__module__", None) == module.__name__
        and getattr(func, "__name__", "") != "new_figure"
        and getattr(func, "__annotations__", {}).get("return") in ("Figure", "'Figure'")
    )


class TickCounter:
    """Counts the :class:`matplotlib.axis.Tick` objects made (each costs a few ms: its lines and label)."""

    def __init__(self) -> None:
        self.count = 0
        init = matplotlib.axis.Tick.__init__

        def counting_init(tick: Any, *args: Any, **kwargs: Any) -> None:
            self.count += 1
            init(tick, *args, **kwargs)

        matplotlib.axis.Tick.__init__ = counting_init  # type: ignore[method-assign]


def draw(call: Call, ticks: TickCounter) -> tuple[float, float, bytes, int]:
    """Build the figure of ``call`` and render it as the report does.

    Returns ``(wall s, CPU s, PNG bytes, ticks made)``.
    """
    module_name, name, args, kwargs = call
    func = getattr(sys.modules[module_name], name)
    before = ticks.count
    t0, c0 = time.perf_counter(), time.process_time()
    fig = func(*args, **kwargs)
    png = render_figures(StudyResult(figures={"f": fig})).figures["f"]
    return time.perf_counter() - t0, time.process_time() - c0, png, ticks.count - before


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="passes over the figures (best kept)")
    parser.add_argument("--cache", type=Path, help="pickle of the recorded data (written, then read)")
    parser.add_argument("--png-dir", type=Path, help="write the rendered PNGs there")
    parser.add_argument("--only", help="time only the figures whose name contains this")
    args = parser.parse_args()
    if args.cache is not None and args.cache.exists():
        figures = pickle.loads(args.cache.read_bytes())
        # xarray's first selection looks for dask and the other array libraries (~0.6 s): paid by the
        # studies in a real run, not by the figures
        xr.DataArray(np.zeros(2), dims="x", coords={"x": [0, 1]}).sel(x=1)
    else:
        print(f"running the studies (load {_load()}) ...", file=sys.stderr)
        figures = record_calls()
        if args.cache is not None:
            args.cache.write_bytes(pickle.dumps(figures))
    if args.only:
        figures = [(n, c) for n, c in figures if args.only in n]
    load_before = _load()
    first: dict[str, float] = {}
    wall: dict[str, float] = {}
    cpu: dict[str, float] = {}
    sizes: dict[str, int] = {}
    ticks: dict[str, int] = {}
    counter = TickCounter()
    for k in range(max(1, args.repeat)):
        for fig_name, call in figures:
            seconds, cpu_seconds, png, made = draw(call, counter)
            if k == 0:
                first[fig_name] = seconds
                sizes[fig_name] = len(png)
                ticks[fig_name] = made
                if args.png_dir is not None:
                    args.png_dir.mkdir(parents=True, exist_ok=True)
                    (args.png_dir / f"{fig_name}.png").write_bytes(png)
            wall[fig_name] = min(wall.get(fig_name, float("inf")), seconds)
            cpu[fig_name] = min(cpu.get(fig_name, float("inf")), cpu_seconds)
    print(f"figures of rr4rr reproduce, build + savefig (PNG, {FIGURE_DPI} dpi) [ms]")
    print(f"load (1, 5, 15 min) before {load_before}, after {_load()}; {os.cpu_count()} cores")
    print(f"first: wall time of the first pass (caches cold, as in a fresh process); best of {args.repeat}:")
    print("wall and CPU time (CPU: this process only, less sensitive to the load of a shared machine);")
    print("ticks: the matplotlib Tick objects the figure made (major and minor, every axis)")
    print(f"  {'figure':36s} {'first':>8s} {'wall':>8s} {'CPU':>8s} {'ticks':>6s} {'PNG kB':>8s}")
    for fig_name, _ in figures:
        print(
            f"  {fig_name:36s} {1e3 * first[fig_name]:8.1f} {1e3 * wall[fig_name]:8.1f}"
            f" {1e3 * cpu[fig_name]:8.1f} {ticks[fig_name]:6d} {sizes[fig_name] / 1e3:8.1f}"
        )
    total = f"total ({len(figures)} figures)"
    print(
        f"  {total:36s} {1e3 * sum(first.values()):8.1f} {1e3 * sum(wall.values()):8.1f}"
        f" {1e3 * sum(cpu.values()):8.1f} {sum(ticks.values()):6d} {sum(sizes.values()) / 1e3:8.1f}"
    )


if __name__ == "__main__":
    main()
