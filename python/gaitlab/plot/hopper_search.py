"""hopper-search (thesis 6.4): the best cost found against simulations used by the downhill
simplex, CMA-ES and SPSA with Adam on the same budget (left), and each initial condition's cost
with Raibert's controller alone and with the learned network (right)."""

from ._source import plt


NAMES = {0: "downhill simplex (NLopt)", 1: "CMA-ES (pagmo)", 2: "SPSA + Adam"}
COLORS = {0: "tab:blue", 1: "tab:orange", 2: "tab:green"}


def draw(src):
    """Draws the figures of hopper-search from `src` (a run folder's series: see gaitlab.plot)."""
    curve = src.csv("convergence.csv")
    per_ic = src.csv("initial_conditions.csv")

    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5))
    for k in sorted(set(int(v) for v in curve["method"])):
        keep = [i for i, v in enumerate(curve["method"]) if int(v) == k]
        sims = [curve["simulations"][i] for i in keep]
        left.plot(sims, [curve["best_cost"][i] for i in keep], color=COLORS[k], lw=1.4,
                  label=NAMES[k])
        left.plot(sims, [curve["cost"][i] for i in keep], color=COLORS[k], lw=0.4, alpha=0.25)
    left.set_xscale("log")
    left.set_xlabel("simulations used")
    left.set_ylabel("J(w): mean cost over the sample")
    left.set_title("Policy search on the hopper")
    left.legend(fontsize=8)

    idx = per_ic["index"]
    right.bar([i - 0.2 for i in idx], per_ic["baseline_cost"], width=0.4, color="0.6",
              label="Raibert alone (π_w = 0)")
    right.bar([i + 0.2 for i in idx], per_ic["learned_cost"], width=0.4, color="tab:red",
              label="Raibert + learned network")
    for i, fell in zip(idx, per_ic["baseline_fell"]):
        if fell:
            right.plot(i - 0.2, 0, "kv", ms=3)
    right.set_xlabel("initial condition (▼: falls with Raibert alone)")
    right.set_ylabel("cost C")
    right.legend(fontsize=8)
    src.save(fig, "hopper-search.png")
