"""Fig. 4-10: the 3D passive walker in MuJoCo: raw roll/pitch/yaw traces, the roll limit cycle
low-pass filtered at 8 Hz, the return-map eigenvalues on two slopes with bootstrap intervals,
and the outcome against the initial roll (domain of attraction); beside it, fig4-10-noise.png:
the thesis's pipeline on the same trials with their sensor noise scaled ([noise_sweep]), and
fig4-10-feet.png: the feet's (and hip's) variants, their eigenvalue on both slopes and whether
their gait lasts ([feet_tradeoff])."""

from ._source import plt
from ._walker3d import eigenvalue_bars, limit_cycle, roll_traces, true_state_markers


def draw(src):
    """Draws the figures of fig4-10 from `src` (a run folder's series: see gaitlab.plot)."""
    traj = src.csv("trajectory.csv")
    filt = src.csv("roll_filtered.csv")
    basin = src.csv("basin.csv")

    fig, axes = plt.subplots(2, 2, figsize=(12, 8))
    roll_traces(axes[0][0], traj)
    axes[0][0].set_title("Raw traces, passive walker down the ramp")
    limit_cycle(axes[0][1], filt, "Roll limit cycle (8 Hz low-pass)")
    ax = axes[1][0]
    for key, label, color, off in (("slope_0_027", "0.027 rad", "tab:blue", -0.1),
                                   ("slope_0_035", "0.035 rad", "tab:orange", 0.1)):
        eig = src.csv("eigenvalues_%s.csv" % key)
        if eig["rank"]:
            eigenvalue_bars(ax, eig, label + " (filtered sensors, as 4.5)", color, off)
        true_state_markers(ax, src, key, color, off)
    ax.axhline(0.88, color="tab:red", ls=":", lw=0.8, label="thesis largest 0.88")
    ax.axhline(1.0, color="k", lw=0.5)
    ax.set_xlabel("rank")
    ax.set_ylabel("|eigenvalue| (95% bootstrap)")
    ax.set_title("Least-squares return map (squares: true state, fixed effects)")
    ax.legend(fontsize=8)
    ax = axes[1][1]
    colors = {0: "tab:green", 1: "tab:blue", 2: "tab:red"}
    names = {0: "stands", 1: "walks", 2: "falls"}
    for k in (0, 1, 2):
        xs = [r for r, o in zip(basin["initial_roll"], basin["outcome"]) if o == k]
        ax.scatter(xs, [k] * len(xs), color=colors[k], label=names[k])
    ax.set_yticks([0, 1, 2])
    ax.set_yticklabels(["stands", "walks", "falls"])
    ax.set_xlabel("initial roll at rest [rad]")
    ax.set_title("Domain of attraction in initial roll")
    src.save(fig, "fig4-10.png")

    if src.has("noise_sweep.csv"):
        draw_noise_sweep(src)
    if src.has("feet_tradeoff.csv"):
        draw_feet_tradeoff(src)


def draw_noise_sweep(src):
    """The largest eigenvalue of the thesis's pipeline against the sensor noise's scale, per
    slope (noise_sweep.csv; scale 1 is the reported trials)."""
    sweep = src.csv("noise_sweep.csv")
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for slope, color in ((0.027, "tab:blue"), (0.035, "tab:orange")):
        rows = sorted((s, e) for s, sl, e in zip(sweep["noise_scale"], sweep["slope"],
                                                 sweep["largest_eigenvalue"])
                      if abs(sl - slope) < 1e-9)
        if rows:
            ax.plot([r[0] for r in rows], [r[1] for r in rows], "o-", color=color,
                    label="%g rad" % slope)
    ax.axhspan(0.83, 0.93, color="tab:red", alpha=0.1, label="thesis 0.88 ± 0.05")
    ax.set_xlabel("sensor noise scale (1: the reported trials)")
    ax.set_ylabel("largest |eigenvalue|, thesis's pipeline")
    ax.set_title("Errors in variables: the fit against the sensor noise")
    ax.legend(fontsize=8)
    src.save(fig, "fig4-10-noise.png")


def draw_feet_tradeoff(src):
    """Each walker of feet_tradeoff.csv at its pipeline's largest eigenvalue down the first slope
    (x) and the second (y): filled if it still walks at the end of every release, hollow if its
    gait stops; the star is the reported walker, the box the thesis's 0.88 ± 0.05 on both."""
    t = src.csv("feet_tradeoff.csv")
    # (torsional friction, impedance, damping ratio, hip damping, reported)
    #   -> [(slope, eigenvalue, walks on)]
    walkers = {}
    for f, d, z, h, rep, slope, eig, rel, walking in zip(
            t["torsional_friction"], t["sole_impedance"], t["sole_damping_ratio"],
            t["hip_damping"], t["reported"], t["slope"], t["largest_eigenvalue"], t["releases"],
            t["releases_walking"]):
        walkers.setdefault((f, d, z, h, rep), []).append((slope, eig, walking == rel))
    fig, ax = plt.subplots(figsize=(6, 5))
    ax.add_patch(plt.Rectangle((0.83, 0.83), 0.1, 0.1, color="tab:red", alpha=0.1,
                               label="thesis 0.88 ± 0.05 on both"))
    for (f, d, z, h, rep), rows in walkers.items():
        rows.sort()
        if len(rows) != 2:
            continue
        walks_on = rows[0][2] and rows[1][2]
        ax.scatter([rows[0][1]], [rows[1][1]], s=120 if rep else 50,
                   marker="*" if rep else "o", color="tab:blue",
                   facecolors="tab:blue" if walks_on else "none")
        label = "%g mm, %g, ζ %g" % (1000 * f, d, z)
        if h > 0:
            label += ", hip %.3g" % h
        ax.annotate(label, (rows[0][1], rows[1][1]), fontsize=7, xytext=(4, 4),
                    textcoords="offset points")
    ax.scatter([], [], marker="o", color="tab:blue", label="walks on")
    ax.scatter([], [], marker="o", facecolors="none", color="tab:blue", label="its gait stops")
    slopes = sorted(set(t["slope"]))
    ax.set_xlabel("largest |eigenvalue| down %g rad (thesis's pipeline)" % slopes[0])
    ax.set_ylabel("largest |eigenvalue| down %g rad" % slopes[-1])
    ax.set_title("Feet: torsional friction, sole impedance, damping ratio ζ; hip damping")
    ax.legend(fontsize=8)
    src.save(fig, "fig4-10-feet.png")
