"""Fig. 5-3: Toddler's roll limit cycle on flat ground under the feedback state machine."""

from ._source import plt
from ._walker3d import limit_cycle, roll_traces


def draw(src):
    """Draws the figures of fig5-3 from `src` (a run folder's series: see gaitlab.plot)."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.5))
    roll_traces(a, src.csv("trajectory.csv"))
    a.set_title("Toddler on flat ground, feedback")
    limit_cycle(b, src.csv("roll_filtered.csv"), "Roll limit cycle (feedback)")
    src.save(fig, "fig5-3.png")
