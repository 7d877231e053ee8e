"""Fig. 3-2: a Van der Pol trajectory in state space with the Poincaré section x = 0 (left),
and the return map through that section with the line of slope one and the staircase of the
trajectory's crossings (right)."""

import math

from ._source import plt


COLORS = ("k", "tab:green")


def select(table, k):
    """The rows of one trajectory (column `trajectory` == k) of a table."""
    keep = [i for i, v in enumerate(table["trajectory"]) if int(v) == k]
    return {c: [vals[i] for i in keep] for c, vals in table.items()}


def draw(src):
    """Draws the figures of fig3-2 from `src` (a run folder's series: see gaitlab.plot)."""
    traj = src.csv("trajectory.csv")
    rmap = src.csv("return_map.csv")
    stairs = src.csv("staircase.csv")

    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.5))

    for k in (0, 1):
        part = select(traj, k)
        left.plot(part["x"], part["xdot"], lw=0.9, color=COLORS[k],
                  label=("from inside" if k == 0 else "from outside"))
    left.axvline(0.0, color="tab:red", lw=1.0, label="section x = 0, ẋ > 0")
    left.set_xlabel("x")
    left.set_ylabel("ẋ")
    left.set_title("Van der Pol trajectory")
    left.legend(loc="lower right", fontsize=8)

    pairs = [(a, b) for a, b in zip(rmap["xdot_n"], rmap["xdot_next"]) if not math.isnan(b)]
    right.plot([p[0] for p in pairs], [p[1] for p in pairs], color="tab:blue", lw=1.2,
               label="return map r(ẋ)")
    hi = max(rmap["xdot_n"])
    right.plot([0, hi], [0, hi], color="0.5", lw=0.8, ls="--", label="slope one")
    # The staircases (cobwebs) of the sample trajectories' successive crossings.
    for k in (0, 1):
        part = select(stairs, k)
        xs, ys = [], []
        for a, b in zip(part["xdot_n"], part["xdot_next"]):
            xs += [a, a]
            ys += [a, b]
        right.plot(xs, ys, color=COLORS[k], lw=0.8)
        right.plot(part["xdot_n"], part["xdot_next"], "o", color=COLORS[k], ms=3,
                   label="simulated crossings" if k == 0 else None)
    right.set_xlabel("ẋ_n")
    right.set_ylabel("ẋ_{n+1}")
    right.set_title("Return map through x = 0")
    right.set_xlim(0, hi)
    right.set_ylim(0, hi)
    right.legend(loc="lower right", fontsize=8)
    src.save(fig, "fig3-2.png")
