"""Fig. 6-4: regions of stability over the plane of initial body angle and leg angle, for the
augmented controller π_raibert + π_w (gray) and the original π_raibert (black), one image."""

import math

from matplotlib.colors import ListedColormap

from ._source import plt


def draw(src):
    """Draws the figures of fig6-4 from `src` (a run folder's series: see gaitlab.plot)."""
    b = src.csv("basin.csv")
    phis = sorted(set(b["body_angle"]))
    thetas = sorted(set(b["leg_angle"]))
    n_phi, n_th = len(phis), len(thetas)
    # 0: fell under both; 1: recovers under the augmented controller; 2: under the original.
    img = [[0.0] * n_phi for _ in range(n_th)]
    has_aug = any(not math.isnan(v) for v in b["augmented"])
    for phi, th, r, a in zip(b["body_angle"], b["leg_angle"], b["raibert"], b["augmented"]):
        i, j = thetas.index(th), phis.index(phi)
        if r == 0:
            img[i][j] = 2.0
        elif has_aug and a == 0:
            img[i][j] = 1.0
    fig, ax = plt.subplots(figsize=(6.5, 5.5))

    ax.imshow(img, origin="lower", extent=(phis[0], phis[-1], thetas[0], thetas[-1]),
              cmap=ListedColormap(["white", "0.6", "black"]), vmin=0, vmax=2, aspect="auto",
              interpolation="nearest")
    ax.set_xlabel("initial body angle φ [rad]")
    ax.set_ylabel("initial leg angle θ [rad]")
    title = "Regions of stability: π_raibert (black)"
    title += ", π_raibert + π_w (gray)" if has_aug else " (no weights file yet)"
    ax.set_title(title, fontsize=10)
    src.save(fig, "fig6-4.png")
