"""Renders a gaitlab animation.json (include/gaitlab/io/animation.h) for papers: an MP4 and/or a
GIF of the trajectory, and a strip of frames shaded by time like thesis Fig. 6-2 (PNG).

Why this renderer: a side view (the x-z plane, seen from -y) drawn by matplotlib and piped to
ffmpeg needs no browser or GPU, uses only Debian's packages, and gives the same pixels on every
machine. Each shape is drawn as the convex outline of its projection (spheres as circles).

Usage: /usr/bin/python3 scripts/render_animation.py ANIMATION.json [--mp4 F] [--gif F]
       [--strip F.png] [--fps N] [--strip-frames N] [--start S] [--end S]
(`gaitlab animate RUN_DIR --mp4 F --gif F --strip F` calls it.)
"""
import argparse
import json
import math
import shutil
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402
from scipy.spatial import ConvexHull  # noqa: E402


def rotation(q):
    """The rotation matrix of a unit quaternion (w, x, y, z)."""
    w, x, y, z = q
    n = math.sqrt(w * w + x * x + y * y + z * z) or 1.0
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def local_points(shape):
    """Points on the shape's surface in its own frame (for its projected outline), or None for
    a sphere (drawn as a circle)."""
    kind, (a, b, c) = shape["kind"], shape["size"]
    ring = np.linspace(0, 2 * math.pi, 24, endpoint=False)
    if kind == "box":
        return np.array([[sx * a, sy * b, sz * c] for sx in (-1, 1) for sy in (-1, 1)
                         for sz in (-1, 1)])
    if kind == "sphere":
        return None
    if kind == "capsule":  # radius a, half-length b along z: the hull of two balls
        u = np.linspace(0, math.pi, 7)
        ball = np.array([[a * math.sin(p) * math.cos(r), a * math.sin(p) * math.sin(r),
                          a * math.cos(p)] for p in u for r in ring])
        return np.vstack([ball + [0, 0, b], ball - [0, 0, b]])
    if kind == "cylinder":
        circle = np.stack([a * np.cos(ring), a * np.sin(ring), np.zeros_like(ring)], axis=1)
        return np.vstack([circle + [0, 0, b], circle - [0, 0, b]])
    if kind == "mesh":
        v = np.asarray(shape["vertices"], dtype=float)
        if len(v) > 4000:
            v = v[:: len(v) // 4000 + 1]
        return v
    raise SystemExit("animation.json: unknown shape kind %r" % kind)


class Scene:
    """The bodies, their shapes' outline points, and the frames of an animation."""

    def __init__(self, anim):
        if anim.get("format") != "gaitlab-animation":
            raise SystemExit("not a gaitlab animation (format %r)" % anim.get("format"))
        self.anim = anim
        self.times = np.asarray(anim["times"], dtype=float)
        self.poses = np.asarray(anim["poses"], dtype=float)  # [frame, body, 7]
        self.slope = float(anim.get("ramp_slope", 0.0))
        self.shapes = []  # per body: [(shape, local points, R_shape, p_shape)]
        extent = 0.05
        for body in anim["bodies"]:
            items = []
            for s in body["shapes"]:
                pts = local_points(s)
                items.append((s, pts, rotation(s["orientation"]), np.asarray(s["position"])))
                extent = max(extent, float(np.linalg.norm(s["position"])) + max(map(abs, s["size"])))
            self.shapes.append(items)
        self.scale = extent

    def pose_at(self, t):
        """Body poses at time t: positions linearly, quaternions normalised-linearly
        interpolated between the neighbouring frames."""
        k = int(np.clip(np.searchsorted(self.times, t, side="right") - 1, 0, len(self.times) - 1))
        k1 = min(k + 1, len(self.times) - 1)
        u = 0.0 if k1 == k else float(np.clip((t - self.times[k]) / (self.times[k1] - self.times[k]), 0, 1))
        a, b = self.poses[k], self.poses[k1]
        qa, qb = a[:, 3:], b[:, 3:].copy()
        flip = np.sum(qa * qb, axis=1) < 0
        qb[flip] *= -1
        q = (1 - u) * qa + u * qb
        q /= np.linalg.norm(q, axis=1, keepdims=True)
        return np.hstack([(1 - u) * a[:, :3] + u * b[:, :3], q])

    def outlines(self, poses):
        """(depth y, kind, geometry, rgba) per shape in world x-z, farthest (largest y) first."""
        out = []
        for body, pose in zip(self.shapes, poses):
            rb, pb = rotation(pose[3:]), pose[:3]
            for shape, pts, rs, ps in body:
                centre = pb + rb @ ps
                if pts is None:
                    out.append((centre[1], "circle", (centre[0], centre[2], shape["size"][0]),
                                shape["rgba"]))
                    continue
                world = (rb @ rs @ pts.T).T + centre
                xz = world[:, [0, 2]]
                try:
                    hull = xz[ConvexHull(xz).vertices]
                except Exception:  # a degenerate (flat edge-on) outline: its bounding segment
                    hull = xz[[np.argmin(xz[:, 0]), np.argmax(xz[:, 0])]]
                out.append((float(np.mean(world[:, 1])), "polygon", hull, shape["rgba"]))
        out.sort(key=lambda o: -o[0])
        return out

    def centre(self, poses):
        return poses[:, 0].mean(), poses[:, 2].mean()


def draw_ground(ax, x0, x1, slope):
    xs = np.array([x0, x1])
    zs = -xs * math.tan(slope)
    ax.fill_between(xs, zs, zs - 10 * (x1 - x0), color="#b9c2a5", zorder=0)
    ax.plot(xs, zs, color="#5d6650", lw=1.2, zorder=1)


def draw_shapes(ax, outlines, shade=None, alpha=1.0, zorder=2):
    for _, kind, geom, rgba in outlines:
        colour = rgba[:3] if shade is None else [shade] * 3
        a = alpha * (rgba[3] if len(rgba) > 3 else 1.0)
        if kind == "circle":
            ax.add_patch(Circle(geom[:2], geom[2], facecolor=colour, edgecolor="k", lw=0.5,
                                alpha=a, zorder=zorder))
        else:
            ax.add_patch(Polygon(geom, closed=True, facecolor=colour, edgecolor="k", lw=0.5,
                                 alpha=a, zorder=zorder))


def start_ffmpeg(args_out, size, fps):
    if shutil.which("ffmpeg") is None:
        raise SystemExit("ffmpeg not found: install Debian's ffmpeg (scripts/install-deps)")
    w, h = size
    return subprocess.Popen(["ffmpeg", "-loglevel", "error", "-y", "-f", "rawvideo",
                             "-pix_fmt", "rgba", "-s", "%dx%d" % (w, h), "-r", str(fps),
                             "-i", "-", "-an"] + args_out, stdin=subprocess.PIPE)


def render_video(scene, mp4, gif, fps, t0, t1):
    """Renders the trajectory at `fps` frames per second of simulated time into the MP4
    and/or GIF, with the view following the bodies."""
    fig = plt.figure(figsize=(8, 4.5), dpi=100)
    fig.canvas.draw()
    w, h = fig.canvas.get_width_height()
    procs = []
    if mp4:
        procs.append(start_ffmpeg(["-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "20",
                                   "-movflags", "+faststart", mp4], (w, h), fps))
    if gif:
        procs.append(start_ffmpeg(["-vf", "scale=480:-1:flags=lanczos,split[a][b];"
                                   "[a]palettegen=max_colors=64[p];[b][p]paletteuse",
                                   "-loop", "0", gif], (w, h), fps))
    half_w = 3.0 * scene.scale
    half_h = half_w * h / w
    n = max(2, int(math.floor((t1 - t0) * fps)) + 1)
    title = scene.anim.get("title", "")
    for i in range(n):
        t = t0 + i / fps
        poses = scene.pose_at(t)
        cx, cz = scene.centre(poses)
        fig.clf()
        ax = fig.add_axes([0, 0, 1, 1])
        ax.set_xlim(cx - half_w, cx + half_w)
        ax.set_ylim(cz - half_h, cz + half_h)
        ax.set_aspect("equal")
        ax.axis("off")
        draw_ground(ax, cx - 2 * half_w, cx + 2 * half_w, scene.slope)
        draw_shapes(ax, scene.outlines(poses))
        ax.text(0.01, 0.98, "%s   t = %.2f s" % (title, t), transform=ax.transAxes,
                va="top", fontsize=9)
        fig.canvas.draw()
        frame = bytes(fig.canvas.buffer_rgba())
        for p in procs:
            p.stdin.write(frame)
    plt.close(fig)
    for p in procs:
        p.stdin.close()
        if p.wait() != 0:
            raise SystemExit("ffmpeg failed (exit %d)" % p.returncode)


def render_strip(scene, path, count, t0, t1):
    """Frames at `count` evenly spaced times in [t0, t1], drawn over one another on one axis,
    shaded from light (early) to dark (late), as in thesis Fig. 6-2."""
    ts = np.linspace(t0, t1, count)
    frames = [scene.pose_at(t) for t in ts]
    outlines = [scene.outlines(p) for p in frames]
    xs = [pt for o in outlines for _, kind, g, _ in o
          for pt in ([g[0] - g[2], g[0] + g[2]] if kind == "circle" else list(g[:, 0]))]
    zs = [pt for o in outlines for _, kind, g, _ in o
          for pt in ([g[1] - g[2], g[1] + g[2]] if kind == "circle" else list(g[:, 1]))]
    pad = 0.2 * scene.scale
    x0, x1, z0, z1 = min(xs) - pad, max(xs) + pad, min(zs) - pad, max(zs) + pad
    z0 = min(z0, -x1 * math.tan(scene.slope) - pad)
    aspect = (x1 - x0) / max(z1 - z0, 1e-9)
    width = float(np.clip(3.0 * aspect, 6, 16))
    fig, ax = plt.subplots(figsize=(width, max(2.5, width / aspect + 0.9)))
    draw_ground(ax, x0, x1, scene.slope)
    for k, o in enumerate(outlines):
        shade = 0.85 - 0.85 * k / max(count - 1, 1)  # light grey early, black late
        draw_shapes(ax, o, shade=shade, alpha=0.9, zorder=2 + k)
    ax.set_xlim(x0, x1)
    ax.set_ylim(z0, z1)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    ax.set_title("%s\n%d frames, t = %.2f … %.2f s, light to dark"
                 % (scene.anim.get("title", ""), count, t0, t1), fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("animation")
    p.add_argument("--mp4")
    p.add_argument("--gif")
    p.add_argument("--strip")
    p.add_argument("--fps", type=float, default=30.0)
    p.add_argument("--strip-frames", type=int, default=10)
    p.add_argument("--start", type=float, help="first time drawn [s] (default: the first frame)")
    p.add_argument("--end", type=float, help="last time drawn [s] (default: the last frame)")
    a = p.parse_args()
    if not (1 <= a.fps <= 120):
        raise SystemExit("--fps must be in [1, 120], got %g" % a.fps)
    if not (2 <= a.strip_frames <= 100):
        raise SystemExit("--strip-frames must be in [2, 100], got %d" % a.strip_frames)
    with open(a.animation) as f:
        scene = Scene(json.load(f))
    first, last = float(scene.times[0]), float(scene.times[-1])
    t0 = first if a.start is None else a.start
    t1 = last if a.end is None else a.end
    if not (first <= t0 < t1 <= last):
        raise SystemExit("--start %g and --end %g must satisfy %g <= start < end <= %g (the "
                         "animation's times)" % (t0, t1, first, last))
    if a.mp4 or a.gif:
        render_video(scene, a.mp4, a.gif, a.fps, t0, t1)
        for out in (a.mp4, a.gif):
            if out:
                print("animate: wrote %s" % out)
    if a.strip:
        render_strip(scene, a.strip, a.strip_frames, t0, t1)
        print("animate: wrote %s" % a.strip)


if __name__ == "__main__":
    sys.exit(main())
