"""Fig. 4-8: the curved-foot walker's limit cycle (left-leg pitch against its rate) from rest
on a 0.027 rad slope, the legs' pitch against time, and the step length against Rs."""

import math

from matplotlib.colors import ListedColormap
from matplotlib.patches import Patch

from ._source import plt


def draw(src):
    """Draws the figures of fig4-8 from `src` (a run folder's series: see gaitlab.plot)."""
    traj = src.csv("trajectory.csv")
    sweep = src.csv("rs_sweep.csv")
    cycle = src.csv("limit_cycle.csv")

    basin = src.csv("basin.csv")
    fig, (phase, time, design, bas) = plt.subplots(1, 4, figsize=(19, 4.3))
    t = traj["t"]
    t_end = t[-1]
    late = [i for i, ti in enumerate(t) if ti > 0.6 * t_end]
    phase.plot(traj["left_pitch"], traj["left_rate"], color="0.75", lw=0.8, label="from rest")
    phase.plot([traj["left_pitch"][i] for i in late], [traj["left_rate"][i] for i in late],
               color="tab:blue", lw=0.8, label="last 40% of the run")
    phase.plot(cycle["left_pitch"], cycle["left_rate"], color="k", lw=1.6,
               label="limit cycle (from the fixed point)")
    phase.set_xlabel("θ_lPitch [rad] (from the slope normal)")
    phase.set_ylabel("dθ_lPitch/dt [rad/s]")
    phase.set_title("Left leg: state space")
    phase.legend(fontsize=8, loc="lower right")

    time.plot(t, traj["left_pitch"], color="tab:blue", lw=1.0, label="left leg")
    time.plot(t, traj["right_pitch"], color="tab:orange", lw=1.0, label="right leg")
    time.set_xlabel("t [s]")
    time.set_ylabel("pitch [rad]")
    time.set_title("Leg pitch from rest (all variables 0)")
    time.legend(fontsize=8, loc="lower right")

    pts = [(r, 100 * s) for r, s in zip(sweep["rs"], sweep["step_length"]) if not math.isnan(s)]
    design.plot([p[0] for p in pts], [p[1] for p in pts], "o-", color="tab:green", ms=4,
                label="simulated step length")
    design.axhline(6.50, color="tab:red", ls="--", lw=1.0, label="thesis: 6.50 cm (its robot)")
    design.set_xlabel("Rs [m]")
    design.set_ylabel("step length [cm]")
    design.set_title("Step length against the sagittal radius")
    design.legend(fontsize=8)
    xs = sorted(set(basin["stance"]))
    ys = sorted(set(basin["stance_rate"]))
    image = [[0.0] * len(xs) for _ in ys]
    code = {0.0: 2, -2.0: 1, -1.0: 0}  # walking (converged), still walking, fell
    for x, y, lab in zip(basin["stance"], basin["stance_rate"], basin["label"]):
        image[ys.index(y)][xs.index(x)] = code[lab]
    colors = ["white", "0.75", "0.35"]
    bas.imshow(image, origin="lower", aspect="auto", cmap=ListedColormap(colors), vmin=0, vmax=2,
               extent=[xs[0], xs[-1], ys[0], ys[-1]], interpolation="nearest")
    bas.set_xlabel("θst just after an impact [rad] (θsw = −θst)")
    bas.set_ylabel("dθst/dt [rad/s] (swing leg at rest)")
    bas.set_title("Basin slice")
    bas.legend(handles=[Patch(facecolor=c, edgecolor="k", label=l) for c, l in
                        zip(colors, ["falls", "still walking, not yet converged", "converges"])],
               fontsize=7, loc="lower right", framealpha=0.9)
    src.save(fig, "fig4-8.png")
