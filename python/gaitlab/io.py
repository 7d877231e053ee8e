"""Reading a run folder written by ``gaitlab run`` (metrics.json and its CSV series)."""
from __future__ import annotations

import csv
import json
import os
from dataclasses import dataclass, field

import numpy as np


@dataclass
class Run:
    """One run folder: ``metrics`` (name → value), the full metric records (``metric_records``:
    value, unit, thesis, reference, tolerance, agrees, note), ``series`` (CSV file stem →
    column name → float64 array), and the rest of metrics.json (``info``: experiment, seed,
    config, version, ...)."""
    path: str
    metrics: dict
    metric_records: dict
    series: dict
    info: dict = field(default_factory=dict)

    def __getitem__(self, name):
        """A metric's value, or a series (a dict of columns) by CSV stem."""
        if name in self.metrics:
            return self.metrics[name]
        return self.series[name]


def _read_csv(path: str) -> dict:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return {}
    header, body = rows[0], rows[1:]
    out = {}
    for j, name in enumerate(header):
        col = [r[j] if j < len(r) else "" for r in body]
        try:
            out[name] = np.array([float(v) if v != "" else np.nan for v in col], dtype=float)
        except ValueError:
            out[name] = np.array(col, dtype=object)
    return out


def load_run(directory: str) -> Run:
    """Loads a run folder: metrics.json (required: a failed run leaves none) and every CSV
    file beside it, as numpy arrays. Raises FileNotFoundError when metrics.json is missing."""
    path = os.path.join(directory, "metrics.json")
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: not a completed gaitlab run (no metrics.json)")
    with open(path) as f:
        data = json.load(f)
    records = data.pop("metrics", {}) or {}
    metrics = {k: (v.get("value") if isinstance(v, dict) else v) for k, v in records.items()}
    series = {}
    for name in sorted(os.listdir(directory)):
        if name.endswith(".csv"):
            series[name[:-4]] = _read_csv(os.path.join(directory, name))
    return Run(directory, metrics, records, series, data)
