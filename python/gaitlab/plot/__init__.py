"""The figures of every gaitlab experiment, in pure matplotlib: drawn from a run folder, a
:class:`gaitlab.io.Run`, or arrays (a dict from CSV name to columns). The ``gaitlab`` program
draws its PNG files with this package (``python3 -m gaitlab.plot RUN_DIR``), so figures need
only matplotlib, not the compiled module.

    import gaitlab.plot
    gaitlab.plot.draw("out/fig4-4")                      # PNGs into the run folder
    figs = gaitlab.plot.draw(run, "fig4-4", out=None)    # kept open, e.g. for a notebook
    gaitlab.plot.draw({"trajectory": {"t": t, "theta": th, "theta_dot": thd}}, "fig4-3", out=None)

One module per experiment (``gaitlab.plot.fig4_4`` for ``fig4-4``), each with ``draw(src)``
taking a :class:`Source`; which series and columns each reads is what the experiment writes.
"""
from __future__ import annotations

import importlib
import json
import os
import pkgutil

from ._source import Source

__all__ = ["Source", "draw", "figure_modules", "main"]


def _module_name(experiment: str) -> str:
    return experiment.replace("-", "_")


def figure_modules() -> list:
    """The experiments that have a figure module, by module name (``fig4_4``, ...)."""
    return sorted(m.name for m in pkgutil.iter_modules(__path__) if not m.name.startswith("_"))


def _experiment_of(data) -> str:
    info = getattr(data, "info", None)
    if isinstance(info, dict) and "experiment" in info:
        return info["experiment"]
    if isinstance(data, (str, os.PathLike)):
        path = os.path.join(os.fspath(data), "metrics.json")
        if os.path.exists(path):
            with open(path) as f:
                return json.load(f)["experiment"]
        # A run folder being written (the program draws before it commits) has no metrics.json.
    raise ValueError("experiment: not given and not found in the run's metrics.json")


def draw(data, experiment: str | None = None, out="run"):
    """Draws the figures of ``experiment`` (its registered name, e.g. ``"fig4-4"``, or module
    name; by default the one named in the run's metrics.json) from ``data``.

    ``out`` is the folder the PNG files go to: ``"run"`` (the default) means the run folder when
    ``data`` is one; ``None`` writes nothing and leaves the figures open. Returns the list of
    (file name, matplotlib Figure) drawn. Raises ValueError for an unknown experiment and KeyError
    naming a series the data lacks."""
    if experiment is None:
        experiment = _experiment_of(data)
    name = _module_name(experiment)
    if name not in figure_modules():
        raise ValueError(f"experiment {experiment!r}: no figures (have {figure_modules()})")
    if out == "run":
        out = os.fspath(data) if isinstance(data, (str, os.PathLike)) else None
    src = Source(data, out)
    importlib.import_module("." + name, __name__).draw(src)
    return src.figures


def main(argv=None) -> int:
    """``python3 -m gaitlab.plot RUN_DIR [EXPERIMENT]``: the PNG files of a run into its folder,
    drawn off screen (Agg). Exit 0, or 2 with a message on bad arguments or data."""
    import sys

    import matplotlib

    argv = sys.argv[1:] if argv is None else list(argv)
    if len(argv) not in (1, 2) or argv[0].startswith("-"):
        print("usage: python3 -m gaitlab.plot RUN_DIR [EXPERIMENT]", file=sys.stderr)
        return 2
    matplotlib.use("Agg")  # files only: no display needed
    try:
        figures = draw(argv[0], argv[1] if len(argv) == 2 else None)
    except (ValueError, KeyError, FileNotFoundError) as error:
        print(f"gaitlab.plot: {error}", file=sys.stderr)
        return 2
    for name, _ in figures:
        print(name)
    return 0
