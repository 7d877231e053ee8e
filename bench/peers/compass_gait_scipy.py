"""Peer: the compass gait walked with scipy.integrate.solve_ivp (RK45, Dormand–Prince 5(4))
at rtol = atol = 1e-10 with a terminal heel-strike event, the same equations as
gaitlab::models::CompassGait. Prints steps per second. Run with /usr/bin/python3."""
import math
import time

import numpy as np
from scipy.integrate import solve_ivp

MH, M, A, B, L, G = 10.0, 5.0, 0.5, 0.5, 1.0, 9.81
SLOPE = 3 * math.pi / 180
MARGIN = 0.05
H11 = (MH + M) * L * L + M * A * A
MLB, MB2 = M * L * B, M * B * B
GST, GSW = (MH * L + M * A + M * L) * G, M * B * G


def rhs(t, x):
    st, sw, ws, ww = x
    d = st - sw
    c, s = math.cos(d), math.sin(d)
    h12 = -MLB * c
    r1 = MLB * s * ww * ww + GST * math.sin(st)
    r2 = -MLB * s * ws * ws - GSW * math.sin(sw)
    inv = 1.0 / (H11 * MB2 - h12 * h12)
    return [ws, ww, (MB2 * r1 - h12 * r2) * inv, (H11 * r2 - h12 * r1) * inv]


def heel_strike(t, x):
    return min(x[0] + x[1] - 2 * SLOPE, x[0] - x[1] - MARGIN)


heel_strike.terminal = True
heel_strike.direction = 1


def impact(x):
    st, sw, ws, ww = x
    c = math.cos(st - sw)
    mab = M * A * B
    p = np.array([[M * B * L * c - M * A * A - (MH + M) * L * L, M * B * (L * c - B)],
                  [M * B * L * c, -MB2]])
    q = np.array([(mab - (MH * L * L + 2 * M * A * L) * c) * ws + mab * ww, mab * ws])
    v = np.linalg.solve(p, q)
    return [sw, st, v[0], v[1]]


def walk(steps):
    th = -0.218669
    x = [th, 2 * SLOPE - th, 1.092384, 0.377374]
    for _ in range(steps):
        sol = solve_ivp(rhs, (0, 5), x, method="RK45", rtol=1e-10, atol=1e-10,
                        events=heel_strike)
        if sol.status != 1:
            raise RuntimeError("no heel strike")
        x = impact(sol.y_events[0][0])
    return x


if __name__ == "__main__":
    steps = 20
    walk(2)  # warm-up
    t0 = time.perf_counter()
    x = walk(steps)
    dt = time.perf_counter() - t0
    print("compass_gait_scipy steps=%d time=%.3f s steps_per_s=%.1f final=%s"
          % (steps, dt, steps / dt, np.round(x, 6)))
