"""Shared helpers of gaitlab's plotting scripts: read a run's CSV files, save PNG figures.

Scripts are run by the gaitlab program as `/usr/bin/python3 scripts/plot/NAME.py RUN_DIR`.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt  # noqa: E402


def run_dir():
    """The run folder given on the command line."""
    if len(sys.argv) != 2 or not os.path.isdir(sys.argv[1]):
        sys.exit("usage: %s RUN_DIR" % os.path.basename(sys.argv[0]))
    return sys.argv[1]


def read_csv(folder, name):
    """Columns of a CSV file written by io::RunWriter, as a dict of float lists."""
    with open(os.path.join(folder, name), newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    return {h: [float(r[i]) for r in data] for i, h in enumerate(header)}


def save(fig, folder, name):
    """Writes a figure as PNG into the run folder."""
    fig.tight_layout()
    fig.savefig(os.path.join(folder, name), dpi=120)
    plt.close(fig)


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
