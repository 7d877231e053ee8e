"""Secs. 5.7-5.8: a learned Toddler policy walking through a change of the world (ramp slope or
sole friction at the dashed line), frozen and with learning left on; and the steps to converge
from w = 0 with the value estimate kept against a blank slate."""

import math

from ._source import plt


def draw(src):
    """Draws the figures of toddler-adaptation from `src` (a run folder's series: see gaitlab.plot)."""
    trace = src.csv("adaptation_trace.csv")
    summary = src.csv("adaptation.csv")
    starts = src.csv("warm_start.csv")

    scenarios = sorted({int(s) for s in trace["scenario"]}) or [0]
    fig, axes = plt.subplots(len(scenarios), 1, figsize=(8, 2.6 * len(scenarios)), squeeze=False)
    for row, s in enumerate(scenarios):
        ax = axes[row][0]
        for learning, color, label in ((0, "tab:blue", "frozen"), (1, "tab:orange", "learning")):
            keep = [i for i in range(len(trace["time"]))
                    if int(trace["scenario"][i]) == s and int(trace["learning"][i]) == learning]
            ax.plot([trace["time"][i] for i in keep], [trace["rate"][i] for i in keep], ".-",
                    ms=3, lw=0.6, color=color, label=label)
        k = [i for i in range(len(summary["scenario"])) if int(summary["scenario"][i]) == s][0]
        ramp = summary.get("ramp_time", [0] * len(summary["scenario"]))[k]
        how = f"tilting over {ramp:.0f} s" if ramp > 0 else "at once"
        ax.set_title(f"slope {summary['slope'][k]:.3f} rad, friction {summary['friction'][k]:.2f} "
                     f"from the change on ({how})", fontsize=9)
        ax.set_ylabel("θ̇_roll at crossing [rad/s]")
        ax.legend(fontsize=8)
    axes[-1][0].set_xlabel("time [s]")
    src.save(fig, "adaptation.png")

    fig, ax = plt.subplots(figsize=(5, 3.5))
    for kept, color, label in ((0, "tab:gray", "blank slate"), (1, "tab:green", "value kept")):
        ys = [v for v, k in zip(starts["steps_to_converge"], starts["value_kept"]) if int(k) == kept]
        xs = [kept] * len(ys)
        ax.plot(xs, [y if not math.isnan(y) else 0 for y in ys], "o", color=color, label=label)
    ax.set_xticks([0, 1])
    ax.set_xticklabels(["blank slate", "value kept"])
    ax.set_ylabel("steps to converge")
    ax.set_title("Learning again with the value estimate kept")
    src.save(fig, "warm-start.png")
