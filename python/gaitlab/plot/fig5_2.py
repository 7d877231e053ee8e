"""Fig. 5-2: Toddler's roll limit cycle on flat ground under the feed-forward oscillator."""

from ._walker3d import trace_and_cycle


def draw(src):
    """Draws the figures of fig5-2 from `src` (a run folder's series: see gaitlab.plot)."""
    trace_and_cycle(src, "feed-forward", "fig5-2.png")
