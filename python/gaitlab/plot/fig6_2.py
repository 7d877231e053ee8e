"""Fig. 6-2: Raibert's controller dropped with a large body angle falls. Top: the robot's frames
(leg and body) shaded darker as time goes on, as in the thesis; bottom: the state traces."""

import math

from ._source import plt


def draw(src):
    """Draws the figures of fig6-2 from `src` (a run folder's series: see gaitlab.plot)."""
    frames = src.csv("frames.csv")
    traj = src.csv("trajectory.csv")

    fig = plt.figure(figsize=(11, 8))
    strip = fig.add_subplot(2, 1, 1)
    n = len(frames["t"])
    half_w, half_h = 0.35, 0.15  # body box half-extents [m] (as in animation.json)
    for k in range(n):
        shade = 0.85 - 0.85 * k / max(1, n - 1)  # light early, dark late
        c = (shade, shade, shade)
        fx, fz = frames["foot_x"][k], frames["foot_z"][k]
        hx, hz = frames["hip_x"][k], frames["hip_z"][k]
        bx, bz, phi = frames["body_x"][k], frames["body_z"][k], frames["body_angle"][k]
        strip.plot([fx, hx], [fz, hz], color=c, lw=2)
        # The body: a box centred on its COM, its long axis perpendicular to the body axis.
        ux, uz = math.cos(phi), -math.sin(phi)  # along the box (x rotated by φ, clockwise)
        vx, vz = math.sin(phi), math.cos(phi)  # body axis
        corners = [(bx + a * half_w * ux + b * half_h * vx, bz + a * half_w * uz + b * half_h * vz)
                   for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1), (-1, -1))]
        strip.plot([p[0] for p in corners], [p[1] for p in corners], color=c, lw=1.2)
        strip.plot([hx, bx], [hz, bz], color=c, lw=0.8)
    strip.axhline(0, color="tab:brown", lw=1.5)
    strip.set_aspect("equal")
    strip.set_xlabel("x [m]")
    strip.set_ylabel("z [m]")
    strip.set_title("Raibert's controller from a large body angle (darker = later)")

    traces = fig.add_subplot(2, 1, 2)
    t = traj["t"]
    for key, label in (("body_angle", "body angle φ [rad]"), ("leg_angle", "leg angle θ [rad]"),
                       ("foot_z", "foot height [m]"), ("leg_length", "leg length r [m]")):
        traces.plot(t, traj[key], lw=1.0, label=label)
    traces.set_xlabel("t [s]")
    traces.legend(fontsize=8, loc="best")
    traces.set_title("State traces until the fall")
    src.save(fig, "fig6-2.png")
