"""Shared drawing for the chapter 2 value-iteration figures (fig2-1, fig2-2, fig2-3): the
instantaneous cost, the value function J and the greedy policy as images over the state grid,
with closed-loop trajectories in white (a cross at each start), like thesis Figs. 2-1 to 2-3."""
from ._source import plt


def grid_image(maps, column):
    """The (position, velocity) grid of one maps.csv column as a 2-D list [velocity][position],
    with the axis extents."""
    xs = sorted(set(maps["position"]))
    vs = sorted(set(maps["velocity"]))
    ix = {x: i for i, x in enumerate(xs)}
    iv = {v: i for i, v in enumerate(vs)}
    img = [[0.0] * len(xs) for _ in vs]
    for x, v, z in zip(maps["position"], maps["velocity"], maps[column]):
        img[iv[v]][ix[x]] = z
    return img, (xs[0], xs[-1], vs[0], vs[-1])


def unwrap_breaks(xs, vs):
    """Inserts a gap where a wrapped angle jumps by more than π, so no line crosses the plot."""
    out_x, out_v = [], []
    for k, (x, v) in enumerate(zip(xs, vs)):
        if k and abs(x - xs[k - 1]) > 3.14159:
            out_x.append(float("nan"))
            out_v.append(float("nan"))
        out_x.append(x)
        out_v.append(v)
    return out_x, out_v


def value_maps(src, trajectories, labels, title, name, out):
    """Three panels (cost at u = 0, value, policy) with the trajectories overlaid."""
    maps = src.csv("maps.csv")
    runs = [src.csv(t) for t in trajectories]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6))
    panels = [("cost_u0", "instantaneous cost g(x, u = 0)", "viridis"),
              ("value", "value function J", "viridis"),
              ("input", "policy u = π(x)", "coolwarm")]
    for ax, (col, sub, cmap) in zip(axes, panels):
        img, ext = grid_image(maps, col)
        im = ax.imshow(img, origin="lower", extent=ext, aspect="auto", cmap=cmap,
                       interpolation="nearest")
        fig.colorbar(im, ax=ax, shrink=0.85)
        for run in runs:
            xs, vs = unwrap_breaks(run["position"], run["velocity"])
            ax.plot(xs, vs, color="white", lw=1.2)
            ax.plot(run["position"][0], run["velocity"][0], "x", color="white", ms=9, mew=2)
        ax.set_xlim(ext[0], ext[1])
        ax.set_ylim(ext[2], ext[3])
        ax.set_xlabel(labels[0])
        ax.set_ylabel(labels[1])
        ax.set_title(sub, fontsize=10)
    fig.suptitle(title, fontsize=11)
    src.save(fig, out)


def time_series(src, trajectory, labels, title, out):
    """The closed-loop trajectory against time: state and input."""
    run = src.csv(trajectory)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    top.plot(run["t"], run["position"], label=labels[0])
    top.plot(run["t"], run["velocity"], label=labels[1])
    top.legend(fontsize=8)
    top.grid(alpha=0.3)
    top.set_title(title, fontsize=10)
    t = run["t"][:-1]
    bottom.step(t, run["input"][:-1], where="post", color="k", lw=1)
    bottom.set_ylabel("input u")
    bottom.set_xlabel("t [s]")
    bottom.grid(alpha=0.3)
    src.save(fig, out)
