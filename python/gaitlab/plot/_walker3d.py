"""Shared drawing of the 3D walker experiments (fig4-10, fig5-2, fig5-3): the roll trace and
the filtered roll limit cycle (Butterworth 8 Hz, computed by gaitlab)."""
from ._source import plt


def roll_traces(ax, traj):
    """Raw roll, pitch and yaw against time (the top panel of Fig. 4-10)."""
    ax.plot(traj["t"], traj["roll"], lw=0.8, label="roll")
    ax.plot(traj["t"], traj["left_pitch"], lw=0.8, label="left leg pitch")
    ax.plot(traj["t"], traj["yaw"], lw=0.8, label="yaw")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("[rad]")
    ax.legend(fontsize=8)


def limit_cycle(ax, filtered, title):
    """The filtered roll phase portrait."""
    ax.plot(filtered["roll"], filtered["roll_rate"], color="k", lw=0.7)
    ax.set_xlabel("θ_roll [rad]")
    ax.set_ylabel("dθ_roll/dt [rad/s]")
    ax.set_title(title)


def eigenvalue_bars(ax, eig, label, color, offset):
    """Eigenvalue moduli with their bootstrap intervals, by rank."""
    ranks = [r + offset for r in eig["rank"]]
    low = [m - lo for m, lo in zip(eig["modulus"], eig["modulus_low"])]
    high = [hi - m for m, hi in zip(eig["modulus"], eig["modulus_high"])]
    ax.errorbar(ranks, eig["modulus"], yerr=[[max(0, v) for v in low], [max(0, v) for v in high]],
                fmt="o", color=color, ms=4, capsize=2, label=label)


def true_state_markers(ax, src, key, color, offset):
    """The fixed-effects fit on the true state (eigenvalues_<key>_true_state.csv), beside the
    thesis's pipeline: hollow markers at the same ranks, when the run wrote them."""
    name = "eigenvalues_%s_true_state.csv" % key
    if not src.has(name):
        return
    eig = src.csv(name)
    if eig["rank"]:
        ax.scatter([r + offset for r in eig["rank"]], eig["modulus"], facecolors="none",
                   edgecolors=color, s=30, marker="s")


def trace_and_cycle(src, controller, name):
    """The two panels of Figs. 5-2 and 5-3: raw traces on flat ground under `controller`, and the
    filtered roll limit cycle; written as `name`."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.5))
    roll_traces(a, src.csv("trajectory.csv"))
    a.set_title("Toddler on flat ground, " + controller)
    limit_cycle(b, src.csv("roll_filtered.csv"), "Roll limit cycle (" + controller + ")")
    src.save(fig, name)
