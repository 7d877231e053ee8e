"""Fig. 5-3: Toddler's roll limit cycle on flat ground under the feedback state machine, and the
section-rate return map of each thrust α (rate_map.csv: the crossings' pairs; the mean step
r_{k+1} − r_k per bin of r_k, whose zeros are the map's fixed points)."""

import math

from ._source import plt
from ._walker3d import trace_and_cycle


def draw(src):
    """Draws the figures of fig5-3 from `src` (a run folder's series: see gaitlab.plot)."""
    trace_and_cycle(src, "feedback", "fig5-3.png")
    pairs = src.csv("rate_map.csv")
    steps = src.csv("rate_map_steps.csv")
    alphas = sorted(set(pairs["alpha"]))
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.5))
    top = max(pairs["rate"] + pairs["next_rate"] + [1.0])
    left.plot([0, top], [0, top], color="0.6", lw=0.8, ls=":", label="r_{k+1} = r_k")
    for a in alphas:
        xs = [r for r, al in zip(pairs["rate"], pairs["alpha"]) if al == a]
        ys = [r for r, al in zip(pairs["next_rate"], pairs["alpha"]) if al == a]
        left.plot(xs, ys, "o", ms=3, label=f"α = {a:g} rad")
        bins = [(c, d) for c, d, al in zip(steps["rate"], steps["mean_next_minus_rate"],
                                           steps["alpha"]) if al == a and not math.isnan(d)]
        right.plot([c for c, _ in bins], [d for _, d in bins], "o-", ms=3, lw=1,
                   label=f"α = {a:g} rad")
    right.axhline(0, color="0.6", lw=0.8, ls=":")
    left.set_xlabel("section roll rate r_k [rad/s]")
    left.set_ylabel("next r_{k+1} [rad/s]")
    left.set_title("Section-rate return map")
    right.set_xlabel("section roll rate [rad/s]")
    right.set_ylabel("mean r_{k+1} − r_k [rad/s]")
    right.set_title("Where it crosses zero falling: a stable gait")
    left.legend(fontsize=7)
    src.save(fig, "fig5-3-rate-map.png")
