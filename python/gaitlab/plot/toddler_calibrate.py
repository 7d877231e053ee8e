"""toddler-calibrate: stage 1's cost against evaluations, and each fitted parameter's place in
its range against the default robot's."""

from ._source import plt


def draw(src):
    """Draws the figures of toddler-calibrate from `src` (a run folder's series)."""
    curve = src.csv("convergence.csv")
    params = src.csv("parameters.csv")
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.5))
    a.semilogy(curve["evaluation"], curve["cost"], ".", color="0.6", ms=3, label="evaluated")
    a.semilogy(curve["evaluation"], curve["best_cost"], color="tab:blue", label="best so far")
    a.set_xlabel("evaluation")
    a.set_ylabel("cost: mean Σ ((measure − thesis)/tolerance)²")
    a.set_title("Stage 1: geometry and masses (downhill simplex)")
    a.legend(fontsize=8)
    names = ["Rf", "Rs", "outer edge", "leg mass", "leg COM", "computer COM", "leg inertia ×"]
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
