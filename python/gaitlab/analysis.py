"""Return maps (thesis 3.4), their fixed points and basins, and the least-squares return-map
fit of thesis 4.5 with bootstrap intervals."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _gaitlab


def return_map(model, *, section: str = "post-impact", **options):
    """The return map of ``model``.

    section: 'post-impact' (the walkers' step-to-step map: RimlessWheel, CompassGait),
        'analytic' (the rimless wheel's closed-form map of 4.1.3), or 'hyperplane' (any model:
        x[axis] = offset crossed in direction, keyword arguments axis, offset, direction).
    options: t_max (longest return allowed) and the integrator options of gaitlab.sim.simulate.

    The map is callable, ``r(x)`` → dict(returned, next, period, status), and has ``batch(X,
    threads=)`` for an (M, K) array of points.
    """
    if section == "post-impact":
        if not hasattr(model, "step_map"):
            raise ValueError(f"section: {type(model).__name__} has no post-impact section")
        return model.step_map(**options)
    if section == "analytic":
        if not hasattr(model, "analytic_map"):
            raise ValueError(f"section: {type(model).__name__} has no analytic map")
        return model.analytic_map()
    if section == "hyperplane":
        return model.return_map(**options)
    raise ValueError(f"section: expected 'post-impact', 'analytic' or 'hyperplane', got {section!r}")


@dataclass
class FixedPoint:
    """x* = r(x*): the point, the map's Jacobian there, its eigenvalues (the Floquet
    multipliers, by decreasing modulus), the return time, and how Newton's method ended."""
    converged: bool
    x: np.ndarray
    jacobian: np.ndarray
    eigenvalues: np.ndarray
    period: float
    residual: float
    iterations: int
    message: str

    @property
    def stable(self) -> bool:
        """Every multiplier strictly inside the unit circle."""
        return self.converged and bool(np.all(np.abs(self.eigenvalues) < 1))


def find_fixed_point(map_, guess, *, tolerance: float = 1e-10, max_iterations: int = 50,
                     relative_step: float = 1e-4) -> FixedPoint:
    """Newton's method on r(x) − x from ``guess`` (analysis::find_fixed_point)."""
    d = map_.find_fixed_point(guess, tolerance=tolerance, max_iterations=max_iterations,
                              relative_step=relative_step)
    return FixedPoint(d["converged"], d["x"], d["jacobian"], d["eigenvalues"], d["period"],
                      d["residual"], d["iterations"], d["message"])


DID_NOT_RETURN = -1
UNDECIDED = -2


def basin_sweep(map_, axes, fixed_points, *, max_iterations: int = 100, tolerance: float = 1e-6,
                threads: int = 1) -> np.ndarray:
    """Labels of a grid of section points, shaped like the grid (one axis per coordinate).

    axes: one (lo, hi, count) per coordinate of the section (a count of 1 fixes it at lo).
    fixed_points: (F, K) attractors; a point is labelled with the index of the first one an
        iterate comes within ``tolerance`` (max-norm) of, DID_NOT_RETURN (-1) when the map stops
        returning (a fall), UNDECIDED (-2) after max_iterations. Identical at any thread count.
    """
    fps = np.atleast_2d(np.asarray(fixed_points, dtype=float))
    return map_.basin_sweep([tuple(a) for a in axes], fps, max_iterations=max_iterations,
                            tolerance=tolerance, threads=threads)


def fit_linear_return_map(trials, *, equilibrium: str = "fixed_effects", tail: int = 10,
                          skip: int = 0, bootstrap: int = 0, level: float = 0.95, seed: int = 1,
                          threads: int = 1) -> dict:
    """Fits x[i+1] − x*_j = A (x[i] − x*_j) by least squares over trials (a list of (T_j, n)
    arrays of successive section crossings; thesis 4.5).

    Returns dict(a, eigenvalues, pairs, trials_used, residual_rms, equilibria) and, with
    ``bootstrap`` resamples of whole trials, modulus_interval and real_interval (n, 2): the
    percentile intervals at ``level`` of each eigenvalue by rank.
    """
    trials = [np.asarray(t, dtype=float) for t in trials]
    if bootstrap > 0:
        return _gaitlab.bootstrap_eigenvalues(trials, equilibrium=equilibrium, tail=tail,
                                              skip=skip, resamples=bootstrap, level=level,
                                              seed=seed, threads=threads)
    return _gaitlab.fit_linear_return_map(trials, equilibrium=equilibrium, tail=tail, skip=skip)
