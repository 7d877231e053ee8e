"""Fig. 6-3: from the start from which Raibert's controller falls (fig6-2), the augmented
controller with the learned network. Top two rows: the robot's frames shaded darker as time goes
on, for the original and the augmented controller; bottom: the body and leg angles of both."""

import math

from ._source import plt


HALF_W, HALF_H = 0.35, 0.15  # body box half-extents [m] (as in animation.json)


def draw_frames(ax, frames, color, title):
    """The robot at each frame: leg as a line, body as its box, fainter early, `color` late."""
    n = len(frames["t"])
    for k in range(n):
        shade = 0.85 - 0.85 * k / max(1, n - 1)
        c = tuple(shade + (1 - shade) * x for x in color)  # `color`, faded towards white
        fx, fz = frames["foot_x"][k], frames["foot_z"][k]
        hx, hz = frames["hip_x"][k], frames["hip_z"][k]
        bx, bz, phi = frames["body_x"][k], frames["body_z"][k], frames["body_angle"][k]
        ax.plot([fx, hx], [fz, hz], color=c, lw=2)
        ux, uz = math.cos(phi), -math.sin(phi)
        vx, vz = math.sin(phi), math.cos(phi)
        corners = [(bx + a * HALF_W * ux + b * HALF_H * vx, bz + a * HALF_W * uz + b * HALF_H * vz)
                   for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1), (-1, -1))]
        ax.plot([p[0] for p in corners], [p[1] for p in corners], color=c, lw=1.2)
        ax.plot([hx, bx], [hz, bz], color=c, lw=0.8)
    ax.axhline(0, color="tab:brown", lw=1.5)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    ax.set_title(title)


def draw(src):
    """Draws the figures of fig6-3 from `src` (a run folder's series: see gaitlab.plot)."""
    fig = plt.figure(figsize=(11, 11))
    draw_frames(fig.add_subplot(3, 1, 1), src.csv("frames_original.csv"), (0, 0, 0),
                "Raibert's controller alone (darker = later)")
    draw_frames(fig.add_subplot(3, 1, 2), src.csv("frames.csv"), (0, 0, 0.6),
                "Raibert's controller + the learned network, same start")
    traces = fig.add_subplot(3, 1, 3)
    orig = src.csv("trajectory_original.csv")
    aug = src.csv("trajectory.csv")
    traces.plot(orig["t"], orig["body_angle"], color="0.5", lw=1.0, label="φ, original")
    traces.plot(orig["t"], orig["leg_angle"], color="0.5", lw=1.0, ls="--", label="θ, original")
    traces.plot(aug["t"], aug["body_angle"], color="tab:blue", lw=1.2, label="φ, augmented")
    traces.plot(aug["t"], aug["leg_angle"], color="tab:blue", lw=1.2, ls="--", label="θ, augmented")
    traces.plot(aug["t"], aug["foot_z"], color="tab:green", lw=0.8, label="foot height, augmented [m]")
    traces.set_xlabel("t [s]")
    traces.set_ylabel("[rad]")
    traces.legend(fontsize=8, loc="best")
    src.save(fig, "fig6-3.png")
