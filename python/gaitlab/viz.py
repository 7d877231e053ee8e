"""The walker viewer in a notebook: a run folder's animation.json (or the dict itself) as the
self-contained three.js page `gaitlab animate` writes, embedded as static HTML (nothing is
fetched at view time).

    gaitlab.viz.show("out/fig4-6")            # in Jupyter: the animation in the cell
    gaitlab.viz.save("out/fig4-6", "walk.html")
"""
from __future__ import annotations

import html
import json
import os

from . import _gaitlab


def _animation_text(source) -> str:
    if isinstance(source, dict):
        return json.dumps(source)
    path = os.fspath(source)
    if os.path.isdir(path):
        path = os.path.join(path, "animation.json")
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: no animation.json (the walking experiments write one)")
    with open(path) as f:
        return f.read()


def _bundle() -> str:
    beside = os.path.join(os.path.dirname(__file__), "viewer.js")
    if os.path.exists(beside):
        with open(beside) as f:
            return f.read()
    return _gaitlab.load_viewer_bundle()


def page(source) -> str:
    """The HTML page playing ``source`` (a run folder, an animation.json path, or its dict)."""
    return _gaitlab.animation_page(_animation_text(source), _bundle())


def save(source, path: str) -> str:
    """Writes the page to ``path`` and returns it."""
    with open(path, "w") as f:
        f.write(page(source))
    return path


def show(source, *, height: int = 520):
    """The page in an iframe (srcdoc) for a Jupyter cell: an IPython HTML object when IPython is
    importable, else the iframe's HTML text."""
    frame = (f'<iframe srcdoc="{html.escape(page(source), quote=True)}" width="100%" '
             f'height="{int(height)}" style="border:0"></iframe>')
    try:
        from IPython.display import HTML
    except ImportError:
        return frame
    return HTML(frame)
