"""Fig. 5-3: Toddler's roll limit cycle on flat ground under the feedback state machine."""
from common import plt, read_csv, run_dir, save
from walker3d_plots import limit_cycle, roll_traces

folder = run_dir()
fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.5))
roll_traces(a, read_csv(folder, "trajectory.csv"))
a.set_title("Toddler on flat ground, feedback")
limit_cycle(b, read_csv(folder, "roll_filtered.csv"), "Roll limit cycle (feedback)")
save(fig, folder, "fig5-3.png")
