"""Toddler learns to walk with the thesis's actor–critic (5.4–5.6) on ToddlerStride-v0, in
numpy: one update per return-map crossing, policy noise z on the 35 tile weights, a value
estimate on 11 overlapping tiles in roll rate, eqs. 5.10–5.13.

    python3 examples/python/toddler_actor_critic.py [--strides 300] [--seed 1]
"""
import argparse

import numpy as np

from gaitlab import envs


def value_features(x, lo=0.0, hi=2.0, tiles=11, overlap=0.75):
    """ψ(x): overlapping tiles in roll rate, normalised over the active set (thesis 5.6)."""
    centres, h = np.linspace(lo, hi, tiles), (hi - lo) / (tiles - 1)
    active = np.abs(np.clip(x, lo, hi) - centres) < overlap * h
    return active / active.sum()


def learn(strides=300, seed=1, gamma=0.1, eta_w=1.0, eta_v=0.2, sigma=0.02):
    env = envs.make("gaitlab/ToddlerStride-v0", slope=0.0)
    rng = np.random.default_rng(seed)
    w = np.zeros(env.action_space.shape)                        # policy weights (5 × 7 tiles)
    grid = np.linspace(0, 2, 201)                                # Ĵ(x) ≈ g(x)/(1 − γ) (5.7)
    Psi = np.array([value_features(x) for x in grid])
    v = np.linalg.lstsq(Psi, [env.cost(x) / (1 - gamma) for x in grid], rcond=None)[0]
    x, _ = env.reset(seed=seed)
    e, costs = np.zeros_like(w), []
    for n in range(strides):
        z = rng.normal(0.0, sigma, size=w.shape)                 # exploration on the weights
        y, reward, terminated, truncated, info = env.step(w + z)
        cost, psi = -reward, value_features(x[0])
        next_value = 0.0 if terminated else gamma * value_features(y[0]) @ v
        d = cost + next_value - psi @ v                          # TD error (5.10)
        e = gamma * e + info["active"] * z                       # eligibility (5.11)
        w -= eta_w * d * e                                       # policy (5.12)
        v += eta_v * d * psi                                     # value (5.13)
        costs.append(cost)
        x = y
        if terminated or truncated:
            x, _ = env.reset()
            e[:] = 0
    return w, np.array(costs)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--strides", type=int, default=300)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    w, costs = learn(args.strides, args.seed)
    k = max(1, len(costs) // 5)
    print(f"{len(costs)} strides: mean cost of the first {k} {costs[:k].mean():.4f}, "
          f"of the last {k} {costs[-k:].mean():.4f}")
    print("learned weights (roll × roll rate):")
    print(np.round(w.reshape(5, 7), 3))
    return w, costs


if __name__ == "__main__":
    main()
