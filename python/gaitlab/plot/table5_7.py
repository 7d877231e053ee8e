"""Table 5.7: return-map eigenvalue moduli with 95% bootstrap intervals, per controller."""

from ._source import plt
from ._walker3d import eigenvalue_bars, true_state_markers


def draw(src):
    """Draws the figures of table5-7 from `src` (a run folder's series: see gaitlab.plot)."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    rows = (("passive", "passive (0.027 rad ramp)", "tab:blue"),
            ("feed_forward", "feed-forward (flat)", "tab:orange"),
            ("feedback", "feedback (flat)", "tab:green"),
            ("learned", "learned (flat)", "tab:red"))
    for k, (key, label, color) in enumerate(rows):
        name = "eigenvalues_%s.csv" % key
        if not src.has(name):
            continue
        eig = src.csv(name)
        if eig["rank"]:
            eigenvalue_bars(ax, eig, label, color, -0.15 + 0.1 * k)
        true_state_markers(ax, src, key, color, -0.15 + 0.1 * k)
    ax.axhline(1.0, color="k", lw=0.5)
    ax.set_xlabel("rank")
    ax.set_ylabel("|eigenvalue|")
    ax.set_title("Table 5.7: return-map eigenvalues, filtered sensors as 4.5\n"
                 "(squares: true state, fixed effects)")
    ax.legend(fontsize=8)
    src.save(fig, "table5-7.png")
