"""Table 5.7: return-map eigenvalue moduli with 95% bootstrap intervals, per controller."""
import os

from common import plt, read_csv, run_dir, save
from walker3d_plots import eigenvalue_bars

folder = run_dir()
fig, ax = plt.subplots(figsize=(8, 4.5))
rows = (("passive", "passive (0.027 rad ramp)", "tab:blue"),
        ("feed_forward", "feed-forward (flat)", "tab:orange"),
        ("feedback", "feedback (flat)", "tab:green"),
        ("learned", "learned (flat)", "tab:red"))
for k, (key, label, color) in enumerate(rows):
    name = "eigenvalues_%s.csv" % key
    if not os.path.exists(os.path.join(folder, name)):
        continue
    eig = read_csv(folder, name)
    if eig["rank"]:
        eigenvalue_bars(ax, eig, label, color, -0.15 + 0.1 * k)
ax.axhline(1.0, color="k", lw=0.5)
ax.set_xlabel("rank")
ax.set_ylabel("|eigenvalue|")
ax.set_title("Table 5.7: least-squares return-map eigenvalues")
ax.legend(fontsize=8)
save(fig, folder, "table5-7.png")
