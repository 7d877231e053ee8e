"""gaitlab.plot: the figures drawn from a run folder (as the program does), from a loaded Run,
and from plain arrays, and the package importable without the compiled module."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")

import gaitlab.plot  # noqa: E402
from gaitlab import io  # noqa: E402

BINARY = os.path.join(os.environ.get("GAITLAB_BINARY_DIR", ""), "gaitlab")
SOURCE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
# Quick forms that take well under a second each, one per kind of figure code.
FAST = ["fig2-1", "fig4-3", "fig3-2", "cart-pole-lqr"]


def run_quick(name, out):
    """`gaitlab run NAME --quick` into `out` with figures on: the program's own path."""
    if not os.path.exists(BINARY):
        pytest.skip("the gaitlab program is not built (GAITLAB_BINARY_DIR)")
    config = os.path.join(SOURCE_DIR, "experiments", name + ".toml")
    done = subprocess.run([BINARY, "run", config, "--quick", "--out", str(out)],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return json.loads((out / "metrics.json").read_text())


def test_every_experiment_has_a_figure_module(source_dir):
    modules = set(gaitlab.plot.figure_modules())
    names = [f[:-5] for f in os.listdir(os.path.join(source_dir, "experiments"))
             if f.endswith(".toml")]
    assert names, "no committed experiment files found"
    for name in names:
        assert name.replace("-", "_") in modules, name


@pytest.mark.parametrize("name", FAST)
def test_the_program_draws_through_the_package(tmp_path, name):
    record = run_quick(name, tmp_path / name)
    assert record["figures_skipped_reason"] is None
    assert record["figures"], "no PNG written"
    for png in record["figures"]:
        assert (tmp_path / name / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_loaded_run_and_its_arrays_draw_the_same_figures(tmp_path):
    record = run_quick("fig4-3", tmp_path / "run")
    run = io.load_run(str(tmp_path / "run"))
    kept = gaitlab.plot.draw(run, out=None)  # the experiment taken from the run's metrics.json
    assert sorted(name for name, _ in kept) == sorted(record["figures"])
    for _, fig in kept:
        assert fig.axes, "an empty figure"
    arrays = {stem: {col: np.asarray(v) for col, v in table.items()}
              for stem, table in run.series.items()}
    out = tmp_path / "from-arrays"
    gaitlab.plot.draw(arrays, "fig4-3", out=str(out))
    assert sorted(os.listdir(out)) == sorted(record["figures"])


def test_arrays_drawn_without_a_run(tmp_path):
    t = np.linspace(0.0, 1.0, 50)
    series = {"trajectory": {"t": t, "position": np.sin(t), "velocity": np.cos(t),
                             "input": -np.sin(t)},
              "maps": {"position": np.repeat([0.0, 1.0], 2), "velocity": np.tile([0.0, 1.0], 2),
                       "cost_u0": np.arange(4.0), "value": np.arange(4.0), "input": -np.arange(4.0)},
              "lqr_comparison.csv": {"input_lqr": [0.0, 1.0], "input_vi": [0.1, 0.9]}}
    figures = gaitlab.plot.draw(series, "fig2-1", out=str(tmp_path))
    assert [name for name, _ in figures] == ["fig2-1.png", "fig2-1-trajectory.png", "fig2-1-lqr.png"]
    assert all((tmp_path / name).exists() for name, _ in figures)


def test_a_missing_series_or_experiment_is_named(tmp_path):
    with pytest.raises(KeyError, match="maps.csv"):
        gaitlab.plot.draw({"trajectory": {"t": [0.0]}}, "fig2-1", out=None)
    with pytest.raises(ValueError, match="no-such"):
        gaitlab.plot.draw({}, "no-such", out=None)
    with pytest.raises(ValueError, match="experiment"):
        gaitlab.plot.draw({}, out=None)


def test_the_command_line_reports_bad_input(tmp_path):
    done = subprocess.run([sys.executable, "-m", "gaitlab.plot", str(tmp_path), "fig2-1"],
                          capture_output=True, text=True)
    assert done.returncode == 2 and "maps.csv" in done.stderr, done.stderr
    done = subprocess.run([sys.executable, "-m", "gaitlab.plot"], capture_output=True, text=True)
    assert done.returncode == 2 and "usage" in done.stderr


def test_the_source_tree_package_plots_without_the_compiled_module(source_dir, tmp_path):
    """What the program runs: the package from python/ (no _gaitlab there) imports and draws."""
    code = ("import sys; sys.path.insert(0, sys.argv[1]); import gaitlab, gaitlab.plot; "
            "assert gaitlab._gaitlab is None; print(len(gaitlab.plot.figure_modules()))")
    done = subprocess.run([sys.executable, "-c", code, os.path.join(source_dir, "python")],
                          capture_output=True, text=True, env={"PATH": os.environ["PATH"]})
    assert done.returncode == 0, done.stderr
    assert int(done.stdout) >= 20
    code = ("import sys; sys.path.insert(0, sys.argv[1]); import gaitlab; gaitlab.models")
    done = subprocess.run([sys.executable, "-c", code, os.path.join(source_dir, "python")],
                          capture_output=True, text=True, env={"PATH": os.environ["PATH"]})
    assert done.returncode != 0 and "compiled module" in done.stderr
