"""Fig. 4-8: the curved-foot walker's limit cycle (left-leg pitch against its rate) from rest
on a 0.027 rad slope, the legs' pitch against time, and the step length against Rs."""
import math

from common import plt, read_csv, run_dir, save

folder = run_dir()
traj = read_csv(folder, "trajectory.csv")
sweep = read_csv(folder, "rs_sweep.csv")
cycle = read_csv(folder, "limit_cycle.csv")

fig, (phase, time, design) = plt.subplots(1, 3, figsize=(14, 4.3))
t = traj["t"]
t_end = t[-1]
late = [i for i, ti in enumerate(t) if ti > 0.6 * t_end]
phase.plot(traj["left_pitch"], traj["left_rate"], color="0.75", lw=0.8, label="from rest")
phase.plot([traj["left_pitch"][i] for i in late], [traj["left_rate"][i] for i in late],
           color="tab:blue", lw=0.8, label="last 40% of the run")
phase.plot(cycle["left_pitch"], cycle["left_rate"], color="k", lw=1.6,
           label="limit cycle (from the fixed point)")
phase.set_xlabel("θ_lPitch [rad] (from the slope normal)")
phase.set_ylabel("dθ_lPitch/dt [rad/s]")
phase.set_title("Left leg: state space")
phase.legend(fontsize=8, loc="lower right")

time.plot(t, traj["left_pitch"], color="tab:blue", lw=1.0, label="left leg")
time.plot(t, traj["right_pitch"], color="tab:orange", lw=1.0, label="right leg")
time.set_xlabel("t [s]")
time.set_ylabel("pitch [rad]")
time.set_title("Leg pitch from rest (all variables 0)")
time.legend(fontsize=8, loc="lower right")

pts = [(r, 100 * s) for r, s in zip(sweep["rs"], sweep["step_length"]) if not math.isnan(s)]
design.plot([p[0] for p in pts], [p[1] for p in pts], "o-", color="tab:green", ms=4,
            label="simulated step length")
design.axhline(6.50, color="tab:red", ls="--", lw=1.0, label="thesis: 6.50 cm (its robot)")
design.set_xlabel("Rs [m]")
design.set_ylabel("step length [cm]")
design.set_title("Step length against the sagittal radius")
design.legend(fontsize=8)
save(fig, folder, "fig4-8.png")
