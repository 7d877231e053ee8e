"""Table 5.7: return-map eigenvalue moduli with 95% bootstrap intervals, per controller; beside
it, table5-7-omega.png: the feed-forward oscillator against its frequency ([omega_sweep]), and
table5-7-pivot.png: three rows against the computer's pivot damping ([pivot_sweep])."""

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
    if src.has("omega_sweep.csv"):
        draw_omega_sweep(src)
    if src.has("pivot_sweep.csv"):
        draw_pivot_sweep(src)


def draw_omega_sweep(src):
    """The feed-forward oscillator's largest eigenvalue against its frequency, one line per set
    of trials (omega_sweep.csv): the true state's fit solid, the thesis's pipeline dashed; a
    cross where a trial of the set fell."""
    t = src.csv("omega_sweep.csv")
    fig, ax = plt.subplots(figsize=(7, 4.5))
    sets = sorted(set(t["replicate"]))
    for k, r in enumerate(sets):
        rows = sorted((w, e, s, f) for w, rep, e, s, f in zip(
            t["omega"], t["replicate"], t["true_state_largest_eigenvalue"],
            t["largest_eigenvalue"], t["trials_fell"]) if rep == r)
        color = "C%d" % k
        ax.plot([x[0] for x in rows], [x[1] for x in rows], "o-", color=color,
                label="set %d, true state" % (int(r) + 1))
        ax.plot([x[0] for x in rows], [x[2] for x in rows], "--", color=color, lw=0.8)
        fell = [x for x in rows if x[3] > 0]
        ax.scatter([x[0] for x in fell], [x[1] for x in fell], marker="x", s=80, color="k")
    ax.axvline(0.55, color="tab:red", ls=":", lw=0.8, label="thesis: best near 0.55 Hz")
    ax.set_xlabel("oscillator frequency ω [Hz]")
    ax.set_ylabel("largest |eigenvalue| (dashed: thesis's pipeline)")
    ax.set_title("Feed-forward oscillator against its frequency (x: a trial fell)")
    ax.legend(fontsize=8)
    src.save(fig, "table5-7-omega.png")



def draw_pivot_sweep(src):
    """The passive, feedback and learned rows' largest eigenvalue (the thesis's pipeline, with
    its 95% interval) against the damping at the computer's pivot (pivot_sweep.csv), each beside
    the thesis's value; the damping axis is linear up to 1e-4 N m s/rad and logarithmic above."""
    t = src.csv("pivot_sweep.csv")
    fig, ax = plt.subplots(figsize=(7, 4.5))
    rows = ((0, "passive (ramp)", "tab:blue", 0.88), (2, "feedback", "tab:green", 0.78),
            (3, "learned", "tab:red", 0.74))
    for code, label, color, thesis in rows:
        pts = sorted((d, e, lo, hi) for d, r, e, lo, hi in zip(
            t["computer_pivot_damping"], t["row"], t["largest_eigenvalue"],
            t["largest_eigenvalue_low"], t["largest_eigenvalue_high"]) if r == code)
        if not pts:
            continue
        x = [p[0] for p in pts]
        y = [p[1] for p in pts]
        err = [[p[1] - p[2] for p in pts], [p[3] - p[1] for p in pts]]
        ax.errorbar(x, y, yerr=err, fmt="o-", color=color, capsize=3, label=label)
        ax.axhline(thesis, color=color, ls=":", lw=0.8)
    ax.set_xscale("symlog", linthresh=1e-4)
    ax.set_xlim(left=0)
    ax.set_xlabel("damping at the computer's pivot [N m s/rad] (calibrated robot: 0)")
    ax.set_ylabel("largest |eigenvalue|, thesis's pipeline")
    ax.set_title("Table 5.7's rows against the computer's pivot damping\n"
                 "(dotted: the thesis's 0.88, 0.78, 0.74)")
    ax.legend(fontsize=8)
    src.save(fig, "table5-7-pivot.png")
