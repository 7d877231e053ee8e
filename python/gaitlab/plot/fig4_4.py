"""Fig. 4-4: the rimless wheel's return map on θ = −α (analytic curve by region, simulated
points over it), the fixed points, and the basins of attraction along θ̇_n (gray: rolling,
white: standing). Beyond the thesis: the fixed points against γ and the basins over (γ, θ̇_n)."""

import itertools
import math

from ._source import plt


def mark(marks, name):
    """A fixed point's value from fixed_points.csv, or None where it does not exist (NaN)."""
    v = marks[name][0]
    return None if math.isnan(v) else v


def stripes(ax, xs, labels, y0, y1):
    """Gray spans where the label is rolling (1), red where undecided/undefined (< 0): one span
    per run of equal labels (every label < 0 alike), so a fine grid draws as fast as a coarse
    one."""
    step = (xs[-1] - xs[0]) / (len(xs) - 1)
    colours = {1: "0.72", -1: "tab:red"}
    start = 0
    for kind, run in itertools.groupby(labels, key=lambda label: -1 if label < 0 else label):
        end = start + len(list(run))
        if kind in colours:
            ax.axvspan(xs[start] - step / 2, xs[end - 1] + step / 2, ymin=y0, ymax=y1,
                       color=colours[kind], lw=0)
        start = end


def draw(src):
    """Draws the figures of fig4-4 from `src` (a run folder's series: see gaitlab.plot)."""
    curve = src.csv("return_map.csv")
    simulated = src.csv("simulated_map.csv")
    basin = src.csv("basin.csv")
    bif = src.csv("bifurcation.csv")
    plane = src.csv("basin_plane.csv")

    marks = src.csv("fixed_points.csv")

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 8.5), sharex=True,
                                      gridspec_kw={"height_ratios": [4, 1]})
    lo, hi = min(curve["rate_n"]), max(curve["rate_n"])
    stripes(top, basin["rate_n"], [int(v) for v in basin["analytic"]], 0, 1)
    # The analytic map, one line per region so the jumps at ω1 and ω2 are not joined.
    xs, ys, last = [], [], None
    for x, y, r in zip(curve["rate_n"], curve["rate_next"], curve["region"]):
        if r != last and xs:
            top.plot(xs, ys, color="k", lw=1.4)
            xs, ys = [], []
        if not math.isnan(y):
            xs.append(x)
            ys.append(y)
        last = r
    top.plot(xs, ys, color="k", lw=1.4, label="analytic map (thesis 4.1.3)")
    top.plot(simulated["rate_n"], simulated["rate_next"], "o", mfc="none", color="tab:blue", ms=4,
             label="simulated map")
    top.plot([lo, hi], [lo, hi], color="0.4", lw=0.8, ls="--", label=r"$\dot\theta_{n+1} = \dot\theta_n$")
    roll = mark(marks, "rolling")
    w1, w2 = mark(marks, "omega1"), mark(marks, "omega2")
    if roll is not None:
        top.plot([roll], [roll], "*", color="tab:green", ms=14, label=r"$\omega^*_{roll}$ = %.4f" % roll)
    top.plot([0], [0], "*", color="tab:orange", ms=14, label=r"$\omega^*_{stand}$ = 0")
    for w, name in ((w1, r"$\omega_1$"), (w2, r"$\omega_2$")):
        if w is not None:
            top.axvline(w, color="tab:purple", lw=0.8, ls=":")
            top.text(w, hi * 0.92, " " + name, color="tab:purple")
    top.set_ylabel(r"$\dot\theta_{n+1}$ [rad/s]")
    top.set_xlim(lo, hi)
    top.set_ylim(lo, hi)
    top.set_title("Rimless wheel return map; gray: basin of rolling, white: of standing")
    top.legend(loc="lower right", fontsize=8)

    stripes(bottom, basin["rate_n"], [int(v) for v in basin["analytic"]], 0.52, 1.0)
    stripes(bottom, basin["rate_n"], [int(v) for v in basin["simulated"]], 0.0, 0.48)
    bottom.set_yticks([0.25, 0.75])
    bottom.set_yticklabels(["simulated", "analytic"])
    bottom.set_xlabel(r"$\dot\theta_n$ [rad/s]")
    src.save(fig, "fig4-4.png")

    # Bifurcation of the fixed points in γ.
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    ax.plot(bif["slope"], bif["rolling"], color="tab:green", lw=1.8, label=r"$\omega^*_{roll}$ (stable)")
    ax.plot(bif["slope"], bif["standing"], color="tab:orange", lw=3, label=r"$\omega^*_{stand}$ = 0 (stable)")
    ax.plot(bif["slope"], bif["omega1"], color="tab:purple", lw=1, ls=":", label=r"$\omega_1$")
    sim_x = [s for s, v in zip(bif["slope"], bif["rolling_simulated"]) if not math.isnan(v)]
    sim_y = [v for v in bif["rolling_simulated"] if not math.isnan(v)]
    ax.plot(sim_x, sim_y, "o", mfc="none", color="tab:blue", label="fixed point of simulated map")
    alpha = mark(marks, "half_angle")
    if alpha is not None:
        ax.axvline(alpha, color="0.5", lw=0.8, ls="--")
        ax.text(alpha, ax.get_ylim()[1] * 0.9, " γ = α", color="0.3")
    ax.set_xlabel("slope γ [rad]")
    ax.set_ylabel(r"fixed point $\dot\theta^*$ [rad/s]")
    ax.set_title("Rimless wheel: fixed points as γ goes from 0 past α")
    ax.legend(loc="upper left", fontsize=8)
    src.save(fig, "fig4-4-bifurcation.png")

    # Basins over the (γ, θ̇_n) plane.
    slopes = sorted(set(plane["slope"]))
    rates = sorted(set(plane["rate_n"]))
    grid = [[0.5] * len(slopes) for _ in rates]
    index_s = {s: i for i, s in enumerate(slopes)}
    index_r = {r: i for i, r in enumerate(rates)}
    for s, r, lab in zip(plane["slope"], plane["rate_n"], plane["label"]):
        grid[index_r[r]][index_s[s]] = {0: 1.0, 1: 0.6}.get(int(lab), 0.0)
    fig, ax = plt.subplots(figsize=(7.5, 5))
    ax.imshow(grid, origin="lower", aspect="auto", cmap="gray", vmin=0, vmax=1,
              extent=[slopes[0], slopes[-1], rates[0], rates[-1]], interpolation="nearest")
    ax.plot(bif["slope"], bif["rolling"], color="tab:green", lw=1.2, label=r"$\omega^*_{roll}$")
    if alpha is not None:
        ax.axvline(alpha, color="tab:red", lw=0.8, ls="--", label="γ = α")
    ax.set_xlabel("slope γ [rad]")
    ax.set_ylabel(r"$\dot\theta_n$ [rad/s]")
    ax.set_title("Basins over the slope (analytic map): gray rolling, white standing")
    ax.legend(loc="lower right", fontsize=8)
    src.save(fig, "fig4-4-basins-slope.png")
