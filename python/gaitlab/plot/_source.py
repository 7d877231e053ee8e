"""Where a figure's series come from and where its PNG files go: a run folder written by
``gaitlab run``, a :class:`gaitlab.io.Run`, or arrays in a dict (CSV name → column → values)."""
from __future__ import annotations

import csv
import os
from collections.abc import Mapping

import matplotlib.pyplot as plt

__all__ = ["Source", "plot_pieces", "plt", "split_at_events"]


def _csv_name(name: str) -> str:
    return name if name.endswith(".csv") else name + ".csv"


def _columns(table: Mapping) -> dict:
    """A table's columns as lists of floats (what the figure code indexes and iterates)."""
    out = {}
    for column, values in table.items():
        tolist = getattr(values, "tolist", None)
        out[column] = [float(v) for v in (tolist() if tolist else values)]
    return out


class Source:
    """The series of one run, read on demand, and the figures drawn from them.

    ``data`` is a run folder (a path), a :class:`gaitlab.io.Run`, or a mapping from a CSV file's
    name (with or without ``.csv``) to its columns (name → array-like). ``out`` is the folder the
    PNG files are written to; it defaults to the run folder when ``data`` is one, and with no
    folder the figures are kept open in :attr:`figures` (a notebook shows them) instead."""

    def __init__(self, data, out=None):
        self.folder = None
        self._tables = None
        if isinstance(data, (str, os.PathLike)):
            self.folder = os.fspath(data)
            if not os.path.isdir(self.folder):
                raise FileNotFoundError(f"{self.folder}: not a run folder")
        elif hasattr(data, "series") and hasattr(data, "path"):
            self._tables = {_csv_name(k): v for k, v in data.series.items()}
            self.folder = None
        elif isinstance(data, Mapping):
            self._tables = {_csv_name(k): v for k, v in data.items()}
        else:
            raise TypeError("data: expected a run folder, a gaitlab.io.Run or a dict of series, "
                            f"got {type(data).__name__}")
        self.out = os.fspath(out) if out is not None else self.folder
        self.figures = []  # (file name, matplotlib Figure), in the order drawn
        self.written = []  # paths of the PNG files written

    def has(self, name: str) -> bool:
        """Whether the run has the CSV series ``name``."""
        name = _csv_name(name)
        if self._tables is not None:
            return name in self._tables
        return os.path.exists(os.path.join(self.folder, name))

    def csv(self, name: str) -> dict:
        """The columns of the CSV series ``name`` as lists of floats. Raises KeyError naming the
        series when the run has none of that name."""
        name = _csv_name(name)
        if self._tables is not None:
            if name not in self._tables:
                raise KeyError(f"series {name!r}: not given (have {sorted(self._tables)})")
            return _columns(self._tables[name])
        path = os.path.join(self.folder, name)
        if not os.path.exists(path):
            raise KeyError(f"series {name!r}: no {path}")
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
        header, data = rows[0], rows[1:]
        return {h: [float(r[i]) for r in data] for i, h in enumerate(header)}

    def save(self, fig, name: str) -> None:
        """Lays out ``fig`` and writes it as PNG ``name`` into :attr:`out` (and closes it), or
        keeps it open in :attr:`figures` when there is no output folder."""
        fig.tight_layout()
        self.figures.append((name, fig))
        if self.out is None:
            return
        os.makedirs(self.out, exist_ok=True)
        path = os.path.join(self.out, name)
        fig.savefig(path, dpi=120)
        plt.close(fig)
        self.written.append(path)


def split_at_events(t, x, y):
    """Splits a sampled path where a time repeats (both sides of an impact are recorded), so
    the jump of a reset is not drawn as a line. Returns a list of (xs, ys) pieces."""
    out, cur = [], ([], [])
    for i in range(len(t)):
        if i and t[i] == t[i - 1]:
            out.append(cur)
            cur = ([], [])
        cur[0].append(x[i])
        cur[1].append(y[i])
    out.append(cur)
    return out


def plot_pieces(ax, t, x, y, label=None, **style):
    """Draws y against x as the pieces between events (split_at_events), with `label` on the
    first piece only."""
    for k, (xs, ys) in enumerate(split_at_events(t, x, y)):
        ax.plot(xs, ys, label=label if k == 0 else None, **style)
