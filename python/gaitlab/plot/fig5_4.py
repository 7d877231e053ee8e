"""Figs. 5-4 … 5-7: Toddler learning to walk on flat ground. The learning curve (average error
per step, every seed, the figure seed bold), roll from standing still under the learned policy,
the learned policy u = π_w(θ, θ̇), and the return maps before and after learning with the line
of slope one (fixed points where they cross it)."""

import math

from ._source import plt


def rows_of(table, column, value):
    keep = [i for i, v in enumerate(table[column]) if int(v) == value]
    return {c: [vals[i] for i in keep] for c, vals in table.items()}


def draw(src):
    """Draws the figures of fig5-4 from `src` (a run folder's series: see gaitlab.plot)."""
    curve = src.csv("learning_curve.csv")
    roll = src.csv("roll_from_standing.csv")
    policy = src.csv("policy.csv")
    before = src.csv("return_map_before.csv")
    after = src.csv("return_map_after.csv")
    steps = src.csv("steps_to_converge.csv")

    # Fig. 5-4: the running average of the last 50 steps' error, per seed, against steps and
    # against robot time (learning, falls, evaluation walks, placing), with each seed's
    # convergence (green) and the level-off of its curve (orange; issue 13's measure).
    fig, (ax, at) = plt.subplots(1, 2, figsize=(12, 4), sharey=True)
    seeds = sorted({int(s) for s in curve["seed_index"]})
    level = dict(zip(steps["seed_index"], steps.get("steps_to_level_off", [])))
    for s in seeds:
        part = rows_of(curve, "seed_index", s)
        cost = part["cost"]
        window = [sum(cost[max(0, n - 49):n + 1]) / len(cost[max(0, n - 49):n + 1])
                  for n in range(len(cost))]
        style = dict(lw=1.6 if s == 0 else 0.6, color="k" if s == 0 else None,
                     alpha=1.0 if s == 0 else 0.6)
        ax.plot(part["step"], window, label="figure seed" if s == 0 else None, **style)
        minutes = [t / 60 for t in part["robot_time"]]
        at.plot(minutes, window, **style)
        lo = level.get(s, math.nan)
        if not math.isnan(lo):
            k = int(lo) - 1
            ax.plot(part["step"][k], window[k], "o", color="tab:orange", ms=4)
            at.plot(minutes[k], window[k], "o", color="tab:orange", ms=4)
    for s, c in zip(steps["seed_index"], steps["steps_to_converge"]):
        if not math.isnan(c):
            ax.axvline(c, color="tab:green", lw=0.5, alpha=0.5)
    at.axvline(20, color="tab:red", lw=0.8, ls="--", label="thesis: within 20 min")
    ax.set_yscale("log")  # the level-off is a factor of ten below the first steps' error
    ax.set_xlabel("step (return-map crossing)")
    ax.set_ylabel("mean error per step (last 50)")
    ax.set_title("Learning curve (green: convergence; orange: level-off)")
    ax.legend(fontsize=8)
    at.set_xlabel("robot time [min]")
    at.set_title("Against robot time")
    at.legend(fontsize=8)
    src.save(fig, "fig5-4.png")

    # Fig. 5-5: roll from standing still with the learned policy.
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(roll["time"], roll["roll"], lw=0.8, color="k")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("θ_roll [rad]")
    ax.set_title("Roll from standing still, learned policy")
    src.save(fig, "fig5-5.png")

    # Fig. 5-6: the learned policy surface.
    ths = sorted(set(policy["roll"]))
    thds = sorted(set(policy["roll_rate"]))
    grid = [[0.0] * len(ths) for _ in thds]
    for th, thd, u in zip(policy["roll"], policy["roll_rate"], policy["u"]):
        grid[thds.index(thd)][ths.index(th)] = u
    fig, ax = plt.subplots(figsize=(6, 4.5))
    im = ax.pcolormesh(ths, thds, grid, shading="nearest", cmap="RdBu_r")
    fig.colorbar(im, ax=ax, label="u_roll = π_w(θ, θ̇) [rad]")
    ax.set_xlabel("θ_roll [rad]")
    ax.set_ylabel("θ̇_roll [rad/s]")
    ax.set_title("Learned feedback policy (right ankle)")
    src.save(fig, "fig5-6.png")

    # Fig. 5-7: return maps before and after learning.
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.5), sharey=True)
    hi = max(max(before["x_n"]), max(after["x_n"]), 0.1) * 1.05
    for ax, table, title in ((axes[0], before, "before learning (w = 0)"),
                             (axes[1], after, "after learning")):
        ax.plot(table["x_n"], table["x_next"], ".", ms=4, color="tab:blue")
        ax.plot([0, hi], [0, hi], "--", color="0.5", lw=0.8)
        ax.set_xlim(0, hi)
        ax.set_ylim(0, hi)
        ax.set_xlabel("θ̇_roll at crossing n [rad/s]")
        ax.set_title(title)
    axes[0].set_ylabel("θ̇_roll at crossing n + 1 [rad/s]")
    src.save(fig, "fig5-7.png")
