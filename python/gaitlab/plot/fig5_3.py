"""Fig. 5-3: Toddler's roll limit cycle on flat ground under the feedback state machine."""

from ._walker3d import trace_and_cycle


def draw(src):
    """Draws the figures of fig5-3 from `src` (a run folder's series: see gaitlab.plot)."""
    trace_and_cycle(src, "feedback", "fig5-3.png")
