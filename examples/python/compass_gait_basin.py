"""The compass gait's basin of attraction from Python (thesis Fig. 4-6's slice): the passive
gait's fixed point on the post-impact section, its multipliers, and which initial rates
(θ̇st, θ̇sw) at the fixed point's stance angle walk back to it.

    python3 examples/python/compass_gait_basin.py [--points 60] [--threads 2] [--plot basin.png]
"""
import argparse

import numpy as np

import gaitlab
from gaitlab import analysis


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=60, help="grid points per rate axis")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--plot", help="write the basin as a PNG (needs matplotlib)")
    args = parser.parse_args()

    walker = gaitlab.models.CompassGait(slope=np.radians(3))
    step = walker.step_map(t_max=3.0)
    fp = analysis.find_fixed_point(step, [-0.22, 1.09, 0.38])
    print("fixed point (θst, θ̇st, θ̇sw):", np.round(fp.x, 4), " step period:", round(fp.period, 4))
    print("multipliers |λ|:", np.round(np.abs(fp.eigenvalues), 4), " stable:", fp.stable)

    axes = [(fp.x[0], fp.x[0], 1),                           # the stance angle held
            (fp.x[1] - 1.2, fp.x[1] + 1.2, args.points),      # θ̇st
            (fp.x[2] - 1.2, fp.x[2] + 1.2, args.points)]      # θ̇sw
    labels = analysis.basin_sweep(step, axes, [fp.x], max_iterations=60, tolerance=1e-4,
                                  threads=args.threads)[0]
    walks = float(np.mean(labels == 0))
    print(f"{labels.size} initial conditions: {walks:.1%} walk to the fixed point, "
          f"{np.mean(labels == analysis.DID_NOT_RETURN):.1%} fall")
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        lo1, hi1 = axes[1][:2]
        lo2, hi2 = axes[2][:2]
        plt.imshow(labels.T == 0, origin="lower", extent=(lo1, hi1, lo2, hi2), aspect="auto",
                   cmap="Greys")
        plt.plot(fp.x[1], fp.x[2], "r+")
        plt.xlabel("θ̇st [rad/s]")
        plt.ylabel("θ̇sw [rad/s]")
        plt.title("compass gait basin (black: walks)")
        plt.savefig(args.plot, dpi=120)
    return walks


if __name__ == "__main__":
    main()
