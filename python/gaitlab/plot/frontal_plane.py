"""Sec. 4.4: the frontal rocking's frequency against Rf (at several peak rolls, and the
closed form without the inner gap), a damped rocking trajectory, and the energy lost per
impact against Rf (derived with the body's inertia, and the thesis's point-mass formula)."""

from ._source import plt


def draw(src):
    """Draws the figures of frontal-plane from `src` (a run folder's series: see gaitlab.plot)."""
    sweep = src.csv("rf_sweep.csv")
    amps = src.csv("amplitudes.csv")
    traj = src.csv("trajectory.csv")

    fig, (freq, roll, loss) = plt.subplots(1, 3, figsize=(14, 4.3))
    for k, a in enumerate(amps["amplitude"]):
        freq.plot(sweep["rf"], sweep["frequency_%d" % k], lw=1.2, label="peak roll %.2f rad" % a)
    freq.plot(sweep["rf"], sweep["frequency_linear_no_gap"], "k--", lw=1.0,
              label="closed form, no gap, small roll")
    freq.axhline(1.4, color="tab:red", lw=0.8, ls=":", label="1.4 Hz (thesis target)")
    freq.set_xlabel("Rf [m]")
    freq.set_ylabel("rocking frequency [Hz]")
    freq.set_title("Frequency against the frontal radius")
    freq.legend(fontsize=8)

    roll.plot(traj["t"], traj["roll"], color="k", lw=1.0)
    roll.set_xlabel("t [s]")
    roll.set_ylabel("θ (roll) [rad]")
    roll.set_title("Damped rocking from rest")
    peak = max(abs(v) for v in traj["roll"])
    roll.set_ylim(-1.1 * peak, 2.6 * peak)  # room for the phase-plane inset above the curve
    inset = roll.inset_axes([0.62, 0.62, 0.36, 0.36])
    inset.plot(traj["roll"], traj["roll_rate"], color="tab:blue", lw=0.6)
    inset.set_xlabel("θ", fontsize=7)
    inset.set_ylabel("dθ/dt", fontsize=7)
    inset.tick_params(labelsize=6)

    loss.plot(sweep["rf"], [100 * v for v in sweep["energy_loss_fraction"]], color="tab:blue",
              label="derived (body inertia)")
    loss.plot(sweep["rf"], [100 * v for v in sweep["energy_loss_fraction_thesis_formula"]],
              color="tab:orange", ls="--", label="thesis formula (point mass)")
    loss.set_xlabel("Rf [m]")
    loss.set_ylabel("kinetic energy lost per impact [%]")
    loss.set_title("Energy lost per impact")
    loss.legend(fontsize=8)
    src.save(fig, "frontal-plane.png")
