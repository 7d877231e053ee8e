"""toddler-calibrate: each stage's cost against its evaluations, each fitted parameter's place
in its range against the default robot's, how well stage 1's targets determine each, and stage
2's cost along each loss (its profile)."""

from ._source import plt


def draw(src):
    """Draws the figures of toddler-calibrate from `src` (a run folder's series)."""
    curve = src.csv("convergence.csv")
    params = src.csv("parameters.csv")
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.5))
    stage = curve.get("stage", [1] * len(curve["evaluation"]))
    for k, (label, color) in ((1, ("stage 1: geometry, masses (simplex)", "tab:blue")),
                              (2, ("stage 2: losses (CMA-ES)", "tab:orange"))):
        rows = [i for i, s in enumerate(stage) if s == k]
        if not rows:
            continue
        x = [curve["evaluation"][i] for i in rows]
        a.semilogy(x, [curve["cost"][i] for i in rows], ".", color=color, alpha=0.35, ms=3)
        a.semilogy(x, [curve["best_cost"][i] for i in rows], color=color, label=label)
    a.set_xlabel("evaluation (of its stage)")
    a.set_ylabel("cost: Σ ((measure − thesis)/tolerance)² (+ penalties)")
    a.set_title("Toddler's calibration")
    a.legend(fontsize=8)
    names = ["Rf", "Rs", "outer edge", "leg mass", "leg COM", "computer COM", "leg inertia ×",
             "servo kd", "rolling friction", "hip damping", "sole softness"]
    for k, (d, f, lo, hi) in enumerate(zip(params["default"], params["fitted"], params["low"],
                                            params["high"])):
        b.plot([0, 1], [k, k], color="0.85", lw=6)
        b.plot((d - lo) / (hi - lo), k, "o", color="0.4", label="default" if k == 0 else None)
        b.plot((f - lo) / (hi - lo), k, "D", color="tab:red", label="fitted" if k == 0 else None)
    b.set_yticks(range(len(names)))
    b.set_yticklabels(names[:len(params["default"])])
    b.set_xlabel("place in the allowed range")
    b.set_title("Fitted parameters")
    b.legend(fontsize=8)
    src.save(fig, "toddler-calibrate.png")

    # Stage 1's identifiability: what its four targets determine of its seven parameters.
    if src.has("jacobian.csv"):
        jac = src.csv("jacobian.csv")
        fig, ax = plt.subplots(figsize=(6, 3.8))
        k = range(len(jac["resolution"]))
        ax.barh(list(k), jac["resolution"], color="tab:purple")
        ax.set_yticks(list(k))
        ax.set_yticklabels(names[:len(jac["resolution"])])
        ax.set_xlim(0, 1)
        ax.set_xlabel("resolution (1: determined by the targets, 0: not)")
        ax.set_title("Stage 1: 4 targets, 7 parameters")
        src.save(fig, "toddler-calibrate-identifiability.png")

    # Stage 2's profile: its cost along each loss, the others at the fit, on the same trials.
    if src.has("profile.csv"):
        prof = src.csv("profile.csv")
        # Each loss's axis: its name, unit and scale from the stored SI value.
        axes_of = [("servo kd [N m s/rad]", 1), ("rolling friction [mm]", 1e3),
                   ("hip damping [N m s/rad]", 1), ("soles' time constant [ms]", 1e3)]
        fig, axes = plt.subplots(2, 2, figsize=(10, 7))
        for k, ax in enumerate(axes.flat):
            rows = [i for i, p in enumerate(prof["parameter"]) if p == k]
            if not rows:
                ax.set_visible(False)
                continue
            label, scale = axes_of[k]
            x = [scale * prof["value"][i] for i in rows]
            ax.plot(x, [prof["cost"][i] for i in rows], "o-", color="tab:orange",
                    label="stage 2 cost")
            fit = [i for i in rows if prof["fitted"][i] == 1]
            ax.plot([scale * prof["value"][i] for i in fit], [prof["cost"][i] for i in fit], "D",
                    color="tab:red", label="the fit")
            ax.set_xlabel(label)
            ax.set_ylabel("cost")
            twin = ax.twinx()
            twin.step(x, [prof["feedback_failed"][i] for i in rows], where="mid", color="0.5",
                      label="feedback trials failed")
            twin.set_ylabel("feedback trials failed", color="0.4")
            twin.set_ylim(bottom=0)
            if k == 0:
                ax.legend(fontsize=8, loc="upper left")
                twin.legend(fontsize=8, loc="upper right")
        fig.suptitle("Stage 2's profile: each loss over its range, the others at the fit")
        fig.tight_layout()
        src.save(fig, "toddler-calibrate-profile.png")
