"""gaitlab.viz: the viewer page of an animation, as `gaitlab animate` writes it."""
import json

import pytest

from gaitlab import _gaitlab, viz

ANIMATION = {"format": "gaitlab-animation", "version": 1, "title": "a <test>",
             "bodies": [], "times": [0.0, 0.1], "poses": [[], []], "ramp_slope": 0.03}


def test_the_page_inlines_the_animation_and_the_bundle():
    page = _gaitlab.animation_page(json.dumps(ANIMATION), "/* the bundle */")
    assert page.startswith("<!doctype html>") and "/* the bundle */" in page
    assert "a &lt;test&gt;" in page


def test_an_invalid_animation_names_its_field():
    bad = dict(ANIMATION, poses=[[]])
    with pytest.raises(ValueError, match="poses"):
        _gaitlab.animation_page(json.dumps(bad), "")


def test_show_and_save_from_a_run_folder(tmp_path):
    try:
        viz._bundle()
    except RuntimeError:
        pytest.skip("no viewer bundle built (target gaitlab_viewer)")
    (tmp_path / "animation.json").write_text(json.dumps(ANIMATION))
    out = viz.save(str(tmp_path), str(tmp_path / "walk.html"))
    assert "gaitlab-animation" in open(out).read()
    frame = viz.show(str(tmp_path))
    text = frame if isinstance(frame, str) else frame.data
    assert text.startswith("<iframe srcdoc=")
    with pytest.raises(FileNotFoundError, match="animation.json"):
        viz.page(str(tmp_path / "nowhere"))
