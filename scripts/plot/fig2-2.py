"""Fig. 2-2: the limit-cycle cost g = ½x² + ½(ẋ − 5)² + u²/20 on the double integrator: cost,
value, policy and two closed-loop trajectories that settle onto the same limit cycle."""
from chapter2 import draw, draw_time
from common import run_dir

folder = run_dir()
draw(folder, ["trajectory.csv", "trajectory2.csv"], ("x [m]", "dx/dt [m/s]"),
     "Fig. 2-2: ẍ = u, g = ½x² + ½(|ẋ| − 5)² + u²/20, γ = 0.9", "fig2-2", "fig2-2.png")
draw_time(folder, "trajectory.csv", ("x [m]", "dx/dt [m/s]"), "closed loop: the optimal limit cycle",
          "fig2-2-trajectory.png")
draw_time(folder, "trajectory_literal.csv", ("x [m]", "dx/dt [m/s]"),
          "literal caption ½(ẋ − 5)²: comes to rest at x = 5/τ (no limit cycle)",
          "fig2-2-literal.png")
