"""Fig. 4-6: the compass gait's left-leg pitch in phase space (the thesis's θ_lPitch, from the
stance/swing angles by book-keeping), a basin slice of its post-impact map, and beyond the
thesis the bifurcation diagram of step period against slope (continuation and brute force)."""

import math

from ._source import plot_pieces, plt


def draw(src):
    """Draws the figures of fig4-6 from `src` (a run folder's series: see gaitlab.plot)."""
    traj = src.csv("trajectory.csv")
    cycle = src.csv("limit_cycle.csv")
    basin = src.csv("basin.csv")
    fixed = src.csv("fixed_point.csv")
    cont = src.csv("continuation.csv")
    cont2 = src.csv("continuation_period2.csv")
    brute = src.csv("brute_force.csv")

    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.8))
    plot_pieces(left, traj["t"], traj["left_pitch"], traj["left_rate"], "from the thesis's q(0)",
                color="0.6", lw=0.8)
    plot_pieces(left, cycle["t"], cycle["left_pitch"], cycle["left_rate"], "limit cycle",
                color="tab:blue", lw=2.0)
    left.plot(traj["left_pitch"][0], traj["left_rate"][0], "o", color="tab:red", label="q(0)")
    left.set_xlabel(r"$\theta_{lPitch}$ [rad]")
    left.set_ylabel(r"$\dot\theta_{lPitch}$ [rad/s]")
    left.set_title("Compass gait at 3°: left leg (stance: right branch, swing: loop)")
    left.legend(loc="lower left", fontsize=8)

    xs = sorted(set(basin["stance_rate"]))
    ys = sorted(set(basin["swing_rate"]))
    ix = {v: i for i, v in enumerate(xs)}
    iy = {v: i for i, v in enumerate(ys)}
    img = [[0.0] * len(xs) for _ in ys]
    for a, b, lab in zip(basin["stance_rate"], basin["swing_rate"], basin["label"]):
        img[iy[b]][ix[a]] = {0: 0.55, -1: 1.0, -2: 0.15}.get(int(lab), 0.0)
    right.imshow(img, origin="lower", aspect="auto", cmap="gray", vmin=0, vmax=1,
                 extent=[xs[0], xs[-1], ys[0], ys[-1]], interpolation="nearest")
    right.plot(fixed["stance_rate"], fixed["swing_rate"], "*", color="tab:red", ms=12,
               label="fixed point")
    right.set_xlabel(r"$\dot\theta_{st}$ after impact [rad/s]")
    right.set_ylabel(r"$\dot\theta_{sw}$ after impact [rad/s]")
    right.set_title(r"Basin slice at $\theta_{st} = \theta_{st}^*$: gray walks, white falls")
    right.legend(loc="upper right", fontsize=8)
    src.save(fig, "fig4-6.png")

    fig, ax = plt.subplots(figsize=(8, 5))
    ax.plot(brute["slope_deg"], brute["period"], ".", color="k", ms=1.5,
            label="brute force (after the transient)")
    stable = [(s, p) for s, p, st in zip(cont["slope_deg"], cont["period"], cont["stable"])
              if not math.isnan(p) and st == 1]
    unstable = [(s, p) for s, p, st in zip(cont["slope_deg"], cont["period"], cont["stable"])
                if not math.isnan(p) and st == 0]
    ax.plot([s for s, _ in stable], [p for _, p in stable], color="tab:blue", lw=1.6,
            label="period one, stable (continuation)")
    ax.plot([s for s, _ in unstable], [p for _, p in unstable], color="tab:blue", lw=1.2, ls="--",
            label="period one, unstable")
    for want, style, name in ((1, "-", "period two, stable (continuation)"),
                              (0, "--", "period two, unstable")):
        rows = [(s, a, b) for s, a, b, st in zip(cont2["slope_deg"], cont2["period_a"],
                                                cont2["period_b"], cont2["stable"]) if st == want]
        for k, idx in enumerate((1, 2)):
            ax.plot([r[0] for r in rows], [r[idx] for r in rows], color="tab:orange", lw=1.4,
                    ls=style, label=name if k == 0 and rows else None)
    ax.set_xlabel("slope [deg]")
    ax.set_ylabel("step period [s]")
    ax.set_title("Compass gait: step period against slope (period doubling toward chaos)")
    ax.legend(loc="upper left", fontsize=8)
    src.save(fig, "fig4-6-bifurcation.png")
