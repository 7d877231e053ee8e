"""toddler-sensitivity: Toddler's learning time (robot minutes to the level-off of the learning
curve: the median over seeds, the seeds' quartiles as bars) against each calibrated loss and
servo parameter scaled by a factor, the calibrated robot at factor one."""

import math

from ._source import plt

# sensitivity.csv's `parameter` column indexes these (toddler_sensitivity.cc, kParameters).
NAMES = ["servo damping kd", "servo stiffness kp", "rolling friction", "hip damping",
         "sole softness"]


def draw(src):
    """Draws the figure of toddler-sensitivity from `src` (a run folder's series)."""
    t = src.csv("sensitivity.csv")
    n = len(t["parameter"])
    q25 = t.get("robot_minutes_q25", [math.nan] * n)
    q75 = t.get("robot_minutes_q75", [math.nan] * n)
    rows = list(zip(t["parameter"], t["factor"], t["median_robot_minutes_to_level_off"], q25, q75))
    base = [(m, a, b) for p, _, m, a, b in rows if p < 0]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    shift = {k: 1 + 0.03 * (k - 2) for k in range(len(NAMES))}  # side by side at each factor
    for k, name in enumerate(NAMES):
        pts = [(f, m, a, b) for p, f, m, a, b in rows if int(p) == k]
        if not pts or not base:
            continue
        pts = sorted(pts + [(1.0,) + base[0]])
        xs = [f * shift[k] for f, _, _, _ in pts]
        ys = [m for _, m, _, _ in pts]
        err = [[m - a for _, m, a, _ in pts], [b - m for _, m, _, b in pts]]
        ax.errorbar(xs, ys, yerr=err, fmt="o-", capsize=2, lw=1, label=name)
    if base:
        ax.axhline(base[0][0], color="0.6", lw=0.8, ls=":", label="calibrated robot")
    ax.axhline(20, color="tab:red", lw=0.8, ls="--", label="thesis: within 20 min")
    ax.set_xscale("log")
    ax.set_xlabel("factor on the calibrated value")
    ax.set_ylabel("robot minutes to level off (median over seeds)")
    ax.set_title("What makes walking hard to learn")
    ax.legend(fontsize=8)
    src.save(fig, "toddler-sensitivity.png")
