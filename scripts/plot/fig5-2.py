"""Fig. 5-2: Toddler's roll limit cycle on flat ground under the feed-forward oscillator."""
from common import plt, read_csv, run_dir, save
from walker3d_plots import limit_cycle, roll_traces

folder = run_dir()
fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.5))
roll_traces(a, read_csv(folder, "trajectory.csv"))
a.set_title("Toddler on flat ground, feed-forward")
limit_cycle(b, read_csv(folder, "roll_filtered.csv"), "Roll limit cycle (feed-forward)")
save(fig, folder, "fig5-2.png")
