"""Fig. 2-3: the torque-limited pendulum (θ = 0 upright) by value iteration: cost, value,
the nonlinear policy, and the swing-up from hanging in closed loop."""

from ._chapter2 import time_series, value_maps


def draw(src):
    """Draws the figures of fig2-3 from `src` (a run folder's series: see gaitlab.plot)."""
    value_maps(src, ["trajectory.csv"], ("θ [rad] (0 = upright)", "dθ/dt [rad/s]"),
               "Fig. 2-3: pendulum, g = 4θ² + ½θ̇² + u²/10, γ = 0.9", "fig2-3", "fig2-3.png")
    time_series(src, "trajectory.csv", ("θ [rad]", "dθ/dt [rad/s]"), "closed loop: swing-up and balance",
                "fig2-3-trajectory.png")
