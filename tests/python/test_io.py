"""gaitlab.io.load_run on a run folder like the ones `gaitlab run` writes."""
import json

import numpy as np
import pytest

from gaitlab import io


def test_load_run_reads_metrics_and_series(tmp_path):
    (tmp_path / "metrics.json").write_text(json.dumps({
        "experiment": "fig4-6", "seed": 1,
        "metrics": {"period": {"value": 0.734, "unit": "s", "reference": 0.73}}}))
    (tmp_path / "basin.csv").write_text("stance_rate,swing_rate,label\n1.0,0.5,0\n1.1,0.4,-1\n")
    run = io.load_run(str(tmp_path))
    assert run.metrics["period"] == 0.734 and run["period"] == 0.734
    assert run.metric_records["period"]["unit"] == "s"
    np.testing.assert_array_equal(run.series["basin"]["label"], [0, -1])
    assert run["basin"]["swing_rate"].dtype == np.float64
    assert run.info["experiment"] == "fig4-6"


def test_a_folder_without_metrics_is_not_a_run(tmp_path):
    with pytest.raises(FileNotFoundError, match="metrics.json"):
        io.load_run(str(tmp_path))
