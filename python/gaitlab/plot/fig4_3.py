"""Fig. 4-3: a rimless-wheel trajectory in (θ, θ̇) from its start (red dot) onto the rolling
limit cycle (thick), with the impacts as vertical jumps joined by the transfer of support."""

import math

from ._source import plot_pieces, plt


def draw(src):
    """Draws the figures of fig4-3 from `src` (a run folder's series: see gaitlab.plot)."""
    traj = src.csv("trajectory.csv")
    cycle = src.csv("limit_cycle.csv")

    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5))
    plot_pieces(left, traj["t"], traj["theta"], traj["theta_dot"], "trajectory",
                color="0.45", lw=0.9)
    plot_pieces(left, cycle["t"], cycle["theta"], cycle["theta_dot"], "limit cycle",
                color="tab:blue", lw=2.2)
    left.plot(traj["theta"][0], traj["theta_dot"][0], "o", color="tab:red", ms=6,
              label="initial condition")
    alpha = max(abs(v) for v in cycle["theta"])
    for a in (-alpha, alpha):
        left.axvline(a, color="0.7", lw=0.8, ls="--")
    left.set_xlabel("θ [rad] (stance spoke from the slope normal)")
    left.set_ylabel(r"$\dot\theta$ [rad/s]")
    left.set_title("Rimless wheel: m = 1, l = 1, g = 9.8, α = π/8, γ = 0.08")
    left.legend(loc="upper right", fontsize=8)

    right.plot(traj["t"], traj["energy"], color="k", lw=1.0)
    right.set_xlabel("t [s]")
    right.set_ylabel(r"energy $\frac{1}{2}ml^2\dot\theta^2 + mgl\cos(\theta+\gamma)$ [J]")
    right.set_title("Energy: constant in stance, lost at each impact")
    src.save(fig, "fig4-3.png")
