#!/usr/bin/python3
"""Work-precision diagrams (issue 15): achieved error against CPU time per map evaluation, one
PNG per problem, one curve per method, from the CSVs of gaitlab_work_precision --csv,
bench/peers/work_precision_scipy.py and gaitlab_bench hopper-work-precision --csv (same
columns; the hopper's error is the mean fall-time error [s] and its time is per rollout); rows
that did not return are left out. And summary.md: at each decade of error 1e-4 … 1e-11 (the
hopper 1e-2 … 1e-11), gaitlab's fastest method against the fastest peer, times interpolated
log-log at that error.

  /usr/bin/python3 bench/work_precision/plot.py OUT_DIR CSV [CSV...]
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def slug(name):
    return "".join(c if c.isalnum() else "-" for c in name.lower()).strip("-")


def time_at_error(pts, error):
    """log-log interpolation of CPU time at `error` on a method's (error, time) points, or None
    outside their range."""
    pts = sorted(pts)
    le = math.log(error)
    for (e0, t0), (e1, t1) in zip(pts, pts[1:]):
        l0, l1 = math.log(e0), math.log(e1)
        if l0 <= le <= l1 and l1 > l0:
            w = (le - l0) / (l1 - l0)
            return math.exp(math.log(t0) + w * (math.log(t1) - math.log(t0)))
    return None


# How each problem's axes read; the maps' default, the hopper's (gaitlab_bench
# hopper-work-precision) its own. "decades": the summary's errors 10^-k. "in_order": draw the
# curve through the points in the CSV's (setting) order, not sorted by error, and label each
# point with its setting (the hopper's error is not monotone in the tolerance). "or_better":
# the summary's time of a method at an error is the smaller of the interpolated time and that of
# its fastest point at least that accurate (marked "≤"; also where the error is outside the
# method's range), i.e. the cost of reaching that error or better.
AXES = {
    "hopper rollouts": {
        "x": "mean |fall time − reference| [s] over 200 drops (reference DOP853 at 3e-12)",
        "y": "CPU time per rollout [µs]",
        "decades": range(2, 12),
        "in_order": True,
        "or_better": True,
    },
}
DEFAULT_AXES = {
    "x": "achieved error (max-norm against DOP853 at 1e-14)",
    "y": "CPU time per map evaluation [µs]",
    "decades": range(4, 12),
    "in_order": False,
    "or_better": False,
}


def summary(curves):
    """Markdown: at each decade of error (1e-4 to 1e-11; the hopper 1e-2 to 1e-11), gaitlab's
    fastest method against the fastest peer (times interpolated at that error)."""
    lines = []
    for problem, methods in curves.items():
        lines += ["", "#### " + problem, "",
                  "| error | gaitlab's fastest | µs | fastest peer | µs | peer / gaitlab |",
                  "|---|---|---|---|---|---|"]
        for k in AXES.get(problem, DEFAULT_AXES)["decades"]:
            error = 10.0 ** -k
            best = {True: None, False: None}
            or_better = AXES.get(problem, DEFAULT_AXES)["or_better"]
            for method, pts in methods.items():
                name, t = method, time_at_error([p[:2] for p in pts], error)
                better = [p[1] for p in pts if p[0] <= error]
                if or_better and better and (t is None or min(better) < t):
                    name, t = method + " (≤)", min(better)
                mine = method.startswith("gaitlab")
                if t is not None and (best[mine] is None or t < best[mine][1]):
                    best[mine] = (name, t)
            g, q = best[True], best[False]
            cell = lambda b: ("–", "–") if b is None else (b[0], "%.2f" % b[1])  # noqa: E731
            ratio = "%.2f" % (q[1] / g[1]) if g and q else "–"
            lines.append("| %.0e | %s | %s | %s | %s | %s |" % ((error,) + cell(g) + cell(q) + (ratio,)))
    return "\n".join(lines) + "\n"


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out_dir, paths = sys.argv[1], sys.argv[2:]
    curves = {}  # problem -> method -> [(error, µs)]
    for path in paths:
        with open(path) as f:
            for row in csv.DictReader(f):
                error = float(row["error"])
                if not math.isfinite(error) or error <= 0:
                    continue
                curves.setdefault(row["problem"], {}).setdefault(row["method"], []).append(
                    (error, 1e6 * float(row["cpu_seconds"]), row["setting"]))
    os.makedirs(out_dir, exist_ok=True)
    for problem, methods in curves.items():
        fig, ax = plt.subplots(figsize=(7, 5))
        axes = AXES.get(problem, DEFAULT_AXES)
        for method, pts in sorted(methods.items()):
            if not axes["in_order"]:
                pts.sort()
            gaitlab = method.startswith("gaitlab")
            line, = ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-" if gaitlab else "s--",
                              label=method, linewidth=2 if gaitlab else 1, markersize=4)
            if axes["in_order"]:
                for e, t, setting in pts:
                    ax.annotate(setting.replace("h = ", "").replace("dt = ", ""), (e, t),
                                textcoords="offset points", xytext=(3, 3), fontsize=6,
                                color=line.get_color())
        ax.set_xlabel(axes["x"])
        ax.set_ylabel(axes["y"])
        ax.set_title("Work-precision: " + problem)
        ax.invert_xaxis()
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        path = os.path.join(out_dir, "work-precision-" + slug(problem) + ".png")
        fig.savefig(path, dpi=110)
        plt.close(fig)
        print(path)
    with open(os.path.join(out_dir, "summary.md"), "w") as f:
        f.write(summary(curves))
    print(os.path.join(out_dir, "summary.md"))


if __name__ == "__main__":
    main()
