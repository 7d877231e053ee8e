"""toddler-sensitivity: Toddler's learning time (robot minutes to the level-off of the learning
curve, median over seeds) against each calibrated loss and servo parameter scaled by a factor,
the calibrated robot at factor one."""

from ._source import plt

# sensitivity.csv's `parameter` column indexes these (toddler_sensitivity.cc, kParameters).
NAMES = ["servo damping kd", "servo stiffness kp", "rolling friction", "hip damping",
         "sole softness"]


def draw(src):
    """Draws the figure of toddler-sensitivity from `src` (a run folder's series)."""
    t = src.csv("sensitivity.csv")
    rows = list(zip(t["parameter"], t["factor"], t["median_robot_minutes_to_level_off"]))
    base = [m for p, _, m in rows if p < 0]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for k, name in enumerate(NAMES):
        pts = sorted((f, m) for p, f, m in rows if int(p) == k)
        if not pts or not base:
            continue
        pts.append((1.0, base[0]))
        pts.sort()
        ax.plot([f for f, _ in pts], [m for _, m in pts], "o-", label=name)
    if base:
        ax.axhline(base[0], color="0.6", lw=0.8, ls=":", label="calibrated robot")
    ax.axhline(20, color="tab:red", lw=0.8, ls="--", label="thesis: within 20 min")
    ax.set_xscale("log")
    ax.set_xlabel("factor on the calibrated value")
    ax.set_ylabel("robot minutes to level off (median over seeds)")
    ax.set_title("What makes walking hard to learn")
    ax.legend(fontsize=8)
    src.save(fig, "toddler-sensitivity.png")
