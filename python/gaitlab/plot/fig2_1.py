"""Fig. 2-1: cost, value and policy of the discounted LQR problem on the double integrator by
value iteration, a closed-loop trajectory, and the policy compared with the LQR gain."""

from ._chapter2 import time_series, value_maps
from ._source import plt


def draw(src):
    """Draws the figures of fig2-1 from `src` (a run folder's series: see gaitlab.plot)."""
    value_maps(src, ["trajectory.csv"], ("x [m]", "dx/dt [m/s]"),
               "Fig. 2-1: ẍ = u, g = ½x² + ½ẋ² + u²/10, γ = 0.9", "fig2-1", "fig2-1.png")
    time_series(src, "trajectory.csv", ("x [m]", "dx/dt [m/s]"), "closed loop of the value-iteration policy",
                "fig2-1-trajectory.png")
    cmp = src.csv("lqr_comparison.csv")
    fig, ax = plt.subplots(figsize=(5.5, 5))
    ax.plot(cmp["input_lqr"], cmp["input_vi"], ".", ms=2, alpha=0.4, label="grid nodes")
    lo, hi = min(cmp["input_vi"]), max(cmp["input_vi"])
    ax.plot([lo, hi], [lo, hi], "k--", lw=0.8, label="u_VI = u_LQR")
    ax.set_xlabel("discounted LQR policy −Kx")
    ax.set_ylabel("value-iteration policy")
    ax.set_title("policy vs LQR (saturation and edge effects off the line)", fontsize=9)
    ax.legend(fontsize=8)
    src.save(fig, "fig2-1-lqr.png")
