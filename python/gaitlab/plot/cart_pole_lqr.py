"""cart-pole-lqr: the cart position, the pole's angle from upright and the LQR force against
time, balancing from a tilt of run.large_tilt rad."""

import math

from ._source import plt


def draw(src):
    """Draws the figures of cart-pole-lqr from `src` (a run folder's series: see gaitlab.plot)."""
    traj = src.csv("trajectory.csv")
    t = traj["t"]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    top.plot(t, traj["x"], label="cart x [m]")
    top.plot(t, [th - math.pi for th in traj["theta"]], label="θ − π [rad]")
    top.axhline(0.0, color="0.5", lw=0.8)
    top.legend(loc="upper right", fontsize=8)
    top.set_title("Cart-pole balanced by LQR")
    bottom.plot(t, traj["force"], color="tab:red")
    bottom.set_xlabel("t [s]")
    bottom.set_ylabel("force [N]")
    src.save(fig, "cart-pole-lqr.png")
