"""Fig. 2-3: the torque-limited pendulum (θ = 0 upright) by value iteration: cost, value,
the nonlinear policy, and the swing-up from hanging in closed loop."""
from chapter2 import draw, draw_time
from common import run_dir

folder = run_dir()
draw(folder, ["trajectory.csv"], ("θ [rad] (0 = upright)", "dθ/dt [rad/s]"),
     "Fig. 2-3: pendulum, g = 4θ² + ½θ̇² + u²/10, γ = 0.9", "fig2-3", "fig2-3.png")
draw_time(folder, "trajectory.csv", ("θ [rad]", "dθ/dt [rad/s]"), "closed loop: swing-up and balance",
          "fig2-3-trajectory.png")
