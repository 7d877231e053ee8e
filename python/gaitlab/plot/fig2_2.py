"""Fig. 2-2: the limit-cycle cost g = ½x² + ½(ẋ − 5)² + u²/20 on the double integrator: cost,
value, policy and two closed-loop trajectories that settle onto the same limit cycle."""

from ._chapter2 import time_series, value_maps


def draw(src):
    """Draws the figures of fig2-2 from `src` (a run folder's series: see gaitlab.plot)."""
    value_maps(src, ["trajectory.csv", "trajectory2.csv"], ("x [m]", "dx/dt [m/s]"),
               "Fig. 2-2: ẍ = u, g = ½x² + ½(|ẋ| − 5)² + u²/20, γ = 0.9", "fig2-2", "fig2-2.png")
    time_series(src, "trajectory.csv", ("x [m]", "dx/dt [m/s]"), "closed loop: the optimal limit cycle",
                "fig2-2-trajectory.png")
    time_series(src, "trajectory_literal.csv", ("x [m]", "dx/dt [m/s]"),
              "literal caption ½(ẋ − 5)²: comes to rest at x = 5/τ (no limit cycle)",
                "fig2-2-literal.png")
